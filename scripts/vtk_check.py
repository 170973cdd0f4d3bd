#!/usr/bin/python3
"""VTK's side of igacast's .vtu checks (tests/vtk_test.cpp, label vtk), with VTK for
Python (Debian's python3-vtk9, VTK 9.1, for /usr/bin/python3; scripts/setup.sh).

  vtk_check.py probe                  print VTK's version (exit 1 without VTK)
  vtk_check.py order P Q R            VTK's point index of every (i, j, k), i fastest (JSON)
  vtk_check.py eval N SEED IN OUT ... N cells of each IN (every cell if fewer) at 2 random
                                      parametric points (from SEED for each IN): EvaluateLocation's point and every
                                      PointData array interpolated with its weights (JSON)
  vtk_check.py rewrite IN OUTSTEM     IN as VTK writes it: OUTSTEM_{appended_raw,
                                      appended_base64,binary,ascii,uint64_plain}.vtu, and
                                      OUTSTEM_lagrange.vtu (Lagrange hexahedra through the
                                      cells' values at their nodes) when every weight is 1
"""
import json
import random
import sys

from vtkmodules.vtkCommonCore import vtkVersion, vtkPoints, vtkDoubleArray, vtkIdList, reference
from vtkmodules.vtkCommonDataModel import (vtkHigherOrderHexahedron, vtkUnstructuredGrid,
                                           vtkGenericCell, VTK_LAGRANGE_HEXAHEDRON)
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter


def read(path):
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    if g.GetNumberOfCells() == 0:
        sys.exit(f"vtk_check: VTK read no cells from {path}")
    return g


def arrays(g):
    pd = g.GetPointData()
    wname = pd.GetRationalWeights().GetName() if pd.GetRationalWeights() else None
    out = []
    for a in range(pd.GetNumberOfArrays()):
        arr = pd.GetArray(a)
        if arr is not None and arr.GetName() != wname and arr.GetNumberOfComponents() == 1:
            out.append(arr)
    return out


def evaluate(cell, pc, attrs):
    x = [0.0, 0.0, 0.0]
    w = [0.0] * cell.GetNumberOfPoints()
    sub = reference(0)
    cell.EvaluateLocation(sub, pc, x, w)
    ids = [cell.GetPointId(i) for i in range(cell.GetNumberOfPoints())]
    vals = {a.GetName(): sum(wi * a.GetValue(i) for wi, i in zip(w, ids)) for a in attrs}
    return x, vals


def cmd_eval(n, seed, pairs):
    for src, dst in pairs:
        rng = random.Random(seed)  # the same cells and points for files of the same cells
        g = read(src)
        attrs = arrays(g)
        ids = g.GetCellData().GetArray("cell")
        nc = g.GetNumberOfCells()
        cells = sorted(rng.sample(range(nc), n)) if nc > n else range(nc)
        out = []
        cell = vtkGenericCell()
        for c in cells:
            g.GetCell(c, cell)
            for _ in range(2):
                pc = [rng.random(), rng.random(), rng.random()]
                x, vals = evaluate(cell, pc, attrs)
                out.append({"vtk_cell": c, "cell": int(ids.GetValue(c)) if ids else c,
                            "type": cell.GetCellType(), "pcoords": pc, "xyz": x,
                            "attributes": vals})
        with open(dst, "w") as f:
            json.dump(out, f)


def write(g, path, setup):
    w = vtkXMLUnstructuredGridWriter()
    w.SetFileName(path)
    w.SetInputData(g)
    setup(w)
    if not w.Write():
        sys.exit(f"vtk_check: VTK failed to write {path}")


def lagrange(g):
    """The same cells as Lagrange hexahedra: each cell's own nodes at its parametric
    coordinates, point and attributes evaluated by VTK."""
    attrs = arrays(g)
    out = vtkUnstructuredGrid()
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    data = []
    for a in attrs:
        d = vtkDoubleArray()
        d.SetName(a.GetName())
        data.append(d)
    degrees = vtkDoubleArray()
    degrees.SetName("HigherOrderDegrees")
    degrees.SetNumberOfComponents(3)
    cell = vtkGenericCell()
    for c in range(g.GetNumberOfCells()):
        g.GetCell(c, cell)
        deg = g.GetCellData().GetHigherOrderDegrees().GetTuple3(c)
        pcs = cell.GetParametricCoords()  # the Bezier cell's own point order
        ids = vtkIdList()
        for q in range(cell.GetNumberOfPoints()):
            x, vals = evaluate(cell, pcs[3 * q:3 * q + 3], attrs)
            ids.InsertNextId(pts.InsertNextPoint(x))
            for d, a in zip(data, attrs):
                d.InsertNextValue(vals[a.GetName()])
        out.InsertNextCell(VTK_LAGRANGE_HEXAHEDRON, ids)
        degrees.InsertNextTuple3(*deg)
    out.SetPoints(pts)
    for d in data:
        out.GetPointData().AddArray(d)
    out.GetCellData().SetHigherOrderDegrees(degrees)
    return out


def cmd_rewrite(src, stem):
    g = read(src)
    write(g, stem + "_appended_raw.vtu", lambda w: (w.SetDataModeToAppended(), w.EncodeAppendedDataOff()))
    write(g, stem + "_appended_base64.vtu", lambda w: (w.SetDataModeToAppended(), w.EncodeAppendedDataOn()))
    write(g, stem + "_binary.vtu", lambda w: w.SetDataModeToBinary())
    write(g, stem + "_ascii.vtu", lambda w: w.SetDataModeToAscii())
    write(g, stem + "_uint64_plain.vtu",
          lambda w: (w.SetDataModeToBinary(), w.SetHeaderTypeToUInt64(), w.SetCompressorTypeToNone()))
    wts = g.GetPointData().GetRationalWeights()
    if wts is None or all(wts.GetValue(i) == 1.0 for i in range(wts.GetNumberOfTuples())):
        write(lagrange(g), stem + "_lagrange.vtu", lambda w: w.SetDataModeToBinary())


def main(argv):
    if len(argv) >= 1 and argv[0] == "probe":
        print(vtkVersion.GetVTKVersion())
    elif len(argv) == 4 and argv[0] == "order":
        p, q, r = (int(v) for v in argv[1:])
        print(json.dumps([vtkHigherOrderHexahedron.PointIndexFromIJK(i, j, k, [p, q, r])
                          for k in range(r + 1) for j in range(q + 1) for i in range(p + 1)]))
    elif len(argv) >= 5 and argv[0] == "eval" and len(argv) % 2 == 1:
        cmd_eval(int(argv[1]), int(argv[2]), list(zip(argv[3::2], argv[4::2])))
    elif len(argv) == 3 and argv[0] == "rewrite":
        cmd_rewrite(argv[1], argv[2])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
