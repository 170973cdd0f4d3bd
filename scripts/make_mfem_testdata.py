#!/usr/bin/env python3
"""Makes the MFEM test meshes of tests/data/mfem whose degrees differ per direction.

MFEM writes the nodal space of such a mesh as `MFEM FiniteElementSpace v1.0` with
`FiniteElementCollection: NURBS` (no order) and an `End: MFEM FiniteElementSpace v1.0`
line. Each mesh here is one patch of the unit cube (topology of data/mfem/cube-nurbs.mesh)
with knot vectors of the given degrees, weights other than 1 and control points at the
Greville points of a smoothly bent cube. PyMFEM loads it, MFEM prints it (the committed
file is MFEM's own output) and MFEM evaluates it at reference points, added to
tests/data/mfem/mfem_reference_points.json (the test MfemMesh.MatchesPyMfemReferencePoints).

Usage (PyMFEM 4.10: python3 -m venv /tmp/pymfem && /tmp/pymfem/bin/pip install mfem):
  /tmp/pymfem/bin/python scripts/make_mfem_testdata.py
"""
import json
import math
import os
import random

import mfem.ser as mfem

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "tests", "data", "mfem")
CUBE = os.path.join(ROOT, "data", "mfem", "cube-nurbs.mesh")

# name: knot vectors (degree, knots) of directions x, y, z (edges 0-1, 0-3, 0-4).
MESHES = {
    "var-223-nurbs.mesh": [(2, [0, 0, 0, 0.5, 1, 1, 1]), (2, [0, 0, 0, 1, 1, 1]),
                           (3, [0, 0, 0, 0, 1, 1, 1, 1])],
    "var-123-nurbs.mesh": [(1, [0, 0, 0.4, 1, 1]), (2, [0, 0, 0, 1, 1, 1]),
                           (3, [0, 0, 0, 0, 0.5, 1, 1, 1, 1])],
}


def greville(p, knots):
    n = len(knots) - p - 1
    return [sum(knots[i + 1:i + p + 1]) / p if p > 0 else knots[i] for i in range(n)]


def spans(p, knots):
    """First basis index of each non-empty knot span."""
    return [i - p for i in range(p, len(knots) - p - 1) if knots[i + 1] > knots[i]]


def bent(g):
    x, y, z = g
    return (x + 0.15 * math.sin(math.pi * y) * z, y + 0.1 * x * x, z + 0.2 * x * y)


def weight(i, j, k):
    return 1.0 + 0.25 * ((i + 2 * j + 3 * k) % 3)  # 1, 1.25, 1.5


def mesh_text(kvs, weights, nodes):
    base = open(CUBE).read()
    text = base[:base.index("knotvectors")] + "knotvectors\n3\n"
    for p, U in kvs:
        text += f"{p} {len(U) - p - 1} " + " ".join(repr(float(u)) for u in U) + "\n"
    text += "\nweights\n" + "\n".join(repr(w) for w in weights) + "\n\n"
    text += ("MFEM FiniteElementSpace v1.0\nFiniteElementCollection: NURBS\nVDim: 3\n"
             "Ordering: 1\nEnd: MFEM FiniteElementSpace v1.0\n\n")
    text += "\n".join(" ".join(repr(c) for c in n) for n in nodes) + "\n"
    return text


def load(text, path):
    with open(path, "w") as f:
        f.write(text)
    return mfem.Mesh(path, 1, 1)


def dof_to_ijk(m, kvs):
    """(i, j, k) of every dof: element e's local basis functions are lexicographic,
    elements run span i fastest."""
    fes = m.GetNodes().FESpace()
    first = [spans(p, U) for p, U in kvs]
    size = [len(U) - p - 1 for p, U in kvs]
    ijk = {}
    e = 0
    for c in first[2]:
        for b in first[1]:
            for a in first[0]:
                dofs = fes.GetElementDofs(e)
                q = 0
                for l2 in range(kvs[2][0] + 1):
                    for l1 in range(kvs[1][0] + 1):
                        for l0 in range(kvs[0][0] + 1):
                            ijk[dofs[q]] = (a + l0, b + l1, c + l2)
                            q += 1
                e += 1
    assert len(ijk) == size[0] * size[1] * size[2]
    return ijk


def main():
    ref_path = os.path.join(OUT, "mfem_reference_points.json")
    ref = json.load(open(ref_path))
    rng = random.Random(11)
    tmp = "/tmp/igacast_mfem_testdata.mesh"
    for name, kvs in MESHES.items():
        size = [len(U) - p - 1 for p, U in kvs]
        ndof = size[0] * size[1] * size[2]
        m = load(mesh_text(kvs, [1.0] * ndof, [(0.0, 0.0, 0.0)] * ndof), tmp)
        ijk = dof_to_ijk(m, kvs)
        g = [greville(p, U) for p, U in kvs]
        weights = [weight(*ijk[d]) for d in range(ndof)]
        nodes = [bent((g[0][ijk[d][0]], g[1][ijk[d][1]], g[2][ijk[d][2]])) for d in range(ndof)]
        m = load(mesh_text(kvs, weights, nodes), tmp)
        out = os.path.join(OUT, name)
        m.Print(out)  # MFEM's own form of the file
        m = mfem.Mesh(out, 1, 1)
        points = []
        for e in range(m.GetNE()):
            T = m.GetElementTransformation(e)
            locals_ = [[0.13, 0.71, 0.37], [0.5, 0.5, 0.5], [1.0, 0.0, 1.0],
                       [rng.random(), rng.random(), rng.random()]]
            for loc in locals_:
                ip = mfem.IntegrationPoint()
                ip.Set3(*loc)
                x = T.Transform(ip)  # PyMFEM returns the point (Transform(ip, x) leaves x)
                points.append({"cell": e, "local": loc, "xyz": [float(x[0]), float(x[1]), float(x[2])]})
        ref["meshes"][name] = {"elements": m.GetNE(), "points": points}
        print(name, m.GetNE(), "elements")
    with open(ref_path, "w") as f:
        json.dump(ref, f, indent=0)
        f.write("\n")
    os.remove(tmp)


if __name__ == "__main__":
    main()
