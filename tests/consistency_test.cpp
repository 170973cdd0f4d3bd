// Properties every render must keep: byte-identical files for any thread count, the
// same image whatever the fragment budget (overflowing tiles are rendered again),
// culling, sort method or precision (within tolerance); no NaN on degenerate models;
// and root isolation finding face hits that the two-start heuristic misses.
#include <fstream>
#include <sstream>

#include <tbb/global_control.h>

#include "accel/registry.h"
#include "model/model.h"
#include "render/camera.h"
#include "render/compare.h"
#include "render/image_io.h"
#include "render/renderer.h"
#include "scene.h"
#include "test_util.h"
#include "truth/truth.h"

namespace igacast {
namespace {

struct Loaded {
  Scene scene;
  Model model;
  Camera camera;
  RenderSettings settings;
};

Loaded load(const std::string& rel, const std::string& view, int size) {
  Loaded l{loadScene(test::sourcePath(rel)), {}, {}, {}};
  l.model = preprocess(loadSceneModel(l.scene));
  const setup::ResolvedRender r = test::sceneRender(l.scene, l.model, view, size, size);
  l.camera = r.camera;
  l.settings = r.settings;
  return l;
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string renderToFile(Loaded& l, const std::string& name, int threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  const RenderOutput out = renderFrame(l.model, l.camera, l.settings);
  const std::string path = test::tempPath(name);
  writeExr(path, out.fb, l.camera, {{"scene", l.scene.name}});
  return fileBytes(path);
}

TEST(Consistency, OneAndTwoThreadsGiveByteIdenticalExr) {
  for (const auto& [scene, view] :
       {std::pair<std::string, std::string>{"scenes/bridge.json", "closeup"},
        {"scenes/turbine.json", "wake"},
        {"scenes/degenerate.json", ""}}) {
    Loaded l = load(scene, view, 128);
    for (const FrontEndEntry& fe : frontEndRegistry()) {
      SCOPED_TRACE(scene + " " + fe.name);
      // The slow reference (pixels x triangles) on a smaller image: the same passes over
      // fewer tiles (two tiles of 32 still run on different threads).
      l.camera.width = l.camera.height = fe.reference ? 64 : 128;
      l.settings.frontEnd = fe.name;
      const std::string one = renderToFile(l, "threads1.exr", 1);
      const std::string two = renderToFile(l, "threads2.exr", 2);
      ASSERT_GT(one.size(), 1000u);
      EXPECT_TRUE(one == two) << "EXR files differ between 1 and 2 threads";
    }
  }
}

// Planes of the framebuffer compared exactly (NaN never occurs; see below). With
// evals = false the work counter is left out (culling changes the work, not the image).
void expectSameImage(const Framebuffer& a, const Framebuffer& b, bool evals = true) {
  for (int c = 0; c < kChannelCount; ++c)
    if (evals || c != kEvals) {
      ASSERT_TRUE(a.plane[c] == b.plane[c]) << "channel " << kChannelNames[c] << " differs";
    }
}

TEST(Consistency, OverflowingTheFragmentBudgetLosesNothing) {
  Loaded l = load("scenes/bridge.json", "closeup", 160);
  const RenderOutput full = renderFrame(l.model, l.camera, l.settings);
  // 1 MiB over 64 x 64 counters: 16 fragments per counter, while a counter's pixels
  // (one per 64 x 64 block) hold about 40 in this view.
  l.settings.frontEndOptions.listBudgetMb = 1.0;
  const RenderOutput tight = renderFrame(l.model, l.camera, l.settings);
  EXPECT_GT(tight.report.counters.at("list_overflow_tiles"), 0.0);
  EXPECT_GT(tight.report.counters.at("list_waves"), 1.0);
  EXPECT_EQ(tight.report.counters.at("fragments"), full.report.counters.at("fragments"));
  expectSameImage(full.fb, tight.fb);
}

TEST(Consistency, CullingAndSortMethodDoNotChangeTheImage) {
  Loaded l = load("scenes/bridge.json", "pier", 128);
  const RenderOutput culled = renderFrame(l.model, l.camera, l.settings);
  l.settings.frontEndOptions.cull = false;
  const RenderOutput all = renderFrame(l.model, l.camera, l.settings);
  EXPECT_GT(all.report.counters.at("fragments"), culled.report.counters.at("fragments"));
  expectSameImage(culled.fb, all.fb, false);
  l.settings.frontEndOptions.cull = true;
  for (const char* sort : {"std", "bubble"}) {
    l.settings.frontEndOptions.sort = sort;
    expectSameImage(culled.fb, renderFrame(l.model, l.camera, l.settings).fb);
  }
  // The other front ends cull too (grid and octree at traversal): the same image.
  l.settings.frontEndOptions.sort = "insertion";
  for (const FrontEndEntry& fe : frontEndRegistry()) {
    if (fe.name == frontEndRegistry().front().name) continue;  // the default, above
    SCOPED_TRACE(fe.name);
    l.settings.frontEnd = fe.name;
    l.settings.frontEndOptions.cull = true;
    const RenderOutput on = renderFrame(l.model, l.camera, l.settings);
    l.settings.frontEndOptions.cull = false;
    const RenderOutput off = renderFrame(l.model, l.camera, l.settings);
    EXPECT_GT(off.report.counters.at("intervals"), on.report.counters.at("intervals"));
    expectSameImage(on.fb, off.fb, false);
  }
}

// Float against double, with the float kernel's tolerances (test::expectFloatMatchesDouble):
// the same kinds, depths within a hundredth of a pixel at p99, max 0.005 footprint away
// from silhouettes and 0.25 at them.
TEST(Consistency, FloatKernelAgreesWithDouble) {
  for (const char* scene :
       {"scenes/bridge.json", "scenes/twisted.json", "scenes/degenerate.json"}) {
    SCOPED_TRACE(scene);
    Loaded l = load(scene, "", 128);
    const RenderOutput d = renderFrame(l.model, l.camera, l.settings);
    l.settings.precision = Precision::Float;
    const RenderOutput f = renderFrame(l.model, l.camera, l.settings);
    const DiffReport r = compareImages(toImage(f.fb), toImage(d.fb), l.camera);
    test::expectFloatMatchesDouble(r);
  }
}

TEST(Consistency, DegenerateModelsRenderWithoutNaN) {
  for (const auto& [scene, view] :
       {std::pair<std::string, std::string>{"scenes/degenerate.json", ""},
        {"scenes/degenerate.json", "apex"},
        {"scenes/turbine.json", ""},
        {"scenes/turbine.json", "wake"}}) {
    SCOPED_TRACE(scene + " " + view);
    Loaded l = load(scene, view, 256);
    for (BoundaryMode b : {BoundaryMode::Opaque, BoundaryMode::Transparent, BoundaryMode::Off}) {
      l.settings.kernel.boundary = b;
      const RenderOutput out = renderFrame(l.model, l.camera, l.settings);
      size_t nan = 0, hits = 0;
      for (int c = 0; c < kChannelCount; ++c)
        for (float v : out.fb.plane[c]) nan += std::isnan(v);
      for (float k : out.fb.plane[kKind]) hits += k != 0;
      EXPECT_EQ(nan, 0u);
      EXPECT_GT(hits, 2000u);
    }
  }
}

}  // namespace
}  // namespace igacast

namespace igacast {
namespace {

// Paper Fig. 13: faces so curved that a ray meets one more than twice. Every boundary
// crossing of the truth must be among the kernel's face roots with root isolation;
// the two-start heuristic (at most two roots per face) must miss some (else the case
// would not be hard). Depths within 0.05 pixel footprints.
TEST(FaceHits, RootIsolationFindsEveryCrossingTheHeuristicMisses) {
  Loaded l = load("scenes/tricubic.json", "grazing", 48);
  // Every crossing, not the first: a transparent boundary, no isosurface, no early
  // ray termination.
  l.settings.kernel.boundary = BoundaryMode::Transparent;
  l.settings.kernel.isoCount = 0;
  l.settings.kernel.opacityCutoff = 2.0;
  l.settings.frontEndOptions.listBudgetMb = 8;
  TruthSettings ts;
  ts.boundary = BoundaryMode::Transparent;
  ts.stepPx = 0.1;
  const TruthRenderer truth(l.model.nurbs, ts);
  const CameraFrame<double> k = cameraFrame(l.camera);
  const double footprintPerT = pixelPerT(k);
  size_t truthCrossings = 0, triple = 0;
  size_t missed[2] = {0, 0};
  for (int row = 0; row < l.camera.height; ++row)
    for (int col = 0; col < l.camera.width; ++col) {
      const auto events = truth.traceRay(k.eye, rayDirection(k, row, col), footprintPerT, false);
      std::vector<double> tb;
      for (const TruthEvent& e : events)
        if (!e.iso) tb.push_back(e.t);
      if (tb.empty()) continue;
      truthCrossings += tb.size();
      triple += tb.size() > 2;
      for (int method = 0; method < 2; ++method) {
        l.settings.kernel.faces = method == 0 ? FaceMethod::RootIso : FaceMethod::Heuristic;
        std::vector<double> roots;
        traceFrame(l.model, l.camera, l.settings, row, col, [&](const TraceRecord& r) {
          if (r.event == TraceEvent::FaceRoot) roots.push_back(r.a);
        });
        for (double t : tb) {
          bool found = false;
          for (double r : roots) found = found || std::abs(r - t) <= 0.05 * footprintPerT * t;
          if (!found) ++missed[method];
        }
      }
    }
  EXPECT_GT(triple, 20u) << "rays meeting the boundary more than twice";
  EXPECT_EQ(missed[0], 0u) << "root isolation missed crossings (of " << truthCrossings << ")";
  EXPECT_GT(missed[1], 0u) << "the heuristic found every crossing: the case is not hard";
  RecordProperty("heuristic_missed", std::to_string(missed[1]));
}

}  // namespace
}  // namespace igacast
