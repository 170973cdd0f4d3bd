// Micro benchmarks of the lists front end's own passes (paper 6.1-6.2): hull
// rasterization per triangle (the bridge's needed hulls in its `total` view at
// 1024x1024, one thread) and the per-pixel sort of k intervals.
#include <algorithm>

#include <benchmark/benchmark.h>

#include "accel/common/intervals.h"
#include "accel/common/surfaces.h"
#include "accel/lists/raster.h"
#include "micro_common.h"
#include "render/camera.h"
#include "scene.h"
#include "setup/settings.h"

namespace igacast::micro {
namespace {

// ---- Hull rasterization (6.1.2) ---------------------------------------------------

void BM_RasterizeHulls(benchmark::State& state) {
  Model& m = const_cast<Model&>(sceneModel("scenes/bridge.json"));
  const Scene scene = loadScene(sourceDir() + "/scenes/bridge.json");
  Camera cam = *scene.view("total");
  cam.width = cam.height = 1024;
  const setup::ViewOptions view;  // (named objects: GCC 12 warns of the temporaries)
  const setup::KernelCliOptions defaults;
  const RenderSettings rs = setup::resolveRender(&scene, m, view, defaults).settings;
  std::vector<double> iso;
  for (int i = 0; i < rs.kernel.isoCount; ++i) iso.push_back(rs.kernel.iso[i].value);
  const std::vector<uint32_t> surfaces = renderedSurfaces(m, rs.attribute, iso, true);
  ensureHulls(m, surfaces);
  const CameraFrame<double> k = cameraFrame(cam);
  const double zNear = nearPlaneDepth(k, m.size, 0.5 * (m.lo + m.hi));
  HullProjection proj;
  proj.project(m, k, surfaces, zNear);
  size_t triangles = 0;
  for (const ScreenHull& h : proj.hulls())
    triangles += m.hulls.triangleBegin[h.hull + 1] - m.hulls.triangleBegin[h.hull];
  FragmentLists lists(cam.width, cam.height, 4, 64, 64, size_t(1) << 30);
  uint64_t fragments = 0;
  for (auto _ : state) {
    lists.reset();
    fragments = 0;
    for (const ScreenHull& h : proj.hulls())
      rasterizeHull(m, proj, h, 0, cam.height, 0, cam.width, lists, fragments);
    benchmark::ClobberMemory();
  }
  const double frames = double(state.iterations());
  state.counters["hulls"] = double(proj.hulls().size());
  state.counters["triangles"] = double(triangles);
  state.counters["fragments"] = double(fragments);
  state.counters["triangles_per_s"] =
      benchmark::Counter(frames * double(triangles), benchmark::Counter::kIsRate);
  state.counters["fragments_per_s"] =
      benchmark::Counter(frames * double(fragments), benchmark::Counter::kIsRate);
  state.counters["seconds_per_triangle"] = benchmark::Counter(
      frames * double(triangles), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_RasterizeHulls)->Unit(benchmark::kMillisecond);

// ---- Per-pixel sort of k intervals (6.2) ------------------------------------------
// Args: k, method (0 insertion, 1 std, 2 bubble). One iteration sorts 4096 random
// pixels' lists of k entries.

void BM_SortIntervals(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  const SortMethod method = state.range(1) == 0   ? SortMethod::Insertion
                            : state.range(1) == 1 ? SortMethod::Std
                                                  : SortMethod::Bubble;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> T(1.0f, 100.0f);
  const int lists = 4096;
  std::vector<Interval> src(size_t(lists) * k), work;
  for (size_t i = 0; i < src.size(); ++i) {
    src[i].surface = static_cast<uint32_t>(i);
    src[i].tIn = T(rng);
    src[i].tOut = src[i].tIn + 1.0f;
  }
  for (auto _ : state) {
    state.PauseTiming();  // once per 4096 lists
    work = src;
    state.ResumeTiming();
    for (int p = 0; p < lists; ++p) sortIntervals(work.data() + size_t(p) * k, k, method);
    benchmark::DoNotOptimize(work.data());
  }
  state.counters["lists_per_s"] =
      benchmark::Counter(double(state.iterations()) * lists, benchmark::Counter::kIsRate);
  state.counters["entries_per_s"] =
      benchmark::Counter(double(state.iterations()) * lists * k, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SortIntervals)
    ->ArgsProduct({{2, 4, 8, 16, 32, 64}, {0, 1, 2}})
    ->ArgNames({"k", "method"});

}  // namespace
}  // namespace igacast::micro
