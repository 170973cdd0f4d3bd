#!/usr/bin/env python3
"""The benchmark report: reads DIR/results.json (igacast bench) and DIR/micro.json
(igacast_micro) and writes DIR/report.md with PNG plots in DIR/plots/.

    python3 scripts/bench_report.py DIR

Figures (the paper's numbering): Fig. 15 frame time per view and front end, Table 2
passes per view, Fig. 16 point evaluations adaptive vs equidistant (totals and heat
maps), Fig. 12 tmax_scale against error and time, Fig. 13 rootiso vs heuristic
(mismatch images), Fig. 8 list memory overhead, speed against error (the `pareto` group:
per view every configuration, the Pareto front, and the fastest configuration per target
error; a `peer` group of outside renderers, if present, on the same axes), thread scaling, the GPU twin's passes against the CPU's and its allocation grid
(Fig. 8/9 on Vulkan), point evaluation against the FMA peak. Every figure carries
the machine, the date and the commit. Groups missing from the results are skipped.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_report_peer  # noqa: E402

# Front ends are whatever the results name (each job's `front_end`, its configurations'
# labels): the registry lives in C++ (accel/registry.h), so nothing here lists them.
# Ratios are against the paper's method; known front ends keep their colours across
# plots, any other gets the fallback colour.
BASELINE_FRONT_END = "lists"
FRONT_END_COLOURS = {"grid": "C0", "octree": "C1", "lists": "C2", "embree": "C3", "brute": "C4"}
FALLBACK_COLOUR = "0.55"


def load(path):
    with open(path) as f:
        return json.load(f)


class Report:
    def __init__(self, out):
        self.out = out
        self.doc = load(os.path.join(out, "results.json"))
        self.results = self.doc["results"]
        micro = os.path.join(out, "micro.json")
        self.micro = load(micro) if os.path.exists(micro) else None
        self.plots = os.path.join(out, "plots")
        os.makedirs(self.plots, exist_ok=True)
        m = self.doc["machine"]
        self.footer = "{} ({} cores) | {} | commit {}".format(
            m["cpu"], m["cores"], self.doc["date"], self.doc["commit"])
        self.md = []

    # ---- helpers ----------------------------------------------------------------
    def group(self, name):
        return [r for r in self.results if r["group"] == name]

    def group_footer(self, group):
        """The footer for a group's plots: the date and commit of the last `--group` rerun
        that measured it, else the document's."""
        m = self.doc["machine"]
        for rr in reversed(self.doc.get("reruns", [])):
            if group in rr["groups"]:
                return "{} ({} cores) | {} | commit {} (--group {})".format(
                    m["cpu"], m["cores"], rr["date"], rr["commit"], group)
        return self.footer

    def save(self, fig, name, title, footer=None):
        fig.text(0.01, 0.005, footer or self.footer, fontsize=6, color="0.4", ha="left", va="bottom")
        fig.tight_layout(rect=(0, 0.03, 1, 1))
        fig.savefig(os.path.join(self.plots, name), dpi=110)
        plt.close(fig)
        self.md.append("![{}](plots/{})\n".format(title, name))

    def h(self, text):
        self.md.append("\n## {}\n".format(text))

    def p(self, text):
        self.md.append(text + "\n")

    def table(self, header, rows):
        self.md.append("| " + " | ".join(header) + " |")
        self.md.append("|" + "---|" * len(header))
        for r in rows:
            self.md.append("| " + " | ".join(str(x) for x in r) + " |")
        self.md.append("")

    @staticmethod
    def view_key(r):
        return "{} {}".format(r["scene"], r["view"])

    @staticmethod
    def counter(r, name, default=0.0):
        return r["stats"]["counters"].get(name, default)

    @staticmethod
    def err(r):
        """Depth error of a configuration: the larger p99 of Z and Ziso, in pixel
        footprints, from the double depths where the results have them."""
        e = r.get("error")
        if not e:
            return None
        if "depth_p99_px_f64" in e:
            return max(e["depth_p99_px_f64"], e["iso_p99_px_f64"])
        return max(e["depth_p99_px"], e["iso_p99_px"])

    @staticmethod
    def labels(rs):
        """Configuration labels in the order the results first name them."""
        out = []
        for r in rs:
            if r["label"] not in out:
                out.append(r["label"])
        return out

    @staticmethod
    def front_end_of(rs, label):
        for r in rs:
            if r["label"] == label:
                return r["stats"].get("front_end", label)
        return label

    def baseline(self, rs):
        """The label ratios are taken against: the first configuration of the paper's
        front end, else the first configuration."""
        labels = self.labels(rs)
        for f in labels:
            if self.front_end_of(rs, f) == BASELINE_FRONT_END:
                return f
        return labels[0] if labels else None

    def have_images(self, r, keys):
        """Whether the per-pixel images of a job are in DIR (they are not committed: a
        `--group` rerun or a fresh clone reports from results.json alone)."""
        im = r.get("images", {})
        return all(k in im and os.path.exists(os.path.join(self.out, im[k])) for k in keys)

    def kept_plot(self, name, title):
        """A plot drawn from per-pixel images DIR no longer has: the PNG of the run that
        had them, if there is one."""
        if os.path.exists(os.path.join(self.plots, name)):
            self.md.append("![{}](plots/{})\n".format(title, name))
            self.p("(Drawn by the run that had the per-pixel images, which are not committed.)")

    @staticmethod
    def alloc_points(rs):
        """Per page size, (alloc grid, overhead, generate ms, list extent bytes) of each
        job, sorted by grid: the Fig. 8 / 9 axes."""
        pts = {}
        for r in rs:
            o = r["stats"]["options"]
            pts.setdefault(o["page_size"], []).append(
                (o["alloc_grid"], r["stats"]["counters"].get("list_memory_overhead", 0.0),
                 r["timings_ms"]["generate"], r["stats"]["memory_bytes"].get("list_extent", 0)))
        for v in pts.values():
            v.sort()
        return dict(sorted(pts.items()))

    def alloc_plot(self, pts, title, name, alt):
        """Memory overhead and generate time against the allocation grid, a line per page."""
        fig, (ax, bx) = plt.subplots(1, 2, figsize=(9, 3.6))
        for page, v in pts.items():
            ax.plot([a for a, *_ in v], [100 * o for _, o, *_ in v], "o-", label="page {}".format(page))
            bx.plot([a for a, *_ in v], [g for _, _, g, _ in v], "o-", label="page {}".format(page))
        for a in (ax, bx):
            a.set_xscale("log", base=2)
            a.set_xlabel("allocation grid (counters per side)")
            a.legend(fontsize=7)
        ax.set_ylabel("memory overhead [%] (unused pages)")
        bx.set_ylabel("generate [ms]")
        ax.set_title(title, fontsize=9)
        self.save(fig, name, alt)

    # ---- sections ---------------------------------------------------------------
    def header(self):
        d = self.doc
        self.md.append("# igacast benchmark report\n")
        m = d["machine"]
        ident = ", ".join(x for x in (m.get("cpu_id"), "Highway target " + m["simd"]
                                      if "simd" in m else None) if x)
        self.p("Machine: **{}**{}, {} cores. Date: {}. Commit: `{}`. Matrix: `{}` ({} jobs)."
               .format(m["cpu"], " ({})".format(ident) if ident else "", m["cores"], d["date"],
                       d["commit"], d["matrix_file"], len(self.results)))
        self.p("Times are medians over the repetitions of each job (warm-up excluded), in ms, "
               "of the frame (`total` = generate + sort + cast; a single-pass front end "
               "reports its interleaved work as `cast`); `build` is the front end's "
               "structure, built once per frame and not in `total`. Errors are against "
               "the brute-force truth (`igacast truth`) at each job's error size: "
               "wrong-kind pixels, and the 99th percentile of the depth errors of the first "
               "hit (Z, where both have the same kind) and of the first isosurface hit "
               "(Ziso) in pixel footprints, the larger of the two, computed from the "
               "double-precision depths of render and truth (the EXR's float32 depths "
               "resolve only about 1e-5 footprints at 128x128). "
               "Regenerate with `scripts/bench.sh` (full) or `scripts/bench.sh --quick`.")
        for rr in d.get("reruns", []):
            self.p("Measured again later (`scripts/bench.sh --group`): group {} on {}, commit `{}`."
                   .format(", ".join("`{}`".format(g) for g in rr["groups"]), rr["date"],
                           rr["commit"]))

    def frontends(self, group="frontends", title="Front ends: frame time per view (Fig. 15 analogue)",
                  figure="fig15_frontends.png"):
        rs = self.group(group)
        if not rs:
            return
        self.h(title)
        views = []
        for r in rs:
            if self.view_key(r) not in views:
                views.append(self.view_key(r))
        by = {(self.view_key(r), r["label"]): r for r in rs}
        labels = self.labels(rs)
        base = self.baseline(rs)
        fig, ax = plt.subplots(figsize=(max(6, 1.6 * len(views)), 4))
        w = 0.8 / max(1, len(labels))
        seen = set()
        for i, f in enumerate(labels):
            fe = self.front_end_of(rs, f)
            ys = [by[(v, f)]["timings_ms"]["total"] if (v, f) in by else 0 for v in views]
            ax.bar(np.arange(len(views)) + (i - (len(labels) - 1) / 2) * w, ys, w, label=f,
                   color=FRONT_END_COLOURS.get(fe, FALLBACK_COLOUR),
                   hatch="//" if fe in seen else None, edgecolor="white")
            seen.add(fe)
        ax.set_xticks(np.arange(len(views)))
        ax.set_xticklabels(views)
        ax.set_ylabel("frame time [ms] (median)")
        ax.set_yscale("log")
        ax.legend(fontsize=8)
        ax.set_title("Frame time per view, {}".format(rs[0]["size"]))
        self.save(fig, figure, "frame time per view and front end")
        rows = []
        others = [f for f in labels if f != base]
        for v in views:
            b = by.get((v, base))
            row = [v]
            for f in labels:
                r = by.get((v, f))
                row.append("{:.0f}".format(r["timings_ms"]["total"]) if r else "")
            for f in others:
                r = by.get((v, f))
                row.append("{:.2f}".format(r["timings_ms"]["total"] / b["timings_ms"]["total"])
                           if r and b else "")
            rows.append(row)
        self.table(["view"] + ["{} ms".format(f) for f in labels] +
                   ["{} / {}".format(f, base) for f in others], rows)
        rows = []
        for v in views:
            for f in labels:
                r = by.get((v, f))
                if not r:
                    continue
                e = r.get("error", {})
                rows.append([v, f, "{:.0f}".format(r["timings_ms"]["build"]),
                             "{:.2f}".format(self.counter(r, "point_evaluations") / 1e6),
                             "{:.2f}".format(self.counter(r, "intervals") / 1e6),
                             e.get("kind_mismatch", ""),
                             "{:.3g}".format(self.err(r)) if e else ""])
        self.p("Per front end: build time, point evaluations and intervals handed to the "
               "kernel, and error against the truth:")
        self.table(["view", "front end", "build ms", "evaluations (M)", "intervals (M)",
                    "wrong-kind px", "p99 depth err (px)"], rows)

    def reference(self):
        # Every front end beside the slow reference without any structure (brute), on
        # images small enough for it: the same images, so any time difference is the
        # front end's own.
        self.frontends("reference", "Front ends against the brute reference (small images)",
                       "fig15_reference.png")

    def passes(self):
        # The multi-pass front ends (a single-pass one reports everything as cast), and
        # of each front end its first configuration.
        rs, first = [], {}
        for r in self.group("frontends"):
            fe = r["stats"].get("front_end", r["label"])
            t = r["timings_ms"]
            if t.get("generate", 0) + t.get("sort", 0) > 0 and first.setdefault(fe, r["label"]) == r["label"]:
                rs.append(r)
        if not rs:
            return
        self.h("Passes per view (Table 2 analogue)")
        rows = []
        for r in rs:
            t = r["timings_ms"]
            rows.append([self.view_key(r), r["label"],
                         "{:.2f}".format(self.counter(r, "fragments") / 1e6),
                         "{:.1f}".format(t["generate"]), "{:.1f}".format(t["sort"]),
                         "{:.1f}".format(t["cast"]), "{:.1f}".format(t["total"]),
                         self.counter(r, "max_fragments_per_pixel", "")])
        self.table(["view", "front end", "fragments (M)", "generate ms", "sort ms", "cast ms",
                    "total ms", "max fragments / px"], rows)

    def sampling(self):
        rs = self.group("sampling")
        if not rs:
            return
        self.h("Point evaluations: adaptive vs equidistant sampling (Fig. 16 analogue)")
        fig, ax = plt.subplots(figsize=(6.5, 3.8))
        labels = [r["label"] for r in rs]
        ev = [self.counter(r, "point_evaluations") / 1e6 for r in rs]
        ax.bar(labels, ev, color=["C1" if l == "adaptive" else "C0" for l in labels])
        ax.set_ylabel("point evaluations [M]")
        ax.set_title("{} {} {}".format(self.view_key(rs[0]), rs[0]["size"], "evaluations"))
        for i, r in enumerate(rs):
            e = self.err(r)
            if e is not None:
                ax.annotate("p99 {:.2f} px\n{} wrong".format(e, r["error"]["kind_mismatch"]),
                            (i, ev[i]), ha="center", va="bottom", fontsize=7)
        self.save(fig, "fig16_evaluations.png", "point evaluations per sampling method")
        rows = [[r["label"], "{:.2f}".format(self.counter(r, "point_evaluations") / 1e6),
                 "{:.0f}".format(r["timings_ms"]["total"]),
                 r.get("error", {}).get("kind_mismatch", ""),
                 "{:.3g}".format(self.err(r)) if r.get("error") else ""] for r in rs]
        self.table(["sampling", "evaluations (M)", "total ms", "wrong-kind px",
                    "p99 depth err (px)"], rows)
        imgs = [r for r in rs if "images" in r]
        if imgs and not all(self.have_images(r, ["evals"]) for r in imgs):
            self.kept_plot("fig16_heatmaps.png", "per-pixel point evaluations")
        elif imgs:
            maps = []
            for r in imgs:
                im = r["images"]
                a = np.fromfile(os.path.join(self.out, im["evals"]), dtype="<f4")
                maps.append(a.reshape(im["height"], im["width"]))
            vmax = max(float(np.percentile(m, 99.5)) for m in maps) or 1.0
            fig, axes = plt.subplots(1, len(maps), figsize=(2.9 * len(maps) + 1, 3.3),
                                     constrained_layout=True)
            axes = np.atleast_1d(axes)
            for ax, r, m in zip(axes, imgs, maps):
                h = ax.imshow(m, cmap="inferno", vmin=0, vmax=vmax)
                ax.set_title("{}: {:.1f} M".format(r["label"], m.sum() / 1e6), fontsize=8)
                ax.axis("off")
            fig.colorbar(h, ax=list(axes), shrink=0.8, label="evaluations per pixel")
            fig.suptitle(self.footer, fontsize=6, color="0.4", y=0.02, va="bottom")
            fig.savefig(os.path.join(self.plots, "fig16_heatmaps.png"), dpi=90)
            plt.close(fig)
            self.md.append("![per-pixel point evaluations](plots/fig16_heatmaps.png)\n")
        ad = [r for r in rs if r["label"] == "adaptive"]
        eq = [r for r in rs if r["label"] != "adaptive" and r.get("error")]
        if ad and ad[0].get("error") and eq:
            a = ad[0]
            # The cheapest equidistant step with an error no worse than adaptive's.
            ok = [r for r in eq if self.err(r) <= self.err(a) + 1e-9 and
                  r["error"]["kind_mismatch"] <= a["error"]["kind_mismatch"]]
            if ok:
                b = min(ok, key=lambda r: self.counter(r, "point_evaluations"))
                self.p("At equal or smaller error, `{}` needs {:.2f}x the evaluations of "
                       "adaptive sampling.".format(
                           b["label"], self.counter(b, "point_evaluations") /
                           self.counter(a, "point_evaluations")))
            else:
                self.p("No equidistant step of the matrix reaches the error of adaptive "
                       "sampling.")

    def tmax(self):
        rs = self.group("tmax")
        if not rs:
            return
        self.h("t_max scale against error and time (Fig. 12 analogue)")
        xs = [float(r["stats"]["options"]["tmax_scale"]) for r in rs]
        fig, ax = plt.subplots(figsize=(6, 3.8))
        ax.plot(xs, [r["timings_ms"]["total"] for r in rs], "o-", color="C0")
        ax.set_xscale("log", base=2)
        ax.set_xlabel("tmax_scale (t_max = scale x S / n)")
        ax.set_ylabel("frame time [ms]", color="C0")
        ax2 = ax.twinx()
        ax2.plot(xs, [r["error"]["kind_mismatch"] if r.get("error") else np.nan for r in rs],
                 "s--", color="C3", label="wrong-kind px")
        ax2.plot(xs, [r["error"]["iso_only_truth"] if r.get("error") else np.nan for r in rs],
                 "^:", color="C2", label="isosurface missed")
        ax2.set_ylabel("pixels vs truth", color="C3")
        ax2.legend(fontsize=7, loc="upper left")
        ax.set_title("{} {}".format(self.view_key(rs[0]), rs[0]["size"]))
        self.save(fig, "fig12_tmax.png", "tmax_scale against error and time")
        self.table(["tmax_scale", "total ms", "evaluations (M)", "wrong-kind px",
                    "isosurface missed px", "p99 depth err (px)"],
                   [[x, "{:.0f}".format(r["timings_ms"]["total"]),
                     "{:.2f}".format(self.counter(r, "point_evaluations") / 1e6),
                     r.get("error", {}).get("kind_mismatch", ""),
                     r.get("error", {}).get("iso_only_truth", ""),
                     "{:.3g}".format(self.err(r)) if r.get("error") else ""]
                    for x, r in zip(xs, rs)])

    def faces(self):
        rs = [r for r in self.group("faces") if "images" in r and "kind" in r["images"]]
        if not rs:
            return
        self.h("Face intersection: rootiso vs heuristic (Fig. 13 analogue)")
        if not all(self.have_images(r, ["kind", "truth_kind"]) for r in rs):
            self.kept_plot("fig13_faces.png", "rootiso vs heuristic: wrong-kind pixels in red")
            self.p("Red: wrong kind; orange: same kind, depth more than one footprint off. "
                   "The count of the orange pixels needs the images, so it is left out here.")
            self.table(["view", "faces", "wrong-kind px", "wrong kind interior",
                        "p99 depth err (px)", "evaluations (M)", "total ms"],
                       [[self.view_key(r), r["label"], r["error"]["kind_mismatch"],
                         r["error"]["kind_mismatch_interior"], "{:.3g}".format(self.err(r)),
                         "{:.2f}".format(self.counter(r, "point_evaluations") / 1e6),
                         "{:.0f}".format(r["timings_ms"]["total"])] for r in rs])
            return
        fig, axes = plt.subplots(1, len(rs), figsize=(3.0 * len(rs), 3.3))
        axes = np.atleast_1d(axes)
        rows = []
        for ax, r in zip(axes, rs):
            im = r["images"]
            shape = (im["error_height"], im["error_width"])
            k = np.fromfile(os.path.join(self.out, im["kind"]), dtype="<f4").reshape(shape)
            t = np.fromfile(os.path.join(self.out, im["truth_kind"]), dtype="<f4").reshape(shape)
            rgb = np.stack([0.85 * (t > 0)] * 3, axis=-1) + 0.1
            wrong = k != t
            deep = np.zeros(shape, dtype=bool)
            if "depth_err_px" in im:
                dz = np.fromfile(os.path.join(self.out, im["depth_err_px"]),
                                 dtype="<f4").reshape(shape)
                deep = (dz > 1.0) & ~wrong
                rgb[deep] = [1.0, 0.6, 0.0]
            rgb[wrong] = [0.9, 0.1, 0.1]
            ax.imshow(np.clip(rgb, 0, 1), interpolation="nearest")
            ax.set_title("{} {}: {} wrong kind, {} depth > 1 px".format(
                r["view"], r["label"], int(wrong.sum()), int(deep.sum())), fontsize=7)
            ax.axis("off")
            rows.append([self.view_key(r), r["label"], int(wrong.sum()), int(deep.sum()),
                         r["error"]["kind_mismatch_interior"],
                         "{:.3g}".format(self.err(r)),
                         "{:.2f}".format(self.counter(r, "point_evaluations") / 1e6),
                         "{:.0f}".format(r["timings_ms"]["total"])])
        self.save(fig, "fig13_faces.png", "rootiso vs heuristic: wrong-kind pixels in red")
        self.p("Red: pixels whose kind (miss / boundary / isosurface) differs from the truth; "
               "orange: same kind, depth more than one footprint off (a hit on another "
               "sheet of the face); grey: the truth's model; at the error size.")
        self.table(["view", "faces", "wrong-kind px", "depth > 1 px", "wrong kind interior", "p99 depth err (px)",
                    "evaluations (M)", "total ms"], rows)

    def memory(self):
        rs = self.group("memory")
        if not rs:
            return
        self.h("Fragment list memory against allocation grid and page size (Fig. 8 analogue)")
        pts = self.alloc_points(rs)
        self.alloc_plot(pts, self.view_key(rs[0]), "fig8_memory.png", "list memory overhead")
        self.table(["page size", "alloc grid", "overhead %", "list extent MB", "generate ms"],
                   [[p, a, "{:.1f}".format(100 * o), "{:.1f}".format(e / 2**20),
                     "{:.1f}".format(g)] for p, v in pts.items() for a, o, g, e in v])

    # The speed-against-error study: the `pareto` group, every configuration one point
    # per view. PEER_GROUP is the hook for outside renderers (a later `peer` group, labels
    # `vtk-...`): any results of that group on the same views are drawn on the same axes
    # with their own marker and named in the tables, but take no part in the front.
    PARETO_GROUP = "pareto"
    PEER_GROUP = "peer"
    PARETO_DEFAULT = "default"
    TARGET_ERRORS = (1.0, 0.1, 0.01, 0.001)
    ERROR_FLOOR = 1e-14  # where an exact (0) error is drawn on the log axis
    # Errors below this many footprints count as equal for the front and the targets:
    # double configurations differ there only by rounding (1e-8 to 1e-13), which would put
    # arbitrary points on the front; the smallest target is 1e3 times larger.
    ERROR_RESOLUTION = 1e-6

    @staticmethod
    def err_max(r):
        """Largest depth error of Z and Ziso, in pixel footprints (double where present)."""
        e = r["error"]
        if "depth_max_px_f64" in e:
            return max(e["depth_max_px_f64"], e["iso_max_px_f64"])
        return max(e["depth_max_px"], e["iso_max_px"])

    @staticmethod
    def pareto_front(pts):
        """Indices of the points (time, error) no other point beats: sorted by time, each
        strictly more exact than every faster one (ties in time: the more exact first)."""
        order = sorted(range(len(pts)), key=lambda i: (pts[i][0], pts[i][1]))
        front, best = [], float("inf")
        for i in order:
            if pts[i][1] < best:
                front.append(i)
                best = pts[i][1]
        return front

    def speed_vs_error(self):
        rs = [r for r in self.group(self.PARETO_GROUP) if r.get("error")]
        if not rs:
            return
        peer = [r for r in self.group(self.PEER_GROUP) if r.get("error")]
        views = []
        for r in rs:
            if self.view_key(r) not in views:
                views.append(self.view_key(r))
        r0 = rs[0]
        self.h("Speed against error: the Pareto front per view")
        self.p("The `{}` group: every configuration (a label and the `igacast render` options "
               "it adds; `{}` adds none) on each view, timed at {} ({} warm-up, {} "
               "repetitions, median frame time) and compared with the brute-force truth at "
               "{} (the truth rendered once per view and cached). Error: the larger p99 of "
               "the Z and Ziso depth errors in pixel footprints of the error image, from the "
               "double depths. Tolerances given in footprints (`--eps-px`, `--bisect-px`, "
               "`--step-px`) are footprints of the image being rendered, so the error image "
               "sees each configuration at its own tolerance. A configuration is *eligible* when "
               "it has no more wrong-kind pixels than `{}` on that view; the front (the step "
               "line: the smallest error reachable within a frame time) is drawn over the "
               "eligible ones, with errors below {:g} px counted as equal (double "
               "configurations differ there only by rounding). Marker area grows with the wrong-kind pixels; a cross marks a "
               "configuration with wrong-kind pixels away from silhouettes; hollow markers "
               "are not eligible.".format(
                   self.PARETO_GROUP, self.PARETO_DEFAULT, r0["size"], r0["warmup"],
                   r0["repeat"], r0.get("error_size", "?"), self.PARETO_DEFAULT,
                   self.ERROR_RESOLUTION))
        if peer:
            self.p("Diamonds: the `{}` group (outside renderers) on the same views, not part "
                   "of the front.".format(self.PEER_GROUP))
        best_rows, all_rows = [], []
        for v in views:
            pts = [r for r in rs if self.view_key(r) == v]
            others = [r for r in peer if self.view_key(r) == v]
            x = np.array([r["timings_ms"]["total"] for r in pts])
            y = np.array([self.err(r) for r in pts])
            k = np.array([r["error"]["kind_mismatch"] for r in pts])
            ki = np.array([r["error"].get("kind_mismatch_interior", 0) for r in pts])
            d = next((r for r in pts if r["label"] == self.PARETO_DEFAULT), None)
            kmax = d["error"]["kind_mismatch"] if d else int(k.min())
            ok = k <= kmax
            idx = [i for i in range(len(pts)) if ok[i]]
            yr = np.maximum(y, self.ERROR_RESOLUTION)
            front = [idx[j] for j in self.pareto_front([(x[i], yr[i]) for i in idx])]
            yp = np.maximum(y, self.ERROR_FLOOR)
            fig, ax = plt.subplots(figsize=(8.5, 6))
            size = 18 + 60 * np.sqrt(k / max(1, k.max()))
            ax.scatter(x[ok], yp[ok], s=size[ok], c="C0", zorder=3, label="eligible")
            ax.scatter(x[~ok], yp[~ok], s=size[~ok], facecolors="none", edgecolors="C3",
                       zorder=3, label="more wrong-kind px than {}".format(self.PARETO_DEFAULT))
            if (ki > 0).any():
                ax.scatter(x[ki > 0], yp[ki > 0], marker="x", s=40, c="k", linewidths=0.8,
                           zorder=4, label="wrong kind away from silhouettes")
            if front:
                fx = [x[i] for i in front] + [x.max() * 1.5]
                fy = [yp[i] for i in front] + [yp[front[-1]]]
                ax.step(fx, fy, where="post", color="C2", lw=1.4, zorder=2, label="Pareto front")
                ax.scatter([x[i] for i in front], [yp[i] for i in front], s=110,
                           facecolors="none", edgecolors="C2", lw=1.4, zorder=4)
            for i, r in enumerate(pts):
                ax.annotate(r["label"], (x[i], yp[i]), fontsize=5.5, xytext=(3, 2),
                            textcoords="offset points", rotation=15,
                            color="k" if i in front else "0.35")
            if others:
                ox = np.array([r["timings_ms"]["total"] for r in others])
                oy = np.maximum(np.array([self.err(r) for r in others]), self.ERROR_FLOOR)
                ax.scatter(ox, oy, marker="D", s=40, c="C1", zorder=4,
                           label="{} (outside renderers)".format(self.PEER_GROUP))
                for r, a, b in zip(others, ox, oy):
                    ax.annotate(r["label"], (a, b), fontsize=6, xytext=(3, -8),
                                textcoords="offset points", color="C1")
            for t in self.TARGET_ERRORS:
                ax.axhline(t, color="0.8", lw=0.6, ls=":", zorder=1)
            allx = np.concatenate([x] + ([ox] if others else []))
            ally = np.concatenate([yp] + ([oy] if others else []))
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlim(allx.min() / 1.2, allx.max() * 1.5)
            ax.set_ylim(ally.min() / 10, max(ally.max(), 1.0) * 10)
            ax.set_xlabel("frame time [ms] (median, {})".format(r0["size"]))
            ax.set_ylabel("p99 depth error [pixel footprints] (at {})".format(
                r0.get("error_size", "?")))
            ax.set_title("Speed against error: {}".format(v), fontsize=9)
            ax.legend(fontsize=6.5, loc="upper right")
            name = "speed_vs_error_{}.png".format(
                "".join(c if c.isalnum() or c in ".-" else "_" for c in v))
            self.p("\n**{}**\n".format(v))
            self.save(fig, name, "speed against error, {}".format(v),
                      self.group_footer(self.PARETO_GROUP))
            dt = d["timings_ms"]["total"] if d else None
            if d:
                # Timing noise: the configurations doing the default's work (the same
                # precision and point evaluations) should take the same time.
                same = [x[i] for i, r in enumerate(pts)
                        if r["stats"].get("precision") == d["stats"].get("precision") and
                        self.counter(r, "point_evaluations") == self.counter(d, "point_evaluations")]
                if len(same) > 1:
                    self.p("Timing noise: {} configurations do exactly the default's work (same "
                           "precision and point evaluations) and took {:.0f} to {:.0f} ms "
                           "(default {:.0f} ms, median {:.0f} ms): differences within about "
                           "{:.0f}% are not significant here.".format(
                               len(same), min(same), max(same), dt, float(np.median(same)),
                               100 * (max(same) - min(same)) / float(np.median(same))))
                    dt = float(np.median(same))
            for t in self.TARGET_ERRORS:
                meet = [i for i in idx if yr[i] <= t]
                # The same eligibility as igacast's: no more wrong-kind pixels than the default.
                peer_meet = [r for r in others
                             if self.err(r) <= t and r["error"]["kind_mismatch"] <= kmax]
                row = [v, "{:g}".format(t)]
                if meet:
                    i = min(meet, key=lambda i: (x[i], y[i]))
                    row += ["`{}`".format(pts[i]["label"]), "{:.0f}".format(x[i]),
                            "{:.2f}".format(dt / x[i]) if dt else "",
                            "{:.3g}".format(y[i]), "{:.3g}".format(self.err_max(pts[i])), int(k[i])]
                else:
                    row += ["(none)", "", "", "", "", ""]
                if peer:
                    p = min(peer_meet, key=lambda r: r["timings_ms"]["total"]) if peer_meet else None
                    row.append("`{}` {:.0f} ms".format(p["label"], p["timings_ms"]["total"])
                               if p else "")
                best_rows.append(row)
            for i in sorted(range(len(pts)), key=lambda i: x[i]):
                r = pts[i]
                all_rows.append([v, "`{}`".format(r["label"]), "{:.0f}".format(x[i]),
                                 "{:.3g}".format(y[i]), "{:.3g}".format(self.err_max(r)),
                                 int(k[i]), int(ki[i]),
                                 "{:.2f}".format(self.counter(r, "point_evaluations") / 1e6),
                                 "yes" if i in front else ("" if ok[i] else "not eligible")])
            for r in others:
                all_rows.append([v, "`{}` ({})".format(r["label"], self.PEER_GROUP),
                                 "{:.0f}".format(r["timings_ms"]["total"]),
                                 "{:.3g}".format(self.err(r)), "{:.3g}".format(self.err_max(r)),
                                 r["error"]["kind_mismatch"],
                                 r["error"].get("kind_mismatch_interior", 0),
                                 "{:.2f}".format(self.counter(r, "point_evaluations") / 1e6), ""])
        self.p("The fastest eligible configuration per view and target error (p99 at most the "
               "target, no more wrong-kind pixels than `{}`, for the peer too); `x default`: "
               "the default's frame "
               "time (the median over the configurations doing its work, where there are "
               "several) over this one's:".format(self.PARETO_DEFAULT))
        self.table(["view", "target p99 (px)", "fastest", "total ms", "x default", "p99 (px)",
                    "max (px)", "wrong-kind px"] + (["fastest {}".format(self.PEER_GROUP)] if peer else []),
                   best_rows)
        self.p("Every configuration, by frame time:")
        self.table(["view", "configuration", "total ms", "p99 (px)", "max (px)", "wrong-kind px",
                    "away from silhouettes", "evaluations (M)", "front"], all_rows)
        bench_report_peer.section(self, rs, peer, views)

    def threads(self):
        rs = self.group("threads")
        if not rs:
            return
        self.h("Thread scaling")
        series = {}
        for r in rs:
            base = r["label"].rsplit("-t", 1)[0]
            series.setdefault(base, []).append((r["stats"]["threads"], r["timings_ms"]["total"]))
        fig, ax = plt.subplots(figsize=(5, 3.6))
        rows = []
        for name, v in series.items():
            v.sort()
            t1 = v[0][1]
            ax.plot([t for t, _ in v], [t1 / ms for _, ms in v], "o-", label=name)
            rows += [[name, t, "{:.0f}".format(ms), "{:.2f}".format(t1 / ms)] for t, ms in v]
        top = max(t for v in series.values() for t, _ in v)
        ax.plot([1, top], [1, top], "k:", label="linear")
        ax.set_xlabel("threads")
        ax.set_ylabel("speed-up over 1 thread")
        ax.legend(fontsize=7)
        ax.set_title(self.view_key(rs[0]), fontsize=9)
        self.save(fig, "threads.png", "thread scaling")
        self.table(["front end", "threads", "total ms", "speed-up"], rows)

    def precision(self):
        rs = self.group("precision")
        if not rs:
            return
        self.h("Float against double")
        self.table(["view", "precision", "total ms", "evaluations (M)", "wrong-kind px",
                    "p99 depth err (px)"],
                   [[self.view_key(r), r["label"], "{:.0f}".format(r["timings_ms"]["total"]),
                     "{:.2f}".format(self.counter(r, "point_evaluations") / 1e6),
                     r.get("error", {}).get("kind_mismatch", ""),
                     "{:.3g}".format(self.err(r)) if r.get("error") else ""] for r in rs])

    def kernel(self):
        # --kernel scalar against simd, per view and precision (labels KERNEL-PRECISION).
        rs = self.group("kernel")
        if not rs:
            return
        self.h("The scalar kernel against the vectorised one (--kernel)")
        by = {(self.view_key(r), r["label"]): r for r in rs}
        rows = []
        for r in rs:
            kernel, prec = r["label"].split("-", 1)
            ref = by.get((self.view_key(r), "scalar-" + prec))
            t = r["timings_ms"]
            rows.append([self.view_key(r), kernel, prec, "{:.0f}".format(t["total"]),
                         "{:.0f}".format(t.get("cast", 0)),
                         "{:.2f}".format(ref["timings_ms"]["cast"] / t["cast"])
                         if ref and t.get("cast") else "",
                         "{:.2f}".format(self.counter(r, "point_evaluations") / 1e6),
                         r.get("error", {}).get("kind_mismatch", ""),
                         "{:.3g}".format(self.err(r)) if r.get("error") else ""])
        self.table(["view", "kernel", "precision", "total ms", "cast ms", "cast speed-up",
                    "evaluations (M)", "wrong-kind px", "p99 depth err (px)"], rows)

    def gpu(self):
        # Two parts of one group: the passes of lists on the CPU and on Vulkan (labels
        # cpu-* and vulkan-*, the same views, sizes and precisions), and the allocation
        # grid against the page size on Vulkan (labels vulkan-gridN-pageM).
        rs = self.group("gpu")
        if not rs:
            return
        alloc = [r for r in rs if r["label"].startswith("vulkan-grid")]
        passes = [r for r in rs if r not in alloc]
        device = next((r["stats"].get("device_name") for r in rs if r["stats"].get("device_name")), "?")
        self.h("The GPU twin: lists on the CPU and on Vulkan ({})".format(device))
        if passes:
            self.p("Per pass, medians in ms at each job's size; generate and sort from Vulkan "
                   "timestamps, cast from the host's clock around its submit (lavapipe's "
                   "timestamps do not bracket a compute dispatch: docs/gpu.md), upload (scene "
                   "and lists) and readback from the host's clock; `total` is the host's clock "
                   "around generate, sort and cast (the lists' upload inside). `x cpu`: the Vulkan "
                   "frame's total over the CPU's of the same view and precision. Errors "
                   "against the truth at the error size, as elsewhere.")
            cpu = {(self.view_key(r), r["stats"]["precision"]): r for r in passes
                   if r["stats"].get("device", "cpu") != "vulkan"}
            rows = []
            for r in passes:
                t = r["timings_ms"]
                key = (self.view_key(r), r["stats"]["precision"])
                base = cpu.get(key)
                ratio = ("{:.1f}".format(t["total"] / base["timings_ms"]["total"])
                         if base is not None and r is not base else "")
                e = r.get("error") or {}
                rows.append([key[0], r["label"], r["size"],
                             "{:.0f}".format(t.get("generate", 0)), "{:.0f}".format(t.get("sort", 0)),
                             "{:.0f}".format(t.get("cast", 0)),
                             "{:.0f}".format(t.get("upload", 0) + t.get("readback", 0)),
                             "{:.0f}".format(t["total"]), ratio, e.get("kind_mismatch", ""),
                             "{:.3g}".format(self.err(r)) if e else ""])
            self.table(["view", "config", "size", "generate ms", "sort ms", "cast ms",
                        "upload + readback ms", "total ms", "x cpu", "wrong-kind px",
                        "p99 depth err (px)"], rows)
        if alloc:
            self.h("Allocation grid against page size on Vulkan (Fig. 8/9 analogue)")
            self.p("The generate pass of {} at {} (medians in ms) and the list memory's "
                   "overhead (unused entries of handed-out pages over the fragments). "
                   "`x one counter`: the generate time of one counter over this one's, at "
                   "the same page size (the paper reports up to 100x on its GPU).".format(
                       self.view_key(alloc[0]), alloc[0]["size"]))
            pts = self.alloc_points(alloc)
            self.alloc_plot(pts, "{} on {}".format(self.view_key(alloc[0]), device),
                            "fig8_gpu_alloc.png", "allocation grid and page size on Vulkan")
            rows = []
            for page, v in pts.items():
                one = v[0][2] if v[0][0] == 1 else None
                rows += [[page, a, "{:.1f}".format(g), "{:.2f}".format(one / g) if one else "",
                          "{:.1f}".format(100 * o)] for a, o, g, _ in v]
            self.table(["page size", "alloc grid", "generate ms", "x one counter", "overhead %"], rows)

    def micro_section(self):
        if not self.micro:
            return
        bms = self.micro["benchmarks"]
        # With repetitions the medians; otherwise the single runs.
        med = [b for b in bms if b.get("aggregate_name") == "median"]
        runs = med if med else [b for b in bms if b.get("run_type", "iteration") == "iteration"]

        def name(b):
            n = b.get("run_name", b["name"])
            return n[:-len("_median")] if n.endswith("_median") else n

        by = {name(b): b for b in runs}
        self.h("Micro benchmarks (Google Benchmark, one thread)")
        ctx = self.micro.get("context", {})
        self.p("{} CPUs at {} MHz, library build: {}. Full JSON in `micro.json`."
               .format(ctx.get("num_cpus", "?"), ctx.get("mhz_per_cpu", "?"),
                       ctx.get("library_build_type", "?")))
        keys = ["evals_per_s", "flops_per_s", "inversions_per_s", "newton_per_inversion",
                "calls_per_s", "evals_per_call", "hits_per_call", "segments_per_s",
                "evals_per_segment", "triangles_per_s", "seconds_per_triangle", "fragments_per_s",
                "entries_per_s"]
        rows = []
        for n, b in by.items():
            c = ", ".join("{}={:.4g}".format(k, b[k]) for k in keys if k in b)
            rows.append([n, "{:.4g} {}".format(b["real_time"], b["time_unit"]), c])
        self.table(["benchmark", "time", "counters"], rows)
        for T in ("double", "float"):
            peak = by.get("BM_FmaPeak<{}>".format(T))
            base = by.get("BM_MulAddBaseline<{}>".format(T))
            # Per kernel (--kernel scalar, simd: the micro benchmarks' simd argument; 2:
            # the scalar contraction multiversioned by the compiler, no --kernel).
            evk = {}
            for k, kname in ((0, "scalar"), (1, "simd"), (2, "multiversion")):
                ev = [(d, by.get("BM_EvaluateCell<{}>/degree:{}/simd:{}".format(T, d, k)))
                      for d in range(1, 5)]
                ev = [(d, b) for d, b in ev if b]
                if ev:
                    evk[kname] = ev
            if not peak or not evk:
                continue
            if not hasattr(self, "_fig"):
                self.h("Point evaluation against the FMA peak")
                self.p("Peak: {} fused multiply-adds ({} bit vectors), one core; baseline: the "
                       "same loop as the scalar kernel is compiled (x86-64 baseline, "
                       "SSE2, no FMA). Evaluation FLOP are an estimate of the scalar "
                       "contraction's (a multiply-add counts 2; see "
                       "bench/micro/micro_common.h), the same for every kernel: `simd` is "
                       "the vectorised kernel (--kernel simd, Highway target {}); "
                       "`multiversion` the scalar contraction compiled by GCC's function "
                       "multiversioning for the CPU, fused by the compiler "
                       "(bench/micro/micro_multiversion.h: measured, not used).".format(
                           peak.get("label", ""), int(peak.get("vector_bits", 0)),
                           next((b.get("label", "?") for _, b in evk.get("simd", [])), "-")))
                fig, ax = plt.subplots(figsize=(5.5, 3.5))
                self._fig = (fig, ax)
            fig, ax = self._fig
            rows = []
            for kname, ev in evk.items():
                pct = [100 * b["flops_per_s"] / peak["flops_per_s"] for _, b in ev]
                ax.plot([d for d, _ in ev], pct,
                        {"simd": "o-", "multiversion": "^:"}.get(kname, "s--"),
                        label="{} {} (of FMA peak)".format(T, kname))
                rows += [[T, kname, d, "{:.2f}".format(b["evals_per_s"] / 1e6),
                          "{:.2f}".format(b["flops_per_s"] / 1e9),
                          "{:.1f}".format(100 * b["flops_per_s"] / peak["flops_per_s"]),
                          "{:.1f}".format(100 * b["flops_per_s"] / base["flops_per_s"])
                          if base else ""] for d, b in ev]
            self.table(["precision", "kernel", "degree", "evaluations/s (M)", "GFLOP/s (est.)",
                        "% of FMA peak", "% of baseline peak"], rows)
            self.p("FMA peak ({}): {:.1f} GFLOP/s; baseline: {:.1f} GFLOP/s.".format(
                T, peak["flops_per_s"] / 1e9, base["flops_per_s"] / 1e9 if base else 0))
        if hasattr(self, "_fig"):
            fig, ax = self._fig
            ax.set_xlabel("degree (all three directions)")
            ax.set_ylabel("% of peak")
            ax.set_xticks([1, 2, 3, 4])
            ax.legend(fontsize=7)
            ax.set_title("evaluateCellWithAttribute, one core", fontsize=9)
            self.save(fig, "peak.png", "point evaluation as a fraction of peak")

    def write(self):
        self.header()
        for s in (self.frontends, self.reference, self.passes, self.sampling, self.tmax, self.faces,
                  self.memory, self.speed_vs_error, self.threads, self.precision, self.kernel, self.gpu,
                  self.micro_section):
            s()
        with open(os.path.join(self.out, "report.md"), "w") as f:
            f.write("\n".join(self.md) + "\n")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: bench_report.py DIR (with DIR/results.json)")
    out = sys.argv[1]
    if not os.path.exists(os.path.join(out, "results.json")):
        sys.exit("bench_report.py: {} has no results.json".format(out))
    Report(out).write()
    print("bench_report: wrote {}".format(os.path.join(out, "report.md")), file=sys.stderr)


if __name__ == "__main__":
    main()
