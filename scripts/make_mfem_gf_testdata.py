#!/usr/bin/env python3
"""Makes the MFEM GridFunctions of tests/data/mfem/*.gf on order-elevated NURBS spaces.

MFEM (fem/fespace.cpp, FiniteElementSpace::Save) writes a space of other orders than the
mesh's nodes, `new NURBSExtension(mesh->NURBSext, order or orders)`, as
  - `FiniteElementSpace` (v0.9) with `FiniteElementCollection: NURBS<order>` when it has one
    order and unit weights (the weights such an extension starts with),
  - `MFEM FiniteElementSpace v1.0` with `NURBS_order <order>` or `NURBS_orders <one per knot
    vector>`, then `NURBS_weights <one per dof>` when they are not all 1.
PyMFEM does not wrap NURBSExtension, so each space is made the way MFEM reads such a file
(FiniteElementSpace::Load): a header written here, loaded by GridFunction(mesh, file), then the L2
projection of a smooth non-polynomial function and GridFunction::Save (the
committed file is MFEM's own output). MFEM's own values at reference points of each element
(GridFunction::GetValue / GetVectorValue, and the physical point) go into the
"gridfunctions" of tests/data/mfem/mfem_reference_points.json (the test
MfemGridFunction.MatchesPyMfemOnElevatedSpaces).

Usage (PyMFEM 4.10: python3 -m venv /tmp/pymfem && /tmp/pymfem/bin/pip install mfem):
  /tmp/pymfem/bin/python scripts/make_mfem_gf_testdata.py
"""
import json
import math
import os
import random

import mfem.ser as mfem

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "tests", "data", "mfem")
V10 = "MFEM FiniteElementSpace v1.0\nFiniteElementCollection: NURBS\nVDim: {vdim}\nOrdering: {ord}\n"
END = "End: MFEM FiniteElementSpace v1.0\n"

# name: (mesh, VDim, Ordering, space header lines or a callable of the dof count for weights)
GFS = {
    # one order, unit weights: v0.9 "NURBS3" on a mesh of orders 2, 2, 3 with weights != 1
    "var-223-o3.gf": ("tests/data/mfem/var-223-nurbs.mesh", 1, 0, "o3"),
    # orders per knot vector (x, y, z here)
    "var-223-o343.gf": ("tests/data/mfem/var-223-nurbs.mesh", 1, 0, [3, 4, 3]),
    # the space's own weights (NURBS_weights), a vector field ordered by VDim
    "var-223-o3w.gf": ("tests/data/mfem/var-223-nurbs.mesh", 3, 1, "o3w"),
    # four patches sharing edges and faces, rational, a C0 knot (elevated to C1 by MFEM)
    "pipe-o3.gf": ("data/mfem/pipe-nurbs.mesh", 1, 0, "o3"),
    # four patches of mixed degrees 2 and 3, knot vectors read against their patches'
    # directions (flipped), unit weights: one order 4
    "c204-o4.gf": ("tests/data/mfem/c204.mesh", 1, 0, "o4"),
    # unit weights on both sides, orders per direction from 1
    "cube-o234.gf": ("data/mfem/cube-nurbs.mesh", 2, 0, [2, 3, 4]),
}


def field(x):
    return [math.sin(2 * x[0]) * math.exp(x[1]) + math.cos(3 * x[2]),
            1.0 / (2.0 + x[0] * x[1] - x[2]),
            math.atan(x[0] + 2 * x[1] * x[2])]


class Scalar(mfem.PyCoefficient):
    def EvalValue(self, x):
        return field(x)[0]


class Vector(mfem.VectorPyCoefficient):
    def __init__(self, n):
        super().__init__(n)
        self.n = n

    def EvalValue(self, x):
        return field(x)[:self.n]


def project(gf, vdim):
    """L2 projection (mass matrix, Jacobi-preconditioned CG): interpolation (ProjectCoefficient) fails on
    NURBS elements of orders that differ per direction."""
    fes = gf.FESpace()
    a = mfem.BilinearForm(fes)
    b = mfem.LinearForm(fes)
    if vdim == 1:
        c = Scalar()
        a.AddDomainIntegrator(mfem.MassIntegrator())
        b.AddDomainIntegrator(mfem.DomainLFIntegrator(c))
    else:
        c = Vector(vdim)
        a.AddDomainIntegrator(mfem.VectorMassIntegrator())
        b.AddDomainIntegrator(mfem.VectorDomainLFIntegrator(c))
    a.Assemble()
    a.Finalize()
    b.Assemble()
    gf.Assign(0.0)
    A = a.SpMat()
    mfem.PCG(A, mfem.DSmoother(A), b, gf, 0, 4000, 1e-24, 0.0)  # relative 1e-12, Jacobi


def space_header(spec, vdim, ordering, nkv):
    if spec in ("o3", "o4", "o3w"):
        if spec != "o3w":
            return (f"FiniteElementSpace\nFiniteElementCollection: NURBS{spec[1]}\nVDim: {vdim}\n"
                    f"Ordering: {ordering}\n"), None
        return V10.format(vdim=vdim, ord=ordering) + "NURBS_order\n3\n", "weights"
    assert len(spec) == nkv
    return V10.format(vdim=vdim, ord=ordering) + "NURBS_orders\n" + " ".join(map(str, spec)) + "\n" + END, None


def load(mesh, text):
    path = "/tmp/igacast_mfem_gf_probe.gf"
    with open(path, "w") as f:
        f.write(text + "\n" + "0\n" * 100000)  # Load reads as many values as the space has
    gf = mfem.GridFunction(mesh, path)
    os.remove(path)
    return gf


def nkv(mesh_path):
    lines = [l.split("#")[0].strip() for l in open(mesh_path)]
    lines = [l for l in lines if l]
    return int(lines[lines.index("knotvectors") + 1])


def main():
    ref_path = os.path.join(OUT, "mfem_reference_points.json")
    ref = json.load(open(ref_path))
    ref["gridfunctions"] = {}
    rng = random.Random(12)
    for name, (mesh_rel, vdim, ordering, spec) in GFS.items():
        mesh = mfem.Mesh(os.path.join(ROOT, mesh_rel), 1, 1)
        head, weights = space_header(spec, vdim, ordering, nkv(os.path.join(ROOT, mesh_rel)))
        if weights:
            # the space's own weights: load once for the dof count, then with the weights
            n = load(mesh, head + END).FESpace().GetNDofs()
            ws = [1.0 + 0.4 * (0.5 + 0.5 * math.sin(1.7 * i)) for i in range(n)]
            head += "NURBS_weights\n" + "\n".join(repr(w) for w in ws) + "\n" + END
        gf = load(mesh, head)
        project(gf, vdim)
        out = os.path.join(OUT, name)
        gf.Save(out)
        gf = mfem.GridFunction(mesh, out)  # what MFEM reads back from the file
        points = []
        for e in range(mesh.GetNE()):
            T = mesh.GetElementTransformation(e)
            for loc in [[0.13, 0.71, 0.37], [1.0, 0.0, 1.0],
                        [rng.random(), rng.random(), rng.random()]]:
                ip = mfem.IntegrationPoint()
                ip.Set3(*loc)
                x = T.Transform(ip)
                if vdim == 1:
                    vals = [float(gf.GetValue(e, ip))]
                else:
                    v = mfem.Vector(vdim)
                    gf.GetVectorValue(e, ip, v)
                    vals = [float(v[c]) for c in range(vdim)]
                points.append({"cell": e, "local": loc,
                               "xyz": [float(x[0]), float(x[1]), float(x[2])], "values": vals})
        ref["gridfunctions"][name] = {"mesh": mesh_rel, "vdim": vdim,
                                      "ndof": gf.FESpace().GetNDofs(), "points": points}
        print(name, mesh.GetNE(), "elements,", gf.FESpace().GetNDofs(), "dofs")
    ref["generated_by_gridfunctions"] = (
        "PyMFEM 4.10 (pip mfem 4.10.0.1): GridFunction(mesh, file).GetValue(e, ip) / "
        "GetVectorValue; scripts/make_mfem_gf_testdata.py")
    with open(ref_path, "w") as f:
        json.dump(ref, f, indent=0)
        f.write("\n")


if __name__ == "__main__":
    main()
