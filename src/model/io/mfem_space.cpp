// MFEM GridFunctions as attributes, on the mesh's own NURBS space or on another NURBS space
// of the mesh: MFEM 4.x's FiniteElementSpace::Load (fem/fespace.cpp) makes
// NURBSExtension(mesh->NURBSext, order or orders) for v0.9 "NURBS<k>" (k not the mesh's one
// order) and v1.0 "NURBS_order" / "NURBS_orders" (mesh/nurbs.cpp). Its knot vectors are
// KnotVector::DegreeElevate(order - p) of the mesh's, where p < order: the interior knots
// keep their multiplicities (so the space is smoother than the geometry at a knot, and
// does not contain it), the ends get order + 1. Its weights are 1 unless "NURBS_weights"
// gives them (one per dof; LoadFE uses them for the element's basis). Its dofs are
// numbered as the mesh's (GenerateOffsets, NURBSPatchMap) from those knot vectors.
//
// igacast keeps one basis per patch for geometry and attributes (a = sum N w a / sum N w
// with the geometry's weights), so both go onto a common basis, exactly: per patch the
// Bezier form (every interior knot of multiplicity = degree) of degree
//  - max(p_patch, p_field) when the field's weight function is proportional to the
//    patch's (both unit, or the mesh's own space after an elevation);
//  - p_geometry + p_field when the field's weights are constant and the patch's weights
//    are still the geometry's (a rational mesh, the unit weights MFEM gives an elevated
//    space): the field's numerator times the geometry's weight function;
//  - p_patch + p_field otherwise (both rational, different): everything times the other
//    side's weight function.
// A degree above kMaxSupportedDegree is refused. A second GridFunction on yet another
// space meets the model the same way: every GridFunction is elevated to a common space.
#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "model/bezier_net.h"
#include "model/error.h"
#include "model/io/mfem_dofs.h"
#include "model/io/model_io.h"
#include "model/knot_insertion.h"

namespace igacast {

using namespace mfem;  // igacast::mfem: the text layer and the dof layout

namespace {

[[noreturn]] void failAt(const std::string& path, int line, const std::string& field,
                         const std::string& msg, int patch = -1) {
  throw ModelError(fmt::format("{}:{}", path, line), patch, field, msg);
}

// KnotVector::DegreeElevate(t) of MFEM: t more end knots, interior knots kept.
KnotVec mfemDegreeElevate(const KnotVec& kv, int t) {
  KnotVec e;
  e.degree = kv.degree + t;
  e.knots.assign(static_cast<size_t>(e.degree) + 1, kv.knots.front());
  const int ncp = kv.ncp() + t;
  for (int i = e.degree + 1; i < ncp; ++i) e.knots.push_back(kv.knots[i - t]);
  e.knots.insert(e.knots.end(), static_cast<size_t>(e.degree) + 1, kv.knots.back());
  return e;
}

// The space's knot vectors (empty: the mesh's own space).
std::vector<KnotVec> spaceKnotVectors(const Mesh& m, const FespaceBlock& b,
                                      const std::string& path) {
  const size_t nkv = m.kvs.size();
  std::vector<int> target;
  if (b.v10 && b.orderField == "NURBS_orders") {
    if (b.orders.size() != nkv)
      failAt(path, b.orderLine, b.orderField,
             fmt::format("has {} orders, but the mesh has {} knot vectors", b.orders.size(), nkv));
    target.assign(b.orders.begin(), b.orders.end());
  } else if (b.v10 && b.orderField == "NURBS_order") {
    target.assign(nkv, b.order);
  } else if (!b.v10 && b.order >= 0) {
    // v0.9: NURBSExtension(mesh, k) unless k is the mesh's one order.
    bool same = true;
    for (const KnotVec& kv : m.kvs) same = same && kv.degree == b.order;
    if (!same) target.assign(nkv, b.order);
  }
  if (target.empty()) return {};
  std::vector<KnotVec> kvs;
  for (size_t i = 0; i < nkv; ++i) {
    // Refused before the elevation, which the order sizes.
    if (std::max(target[i], m.kvs[i].degree) > kMaxSupportedDegree)
      failAt(path, b.orderLine, b.orderField,
             fmt::format("order {} is above {}, the highest degree supported",
                         std::max(target[i], m.kvs[i].degree), kMaxSupportedDegree));
    const int t = target[i] - m.kvs[i].degree;
    kvs.push_back(t > 0 ? mfemDegreeElevate(m.kvs[i], t) : m.kvs[i]);
  }
  return kvs;
}

// The patch's net (x, y, z, w, attributes) in homogeneous form, in Bezier form.
BezierNet patchNet(const NurbsPatch& p) {
  return toBezierNet(p.degree, p.knots, p.size, 4 + static_cast<int>(p.attributes.size()),
                     packHomogeneous(p));
}

std::array<int, 3> maxDegree(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  return {std::max(a[0], b[0]), std::max(a[1], b[1]), std::max(a[2], b[2])};
}

bool sameBreaks(const BezierNet& a, const BezierNet& b) {
  for (int d = 0; d < 3; ++d) {
    if (a.breaks[d].size() != b.breaks[d].size()) return false;
    const double tol = 1e-12 * (a.breaks[d].back() - a.breaks[d].front());
    for (size_t i = 0; i < a.breaks[d].size(); ++i)
      if (std::abs(a.breaks[d][i] - b.breaks[d][i]) > tol) return false;
  }
  return true;
}

// Puts patch `cur` and the field net (vdim numerators v f, then v) on one basis and
// returns the patch with the field's components appended as attributes.
NurbsPatch combine(const NurbsPatch& cur, const NurbsPatch& geometry, const BezierNet& field,
                   int vdim, char& geometryDenominator, const std::string& path, int pi) {
  BezierNet net = patchNet(cur);
  if (!sameBreaks(net, field))
    failAt(path, 1, "FiniteElementSpace", "the space's knot vectors do not have the mesh's knots",
           pi);
  const int nattr = static_cast<int>(cur.attributes.size());
  BezierNet num = field;  // the field's numerators over the patch's new weight function
  num.comps = vdim;
  num.data.clear();
  for (size_t i = 0; i < field.data.size(); i += field.comps)
    num.data.insert(num.data.end(), field.data.begin() + i, field.data.begin() + i + vdim);
  const BezierNet v = netComponent(field, vdim);
  bool constantV = true;
  for (double x : v.data) constantV = constantV && x == v.data.front();
  const std::array<int, 3> q = maxDegree(net.degree, field.degree);
  double lambda = 1.0;
  const BezierNet w = netComponent(elevateNet(net, q), 3);
  if (proportionalNets(w, elevateNet(v, q), 1e-13, lambda)) {
    net = elevateNet(net, q);
    num = elevateNet(num, q);
    for (double& x : num.data) x /= lambda;
  } else if (constantV && geometryDenominator) {
    // f = (num / v0) W / W with W the geometry's weight function, at its own degree.
    const BezierNet W = netComponent(patchNet(geometry), 3);
    BezierNet scaled = num;
    for (double& x : scaled.data) x /= v.data.front();
    num = multiplyNets(scaled, W);
  } else {
    num = multiplyNets(num, netComponent(net, 3));
    net = multiplyNets(net, v);
    geometryDenominator = 0;
  }
  const std::array<int, 3> deg = maxDegree(net.degree, num.degree);
  for (int d = 0; d < 3; ++d)
    if (deg[d] > kMaxSupportedDegree)
      failAt(path, 1, "FiniteElementSpace",
             fmt::format("the common basis of the mesh and this space would have degree {} in "
                         "direction {} (above {}): the space's weight function is not "
                         "proportional to the patch's",
                         deg[d], d, kMaxSupportedDegree),
             pi);
  net = elevateNet(net, deg);
  num = elevateNet(num, deg);
  NurbsPatch out;
  out.degree = deg;
  for (int d = 0; d < 3; ++d) out.knots[d] = net.knots(d), out.size[d] = net.dim(d);
  const int n = out.controlCount();
  out.attributes.assign(static_cast<size_t>(nattr + vdim), std::vector<double>(n));
  for (int i = 0; i < n; ++i) {
    const double* h = &net.data[static_cast<size_t>(i) * net.comps];
    const double wt = h[3];
    out.control.emplace_back(h[0] / wt, h[1] / wt, h[2] / wt, wt);
    for (int a = 0; a < nattr; ++a) out.attributes[a][i] = h[4 + a] / wt;
    for (int c = 0; c < vdim; ++c)
      out.attributes[nattr + c][i] = num.data[static_cast<size_t>(i) * vdim + c] / wt;
  }
  return out;
}

}  // namespace

void addMfemGridFunction(NurbsModel& model, MfemDofMap& map, const std::string& name,
                         const std::string& path) {
  if (map.dofOf.empty())
    throw ModelError(path, -1, "--attribute-file",
                     "the mesh has no global dof numbering (patches form); GridFunctions need "
                     "the patch-topology form");
  const std::string content = readTextFile(path);
  Tokens tk(content, path, /*hasHeader=*/false);
  if (!atFespace(tk)) tk.fail("FiniteElementSpace", "not an MFEM GridFunction on a NURBS space");
  const FespaceBlock b = readFespace(tk);
  // H1 NURBS ("NURBS", "NURBS<k>"); NURBS_HDiv / NURBS_HCurl have other bases.
  if (b.collection.rfind("NURBS", 0) != 0 ||
      !std::all_of(b.collection.begin() + 5, b.collection.end(),
                   [](char c) { return c >= '0' && c <= '9'; }))
    failAt(path, b.orderLine, "FiniteElementCollection",
           fmt::format("'{}' is not an H1 NURBS collection (NURBS or NURBS<order>)", b.collection));
  std::vector<std::string> names;
  for (int c = 0; c < b.vdim; ++c) {
    names.push_back(b.vdim == 1 ? name : fmt::format("{}_{}", name, c));
    if (model.attributeIndex(names.back()) >= 0)
      throw ModelError(path, -1, "--attribute-file",
                       fmt::format("attribute '{}' exists already", names.back()));
  }
  const Mesh& mesh = *map.mesh;
  const std::vector<KnotVec> kvs = spaceKnotVectors(mesh, b, path);
  if (kvs.empty() && !b.weights.empty())
    failAt(path, b.weightsLine, "NURBS_weights", "weights of the mesh's own space");
  if (kvs.empty() && map.meshSpace) {  // the mesh's space: control point = dof
    if (b.values.size() != static_cast<size_t>(map.dofCount) * b.vdim)
      failAt(path, b.valuesLine, "values",
             fmt::format("has {} values, but the mesh has {} dofs x VDim {}", b.values.size(),
                         map.dofCount, b.vdim));
    for (int c = 0; c < b.vdim; ++c) {
      model.attributeNames.push_back(names[c]);
      for (size_t pi = 0; pi < model.patches.size(); ++pi) {
        std::vector<double> v;
        for (int dof : map.dofOf[pi]) v.push_back(nodeValue(b, dof, c, map.dofCount));
        model.patches[pi].attributes.push_back(std::move(v));
      }
    }
    return;
  }
  if (!mesh.grids.empty())
    failAt(path, b.orderLine, b.orderField.empty() ? "FiniteElementSpace" : b.orderField,
           "GridFunctions on other spaces than an NC-patch mesh's own are not supported");
  // The space's dof numbering, built as the mesh's from its knot vectors.
  Mesh s = mesh;
  std::vector<double> weights = map.weights;
  if (!kvs.empty()) {
    s.kvs = kvs;
    s.kvLine = b.orderLine, s.kvField = b.orderField;
    s.faces.clear(), s.elemFaces.clear(), s.eoff.clear(), s.foff.clear(), s.poff.clear();
    numberDofs(s, tk);
  }
  // The values (read from the file, so bounded by it) before anything sized by the dofs.
  if (b.values.size() != static_cast<size_t>(s.ndof) * b.vdim)
    failAt(path, b.valuesLine, "values",
           fmt::format("has {} values, but the space has {} dofs x VDim {}", b.values.size(),
                       s.ndof, b.vdim));
  if (!kvs.empty()) weights = b.weights.empty() ? std::vector<double>(s.ndof, 1.0) : b.weights;
  if (weights.size() != static_cast<size_t>(s.ndof))
    failAt(path, b.weightsLine, "NURBS_weights",
           fmt::format("has {} weights, but the space has {} dofs", weights.size(), s.ndof));
  if (map.geometryDenominator.empty()) map.geometryDenominator.assign(model.patches.size(), 1);
  for (size_t ei = 0; ei < s.elems.size(); ++ei) {
    const int pi = static_cast<int>(ei);
    std::array<int, 3> size;
    const std::vector<int> dofs = patchDofs(s, pi, size, tk);
    std::array<int, 3> degree;
    std::array<std::vector<double>, 3> knots;
    const auto& v = s.elems[ei];
    const int dirEnd[3] = {1, 3, 4};
    for (int d = 0; d < 3; ++d) {
      const int a = v[0], e = v[dirEnd[d]];
      const KnotVec& kv = s.kvs[s.edges[s.edge(a, e, tk)][0]];
      const KnotVec k = a > e ? flipped(kv) : kv;
      degree[d] = k.degree;
      knots[d] = k.knots;
    }
    std::vector<double> h;
    for (int dof : dofs) {
      const double w = weights[dof];
      for (int c = 0; c < b.vdim; ++c) h.push_back(w * nodeValue(b, dof, c, s.ndof));
      h.push_back(w);
    }
    const BezierNet field = toBezierNet(degree, knots, size, b.vdim + 1, std::move(h));
    model.patches[pi] = combine(model.patches[pi], map.geometry[pi], field, b.vdim,
                                map.geometryDenominator[pi], path, pi);
  }
  for (const std::string& n : names) model.attributeNames.push_back(n);
  map.meshSpace = false;
}

}  // namespace igacast
