#!/usr/bin/python3
"""The benchmark's peer (issue 12): what a ParaView user does to see an isosurface and
the boundary of a Bezier/NURBS result, with VTK's own filters (Debian's python3-vtk9,
VTK 9.1), on igacast's models (through `igacast export -o model.vtu`), for the views of
a peer matrix (bench/peer.json). Per configuration:

  iso       {"tess": 0}: vtkContourFilter directly on the Bezier cells;
            {"tess": N}: vtkTessellatorFilter (N subdivisions, every edge split: chord
            error 0) then vtkContourFilter; {"tess": "default"}: the Tessellate filter
            at its defaults (ParaView's: chord error 1e-3, at most 3 subdivisions);
  boundary  {"surface": L}: vtkDataSetSurfaceFilter on the Bezier cells at nonlinear
            subdivision level L (ParaView's Surface representation; its default is 1);
            {"tess": N}: vtkDataSetSurfaceFilter on the Tessellate output (the Surface
            representation of that output).

VTK's time (vtk_ms) is the filters' time, measured around Update(); a stage used by
several configurations of a view runs once and is charged to each. The triangles
(boundary kind 1, isosurface kind 2, as the EXR's `kind`) go to a triangle file that
`igacast bench-peer` casts at igacast's pixel centres (Embree), times and compares with
the cached truth by the same code as `igacast bench`, then merges into OUT/results.json
as the group `peer`. The view decides what is shown: an opaque boundary hides the
isosurface (no iso stage runs), `off` hides the boundary.

Levels that would not fit are skipped and recorded with the reason: a Tessellate level
is predicted from the one below it (8x the tetrahedra and the time per level; level 1
from the cells), a surface level from the one below (4x the triangles), against the
matrix's max_tetrahedra (about 210 bytes each were measured: 6e7 is about 13 GB),
max_triangles and max_stage_s.

  bench_peer.py --out DIR [--matrix bench/peer.json] [--igacast BIN] [--cache DIR]
                [--commit C] [--work DIR]
  bench_peer.py --probe     exit 0 if VTK for Python is there, 1 if not
"""
import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import time

try:
    import numpy as np
    from vtkmodules.vtkCommonCore import vtkVersion
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    from vtkmodules.vtkFiltersCore import vtkContourFilter, vtkTriangleFilter
    from vtkmodules.vtkFiltersGeneral import vtkTessellatorFilter
    from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
    from vtkmodules.util.numpy_support import vtk_to_numpy, numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkUnstructuredGrid
    from vtkmodules.vtkCommonCore import vtkPoints
    HAVE_VTK = True
except ImportError as e:  # reported by main()
    HAVE_VTK = False
    IMPORT_ERROR = str(e)

MAGIC = b"IGTRI001"
TESS_PER_CELL = 38  # tetrahedra per hexahedron per 8^level, measured (pipe, levels 1-3)


def log(msg):
    print("bench-peer: " + msg, file=sys.stderr, flush=True)


def timed(f):
    t0 = time.perf_counter()
    out = f()
    return out, 1e3 * (time.perf_counter() - t0)


def load(vtu, attribute):
    """The export, its duplicated per-cell points merged (ParaView: Clean to Grid) so
    that shared faces are inner faces, only the shown attribute kept (less work for
    VTK); x, y, z, which the export leaves out, from the coordinates (Calculator)."""
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(vtu)
    r.Update()
    g = r.GetOutput()
    pts = vtk_to_numpy(g.GetPoints().GetData()).astype(np.float64)
    pd = g.GetPointData()
    w = vtk_to_numpy(pd.GetRationalWeights()).astype(np.float64)
    if attribute in ("x", "y", "z"):
        a = pts[:, "xyz".index(attribute)].copy()
    else:
        arr = pd.GetArray(attribute)
        if arr is None or arr.GetNumberOfComponents() != 1:
            sys.exit("bench-peer: {} has no scalar point array '{}'".format(vtu, attribute))
        a = vtk_to_numpy(arr).astype(np.float64)
    size = float(np.ptp(pts, axis=0).max()) or 1.0
    q = np.round(pts / (1e-9 * size)).astype(np.int64)
    _, first, inv = np.unique(q, axis=0, return_index=True, return_inverse=True)
    inv = inv.reshape(-1)
    out = vtkUnstructuredGrid()
    p = vtkPoints()
    p.SetData(numpy_to_vtk(pts[first], deep=True))
    out.SetPoints(p)
    conn = vtk_to_numpy(g.GetCells().GetConnectivityArray()).astype(np.int64)
    offs = vtk_to_numpy(g.GetCells().GetOffsetsArray()).astype(np.int64)
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(offs, deep=True),
                  numpy_to_vtkIdTypeArray(inv[conn].astype(np.int64), deep=True))
    types = vtk_to_numpy(g.GetCellTypesArray()).copy()
    out.SetCells(numpy_to_vtk(types, deep=True), cells)  # uint8: a vtkUnsignedCharArray
    wa = numpy_to_vtk(w[first], deep=True)
    wa.SetName("RationalWeights")
    out.GetPointData().SetRationalWeights(wa)
    aa = numpy_to_vtk(a[first], deep=True)
    aa.SetName(attribute)
    out.GetPointData().AddArray(aa)
    out.GetPointData().SetActiveScalars(attribute)
    deg = g.GetCellData().GetHigherOrderDegrees()
    if deg is not None:
        out.GetCellData().SetHigherOrderDegrees(deg)
    return out


def triangles(poly):
    """The polygons of a filter's output as (vertices float64 [V,3], triangles [T,3])."""
    t = vtkTriangleFilter()
    t.SetInputData(poly)
    t.PassLinesOff()
    t.PassVertsOff()
    t.Update()
    o = t.GetOutput()
    if o.GetNumberOfPolys() == 0:
        return np.zeros((0, 3)), np.zeros((0, 3), np.uint32)
    v = vtk_to_numpy(o.GetPoints().GetData()).astype(np.float64)
    c = vtk_to_numpy(o.GetPolys().GetConnectivityArray()).astype(np.uint32).reshape(-1, 3)
    return v, c


def write_tri(path, parts):
    """parts: [(vertices, triangles, kind)] -> one triangle file (peer_mesh.h)."""
    vs, ts, ks, base = [], [], [], 0
    for v, t, k in parts:
        vs.append(v)
        ts.append(t.astype(np.uint32) + np.uint32(base))
        ks.append(np.full(len(t), k, np.uint8))
        base += len(v)
    v = np.concatenate(vs) if vs else np.zeros((0, 3))
    t = np.concatenate(ts) if ts else np.zeros((0, 3), np.uint32)
    k = np.concatenate(ks) if ks else np.zeros(0, np.uint8)
    with open(path, "wb") as f:
        f.write(MAGIC)
        f.write(np.array([len(v), len(t)], "<u8").tobytes())
        f.write(np.ascontiguousarray(v, "<f8").tobytes())
        f.write(np.ascontiguousarray(t, "<u4").tobytes())
        f.write(k.tobytes())
    return len(t)


class Skip(Exception):
    pass


class View:
    """The stages of one view's pipelines, each run once (its time charged to every
    configuration using it), with the predictions that skip what would not fit."""

    def __init__(self, grid, iso, limits):
        self.grid, self.iso, self.lim = grid, iso, limits
        self.cells = grid.GetNumberOfCells()
        self.tess_out = {}   # level -> (vtkUnstructuredGrid, ms): the last one only
        self.tess_seen = {}  # level -> (tetrahedra, ms)
        self.surf_seen = {}  # level -> (triangles, ms)
        self.done = {}       # stage key -> ((vertices, triangles), ms, triangulation ms)
        self.tess_ms = {}    # level -> ms of Tessellate (charged once per configuration)

    def repeat(self, f):
        """Median of 2 runs where one takes under a second, else the one run."""
        out, ms = timed(f)
        if ms < 1000:
            out, ms2 = timed(f)
            ms = 0.5 * (ms + ms2)
        return out, ms

    def tess(self, level):
        if level in self.tess_out:
            return self.tess_out[level]
        n = 3 if level == "default" else level
        below = self.tess_seen.get(n - 1)
        tets = below[0] * 8 if below else self.cells * TESS_PER_CELL * 8 ** n
        secs = below[1] * 8e-3 if below else tets * 3.5e-6
        if n >= 1 and (tets > self.lim["max_tetrahedra"] or secs > self.lim["max_stage_s"]):
            raise Skip("Tessellate level {} predicted {:.3g} tetrahedra and {:.0f} s "
                       "(limits {:.3g}, {:.0f} s)".format(n, tets, secs, self.lim["max_tetrahedra"],
                                                           self.lim["max_stage_s"]))
        self.tess_out.clear()  # one tessellation in memory at a time

        def run():
            t = vtkTessellatorFilter()
            t.SetInputData(self.grid)
            t.SetOutputDimension(3)
            t.MergePointsOn()
            if level != "default":
                t.SetMaximumNumberOfSubdivisions(level)
                t.SetChordError(1e-300)  # every edge split: the uniform level
            t.Update()
            o = t.GetOutput()
            o.GetPointData().SetActiveScalars(self.iso_name)
            return o
        self.iso_name = self.grid.GetPointData().GetScalars().GetName()
        out, ms = self.repeat(run)
        if level != "default":
            self.tess_seen[level] = (out.GetNumberOfCells(), ms)
        self.tess_out[level] = (out, ms)
        self.tess_ms[level] = ms
        return out, ms

    def stage(self, key):
        """((vertices, triangles), ms, triangulation ms) of ("contour", tess level or 0),
        ("tess-surface", level) or ("surface", subdivision level); ms is the stage's own
        filter, without the Tessellate it reads (tess_ms)."""
        if key in self.done:
            return self.done[key]
        what, level = key
        if what == "surface":
            below = self.surf_seen.get(level - 1)
            if below and below[0] * 4 > self.lim["max_triangles"]:
                raise Skip("Surface subdivision level {} predicted {:.3g} triangles (limit "
                           "{:.3g})".format(level, below[0] * 4, self.lim["max_triangles"]))

            def run():
                s = vtkDataSetSurfaceFilter()
                s.SetInputData(self.grid)
                s.SetNonlinearSubdivisionLevel(level)
                s.Update()
                return s.GetOutput()
            poly, ms = self.repeat(run)
        else:
            src = self.grid if level == 0 else self.tess(level)[0]

            def run():
                f = vtkContourFilter() if what == "contour" else vtkDataSetSurfaceFilter()
                f.SetInputData(src)
                if what == "contour":
                    f.SetValue(0, self.iso)
                f.Update()
                return f.GetOutput()
            poly, ms = self.repeat(run)
        tri, tri_ms = timed(lambda: triangles(poly))
        if what == "surface":
            self.surf_seen[level] = (len(tri[1]), ms)
        self.done[key] = (tri, ms, tri_ms)
        return self.done[key]


def describe(c, boundary_mode, iso_level):
    """The pipeline in words; iso_level: (the Tessellate level the isosurface used, why
    the configuration's own was not) where a fallback took a lower one."""
    def one(part, kind):
        if kind == "iso":
            t = part["tess"] if iso_level[0] is None else iso_level[0]
            return ("Contour on the Bezier cells" if t == 0 else
                    "Tessellate ({}) + Contour".format(
                        "defaults: chord error 1e-3, 3 subdivisions" if t == "default" else
                        "{} subdivisions".format(t)))
        if "surface" in part:
            return "Surface (nonlinear subdivision {})".format(part["surface"])
        t = part["tess"]
        return "Tessellate ({}) + Surface".format(
            "defaults" if t == "default" else "{} subdivisions".format(t))
    shown = []
    if boundary_mode != "off":
        shown.append("boundary: " + one(c["boundary"], "boundary"))
    if boundary_mode != "opaque":
        shown.append("isosurface: " + one(c["iso"], "iso"))
        if iso_level[1]:
            shown[-1] += " (the finest that fits: {})".format(iso_level[1])
    return "; ".join(shown)


def run_view(args, mat, scene_file, view, configs, work):
    with open(scene_file) as f:
        scene = json.load(f)
    attribute = scene.get("attribute")
    iso = scene["iso"][0]["value"]
    boundary_mode = scene.get("boundary", "opaque")
    name = os.path.splitext(os.path.basename(scene_file))[0]
    vtu = os.path.join(work, name + ".vtu")
    if not os.path.exists(vtu):
        subprocess.run([args.igacast, "export", scene_file, "-o", vtu], check=True,
                       stdout=subprocess.DEVNULL)
    grid, input_ms = timed(lambda: load(vtu, attribute))
    v = View(grid, iso, mat)
    entries, skipped, iso_levels = [], [], {}
    for c in configs:
        label = c["label"]
        parts, ms, tri_ms, tess_used = [], 0.0, 0.0, set()
        try:
            if boundary_mode != "off":
                b = c["boundary"]
                key = ("surface", b["surface"]) if "surface" in b else ("tess-surface", b["tess"])
                tri, t, tt = v.stage(key)
                parts.append((tri[0], tri[1], 1))
                ms, tri_ms = ms + t, tri_ms + tt
                if key[0] == "tess-surface":
                    tess_used.add(key[1])
            if boundary_mode != "opaque":
                level, why = c["iso"]["tess"], None
                while True:
                    try:
                        tri, t, tt = v.stage(("contour", level))
                        break
                    except Skip as e:
                        # "fallback": the finest Tessellate level below that fits.
                        if not c["iso"].get("fallback") or not isinstance(level, int) or level < 1:
                            raise
                        why, level = why or str(e), level - 1
                parts.append((tri[0], tri[1], 2))
                ms, tri_ms = ms + t, tri_ms + tt
                iso_levels[label] = (level, why)
                if level != 0:
                    tess_used.add(level)
            ms += sum(v.tess_ms[t] for t in tess_used)  # one Tessellate per level
        except Skip as e:
            log("{} {} {}: skipped: {}".format(name, view, label, e))
            skipped.append({"label": label, "reason": str(e)})
            continue
        path = os.path.join(work, "{}_{}_{}.tri".format(name, view, label))
        n = write_tri(path, parts)
        log("{} {} {}: VTK {:.0f} ms, {} triangles".format(name, view, label, ms, n))
        pipeline = describe(c, boundary_mode, iso_levels.get(label, (None, None)))
        entries.append({"label": label, "pipeline": pipeline, "triangles": path,
                        "vtk_ms": ms, "triangulate_ms": tri_ms, "input_ms": input_ms,
                        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024})
        # peak_rss_mb: the process's peak so far (its views run one after the other).
    manifest = {"scene_file": scene_file, "view": view, "size": mat["size"],
                "error_size": mat["error_size"], "repeat": mat.get("repeat", 2),
                "vtk_version": vtkVersion.GetVTKVersion(), "configs": entries,
                "skipped": skipped}
    mpath = os.path.join(work, "{}_{}_manifest.json".format(name, view))
    with open(mpath, "w") as f:
        json.dump(manifest, f, indent=1)
    cmd = [args.igacast, "bench-peer", mpath, "--out", args.out]
    if args.cache:
        cmd += ["--cache", args.cache]
    if args.commit:
        cmd += ["--commit", args.commit]
    subprocess.run(cmd, check=True)
    for e in entries:
        os.remove(e["triangles"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out")
    ap.add_argument("--matrix", default="bench/peer.json")
    ap.add_argument("--igacast", default="build/release/src/cli/igacast")
    ap.add_argument("--cache", default="build/bench-truth-cache")
    ap.add_argument("--commit", default="")
    ap.add_argument("--work", default="")
    ap.add_argument("--probe", action="store_true")
    args = ap.parse_args()
    if not HAVE_VTK:
        log("VTK for Python is missing ({}; Debian's python3-vtk9, scripts/setup.sh)".format(
            IMPORT_ERROR))
        return 1
    if args.probe:
        print(vtkVersion.GetVTKVersion())
        return 0
    if not args.out:
        ap.error("--out is required")
    with open(args.matrix) as f:
        mat = json.load(f)
    work = args.work or os.path.join(args.out, "peer-work")
    os.makedirs(work, exist_ok=True)
    t0 = time.time()
    for scene_file, views in mat["views"].items():
        for view in views:
            run_view(args, mat, scene_file, view, mat["configs"], work)
    shutil.rmtree(work, ignore_errors=True) if not args.work else None
    log("done in {:.0f} s".format(time.time() - t0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
