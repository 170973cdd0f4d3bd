// What the GPU twin's tests share (tests/gpu_*_test.cpp, one executable
// igacast_gpu_tests, label gpu): the lavapipe fixture with validation, the scenes
// whose cells the per-function vectors are drawn from, bit-level agreement counts,
// the scene buffers as scene.glsl reads them, one dispatch, running the CLI.
#pragma once

#include <sys/wait.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "accel/lists/lists.h"
#include "gpu/buffer.h"
#include "gpu/compute.h"
#include "gpu/context.h"
#include "gpu/instance.h"
#include "render/camera.h"
#include "render/kernel_data.h"
#include "render/renderer.h"
#include "scene.h"
#include "test_util.h"

namespace igacast::gpu {

inline constexpr const char* kLavapipeIcd = "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json";

inline bool skipGpu() {
  const char* v = std::getenv("IGACAST_SKIP_GPU");
  return v != nullptr && std::strcmp(v, "1") == 0;
}

// Every test that touches Vulkan: lavapipe only, validation on, and afterwards (the
// context and everything on it destroyed) not one validation message.
class Gpu : public ::testing::Test {
 protected:
  void SetUp() override {
    if (skipGpu()) GTEST_SKIP() << "IGACAST_SKIP_GPU=1: GPU tests skipped";
    // Before the first Vulkan call: the loader reads these when it scans for drivers.
    setenv("VK_DRIVER_FILES", kLavapipeIcd, 1);
    setenv("VK_ICD_FILENAMES", kLavapipeIcd, 1);  // loaders before 1.3.207
    ASSERT_TRUE(std::filesystem::exists(kLavapipeIcd))
        << kLavapipeIcd
        << " is missing: install mesa-vulkan-drivers (or set IGACAST_SKIP_GPU=1 to skip the "
           "GPU tests)";
    ASSERT_TRUE(validationLayerAvailable())
        << kValidationLayer
        << " is not installed: install vulkan-validationlayers (or set IGACAST_SKIP_GPU=1 to "
           "skip the GPU tests)";
  }
  void TearDown() override {
    if (log_) {
      EXPECT_EQ(log_->count(), 0u) << "validation said:\n" << log_->text();
    }
  }
  ContextOptions options() {
    ContextOptions o;
    o.validation = true;
    o.log = log_ = std::make_shared<ValidationLog>();
    return o;
  }

  std::shared_ptr<ValidationLog> log_;
};

template <class T>
bool sameBits(T x, T y) {
  using U = std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>;
  return std::bit_cast<U>(x) == std::bit_cast<U>(y);
}

// Every scene of scenes/ but turbine_full (705k cells: bench only) and of
// scenes/singular/ (the fold check of the inversion), preprocessed once for the float
// and the double test.
struct EvalScene {
  std::string name;
  Model model;
  int attribute;              // the scene's attribute, else the first (the coordinates)
  std::vector<Camera> views;  // the scene file's cameras, in file order
};

inline const std::vector<EvalScene>& evalScenes() {
  static const std::vector<EvalScene> scenes = [] {
    std::vector<EvalScene> out;
    for (const char* dir : {"", "singular/"})
      for (const std::string& n : test::sceneNames(dir)) {
        const Scene s = loadScene(test::scenePath(n));
        Model m = preprocess(loadSceneModel(s));
        const int a = s.attribute.empty() ? 0 : m.nurbs.attributeIndex(s.attribute);
        std::vector<Camera> views;
        for (const auto& v : s.views) views.push_back(v.second);
        out.push_back({s.name, std::move(m), a, std::move(views)});
      }
    return out;
  }();
  return scenes;
}

// The distance of the GPU's value g from the CPU's c in units in the last place of
// `scale` (>= |c|): the tolerance's yardstick, stated with each test.
template <class T>
double ulpsOf(T g, T c, T scale) {
  if (sameBits(g, c)) return 0;
  if (!std::isfinite(g) || !std::isfinite(c)) return std::numeric_limits<double>::infinity();
  const T ulp = std::nextafter(scale, std::numeric_limits<T>::infinity()) - scale;
  return std::abs(double(g) - double(c)) / double(ulp);
}

// Agreement counts per named group of values: how many are bit-identical to the CPU's,
// and the largest distance in ulp of each value's yardstick (given by the caller,
// stated with each test). Integers (statuses, counts, indices)
// must be equal: one that differs counts as infinitely many ulp.
struct Agreement {
  explicit Agreement(std::vector<std::string> names)
      : groups(std::move(names)),
        values(groups.size()),
        identical(groups.size()),
        groupMaxUlps(groups.size()) {}

  template <class T, class Describe>
  void compare(std::size_t group, T g, T c, T scale, const Describe& describe) {
    const bool same = sameBits(g, c);
    ++values[group];
    identical[group] += same;
    if (same) return;
    note(group, ulpsOf(g, c, scale), describe(), double(g), double(c));
  }
  template <class Describe>
  void compareInt(std::size_t group, int g, int c, const Describe& describe) {
    ++values[group];
    identical[group] += g == c;
    if (g != c) note(group, std::numeric_limits<double>::infinity(), describe(), g, c);
  }
  void note(std::size_t group, double u, const std::string& what, double g, double c) {
    char line[640];
    std::snprintf(line, sizeof line, "%s, %s: gpu %.17g cpu %.17g, %.2f ulp", what.c_str(),
                  groups[group].c_str(), g, c, u);
    if (firstDifference.empty()) firstDifference = line;
    if (verbose) std::printf("  differs: %s\n", line);
    groupMaxUlps[group] = std::max(groupMaxUlps[group], u);
    if (u > maxUlps || worst.empty()) {
      maxUlps = std::max(maxUlps, u);
      worst = line;
    }
  }
  // Prints the counts and checks the tolerance: at most 4 ulp of the yardstick.
  void report(const char* shader, const char* what) const {
    std::size_t all = 0, same = 0;
    for (std::size_t g = 0; g < groups.size(); ++g) all += values[g], same += identical[g];
    std::printf(
        "%s: %zu cases %s, dispatch %.1f ms; %zu of %zu values bit-identical to the CPU's\n",
        shader, cases, what, dispatchMs, same, all);
    for (std::size_t g = 0; g < groups.size(); ++g)
      std::printf("  %-26s %zu of %zu bit-identical, largest %.3g ulp\n", groups[g].c_str(),
                  identical[g], values[g], groupMaxUlps[g]);
    if (!firstDifference.empty())
      std::printf("  first difference: %s\n  largest: %s\n", firstDifference.c_str(),
                  worst.c_str());
    ::testing::Test::RecordProperty("cases", std::to_string(cases));
    ::testing::Test::RecordProperty("values", std::to_string(all));
    ::testing::Test::RecordProperty("bit_identical", std::to_string(same));
    ::testing::Test::RecordProperty("max_ulps", std::to_string(maxUlps));
    EXPECT_LE(maxUlps, 4.0) << worst;
  }

  std::vector<std::string> groups;
  std::vector<std::size_t> values, identical;
  std::vector<double> groupMaxUlps;
  // IGACAST_TWIN_VERBOSE=1 prints every value that differs.
  bool verbose = std::getenv("IGACAST_TWIN_VERBOSE") != nullptr;
  std::size_t cases = 0;
  double maxUlps = 0, dispatchMs = 0;
  std::string firstDifference, worst;
};

// A scene's KernelScene arrays in bindings 0..5, as scene.glsl reads them (no conversion
// on the way): ctrl, attr, cellOffset, cellStride, cellDegree, cellOrientation.
template <class T>
struct SceneOnGpu {
  SceneOnGpu(Context& ctx, const EvalScene& es) {
    const CellSet& cells = es.model.cells;
    const std::size_t count = cells.count();
    makeKernelData(es.model, es.attribute, kd);
    const KernelScene<T>& ks = kd.scene;
    buffers.push_back(Buffer::of<T>(ctx, std::span<const T>(ks.ctrl, cells.ctrl.size()), "ctrl"));
    buffers.push_back(
        Buffer::of<T>(ctx, std::span<const T>(ks.attr, cells.attr[es.attribute].size()), "attr"));
    buffers.push_back(
        Buffer::of<uint64_t>(ctx, std::span<const uint64_t>(ks.cellOffset, count), "cellOffset"));
    buffers.push_back(
        Buffer::of<int32_t>(ctx, std::span<const int32_t>(ks.cellStride, 2 * count), "cellStride"));
    buffers.push_back(
        Buffer::of<uint8_t>(ctx, std::span<const uint8_t>(ks.cellDegree, 3 * count), "cellDegree"));
    buffers.push_back(Buffer::of<int8_t>(ctx, std::span<const int8_t>(ks.cellOrientation, count),
                                         "cellOrientation"));
    EXPECT_LT(cells.ctrl.size(), std::size_t(1) << 32) << "scene.glsl reads 32-bit offsets";
  }
  const KernelScene<T>& scene() const { return kd.scene; }

  KernelData<T> kd;
  std::vector<Buffer> buffers;
};

// Binds `bindings` to `pipe`, records `dispatches(cmd)` between two timestamps in one
// submit (results visible to the host after it), and adds the time between them to `ms`.
template <class Record>
void timedDispatches(Context& ctx, ComputePipeline& pipe, std::vector<Buffer*>& bindings,
                     double& ms, const Record& dispatches) {
  pipe.bind(std::span<Buffer* const>(bindings.data(), bindings.size()));
  TimestampQueries times(ctx, 2);
  ctx.submitAndWait([&](VkCommandBuffer cmd) {
    times.reset(cmd);
    times.write(cmd, 0);
    dispatches(cmd);
    times.write(cmd, 1);
    computeToHostBarrier(cmd);
  });
  ms += times.millis(times.ticks(), 0, 1);
}

// dispatchCases on a pipeline made once: lavapipe (llvmpipe) compiles a shader at its
// first dispatch, not when the pipeline is made, so tests that dispatch one large
// shader once per scene make its pipeline once and rebind it between submits.
template <class Push>
void dispatchCasesOn(Context& ctx, ComputePipeline& pipe, std::vector<Buffer*> bindings,
                     const Push& push, std::size_t n, double& ms) {
  timedDispatches(ctx, pipe, bindings, ms,
                  [&](VkCommandBuffer cmd) { pipe.dispatchWith(cmd, push, groupsFor(n, 64)); });
}

// One dispatch of `shader` over n cases with `bindings` and push constants `push`;
// adds the dispatch time to `ms`.
template <class Push>
void dispatchCases(Context& ctx, const char* shader, std::vector<Buffer*> bindings,
                   const Push& push, std::size_t n, double& ms) {
  ComputePipeline pipe(ctx, shader, static_cast<uint32_t>(bindings.size()), sizeof(Push));
  dispatchCasesOn(ctx, pipe, std::move(bindings), push, n, ms);
}

// lavapipe's loop limiter (src/gpu/shaders/loop_limit.glsl): runs each of `cases`
// again as the only invocation of its workgroup (and so of its SIMD bundle), all in
// one submission, so that only its own loops count against the limit.
template <class Push>
void dispatchAlone(Context& ctx, ComputePipeline& pipe, std::vector<Buffer*> bindings,
                   const std::vector<uint32_t>& cases, double& ms) {
  if (cases.empty()) return;
  timedDispatches(ctx, pipe, bindings, ms, [&](VkCommandBuffer cmd) {
    for (uint32_t i : cases) pipe.dispatchWith(cmd, Push{1, i}, 1);
  });
}

// The cases of one dispatch whose bundle ran into lavapipe's loop limiter: each case's
// last int of `ints` (stride ints per case) is loop_limit.glsl's loopLimitHit(). They run
// again alone (dispatchAlone); `stillLimited` hit the limiter even alone, so their
// outputs are not the kernel's and stay out of the comparison.
struct LimitCounts {
  std::size_t limited = 0, stillLimited = 0;
};
template <class Push>
LimitCounts recastLimited(Context& ctx, ComputePipeline& pipe, std::vector<Buffer*> bindings,
                          std::span<const int32_t> ints, std::size_t stride, std::size_t n,
                          double& ms) {
  const auto hit = [&](std::size_t i) { return ints[stride * i + stride - 1] != 0; };
  std::vector<uint32_t> limited;
  for (std::size_t i = 0; i < n; ++i)
    if (hit(i)) limited.push_back(static_cast<uint32_t>(i));
  dispatchAlone<Push>(ctx, pipe, std::move(bindings), limited, ms);
  LimitCounts c;
  c.limited = limited.size();
  for (uint32_t i : limited) c.stillLimited += hit(i);
  return c;
}

struct CliResult {
  int code;
  std::string out;  // stdout and stderr together
};

inline CliResult runIgacast(const std::string& env, const std::string& args) {
  const std::string cmd = env + " " + IGACAST_BINARY + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return {-1, "popen failed"};
  std::string out;
  char buf[4096];
  while (std::size_t k = std::fread(buf, 1, sizeof buf, p)) out.append(buf, k);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// The intervals of every pixel p = row * width + col.
using PixelIntervals = std::vector<std::vector<Interval>>;

// The CPU lists front end's intervals per pixel, for the frame `setup`: a walker that
// records every interval it is handed and is never done.
class IntervalRecorder : public PixelCaster {
 public:
  IntervalRecorder(int width, int height)
      : width_(width), pixels(static_cast<std::size_t>(width) * height) {}
  std::unique_ptr<PixelWalker> walker() const override {
    return std::make_unique<Walker>(const_cast<IntervalRecorder&>(*this));
  }
  int width_;
  PixelIntervals pixels;

 private:
  struct Walker : PixelWalker {
    explicit Walker(IntervalRecorder& r) : rec(r) {}
    void begin(int row, int col) override {
      cur = &rec.pixels[static_cast<std::size_t>(row) * rec.width_ + col];
    }
    void add(const Interval& iv) override { cur->push_back(iv); }
    void flush(double) override {}
    bool done() const override { return false; }
    void end() override {}
    IntervalRecorder& rec;
    std::vector<Interval>* cur = nullptr;
  };
};

// The CPU frame the GPU twin is diffed against: the scalar kernel it mirrors (the
// default CPU kernel is simd where the CPU has it).
inline RenderSettings scalarKernel(RenderSettings s) {
  s.cpuKernel = CpuKernel::Scalar;
  return s;
}

inline PixelIntervals cpuListsIntervals(Model& model, const FrameSetup& setup) {
  ListsFrontEnd fe;
  FrontEndReport report;
  fe.build(model, setup, report);
  IntervalRecorder rec(setup.camera.width, setup.camera.height);
  fe.render(setup, rec, report);
  return std::move(rec.pixels);
}

}  // namespace igacast::gpu
