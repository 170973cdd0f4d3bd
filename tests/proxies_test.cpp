// Proxies: every hull contains its face's control points and is convex; every
// parallelepiped contains them; attribute bins find exactly the cells holding a value.
#include "model/bins.h"
#include "model/model.h"
#include "test_util.h"

namespace igacast {
namespace {

class EveryModelProxies : public ::testing::TestWithParam<test::NamedModel> {};

// Containment within 1e-9 x model size (CGAL's predicates are exact, the plane
// constructions in this test are not).
TEST_P(EveryModelProxies, HullsAndBoxesContainTheirFaces) {
  PreprocessOptions opt;
  opt.allHulls = true;
  const Model m = preprocess(GetParam().load(), opt);
  const double eps = 1e-9 * m.size;
  ASSERT_EQ(m.parallelepipeds.size(), m.faces.surfaces.size());
  ASSERT_EQ(m.hulls.count(), m.faces.surfaces.size());
  size_t flat = 0;
  for (size_t s = 0; s < m.faces.surfaces.size(); ++s) {
    const uint32_t id = m.faces.surfaces[s];
    const FaceNet net = faceNet(m.cells, id / 6, id % 6);
    for (int q = 0; q < net.count(); ++q)
      ASSERT_TRUE(m.parallelepipeds[s].contains(net.p[q], eps))
          << "surface " << s << " point " << q;
    const int32_t h = m.hulls.of[s];
    ASSERT_GE(h, 0);
    const uint32_t v0 = m.hulls.vertexBegin[h], v1 = m.hulls.vertexBegin[h + 1];
    const uint32_t t0 = m.hulls.triangleBegin[h], t1 = m.hulls.triangleBegin[h + 1];
    ASSERT_GE(v1 - v0, 3u);
    ASSERT_GE(t1 - t0, 1u);
    if (m.hulls.flat[h]) {
      // A polygon: every control point lies within the flatness tolerance of its plane
      // and projects inside it.
      ++flat;
      // Newell's normal of the polygon (robust to collinear consecutive vertices).
      const glm::dvec3 o = m.hulls.position[v0];
      glm::dvec3 n(0.0);
      for (uint32_t t = t0; t < t1; ++t) {
        const auto& tri = m.hulls.triangles[t];
        n += glm::cross(m.hulls.position[v0 + tri[1]] - o, m.hulls.position[v0 + tri[2]] - o);
      }
      ASSERT_GT(glm::length(n), 0.0) << "surface " << s;
      n = glm::normalize(n);
      for (int q = 0; q < net.count(); ++q) {
        EXPECT_LE(std::abs(glm::dot(net.p[q] - o, n)), 2 * m.flatTolerance + eps)
            << "surface " << s;
        for (uint32_t v = v0; v < v1; ++v) {
          const glm::dvec3 a = m.hulls.position[v];
          const glm::dvec3 b = m.hulls.position[v + 1 < v1 ? v + 1 : v0];
          EXPECT_GE(glm::dot(glm::cross(b - a, net.p[q] - a), n), -eps * glm::length(b - a))
              << "surface " << s << " point " << q << " outside the polygon";
        }
      }
      continue;
    }
    for (uint32_t t = t0; t < t1; ++t) {
      const auto& tri = m.hulls.triangles[t];
      const glm::dvec3 a = m.hulls.position[v0 + tri[0]], b = m.hulls.position[v0 + tri[1]],
                       c = m.hulls.position[v0 + tri[2]];
      const glm::dvec3 n = glm::cross(b - a, c - a);
      // Sliver triangles (collinear corners up to rounding) have no reliable normal.
      if (glm::length(n) <= 1e-9 * glm::length(b - a) * glm::length(c - a)) continue;
      const glm::dvec3 un = glm::normalize(n);
      // Outward triangles: every control point and every hull vertex is behind the plane.
      for (int q = 0; q < net.count(); ++q)
        EXPECT_LE(glm::dot(net.p[q] - a, un), eps) << "surface " << s << " triangle " << t;
      for (uint32_t v = v0; v < v1; ++v) EXPECT_LE(glm::dot(m.hulls.position[v] - a, un), eps);
    }
    // Each hull vertex carries face parameters in [0, 1]^2.
    for (uint32_t v = v0; v < v1; ++v) {
      EXPECT_GE(m.hulls.uv[v].x, 0.0);
      EXPECT_LE(m.hulls.uv[v].x, 1.0);
      EXPECT_GE(m.hulls.uv[v].y, 0.0);
      EXPECT_LE(m.hulls.uv[v].y, 1.0);
    }
  }
  if (GetParam().name.find("fichera") != std::string::npos) {
    EXPECT_GT(flat, 0u);  // its faces are planar
  }
}

INSTANTIATE_TEST_SUITE_P(Models, EveryModelProxies, ::testing::ValuesIn(test::allModels()),
                         test::ModelTestName());

TEST(Bins, FindExactlyTheCellsHoldingAValue) {
  const Model m = preprocess(loadModel(test::dataPath("examples/quarter_ring.json")));
  const int a = m.nurbs.attributeIndex("u");
  for (double v : {0.0, 0.1, 0.5, 0.77, 1.0, 1.5, -0.5}) {
    std::vector<uint32_t> brute;
    for (size_t c = 0; c < m.cells.count(); ++c)
      if (m.cells.bounds[a][c].x <= v && v <= m.cells.bounds[a][c].y) brute.push_back(c);
    std::vector<uint32_t> found = cellsContaining(m.cells, a, m.bins[a], v);
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, brute) << "value " << v;
  }
  // Needed surfaces: every outer one plus all faces of cells holding the isovalue.
  const auto need = renderedSurfaces(m, a, {0.5}, true);
  EXPECT_GT(need.size(), m.faces.outer);
  EXPECT_LT(need.size(), m.faces.surfaces.size());
}

}  // namespace
}  // namespace igacast
