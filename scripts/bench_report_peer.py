"""The peer's part of the benchmark report (scripts/bench_report.py calls it after the
speed-against-error plots, which draw the peer's points): what each VTK pipeline does,
the configurations skipped and why, and per view the time ratio igacast / VTK at each
error both reach: for every peer result, the fastest igacast configuration at least as
good (p99 at most the peer's, and no more wrong-kind pixels than the peer or igacast's
default on that view, whichever is more), against the peer's time. Results come from scripts/bench_peer.py and
`igacast bench-peer` (bench/runner/peer.h), as the group `peer`.
"""


HIGH_GROUP = "pareto-hires"  # bench/matrix.json: the pareto views at 1024x1024 (quick: 512x512)


def width(size):
    return int(size.split("x")[0])


def at_high_resolution(rep, peer, views):
    """Where the peer cannot get: pixel accuracy at 1024x1024. The `pareto-hires` group
    times igacast at 1024x1024 on the pareto views; errors are measured at the error
    size and scaled to the timed size in footprints (a depth error fixed in model units,
    as a triangle's distance from the spline, grows in footprints with the width)."""
    high = [r for r in rep.group(HIGH_GROUP) if r.get("error")]
    if not high:
        return
    rows = []
    for v in views:
        mine = [r for r in high if rep.view_key(r) == v]
        if not mine:
            continue
        size = mine[0]["size"]
        d = next((r for r in mine if r["label"] == rep.PARETO_DEFAULT), None)
        kmax = d["error"]["kind_mismatch"] if d else min(r["error"]["kind_mismatch"] for r in mine)

        def scaled(r):
            return rep.err(r) * width(size) / width(r["error_size"])
        ok = [r for r in mine if scaled(r) <= 1.0 and r["error"]["kind_mismatch"] <= kmax]
        b = min(ok, key=lambda r: r["timings_ms"]["total"]) if ok else None
        theirs = [r for r in peer if rep.view_key(r) == v]
        best = min(theirs, key=lambda r: (rep.err(r), r["timings_ms"]["total"])) if theirs else None
        row = [v]
        row += (["`{}`".format(b["label"]), "{:.0f}".format(b["timings_ms"]["total"]),
                 "{:.3g}".format(scaled(b))] if b else ["(none)", "", ""])
        if best:
            e = rep.err(best) * width(size) / width(best["error_size"])
            row += ["`{}`".format(best["label"]), "{:.3g}".format(rep.err(best)),
                    "{:.3g}".format(e), "{:.0f}".format(best["timings_ms"]["total"]),
                    "yes" if e <= 1.0 else "no"]
        else:
            row += ["", "", "", "", ""]
        rows.append(row)
    rep.p("At {0} (the group `{1}`: igacast's configurations timed at {0}, their errors "
          "measured at {2} and scaled to {0} in footprints, x{3}/{4}, as a depth error "
          "fixed in model units grows; the same scaling for VTK's "
          "most accurate result, which is timed at the pareto size): the fastest igacast "
          "configuration within 1 pixel at {0} (no more wrong-kind pixels than the default), "
          "and whether VTK gets there at all.".format(size, HIGH_GROUP, high[0]["error_size"],
                                                      width(size), width(high[0]["error_size"])))
    rep.table(["view", "igacast within 1 px", "igacast ms", "igacast p99 (px, scaled)",
               "most accurate VTK", "VTK p99 (px, measured)", "VTK p99 (px, scaled)",
               "VTK ms (pareto size)", "VTK within 1 px"], rows)


def section(rep, rs, peer, views):
    """rep: the Report; rs: the pareto results with errors; peer: the peer's; views:
    the pareto views in order."""
    skipped = rep.doc.get("peer_skipped", [])
    if not peer and not skipped:
        return
    rep.h("The peer: VTK's pipelines on the same views")
    p0 = peer[0] if peer else None
    rep.p("What a ParaView user does to see the isosurface and the boundary of a Bezier/NURBS "
          "result, with VTK {} for Python (scripts/bench_peer.py): the export (`igacast export "
          "-o model.vtu`, its per-cell points merged as ParaView's Clean to Grid does, only the "
          "shown attribute kept) through vtkContourFilter on the Bezier cells, "
          "vtkTessellatorFilter at a fixed number of subdivisions (every edge split) or at its "
          "defaults (chord error 1e-3, 3 subdivisions: ParaView's) then vtkContourFilter, and "
          "vtkDataSetSurfaceFilter (ParaView's Surface representation) on the Bezier cells at a "
          "nonlinear subdivision level or on the Tessellate output. What each view shows decides "
          "what runs: an opaque boundary hides the isosurface (no contour runs), a transparent "
          "one shows both. The triangles are ray cast at igacast's pixel centres with Embree "
          "(`igacast bench-peer`, depths in double from the triangle hit) and compared with the "
          "same cached truth by the same code. Time: VTK's filters (around Update(), a stage "
          "shared by configurations counted in each) + the BVH build + the cast at {}; the "
          "triangulation for the caster is not counted. VTK's filters run on one core, the "
          "build and the cast on all.".format(
              p0["stats"].get("vtk_version", "?") if p0 else "?",
              p0["size"] if p0 else "?"))
    if peer:
        pipes = {}
        for r in peer:
            pipes.setdefault(r["label"], set()).add(r["args"])
        rep.table(["configuration", "pipeline (per boundary mode)"],
                  [["`{}`".format(k), "<br>".join(sorted(v))] for k, v in pipes.items()])
    if skipped:
        rep.p("Skipped (predicted past the limits of bench/peer.json, so as to fit the memory "
              "and the run time):")
        rep.table(["view", "configuration", "reason"],
                  [["{} {}".format(s["scene_file"], s["view"]), "`{}`".format(s["label"]),
                    s["reason"]] for s in skipped])
    rows = []
    for v in views:
        pts = [r for r in rs if rep.view_key(r) == v]
        others = sorted((r for r in peer if rep.view_key(r) == v),
                        key=lambda r: r["timings_ms"]["total"])
        d = next((r for r in pts if r["label"] == rep.PARETO_DEFAULT), None)
        kmax = d["error"]["kind_mismatch"] if d else min(r["error"]["kind_mismatch"] for r in pts)
        for o in others:
            e = max(rep.err(o), rep.ERROR_RESOLUTION)
            kind = max(kmax, o["error"]["kind_mismatch"])
            meet = [r for r in pts if max(rep.err(r), rep.ERROR_RESOLUTION) <= e and
                    r["error"]["kind_mismatch"] <= kind]
            row = [v, "`{}`".format(o["label"]), "{:.0f}".format(o["timings_ms"]["total"]),
                   "{:.3g}".format(rep.err(o)), o["error"]["kind_mismatch"]]
            if meet:
                b = min(meet, key=lambda r: r["timings_ms"]["total"])
                row += ["`{}`".format(b["label"]), "{:.0f}".format(b["timings_ms"]["total"]),
                        "{:.3g}".format(rep.err(b)),
                        "{:.3g}".format(b["timings_ms"]["total"] / o["timings_ms"]["total"])]
            else:
                row += ["(none)", "", "", ""]
            rows.append(row)
    if rows:
        rep.p("igacast against VTK: for every peer result, the fastest igacast configuration "
              "at least as good (p99 of Z and Ziso at most the peer's, and no more wrong-kind "
              "pixels than the peer or igacast's default, whichever is more), and the ratio of "
              "the frame times igacast / VTK (below 1: igacast is faster at that error):")
        rep.table(["view", "VTK", "VTK ms", "VTK p99 (px)", "VTK wrong-kind px",
                   "fastest igacast at that error", "igacast ms", "igacast p99 (px)",
                   "igacast / VTK"], rows)
    at_high_resolution(rep, peer, views)
