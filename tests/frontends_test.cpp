// The four front ends (issue "Three more front ends on the same kernel"): the same
// image from lists, grid, octree and embree on every scene's views and the shared
// data models, with both face methods; grid and octree traversals that report
// exactly the parallelepipeds a ray crosses, in an order the kernel may rely on.
#include <random>
#include <set>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/string_cast.hpp>

#include "accel/common/single_pass.h"
#include "accel/grid/grid_traverse.h"
#include "accel/octree/octree_traverse.h"
#include "model/model.h"
#include "render/compare.h"
#include "render/renderer.h"
#include "scene.h"
#include "test_util.h"

namespace igacast {
namespace {

struct Case {
  std::string scene;
  std::string view;
  FaceMethod faces;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.scene << " " << c.view << (c.faces == FaceMethod::Heuristic ? " heuristic" : " rootiso");
}

std::vector<Case> allCases() {
  const char* scenes[] = {"scenes/bridge.json",
                          "scenes/degenerate.json",
                          "scenes/quarter_ring.json",
                          "scenes/ring.json",
                          "scenes/thin.json",
                          "scenes/tricubic.json",
                          "scenes/turbine.json",
                          "scenes/twisted.json",
                          "scenes/data/ball.json",
                          "scenes/data/beam.json",
                          "scenes/data/cube.json",
                          "scenes/data/cylinder.json",
                          "scenes/data/fichera.json",
                          "scenes/data/gismo_cube.json",
                          "scenes/data/gshaped.json",
                          "scenes/data/linear_elasticity.json",
                          "scenes/data/nc_nurbs.json",
                          "scenes/data/pipe.json",
                          "scenes/data/twisted_fichera.json"};
  std::vector<Case> cases;
  for (const char* s : scenes) {
    const Scene sc = loadScene(test::sourcePath(s));
    for (const auto& [name, cam] : sc.views)
      for (FaceMethod f : {FaceMethod::RootIso, FaceMethod::Heuristic})
        cases.push_back({s, name, f});
  }
  return cases;
}

class FrontEndAgreement : public ::testing::TestWithParam<Case> {};

// Tolerances (the issue's): the kind of every pixel equal except at most 0.01% of the
// pixels, all of them at silhouettes (within one pixel of a change of kind); where
// both hit, Z (and Ziso where both have one) within 1e-9 x the model size, compared
// in the kernel's double precision (float32 EXR depths could not show it).
TEST_P(FrontEndAgreement, FourFrontEndsGiveTheSameImage) {
  const Case& c = GetParam();
  const Scene s = loadScene(test::sourcePath(c.scene));
  Model m = preprocess(loadSceneModel(s));
  const setup::ResolvedRender rr = test::sceneRender(s, m, c.view, 128, 128);
  const Camera cam = rr.camera;
  RenderSettings settings = rr.settings;
  settings.kernel.faces = c.faces;
  settings.accel = "lists";
  const RenderOutput ref = renderFrame(m, cam, settings);
  const ExrImage refImage = toImage(ref.fb);
  const double tol = 1e-9 * m.size;
  size_t hits = 0;
  for (const std::string fe : {"grid", "octree", "embree"}) {
    SCOPED_TRACE(fe);
    settings.accel = fe;
    const RenderOutput out = renderFrame(m, cam, settings);
    const DiffReport d = compareImages(toImage(out.fb), refImage, cam);
    EXPECT_EQ(d.kindMismatchInterior, 0u);
    EXPECT_LE(double(d.kindMismatchSilhouette), 1e-4 * d.pixels);
    double worst = 0, worstIso = 0;
    size_t at = 0, atIso = 0;
    hits = 0;
    for (size_t i = 0; i < ref.fb.depth.size(); ++i) {
      if (ref.fb.plane[kKind][i] == 0 || out.fb.plane[kKind][i] != ref.fb.plane[kKind][i]) continue;
      ++hits;
      const double e = std::abs(out.fb.depth[i] - ref.fb.depth[i]);
      if (e > worst) worst = e, at = i;
      if (std::isfinite(ref.fb.depthIso[i]) && std::isfinite(out.fb.depthIso[i])) {
        const double ei = std::abs(out.fb.depthIso[i] - ref.fb.depthIso[i]);
        if (ei > worstIso) worstIso = ei, atIso = i;
      }
    }
    EXPECT_LE(worst, tol) << "Z at col " << at % 128 << " row " << at / 128;
    EXPECT_LE(worstIso, tol) << "Ziso at col " << atIso % 128 << " row " << atIso / 128;
    for (const auto& p : d.mismatches)
      ADD_FAILURE_AT(__FILE__, __LINE__)
          << "kind " << p.kindA << " vs " << p.kindB << " at col " << p.col << " row " << p.row;
    EXPECT_LE(double(d.isoOnlyA + d.isoOnlyB), 1e-4 * d.pixels)
        << "an isosurface in one image only";
    EXPECT_EQ(out.rays, ref.rays);
  }
  EXPECT_GT(hits, 100u) << "the view shows too little of the model to test anything";
}

INSTANTIATE_TEST_SUITE_P(Scenes, FrontEndAgreement, ::testing::ValuesIn(allCases()),
                         [](const auto& p) {
                           std::string n = p.param.scene.substr(p.param.scene.rfind('/') + 1);
                           n = n.substr(0, n.size() - 5) + "_" + p.param.view +
                               (p.param.faces == FaceMethod::Heuristic ? "_heuristic" : "");
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

// --- Traversal -------------------------------------------------------------------

// Random rays at the model: from a sphere around it towards a point of its bounds,
// from inside its bounds, and some parallel to the axes (zero direction components).
struct TestRay {
  glm::dvec3 o, d;
};
std::vector<TestRay> randomRays(const Model& m, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const glm::dvec3 c = 0.5 * (m.lo + m.hi);
  auto inside = [&] { return m.lo + glm::dvec3(U(rng), U(rng), U(rng)) * (m.hi - m.lo); };
  std::vector<TestRay> rays;
  for (int i = 0; i < n; ++i) {
    TestRay r;
    if (i % 4 == 3) {
      r.o = inside();
    } else {
      const double z = 2 * U(rng) - 1, phi = 6.283185307179586 * U(rng);
      const double q = std::sqrt(1 - z * z);
      r.o = c + 0.8 * m.size * glm::dvec3(q * std::cos(phi), q * std::sin(phi), z);
    }
    r.d = inside() - r.o;
    if (i % 8 == 5) {  // axis-parallel through the model
      const int k = static_cast<int>(U(rng) * 3) % 3;
      r.o = inside();
      r.o[k] = m.lo[k] - 0.1 * m.size;
      r.d = glm::dvec3(0.0);
      r.d[k] = 1.0;
    }
    r.d = glm::normalize(r.d);
    rays.push_back(r);
  }
  return rays;
}

// The single-pass walk of one ray: every interval, and a check of the order contract
// (intervals by entry; none starts before a depth declared safe).
template <class Traverser>
std::set<uint32_t> walked(const Traverser& tr, const BoxProxies& p, const std::vector<uint8_t>& all,
                          const TestRay& r, SinglePassRay& state) {
  std::set<uint32_t> got;
  double safe = -HUGE_VAL, last = -HUGE_VAL;
  walkSinglePass(
      tr, p, all, r.o, r.d, 0.0, state,
      [&](const Interval& iv) {
        EXPECT_TRUE(got.insert(iv.surface).second) << "surface " << iv.surface << " twice";
        EXPECT_GE(double(iv.tIn), last) << "out of order";
        EXPECT_GE(double(iv.tIn), safe) << "starts before a depth declared safe";
        EXPECT_LE(iv.tIn, iv.tOut);
        last = iv.tIn;
        return true;
      },
      [&](double t) {
        safe = std::max(safe, t);
        return true;
      });
  return got;
}

TEST(Traversal, GridAndOctreeReportExactlyTheCrossedParallelepipeds) {
  for (const char* scene : {"scenes/bridge.json", "scenes/turbine.json", "scenes/twisted.json",
                            "scenes/degenerate.json", "scenes/thin.json", "scenes/ring.json"}) {
    SCOPED_TRACE(scene);
    const Scene s = loadScene(test::sourcePath(scene));
    Model m = preprocess(loadSceneModel(s));
    BoxProxies proxies;
    FrameSetup setup;
    buildBoxProxies(m, setup, proxies);
    const std::vector<uint8_t> all(m.boxes.size(), 1);
    const double eps = 1e-9 * m.size;
    glm::dvec3 lo, hi;
    allBoxBounds(m.boxes, eps, lo, hi);
    std::vector<Grid> grids(3);
    const int res[3] = {1, autoGridResolution(lo, hi, m.boxes.size()),
                        3 * autoGridResolution(lo, hi, m.boxes.size())};
    for (int k = 0; k < 3; ++k) buildGrid(m.boxes, lo, hi, res[k], eps, grids[k]);
    std::vector<Octree> trees(3);
    const int depth[3] = {0, 6, 12}, leaf[3] = {8, 1, 8};
    for (int k = 0; k < 3; ++k) buildOctree(m.boxes, lo, hi, depth[k], leaf[k], eps, trees[k]);
    EXPECT_GT(trees[2].depth, 2);
    SinglePassRay state;
    size_t crossings = 0;
    for (const TestRay& r : randomRays(m, 400, 7)) {
      std::set<uint32_t> brute;
      for (uint32_t b = 0; b < m.boxes.size(); ++b) {
        const BoxHit h = intersectRayParallelepiped(m.boxes[b], r.o, r.d);
        if (h.hit && h.t1 >= 0.0) brute.insert(b);
      }
      crossings += brute.size();
      bool ok = true;
      for (int k = 0; k < 3; ++k) {
        const auto g = walked(GridTraverser{&grids[k]}, proxies, all, r, state);
        const auto o = walked(OctreeTraverser{&trees[k]}, proxies, all, r, state);
        EXPECT_EQ(g, brute) << "grid res " << res[k] << ", ray " << glm::to_string(r.o) << " "
                            << glm::to_string(r.d);
        EXPECT_EQ(o, brute) << "octree depth " << depth[k] << ", ray " << glm::to_string(r.o) << " "
                            << glm::to_string(r.d);
        ok = ok && g == brute && o == brute;
      }
      if (!ok) break;  // one ray's report is enough
    }
    EXPECT_GT(crossings, 200u) << "the rays miss the model";
  }
}

TEST(Traversal, GridLeavesNoBoxOutOfAGridCellItOverlaps) {
  // Every box is listed in the grid cell of each of its corners that lies in the grid.
  const Scene s = loadScene(test::sourcePath("scenes/bridge.json"));
  const Model m = preprocess(loadSceneModel(s));
  const double eps = 1e-9 * m.size;
  Grid g;
  buildGrid(m.boxes, m.lo - glm::dvec3(eps), m.hi + glm::dvec3(eps), 40, eps, g);
  const Occupancy occ = gridOccupancy(g);
  EXPECT_EQ(occ.mean * double(g.cellCount()), double(g.items.size()));
  for (uint32_t b = 0; b < m.boxes.size(); b += 7) {
    const Parallelepiped& p = m.boxes[b];
    for (int corner = 0; corner < 8; ++corner) {
      glm::dvec3 x = p.center;
      for (int k = 0; k < 3; ++k) x += p.axis[k] * (((corner >> k) & 1) ? p.half[k] : -p.half[k]);
      glm::ivec3 i;
      bool in = true;
      for (int k = 0; k < 3; ++k) {
        i[k] = static_cast<int>(std::floor((x[k] - g.lo[k]) / g.cell[k]));
        in = in && i[k] >= 0 && i[k] < g.res[k];
      }
      if (!in) continue;
      const size_t c = g.index(i.x, i.y, i.z);
      EXPECT_TRUE(
          std::binary_search(g.items.begin() + g.begin[c], g.items.begin() + g.begin[c + 1], b))
          << "box " << b << " corner " << corner;
    }
  }
}

}  // namespace
}  // namespace igacast
