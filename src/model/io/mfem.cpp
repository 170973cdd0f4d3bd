// MFEM NURBS meshes: "MFEM NURBS mesh v1.0/v1.1" (patch topology + knotvectors +
// weights + FiniteElementSpace nodes, v0.9 for one order or v1.0 for orders per knot
// vector, or the per-patch "patches" form) and the
// degree-1 case of "MFEM NURBS NC-patch mesh v1.0". GridFunctions as attributes:
// mfem_space.cpp.
//
// The dof layout follows MFEM 4.10 (mesh/nurbs.cpp, mesh/nurbs.hpp): vertex dofs, then
// edge interiors in file order, then face interiors (faces numbered by first use,
// keeping that element's vertex order), then patch interiors; NURBSPatchMap maps a
// patch's (i, j, k) to a dof with the edge and face orientations (mfem_dofs.cpp). A patch's
// directions are its element edges v0->v1, v0->v3, v0->v4, and a knot vector is read
// from the edge's lower vertex id to its higher one (flipped when the patch runs the
// other way). Checked against PyMFEM 4.10 (tests/data/mfem/).
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "model/error.h"
#include "model/io/mfem_dofs.h"
#include "model/io/model_io.h"

namespace igacast {

using namespace mfem;  // igacast::mfem: the text layer and the dof layout

NurbsModel readMfemModel(const std::string& content, const std::string& path, MfemDofMap* dofsOut) {
  Tokens tk(content, path);
  const std::string& h = tk.header();
  Mesh m;
  if (h.rfind("MFEM NURBS NC-patch mesh v1.0", 0) == 0)
    m.nc = true;
  else if (h.rfind("MFEM NURBS mesh v1.0", 0) != 0 && h.rfind("MFEM NURBS mesh v1.1", 0) != 0)
    tk.fail("header", fmt::format("'{}' is not a supported MFEM NURBS mesh header", h));
  tk.expect("dimension");
  const long dim = tk.integer("dimension");
  if (dim != 3) tk.fail("dimension", fmt::format("dimension {} is not 3 (volumes only)", dim));
  tk.expect("elements");
  const long ne = tk.count("elements");
  for (long e = 0; e < ne; ++e) {
    if (m.nc) {
      tk.integer("elements rank");
      tk.integer("elements attribute");
      const long geom = tk.integer("elements geometry");
      const long ref = tk.integer("elements ref_type");
      if (geom != 5) tk.fail("elements", fmt::format("geometry {} is not a hexahedron (5)", geom));
      if (ref != 0) tk.fail("elements", "refined NC-patch topology elements are not supported");
    } else {
      tk.integer("elements attribute");
      const long geom = tk.integer("elements geometry");
      if (geom != 5) tk.fail("elements", fmt::format("geometry {} is not a hexahedron (5)", geom));
    }
    std::array<int, 8> v{};
    for (int q = 0; q < 8; ++q) v[q] = static_cast<int>(tk.count("elements vertex"));
    m.elems.push_back(v);
  }
  tk.expect("boundary");
  const long nb = tk.count("boundary");
  for (long b = 0; b < nb; ++b) {
    tk.integer("boundary attribute");
    const long geom = tk.integer("boundary geometry");
    const int nvb = geom == 3 ? 4 : geom == 1 ? 2 : geom == 2 ? 3 : 0;
    if (nvb == 0) tk.fail("boundary", fmt::format("boundary geometry {} is not supported", geom));
    for (int q = 0; q < nvb; ++q) tk.integer("boundary vertex");
  }
  std::vector<std::pair<int, std::array<int, 6>>> v2k;  // hanging vertex, (k1, k2, pv0..pv3)
  if (m.nc) {
    if (tk.peek() == "vertex_to_knotspan") {
      tk.next("vertex_to_knotspan");
      const long n = tk.count("vertex_to_knotspan");
      for (long i = 0; i < n; ++i) {
        const int tv = static_cast<int>(tk.count("vertex_to_knotspan"));
        std::array<int, 6> r{};
        for (int q = 0; q < 6; ++q) r[q] = static_cast<int>(tk.count("vertex_to_knotspan"));
        v2k.push_back({tv, r});
      }
    }
    tk.expect("coordinates");
    m.nv = static_cast<int>(tk.count("coordinates"));
    const long sd = tk.count("coordinates");
    for (long i = 0; i < m.nv * sd; ++i) tk.real("coordinates");
  }
  tk.expect("edges");
  const long ned = tk.count("edges");
  for (long e = 0; e < ned; ++e) {
    std::array<int, 3> ed{};
    for (int q = 0; q < 3; ++q) ed[q] = static_cast<int>(tk.integer("edges"));
    if (ed[0] < 0) tk.fail("edges", "negative knot vector index");
    m.edgeOf[{std::min(ed[1], ed[2]), std::max(ed[1], ed[2])}] = static_cast<int>(e);
    m.edges.push_back(ed);
  }
  if (!m.nc) {
    tk.expect("vertices");
    m.nv = static_cast<int>(tk.count("vertices"));
  }
  NurbsModel model;
  model.source = path;
  {
    const size_t s = path.find_last_of('/');
    model.name = path.substr(s == std::string::npos ? 0 : s + 1);
  }
  const std::string section = tk.next("knotvectors");
  if (section == "patches") {
    // One block per element: its own knot vectors and control points (i fastest).
    for (long e = 0; e < ne; ++e) {
      const int pi = static_cast<int>(e);
      tk.expect("knotvectors");
      if (tk.integer("knotvectors") != 3) tk.fail("knotvectors", "a patch needs 3", pi);
      NurbsPatch p;
      for (int d = 0; d < 3; ++d) {
        const KnotVec kv = readKnotVector(tk, fmt::format("knots[{}]", d));
        p.degree[d] = kv.degree;
        p.knots[d] = kv.knots;
        p.size[d] = kv.ncp();
      }
      tk.expect("dimension");
      const long sd = tk.integer("dimension");
      if (sd != 3) tk.fail("dimension", "control points must be 3D", pi);
      const std::string kind = tk.next("controlpoints");
      const bool cart = kind == "controlpoints_cartesian";
      if (!cart && kind != "controlpoints" && kind != "controlpoints_homogeneous")
        tk.fail("controlpoints", fmt::format("unknown block '{}'", kind), pi);
      const long n = static_cast<long>(p.size[0]) * p.size[1] * p.size[2];
      for (long i = 0; i < n; ++i) {
        double c[4];
        for (int q = 0; q < 4; ++q) c[q] = tk.real("control_points");
        const double w = c[3];
        if (!(w > 0)) tk.fail("weights", fmt::format("weight of point {} is {}", i, w), pi);
        if (cart)
          p.control.emplace_back(c[0], c[1], c[2], w);
        else
          p.control.emplace_back(c[0] / w, c[1] / w, c[2] / w, w);
      }
      model.patches.push_back(std::move(p));
    }
    if (dofsOut) *dofsOut = MfemDofMap{};
    return model;
  }
  if (section != "knotvectors")
    tk.fail("knotvectors", fmt::format("expected 'knotvectors' or 'patches', found '{}'", section));
  m.kvLine = tk.line();
  const long nkv = tk.count("knotvectors");
  for (long i = 0; i < nkv; ++i)
    m.kvs.push_back(readKnotVector(tk, fmt::format("knotvectors[{}]", i)));
  for (const auto& e : m.edges)
    if (e[0] >= static_cast<int>(m.kvs.size()))
      tk.fail("edges", fmt::format("knot vector {} does not exist", e[0]));
  while (tk.peek() == "refinements" || tk.peek() == "knotvector_refinements" ||
         tk.peek() == "spacing") {
    const std::string s = tk.next("spacing");
    if (s == "refinements") {
      for (int d = 0; d < 3; ++d) tk.integer("refinements");
    } else if (s == "knotvector_refinements") {
      for (long i = 0; i < nkv; ++i) {
        const long nf = tk.count("knotvector_refinements");
        for (long q = 0; q < nf; ++q) tk.integer("knotvector_refinements");
      }
    } else {
      const long ns = tk.count("spacing");
      for (long i = 0; i < ns; ++i) {
        tk.integer("spacing");
        tk.integer("spacing");
        const long ni = tk.count("spacing"), nr = tk.count("spacing");
        for (long q = 0; q < ni; ++q) tk.integer("spacing");
        for (long q = 0; q < nr; ++q) tk.real("spacing");
      }
    }
  }
  if (tk.peek() == "mesh_elements" || tk.peek() == "periodic")
    tk.fail(tk.peek(), "inactive elements and periodic meshes are not supported");
  for (const auto& [tv, r] : v2k) {
    Mesh::Grid& g = m.grids[sortedKey({r[2], r[3], r[4], r[5]})];
    if (g.n1 == 0) {
      g.pv = {r[2], r[3], r[4], r[5]};
      auto spans = [&](int a, int b) {
        const KnotVec& kv = m.kvs[m.edges[m.edge(a, b, tk)][0]];
        std::set<double> u(kv.knots.begin(), kv.knots.end());
        return static_cast<int>(u.size()) - 1;
      };
      g.n1 = spans(g.pv[0], g.pv[1]);
      g.n2 = spans(g.pv[1], g.pv[2]);
      g.at[{0, 0}] = g.pv[0];
      g.at[{g.n1, 0}] = g.pv[1];
      g.at[{g.n1, g.n2}] = g.pv[2];
      g.at[{0, g.n2}] = g.pv[3];
    }
    g.at[{r[0], r[1]}] = tv;
  }
  for (auto& [key, g] : m.grids)
    for (const auto& [ab, vtx] : g.at) g.pos[vtx] = ab;
  numberDofs(m, tk);
  const std::string wsec = tk.next("weights");
  std::vector<double> weights;  // unit weights: filled once the nodes' count is checked
  if (wsec == "weights") {
    if (tk.left() < static_cast<size_t>(m.ndof))
      tk.fail("weights",
              fmt::format("has {} tokens left, but the mesh has {} dofs", tk.left(), m.ndof));
    weights.reserve(static_cast<size_t>(m.ndof));
    for (int i = 0; i < m.ndof; ++i) weights.push_back(tk.real("weights"));
  } else if (wsec != "unitweights" && wsec != "autoweights") {
    tk.fail("weights", fmt::format("expected 'weights', found '{}'", wsec));
  }
  if (!atFespace(tk))
    tk.fail("FiniteElementSpace",
            fmt::format("expected the nodes' FiniteElementSpace (v0.9 or v1.0), found '{}'",
                        tk.peek()));
  const FespaceBlock nodes = readFespace(tk);
  if (nodes.v10Space()) {
    const bool order = !nodes.orderField.empty();
    throw ModelError(fmt::format("{}:{}", path, order ? nodes.orderLine : nodes.weightsLine), -1,
                     order ? nodes.orderField : "NURBS_weights",
                     "the nodes must be on the mesh's own NURBS space (its knot vectors and "
                     "weights)");
  }
  if (nodes.vdim != 3) tk.fail("FiniteElementSpace", fmt::format("VDim {} is not 3", nodes.vdim));
  if (nodes.values.size() != static_cast<size_t>(m.ndof) * 3)
    tk.fail("FiniteElementSpace", fmt::format("has {} values, but {} dofs x 3 are {}",
                                              nodes.values.size(), m.ndof, size_t(3) * m.ndof));
  if (weights.empty()) weights.assign(static_cast<size_t>(m.ndof), 1.0);
  MfemDofMap map;
  map.dofCount = m.ndof;
  map.weights = weights;
  for (size_t ei = 0; ei < m.elems.size(); ++ei) {
    const int pi = static_cast<int>(ei);
    std::array<int, 3> size;
    std::vector<int> dofs = patchDofs(m, pi, size, tk);
    if (m.nc) {
      const int degreeOf = m.kvs[m.edges[m.edge(m.elems[ei][0], m.elems[ei][1], tk)][0]].degree;
      if (!m.grids.empty() && degreeOf != 1)
        tk.fail("vertex_to_knotspan", "NC-patch meshes are supported for degree 1 only", pi);
      applyHangingVertices(m, pi, size, dofs);
    }
    NurbsPatch p;
    const auto& v = m.elems[ei];
    const int dirEnd[3] = {1, 3, 4};
    for (int d = 0; d < 3; ++d) {
      const int a = v[0], b = v[dirEnd[d]];
      const KnotVec& kv = m.kvs[m.edges[m.edge(a, b, tk)][0]];
      const KnotVec k = a > b ? flipped(kv) : kv;
      p.degree[d] = k.degree;
      p.knots[d] = k.knots;
      p.size[d] = size[d];
    }
    // The four parallel edges of a direction must use knot vectors of one size.
    for (int le = 0; le < 12; ++le) {
      const int d = le < 8 ? (le % 2 == 0 ? 0 : 1) : 2;
      const int e = m.edge(v[kHexEdges[le][0]], v[kHexEdges[le][1]], tk);
      if (m.ncpOfEdge(e) != size[d])
        tk.fail("edges",
                fmt::format("edges of one direction of patch {} use knot vectors of "
                            "different sizes",
                            pi),
                pi);
    }
    for (int dof : dofs) {
      if (dof < 0 || dof >= m.ndof) tk.fail("FiniteElementSpace", "dof out of range", pi);
      p.control.emplace_back(nodeValue(nodes, dof, 0, m.ndof), nodeValue(nodes, dof, 1, m.ndof),
                             nodeValue(nodes, dof, 2, m.ndof), weights[dof]);
    }
    map.dofOf.push_back(std::move(dofs));
    model.patches.push_back(std::move(p));
  }
  // The faces two elements share are the interfaces the file declares: the matcher
  // (faces.cpp) joins the cells on them even where the two sides' knot breaks differ.
  // kHexFaces[lf] as a cell face 2 d + side: {3,2,1,0} is w = 0, {0,1,5,4} v = 0, {1,2,6,5}
  // u = 1, {2,3,7,6} v = 1, {3,0,4,7} u = 0, {4,5,6,7} w = 1.
  constexpr int kCellFaceOfHexFace[6] = {4, 2, 1, 3, 0, 5};
  std::map<int, std::vector<std::pair<int, int>>> users;  // mesh face -> (patch, cell face)
  for (size_t ei = 0; ei < m.elemFaces.size(); ++ei)
    for (int lf = 0; lf < 6; ++lf)
      users[m.elemFaces[ei][lf]].emplace_back(static_cast<int>(ei), kCellFaceOfHexFace[lf]);
  for (const auto& [face, u] : users)
    if (u.size() == 2)
      model.interfaces.push_back({{u[0].first, u[1].first}, {u[0].second, u[1].second}});
  if (dofsOut) {
    map.geometry = model.patches;
    map.mesh = std::make_shared<const Mesh>(std::move(m));
    *dofsOut = std::move(map);
  }
  return model;
}

}  // namespace igacast
