// The lists front end's GPU twin, passes 1 and 2 (src/gpu/lists_passes.h): for every
// pixel, the GPU's intervals equal the CPU lists front end's bit for bit (every view of
// every scene at 256 x 256, a closeup, a view whose near plane clips hulls); an
// overflowing budget is rendered again and gives the same intervals; two runs give the
// same buffers; page size and allocation grid change nothing.
#include <bit>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "accel/common/surfaces.h"
#include "accel/lists/lists.h"
#include "accel/lists/raster.h"
#include "gpu/context.h"
#include "gpu/lists_passes.h"
#include "gpu_test_util.h"
#include "kernel/camera.h"
#include "render/camera.h"
#include "scene.h"

namespace igacast::gpu {
namespace {

// Scenes with what a frame needs (the model is hull-computed in place: not const).
struct ListsScene {
  Scene scene;
  Model model;
};

std::vector<ListsScene>& listsScenes() {
  static std::vector<ListsScene> scenes = [] {
    std::vector<ListsScene> out;
    for (const std::string& n : test::sceneNames("")) {
      Scene s = loadScene(test::scenePath(n));
      Model m = preprocess(loadSceneModel(s));
      out.push_back({std::move(s), std::move(m)});
    }
    return out;
  }();
  return scenes;
}

ListsScene& sceneNamed(const std::string& name) {
  for (ListsScene& s : listsScenes())
    if (s.scene.name == name) return s;
  ADD_FAILURE() << "no scene " << name;
  return listsScenes().front();
}

FrameSetup frameSetup(ListsScene& ls, Camera c, int size) {
  c.width = c.height = size;
  FrameSetup setup;
  setup.model = &ls.model;
  setup.camera = cameraFrame(c);
  setup.tNear = nearPlaneDepth(setup.camera, ls.model.size, 0.5 * (ls.model.lo + ls.model.hi));
  setup.window = PixelWindow::image(c.width, c.height);
  setup.attribute =
      ls.scene.attribute.empty() ? -1 : ls.model.nurbs.attributeIndex(ls.scene.attribute);
  for (const auto& iso : ls.scene.iso) setup.isovalues.push_back(iso.value);
  setup.boundary = ls.scene.boundary != BoundaryMode::Off;
  return setup;
}

PixelIntervals cpuIntervals(ListsScene& ls, const FrameSetup& setup) {
  return cpuListsIntervals(ls.model, setup);
}

bool sameInterval(const Interval& a, const Interval& b) {
  return a.surface == b.surface && sameBits(a.tIn, b.tIn) && sameBits(a.tOut, b.tOut) &&
         sameBits(a.stIn[0], b.stIn[0]) && sameBits(a.stIn[1], b.stIn[1]) &&
         sameBits(a.stOut[0], b.stOut[0]) && sameBits(a.stOut[1], b.stOut[1]);
}

std::string describe(const Interval& v) {
  char s[256];
  std::snprintf(s, sizeof s, "{surface %u, t [%.9g, %.9g], stIn (%.9g, %.9g), stOut (%.9g, %.9g)}",
                v.surface, v.tIn, v.tOut, v.stIn[0], v.stIn[1], v.stOut[0], v.stOut[1]);
  return s;
}

struct Comparison {
  std::size_t pixels = 0, intervalsCpu = 0, intervalsGpu = 0, equal = 0, pixelsDiffering = 0;
  std::string first;
};

void compareInto(const PixelIntervals& gpu, const PixelIntervals& cpu, int width,
                 const std::string& what, Comparison& c) {
  ASSERT_EQ(gpu.size(), cpu.size());
  for (std::size_t p = 0; p < cpu.size(); ++p) {
    ++c.pixels;
    c.intervalsCpu += cpu[p].size();
    c.intervalsGpu += gpu[p].size();
    bool same = gpu[p].size() == cpu[p].size();
    for (std::size_t i = 0; i < std::min(gpu[p].size(), cpu[p].size()); ++i) {
      if (sameInterval(gpu[p][i], cpu[p][i]))
        ++c.equal;
      else
        same = false;
    }
    if (!same) {
      ++c.pixelsDiffering;
      if (c.first.empty()) {
        c.first = what + ", pixel row " + std::to_string(p / width) + " col " +
                  std::to_string(p % width) + ": gpu " + std::to_string(gpu[p].size()) +
                  " intervals, cpu " + std::to_string(cpu[p].size());
        for (std::size_t i = 0; i < std::max(gpu[p].size(), cpu[p].size()); ++i) {
          c.first += "\n  " + std::to_string(i) + ": gpu " +
                     (i < gpu[p].size() ? describe(gpu[p][i]) : "-") + "\n     cpu " +
                     (i < cpu[p].size() ? describe(cpu[p][i]) : "-");
        }
      }
    }
  }
}

void expectAllEqual(const Comparison& c, const char* test) {
  std::printf(
      "%s: %zu pixels, %zu CPU intervals, %zu GPU intervals, %zu equal bit for bit, %zu "
      "pixels differ\n",
      test, c.pixels, c.intervalsCpu, c.intervalsGpu, c.equal, c.pixelsDiffering);
  ::testing::Test::RecordProperty("pixels", std::to_string(c.pixels));
  ::testing::Test::RecordProperty("intervals", std::to_string(c.intervalsCpu));
  ::testing::Test::RecordProperty("equal", std::to_string(c.equal));
  EXPECT_EQ(c.pixelsDiffering, 0u) << "first difference: " << c.first;
  EXPECT_EQ(c.equal, c.intervalsCpu);
  EXPECT_EQ(c.intervalsGpu, c.intervalsCpu);
}

PixelIntervals gpuIntervals(ListsPasses& passes, ListsScene& ls, const FrameSetup& setup,
                            ListsPassesReport* report = nullptr) {
  const std::vector<uint32_t> surfaces = renderedSurfaces(ls.model, setup);
  ensureHulls(ls.model, surfaces);
  const ListsPassesReport& r = passes.run(ls.model, setup, surfaces);
  if (report) *report = r;
  return passes.readIntervals();
}

// A camera inside the model's box, looking along the box's longest axis: the near plane
// cuts hulls.
Camera insideCamera(const Model& m) {
  Camera c;
  const glm::dvec3 centre = 0.5 * (m.lo + m.hi), ext = m.hi - m.lo;
  glm::dvec3 dir(0);
  int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : ext.y >= ext.z ? 1 : 2;
  dir[axis] = 1;
  c.eye = centre - 0.3 * ext[axis] * dir;
  c.target = c.eye + dir;
  c.up = axis == 2 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
  c.fovYDeg = 70;
  return c;
}

TEST_F(Gpu, ListsIntervalsEqualTheCpuInEveryView) {
  Context ctx(options());
  ListsPasses passes(ctx);
  Comparison c;
  std::size_t clippedViews = 0;
  for (ListsScene& ls : listsScenes()) {
    std::vector<std::pair<std::string, Camera>> views = ls.scene.views;
    views.push_back({"inside", insideCamera(ls.model)});
    for (const auto& [name, cam] : views) {
      const FrameSetup setup = frameSetup(ls, cam, 256);
      const PixelIntervals cpu = cpuIntervals(ls, setup);
      ListsPassesReport r;
      const PixelIntervals gpu = gpuIntervals(passes, ls, setup, &r);
      // Whether some hull has a vertex before the near plane.
      HullProjection proj;
      proj.project(ls.model, setup.camera, renderedSurfaces(ls.model, setup), setup.tNear);
      bool clipped = false;
      for (const ScreenHull& h : proj.hulls()) clipped = clipped || h.clipped;
      clippedViews += clipped;
      std::printf(
          "  %s/%s: %llu triangles, %llu fragments, %llu intervals, most %llu per pixel, "
          "generate %.1f ms, sort %.1f ms%s\n",
          ls.scene.name.c_str(), name.c_str(), (unsigned long long)r.triangles,
          (unsigned long long)r.fragments, (unsigned long long)r.intervals,
          (unsigned long long)r.maxFragmentsPerPixel, r.generateMs, r.sortMs,
          clipped ? ", near plane clips hulls" : "");
      compareInto(gpu, cpu, 256, ls.scene.name + "/" + name, c);
    }
  }
  EXPECT_GT(clippedViews, 0u) << "no view clips a hull at the near plane";
  expectAllEqual(c, "every view at 256x256");
}

TEST_F(Gpu, ListsOverflowRendersAgainWithTheSameIntervals) {
  Context ctx(options());
  ListsPasses passes(ctx);
  ListsScene& bridge = sceneNamed("bridge");
  const Camera* cam = bridge.scene.view("closeup");
  ASSERT_NE(cam, nullptr);
  FrameSetup setup = frameSetup(bridge, *cam, 256);
  ListsPassesReport big, tiny;
  const PixelIntervals ref = gpuIntervals(passes, bridge, setup, &big);
  EXPECT_EQ(big.reRenders, 0);
  setup.options.listBudgetMb = 0.25;
  const PixelIntervals small = gpuIntervals(passes, bridge, setup, &tiny);
  std::printf(
      "bridge closeup: default budget %llu bytes, %d re-renders; budget 0.25 MB: %d "
      "re-renders, final pool %llu bytes, extent %llu bytes\n",
      (unsigned long long)big.listBudget, big.reRenders, tiny.reRenders,
      (unsigned long long)tiny.listBudget, (unsigned long long)tiny.listExtent);
  EXPECT_GT(tiny.reRenders, 0);
  EXPECT_EQ(tiny.fragments, big.fragments);
  Comparison c;
  compareInto(small, ref, 256, "budget 0.25 MB against the default", c);
  expectAllEqual(c, "overflow");
}

TEST_F(Gpu, ListsAreDeterministicAndIndependentOfPagesAndGrid) {
  Context ctx(options());
  ListsPasses passes(ctx);
  ListsScene& bridge = sceneNamed("bridge");
  FrameSetup setup = frameSetup(bridge, *bridge.scene.view("closeup"), 256);
  const PixelIntervals ref = gpuIntervals(passes, bridge, setup);
  // The raw buffers of two runs are the same bytes.
  auto snapshot = [&] {
    std::vector<uint8_t> bytes;
    for (Buffer* b : {&passes.intervalBegin(), &passes.intervalCount(), &passes.intervals()}) {
      const auto* d = static_cast<const uint8_t*>(b->data());
      bytes.insert(bytes.end(), d, d + b->size());
    }
    return bytes;
  };
  const std::vector<uint8_t> first = snapshot();
  gpuIntervals(passes, bridge, setup);
  EXPECT_TRUE(first == snapshot()) << "two runs gave different interval buffers";
  Comparison c;
  for (auto [grid, page] : {std::pair{1, 1}, std::pair{64, 4}, std::pair{128, 16}}) {
    setup.options.allocGrid = grid;
    setup.options.pageSize = page;
    ListsPassesReport r;
    const PixelIntervals got = gpuIntervals(passes, bridge, setup, &r);
    std::printf("  grid %dx%d page %d: extent %llu bytes, %d re-renders\n", grid, grid, page,
                (unsigned long long)r.listExtent, r.reRenders);
    compareInto(got, ref, 256, "grid " + std::to_string(grid) + " page " + std::to_string(page), c);
  }
  expectAllEqual(c, "grids and pages");
}

// Timings (run by hand: --gtest_also_run_disabled_tests): generate and sort on every
// bridge view at 256 and 1024 pixels square, the second of two runs.
TEST_F(Gpu, DISABLED_ListsTimingsOnTheBridge) {
  Context ctx(options());
  ListsPasses passes(ctx);
  ListsScene& bridge = sceneNamed("bridge");
  for (int size : {256, 1024})
    for (const auto& [name, cam] : bridge.scene.views) {
      const FrameSetup setup = frameSetup(bridge, cam, size);
      ListsPassesReport r;
      gpuIntervals(passes, bridge, setup, &r);
      gpuIntervals(passes, bridge, setup, &r);
      std::printf(
          "bridge/%s %dx%d: %llu triangles, %llu fragments, %llu intervals, most %llu; "
          "generate %.1f ms, sort %.1f ms, upload %.1f ms, extent %.1f MiB\n",
          name.c_str(), size, size, (unsigned long long)r.triangles,
          (unsigned long long)r.fragments, (unsigned long long)r.intervals,
          (unsigned long long)r.maxFragmentsPerPixel, r.generateMs, r.sortMs, r.uploadMs,
          r.listExtent / 1048576.0);
    }
}

}  // namespace
}  // namespace igacast::gpu
