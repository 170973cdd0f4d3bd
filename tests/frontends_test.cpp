// The front ends (issues "Three more front ends on the same kernel", "One path from
// options to pixels"): the same image from every registered front end on every
// scene's views and the shared data models, with both face methods, in double and in
// float; each against the brute-force truth on light views; grid and octree
// traversals that report exactly the parallelepipeds a ray crosses, in an order the
// kernel may rely on.
#include <chrono>
#include <random>
#include <set>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/string_cast.hpp>

#include "accel/common/single_pass.h"
#include "accel/grid/grid_traverse.h"
#include "accel/octree/octree_traverse.h"
#include "accel/registry.h"
#include "model/model.h"
#include "render/compare.h"
#include "render/names.h"
#include "render/renderer.h"
#include "scene.h"
#include "test_util.h"
#include "truth/truth.h"

namespace igacast {
namespace {

// --- The registry ----------------------------------------------------------------

TEST(Registry, EveryEntryMakesItsFrontEndAndIsNamedInHelpAndErrors) {
  const auto& reg = frontEndRegistry();
  ASSERT_GE(reg.size(), 5u);
  EXPECT_EQ(frontEndNames().size(), reg.size());
  const setup::OptionRow* accel = nullptr;
  for (const setup::OptionRow& row : setup::optionTable())
    if (std::string(row.flag) == "--accel") accel = &row;
  ASSERT_NE(accel, nullptr);
  const std::string help = setup::optionHelp(*accel);
  EXPECT_EQ(help.rfind(std::string("front end: ") + reg.front().name + " (default)", 0), 0u)
      << help;
  std::string error;
  try {
    makeFrontEnd("nope");
  } catch (const std::invalid_argument& e) {
    error = e.what();
  }
  std::set<std::string> names;
  for (size_t i = 0; i < reg.size(); ++i) {
    const FrontEndEntry& e = reg[i];
    SCOPED_TRACE(e.name);
    EXPECT_TRUE(names.insert(e.name).second) << "registered twice";
    EXPECT_EQ(frontEndNames()[i], e.name);
    EXPECT_STREQ(makeFrontEnd(e.name)->name(), e.name);
    EXPECT_EQ(findFrontEnd(e.name), &e);
    EXPECT_NE(help.find(std::string(i ? "| " : ": ") + e.name), std::string::npos) << help;
    EXPECT_NE(error.find(e.name), std::string::npos) << error;
    EXPECT_NE(frontEndDescriptions().find(e.reads), std::string::npos);
    EXPECT_TRUE(std::string(e.proxies) == "hulls" || std::string(e.proxies) == "parallelepipeds");
    if (e.reference) {  // the agreement test relies on it: no face method, run once per view
      EXPECT_EQ(std::string(e.reads).find("hullGuesses"), std::string::npos);
    }
  }
  EXPECT_EQ(findFrontEnd("nope"), nullptr);
}

// --- Agreement ---------------------------------------------------------------------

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

// The reference the others are compared with: the registry's default (lists, the
// paper's method).
const FrontEndEntry& referenceFrontEnd() {
  return frontEndRegistry().front();
}

constexpr int kAgreementSize = 96;

// Tolerances (the issue's): the kind of every pixel equal, except at silhouettes
// (within one pixel of a change of kind) where a ray grazing a hull edge is a tie that
// front ends may break differently: at most 0.01% of the pixels there, which at 96x96
// (9216 pixels) allows none, so in effect every pixel's kind is equal. Where both hit,
// Z (and Ziso where both have one) within 1e-9 x the model size, compared in the
// kernel's double precision (float32 EXR depths could not show it).
// Front ends on the reference's proxies (the hulls: lists, embree, brute) find the same
// hull crossings, so they must hand the kernel the same intervals: their counts of
// intervals generated within 0.1% of the reference's (ties at hull edges seen edge-on).
// The intervals the kernel walks are not compared: they differ with the face-parameter
// guesses (barycentric in embree and brute, interpolated by the rasterizer in lists),
// which can move where a walk ends without changing a pixel. Grid and octree intersect
// parallelepipeds, whose intervals are other ones (and single-pass: found only as far
// as the walk goes), so only their image is compared. (rays, the window's area, used to
// be compared here: no front end can change it.) The slow reference (brute) is
// compared on every view, with the rootiso face method.
TEST_P(FrontEndAgreement, EveryFrontEndGivesTheSameImage) {
  const Case& c = GetParam();
  const Scene s = loadScene(test::sourcePath(c.scene));
  Model m = preprocess(loadSceneModel(s));
  const setup::ResolvedRender rr = test::sceneRender(s, m, c.view, kAgreementSize, kAgreementSize);
  const Camera cam = rr.camera;
  RenderSettings settings = rr.settings;
  settings.kernel.faces = c.faces;
  const FrontEndEntry& refFe = referenceFrontEnd();
  settings.frontEnd = refFe.name;
  const RenderOutput ref = renderFrame(m, cam, settings);
  const ExrImage refImage = toImage(ref.fb);
  const double tol = 1e-9 * m.size;
  const int w = cam.width;
  size_t hits = 0;
  for (const FrontEndEntry& fe : frontEndRegistry()) {
    if (&fe == &refFe) continue;
    // The slow reference reads no face method (no hullGuesses): its intervals in a
    // heuristic case are those of the rootiso case of the same view, checked there.
    if (fe.reference && c.faces == FaceMethod::Heuristic) continue;
    SCOPED_TRACE(fe.name);
    settings.frontEnd = fe.name;
    const RenderOutput out = renderFrame(m, cam, settings);
    const DiffReport d = compareImages(toImage(out.fb), refImage, cam);
    EXPECT_EQ(d.kindMismatchInterior, 0u);
    const size_t silhouetteAllowed = static_cast<size_t>(1e-4 * double(d.pixels));
    EXPECT_LE(d.kindMismatchSilhouette, silhouetteAllowed);
    if (d.kindMismatch > silhouetteAllowed)
      for (const auto& p : d.mismatches)
        ADD_FAILURE_AT(__FILE__, __LINE__)
            << "kind " << p.kindA << " vs " << p.kindB << " at col " << p.col << " row " << p.row
            << (p.silhouette ? " (silhouette)" : " (interior)");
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
    EXPECT_LE(worst, tol) << "Z at col " << at % w << " row " << at / w;
    EXPECT_LE(worstIso, tol) << "Ziso at col " << atIso % w << " row " << atIso / w;
    EXPECT_LE(double(d.isoOnlyA + d.isoOnlyB), 1e-4 * d.pixels)
        << "an isosurface in one image only";
    if (std::string(fe.proxies) == refFe.proxies) {
      const double gen = out.report.counters.at("intervals"),
                   genRef = ref.report.counters.at("intervals");
      EXPECT_NEAR(gen, genRef, 1e-3 * genRef) << "intervals generated";
    }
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

// --- Against the truth, and in float ----------------------------------------------

// Light views (the truth takes under a second each at 64x64 on the 2-core machine)
// with a boundary and an isosurface in sight.
const std::pair<const char*, const char*> kLightViews[] = {
    {"scenes/data/cube.json", ""},
    {"scenes/data/beam.json", ""},
    {"scenes/data/cylinder.json", ""},
};

// Every registered front end against the brute-force truth (src/truth, independent of
// the kernel and of every front end), with render_test's tolerances: no kind mismatch
// away from silhouettes, at most 0.1% of the pixels at them (kind or a depth error over
// one footprint), Z and Ziso p99 <= 0.1 footprint, max <= 1 footprint away from
// silhouettes. render_test checks lists on the hard views; this checks that no front
// end loses a surface the truth sees.
TEST(FrontEndVsTruth, EveryFrontEndMatchesTheTruthOnLightViews) {
  for (const auto& [scene, view] : kLightViews) {
    const Scene s = loadScene(test::sourcePath(scene));
    Model m = preprocess(loadSceneModel(s));
    const setup::ResolvedRender rr = test::sceneRender(s, m, view, 64, 64);
    const Camera& cam = rr.camera;
    RenderSettings settings = rr.settings;
    const TruthRenderer truth(m.nurbs, setup::truthSettings(settings));
    const ExrImage ref = toImage(truth.render(cam));
    for (const FrontEndEntry& fe : frontEndRegistry())
      for (CpuKernel k : {CpuKernel::Scalar, CpuKernel::Simd}) {
        SCOPED_TRACE(std::string(scene) + " " + view + " " + fe.name + " " + cpuKernelName(k));
        settings.frontEnd = fe.name;
        settings.cpuKernel = k;
        const RenderOutput out = renderFrame(m, cam, settings);
        const DiffReport d = compareImages(toImage(out.fb), ref, cam);
        test::expectMatchesTheTruth(d, settings);
      }
  }
}

// Every registered front end with the float kernel against the reference front end's
// double render. Float changes the kernel's arithmetic, not the intervals (the front
// ends build them in double and store them in float either way), so the errors are the
// float kernel's own, with its tolerances (test::expectFloatMatchesDouble), and no kind
// mismatch away from silhouettes (a float root a rounding away from a face edge is at
// one).
TEST(FrontEndFloat, EveryFrontEndInFloatAgreesWithDouble) {
  for (const auto& [scene, view] : kLightViews) {
    const Scene s = loadScene(test::sourcePath(scene));
    Model m = preprocess(loadSceneModel(s));
    const setup::ResolvedRender rr = test::sceneRender(s, m, view, 64, 64);
    const Camera& cam = rr.camera;
    RenderSettings settings = rr.settings;
    settings.frontEnd = referenceFrontEnd().name;
    const ExrImage ref = toImage(renderFrame(m, cam, settings).fb);
    settings.precision = Precision::Float;
    for (const FrontEndEntry& fe : frontEndRegistry()) {
      SCOPED_TRACE(std::string(scene) + " " + view + " " + fe.name);
      settings.frontEnd = fe.name;
      const DiffReport d = compareImages(toImage(renderFrame(m, cam, settings).fb), ref, cam);
      EXPECT_EQ(d.kindMismatchInterior, 0u);
      test::expectFloatMatchesDouble(d);
      EXPECT_GT(d.depth.count, 300u);
    }
  }
}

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
std::set<uint32_t> walked(const Traverser& tr, const ParallelepipedProxies& p,
                          const std::vector<uint8_t>& all, const TestRay& r, SinglePassRay& state) {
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
    ParallelepipedProxies proxies;
    FrameSetup setup;
    buildParallelepipedProxies(m, setup, proxies);
    const std::vector<uint8_t> all(m.parallelepipeds.size(), 1);
    const double eps = 1e-9 * m.size;
    glm::dvec3 lo, hi;
    parallelepipedBounds(m.parallelepipeds, eps, lo, hi);
    std::vector<Grid> grids(3);
    const int res[3] = {1, autoGridResolution(lo, hi, m.parallelepipeds.size()),
                        3 * autoGridResolution(lo, hi, m.parallelepipeds.size())};
    for (int k = 0; k < 3; ++k) buildGrid(m.parallelepipeds, lo, hi, res[k], eps, grids[k]);
    std::vector<Octree> trees(3);
    const int depth[3] = {0, 6, 12}, leaf[3] = {8, 1, 8};
    for (int k = 0; k < 3; ++k)
      buildOctree(m.parallelepipeds, lo, hi, depth[k], leaf[k], eps, trees[k]);
    EXPECT_GT(trees[2].depth, 2);
    SinglePassRay state;
    size_t crossings = 0;
    for (const TestRay& r : randomRays(m, 400, 7)) {
      std::set<uint32_t> brute;
      for (uint32_t b = 0; b < m.parallelepipeds.size(); ++b) {
        const ParallelepipedHit h = intersectRayParallelepiped(m.parallelepipeds[b], r.o, r.d);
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
  buildGrid(m.parallelepipeds, m.lo - glm::dvec3(eps), m.hi + glm::dvec3(eps), 40, eps, g);
  for (uint32_t b = 0; b < m.parallelepipeds.size(); b += 7) {
    const Parallelepiped& p = m.parallelepipeds[b];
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

TEST(Traversal, GridOccupancyCountsEveryOverlapOfEveryGridCell) {
  // The occupancy of a coarse grid against an independent count: every box tested
  // against every grid cell (no bounds range, no prefix sums), by the overlap the grid
  // is defined with.
  const Scene s = loadScene(test::sourcePath("scenes/bridge.json"));
  const Model m = preprocess(loadSceneModel(s));
  const double eps = 1e-9 * m.size;
  Grid g;
  buildGrid(m.parallelepipeds, m.lo - glm::dvec3(eps), m.hi + glm::dvec3(eps), 10, eps, g);
  const Occupancy occ = gridOccupancy(g);
  uint64_t entries = 0, most = 0, empty = 0;
  for (int z = 0; z < g.res.z; ++z)
    for (int y = 0; y < g.res.y; ++y)
      for (int x = 0; x < g.res.x; ++x) {
        const glm::dvec3 lo = g.lo + glm::dvec3(x, y, z) * g.cell, hi = lo + g.cell;
        uint64_t n = 0;
        for (const Parallelepiped& b : m.parallelepipeds)
          n += parallelepipedOverlapsBox(b, lo, hi, eps);
        entries += n;
        most = std::max(most, n);
        empty += n == 0;
      }
  ASSERT_GT(entries, m.parallelepipeds.size()) << "a coarse grid holds every box at least once";
  EXPECT_EQ(occ.buckets, g.cellCount());
  EXPECT_DOUBLE_EQ(occ.mean, double(entries) / double(g.cellCount()));
  EXPECT_EQ(occ.max, most);
  ASSERT_FALSE(occ.histogram.empty());
  EXPECT_EQ(occ.histogram[0], empty);
}

}  // namespace
}  // namespace igacast
