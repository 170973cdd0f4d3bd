// The only CGAL translation unit (TOOLCHAIN.md: keep CGAL's flags out of the rest).
#include <CGAL/Convex_hull_traits_3.h>
#include <CGAL/Convex_hull_traits_adapter_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/property_map.h>

#include <map>

#include "model/hull.h"

namespace igacast {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Point2 = Kernel::Point_2;
// Robust traits: orientation tests against planes through three input points are
// exact (filtered). The plain kernel, which the overload without traits uses,
// constructs planes inexactly and trips quickhull's assertions on near-coplanar faces.
using Traits = CGAL::Convex_hull_traits_3<Kernel, CGAL::Default, CGAL::Tag_true>;
using Triangles = std::vector<std::array<std::size_t, 3>>;

// A polygon: the 2D hull of the points projected into their plane, fanned into
// triangles counter-clockwise seen from +normal.
HullResult flatHull(const std::vector<glm::dvec3>& p, const std::vector<int>& index,
                    const glm::dvec3& origin, const glm::dvec3& e1, const glm::dvec3& e2) {
  HullResult r;
  std::vector<Point2> q;
  for (const glm::dvec3& x : p) q.emplace_back(glm::dot(x - origin, e1), glm::dot(x - origin, e2));
  std::vector<std::size_t> ids(q.size()), out;
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = i;
  using Adapter =
      CGAL::Convex_hull_traits_adapter_2<Kernel, CGAL::Pointer_property_map<Point2>::type>;
  CGAL::convex_hull_2(ids.begin(), ids.end(), std::back_inserter(out),
                      Adapter(CGAL::make_property_map(q)));
  if (out.size() < 3) return r;
  for (std::size_t i : out) r.vertices.push_back(index[i]);
  for (uint32_t k = 1; k + 1 < out.size(); ++k) r.triangles.push_back({0, k, k + 1});
  r.flat = true;
  r.valid = true;
  return r;
}

}  // namespace

HullResult convexHull(const glm::dvec3* pts, int n, double flatTolerance) {
  HullResult r;
  // Exact duplicates (collapsed edges) are removed first: CGAL's quickhull asserts on
  // them in some configurations. firstIndex maps a point to its first input index.
  std::map<std::array<double, 3>, int> firstIndex;
  std::vector<glm::dvec3> p;
  std::vector<int> index;
  for (int i = 0; i < n; ++i)
    if (firstIndex.emplace(std::array<double, 3>{pts[i].x, pts[i].y, pts[i].z}, i).second) {
      p.push_back(pts[i]);
      index.push_back(i);
    }
  if (p.size() < 3) return r;
  // Plane through the farthest pair (a, b) and the point c farthest from their line.
  size_t a = 0, b = 0, c = 0;
  double best = -1.0;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 1; j < p.size(); ++j)
      if (glm::dot(p[i] - p[j], p[i] - p[j]) > best)
        best = glm::dot(p[i] - p[j], p[i] - p[j]), a = i, b = j;
  const glm::dvec3 e1 = glm::normalize(p[b] - p[a]);
  best = -1.0;
  for (size_t i = 0; i < p.size(); ++i) {
    glm::dvec3 v = p[i] - p[a];
    v -= e1 * glm::dot(v, e1);
    if (glm::dot(v, v) > best) best = glm::dot(v, v), c = i;
  }
  if (!(std::sqrt(best) > flatTolerance)) return r;  // collinear: no hull
  glm::dvec3 e2 = p[c] - p[a];
  e2 = glm::normalize(e2 - e1 * glm::dot(e2, e1));
  const glm::dvec3 normal = glm::cross(e1, e2);
  double thickness = 0.0;
  for (const glm::dvec3& x : p)
    thickness = std::max(thickness, std::abs(glm::dot(x - p[a], normal)));
  // Coplanar within the tolerance (planar faces, rounded): a polygon. A 3D hull of such
  // points is a sliver whose triangles have no meaningful orientation.
  if (thickness <= flatTolerance) return flatHull(p, index, p[a], e1, e2);

  std::vector<Point> in;
  for (const glm::dvec3& x : p) in.emplace_back(x.x, x.y, x.z);
  // The indexed-triangle-set overload skips building a halfedge structure: the cheapest
  // route for a few points. The output points are copies of input points.
  std::vector<Point> outPts;
  Triangles outTris;
  CGAL::convex_hull_3<std::vector<Point>::const_iterator, Point, std::vector<Point>, Triangles,
                      Traits>(in.cbegin(), in.cend(), outPts, outTris, Traits());
  if (outPts.size() < 4 || outTris.empty()) return r;
  r.vertices.resize(outPts.size());
  for (size_t i = 0; i < outPts.size(); ++i) {
    const auto it = firstIndex.find({outPts[i].x(), outPts[i].y(), outPts[i].z()});
    if (it == firstIndex.end()) return r;
    r.vertices[i] = it->second;
  }
  // Orient every triangle away from the centroid: CGAL's special case for exactly four
  // points (a tetrahedron) comes out inward in this overload.
  glm::dvec3 centre(0.0);
  for (int v : r.vertices) centre += pts[v];
  centre /= double(r.vertices.size());
  for (const auto& t : outTris) {
    std::array<uint32_t, 3> tri = {static_cast<uint32_t>(t[0]), static_cast<uint32_t>(t[1]),
                                   static_cast<uint32_t>(t[2])};
    const glm::dvec3 a = pts[r.vertices[tri[0]]], b = pts[r.vertices[tri[1]]],
                     c = pts[r.vertices[tri[2]]];
    if (glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0 - centre) < 0.0)
      std::swap(tri[1], tri[2]);
    r.triangles.push_back(tri);
  }
  r.valid = true;
  return r;
}

}  // namespace igacast
