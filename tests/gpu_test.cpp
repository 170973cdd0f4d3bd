// The GPU twin's foundation on lavapipe: the context comes up with validation and
// the layer says nothing; the self-test shader agrees with the CPU bit for bit in
// float and double (and what fma() does there); `igacast devices` lists lavapipe
// with every needed feature; no device gives one message and exit code 2.
//
// The tests select lavapipe through VK_DRIVER_FILES, so a machine with a real GPU
// runs them on the same device as CI. Without lavapipe or the validation layer they
// fail with a message saying what to install; IGACAST_SKIP_GPU=1 skips them instead.
// This file is compiled with -ffp-contract=off (tests/CMakeLists.txt), so the CPU's
// a*b+c is two roundings, as the reference renderer's will be.
#include <sys/wait.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu/buffer.h"
#include "gpu/compute.h"
#include "gpu/context.h"
#include "gpu/devices.h"
#include "gpu/error.h"
#include "gpu/shader_registry.h"
#include "kernel/evaluate.h"
#include "render/kernel_data.h"
#include "scene.h"

namespace igacast::gpu {
namespace {

constexpr const char* kLavapipeIcd = "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json";

bool skipGpu() {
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

TEST_F(Gpu, ContextComesUpOnLavapipeWithValidationQuiet) {
  {
    Context ctx(options());
    ASSERT_NE(ctx.validationLog(), nullptr);
    EXPECT_NE(ctx.device().name.find("llvmpipe"), std::string::npos) << ctx.device().name;
    EXPECT_EQ(ctx.device().type, VK_PHYSICAL_DEVICE_TYPE_CPU);
    EXPECT_GE(ctx.device().apiVersion, VK_API_VERSION_1_3);
    EXPECT_TRUE(ctx.device().usable());
    EXPECT_EQ(ctx.device().maxStorageBufferRange, 128u << 20);  // docs/gpu.md relies on it
    EXPECT_TRUE(ctx.device().hostVisibleIsDeviceLocal);
    Buffer b(ctx, 1000, "probe");
    EXPECT_NE(b.data(), nullptr);
  }
  // TearDown checks the log, creation and destruction messages included.
}

// The zero-messages checks mean something only if messages arrive: a message
// submitted through the debug-utils extension must land in the log as a warning.
TEST_F(Gpu, ValidationLogRecordsMessages) {
  InstanceOptions io;
  io.validation = true;
  io.log = std::make_shared<ValidationLog>();  // not the fixture's: this one must fill up
  Instance instance(io);
  auto submit = reinterpret_cast<PFN_vkSubmitDebugUtilsMessageEXT>(
      vkGetInstanceProcAddr(instance.handle(), "vkSubmitDebugUtilsMessageEXT"));
  ASSERT_NE(submit, nullptr);
  VkDebugUtilsMessengerCallbackDataEXT data{
      VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CALLBACK_DATA_EXT};
  data.pMessageIdName = "igacast-test";
  data.pMessage = "a warning from the test";
  submit(instance.handle(), VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT,
         VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT, &data);
  EXPECT_GE(io.log->warnings(), 1u);
  EXPECT_EQ(io.log->errors(), 0u);
  EXPECT_NE(io.log->text().find("a warning from the test"), std::string::npos) << io.log->text();
}

TEST_F(Gpu, StorageBufferPastTheBindingLimitIsRefused) {
  Context ctx(options());
  const std::size_t limit = ctx.device().maxStorageBufferRange;
  try {
    Buffer b(ctx, limit + 4, "fragment pages");
    FAIL() << "a buffer of maxStorageBufferRange + 4 bytes was made";
  } catch (const GpuError& e) {
    EXPECT_NE(std::string(e.what()).find("'fragment pages'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("maxStorageBufferRange"), std::string::npos) << e.what();
  }
  Buffer atLimit(ctx, limit, "exactly the limit");
  EXPECT_EQ(atLimit.size(), limit);
}

// Inputs that tell a fused multiply-add from an unfused one: for most elements c is
// close to -a*b, so the product's rounding error decides the low bits of the result.
template <class T>
void makeInputs(std::size_t n, std::vector<T>& a, std::vector<T>& b, std::vector<T>& c) {
  std::mt19937_64 rng(20140101);
  std::uniform_real_distribution<T> unit(T(0.5), T(2));
  std::uniform_real_distribution<T> wide(T(-4), T(4));
  a.resize(n), b.resize(n), c.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = unit(rng) * (i % 2 ? 1 : -1);
    b[i] = unit(rng);
    c[i] = i % 4 == 3 ? wide(rng) : -(a[i] * b[i]) * (1 + std::ldexp(wide(rng), -12));
  }
}

template <class T>
struct SelfTestCounts {
  std::size_t plainDiffers = 0, preciseDiffers = 0;  // from the CPU's a*b+c
  std::size_t fmaEqualsUnfused = 0, fmaEqualsFused = 0;
  std::size_t cpuFusedDiffers = 0;  // elements where fused and unfused differ on the CPU
  double dispatchMs = 0;
};

template <class T>
bool sameBits(T x, T y) {
  using U = std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>;
  return std::bit_cast<U>(x) == std::bit_cast<U>(y);
}

template <class T>
SelfTestCounts<T> runSelfTest(Context& ctx, const char* shader, std::size_t n) {
  std::vector<T> a, b, c;
  makeInputs(n, a, b, c);
  Buffer ba = Buffer::of<T>(ctx, a, "a"), bb = Buffer::of<T>(ctx, b, "b"),
         bc = Buffer::of<T>(ctx, c, "c");
  Buffer plain(ctx, n * sizeof(T), "plain"), precise(ctx, n * sizeof(T), "precise"),
      fused(ctx, n * sizeof(T), "fused");
  ComputePipeline pipe(ctx, shader, 6, sizeof(uint32_t));
  pipe.bind({&ba, &bb, &bc, &plain, &precise, &fused});
  TimestampQueries times(ctx, 2);
  const uint32_t count = static_cast<uint32_t>(n);
  ctx.submitAndWait([&](VkCommandBuffer cmd) {
    times.reset(cmd);
    times.write(cmd, 0);
    pipe.dispatchWith(cmd, count, groupsFor(n, 64));
    times.write(cmd, 1);
    computeToHostBarrier(cmd);
  });
  SelfTestCounts<T> r;
  r.dispatchMs = times.millis(times.ticks(), 0, 1);
  for (std::size_t i = 0; i < n; ++i) {
    const T unfused = a[i] * b[i] + c[i];  // -ffp-contract=off: two roundings
    const T fusedCpu = std::fma(a[i], b[i], c[i]);
    r.plainDiffers += !sameBits(plain.as<T>()[i], unfused);
    r.preciseDiffers += !sameBits(precise.as<T>()[i], unfused);
    r.fmaEqualsUnfused += sameBits(fused.as<T>()[i], unfused);
    r.fmaEqualsFused += sameBits(fused.as<T>()[i], fusedCpu);
    r.cpuFusedDiffers += !sameBits(unfused, fusedCpu);
  }
  return r;
}

template <class T>
void checkSelfTest(Context& ctx, const char* shader) {
  constexpr std::size_t n = 10000;
  const SelfTestCounts<T> r = runSelfTest<T>(ctx, shader, n);
  std::printf(
      "%s: %zu elements, dispatch %.3f ms; fma() equals the unfused a*b+c in %zu, the fused "
      "std::fma in %zu (the two differ in %zu)\n",
      shader, n, r.dispatchMs, r.fmaEqualsUnfused, r.fmaEqualsFused, r.cpuFusedDiffers);
  // The inputs must tell fused from unfused, else the fma check below proves nothing.
  ASSERT_GT(r.cpuFusedDiffers, n / 4);
  EXPECT_EQ(r.plainDiffers, 0u) << "a*b+c differs from the CPU's";
  EXPECT_EQ(r.preciseDiffers, 0u) << "precise a*b+c differs from the CPU's";
  // TOOLCHAIN.md: lavapipe does not fuse fma(); the float reference relies on it.
  EXPECT_EQ(r.fmaEqualsUnfused, n) << "fma() was fused in " << r.fmaEqualsFused << " elements";
  EXPECT_GE(r.dispatchMs, 0.0);
}

TEST_F(Gpu, SelfTestFloatIsBitIdenticalToTheCpu) {
  Context ctx(options());
  checkSelfTest<float>(ctx, "selftest_float");
}

TEST_F(Gpu, SelfTestDoubleIsBitIdenticalToTheCpu) {
  Context ctx(options());
  checkSelfTest<double>(ctx, "selftest_double");
}

// ---- evaluate.glsl against kernel/evaluate.h -------------------------------------

// Every scene of scenes/ but turbine_full (705k cells: bench only), preprocessed once
// for the float and the double test.
struct EvalScene {
  std::string name;
  Model model;
  int attribute;  // the scene's attribute, else the first (the coordinates)
};

const std::vector<EvalScene>& evalScenes() {
  static const std::vector<EvalScene> scenes = [] {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(IGACAST_SOURCE_DIR "/scenes"))
      if (e.path().extension() == ".json" && e.path().stem() != "turbine_full")
        files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    std::vector<EvalScene> out;
    for (const std::string& f : files) {
      const Scene s = loadScene(f);
      Model m = preprocess(loadSceneModel(s));
      const int a = s.attribute.empty() ? 0 : m.nurbs.attributeIndex(s.attribute);
      out.push_back({s.name, std::move(m), a});
    }
    return out;
  }();
  return scenes;
}

// eval_test.comp's output: 30 values per case, evaluateCell's then
// evaluateCellWithAttribute's.
constexpr std::size_t kEvalOut = 30;
enum EvalGroup { kX, kJ, kW, kA, kDa, kGroups };
constexpr const char* kGroupName[kGroups] = {"x", "J", "w", "a", "da"};
constexpr EvalGroup kEvalGroup[kEvalOut] = {kX, kX, kX, kJ, kJ, kJ, kJ, kJ,  kJ,  kJ,
                                            kJ, kJ, kW, kX, kX, kX, kJ, kJ,  kJ,  kJ,
                                            kJ, kJ, kJ, kJ, kJ, kW, kA, kDa, kDa, kDa};

template <class T>
void evalValues(const CellPoint<T>& p, const CellSample<T>& s, T* v) {
  for (int r = 0; r < 3; ++r) v[r] = p.x[r];
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) v[3 + 3 * c + r] = p.J[c][r];
  v[12] = p.w;
  for (int r = 0; r < 3; ++r) v[13 + r] = s.x[r];
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) v[16 + 3 * c + r] = s.J[c][r];
  v[25] = s.w;
  v[26] = s.a;
  for (int r = 0; r < 3; ++r) v[27 + r] = s.da[r];
}

struct EvalCounts {
  std::size_t cases = 0, values = 0, identical = 0;
  std::size_t groupValues[kGroups] = {}, groupIdentical[kGroups] = {};
  std::size_t quadratic = 0, cubic = 0, generic = 0;  // cases per C++ contraction path
  double maxUlps = 0;
  std::string firstDifference, worst;
  double dispatchMs = 0;
};

// The distance of the GPU's value g from the CPU's c in units in the last place of
// `scale` (>= |c|): the tolerance's yardstick, see checkEval.
template <class T>
double ulpsOf(T g, T c, T scale) {
  if (sameBits(g, c)) return 0;
  if (!std::isfinite(g) || !std::isfinite(c)) return std::numeric_limits<double>::infinity();
  const T ulp = std::nextafter(scale, std::numeric_limits<T>::infinity()) - scale;
  return std::abs(double(g) - double(c)) / double(ulp);
}

template <class T>
void runEval(Context& ctx, const char* shader, const EvalScene& es, std::size_t n, uint64_t seed,
             EvalCounts& counts) {
  const Model& m = es.model;
  const CellSet& cells = m.cells;
  const std::size_t count = cells.count();
  KernelData<T> kd;
  makeKernelData(m, es.attribute, kd);
  const KernelScene<T>& ks = kd.scene;
  // The KernelScene's arrays as they are (scene.glsl): no conversion on the way.
  Buffer ctrl = Buffer::of<T>(ctx, std::span<const T>(ks.ctrl, cells.ctrl.size()), "ctrl");
  Buffer attr =
      Buffer::of<T>(ctx, std::span<const T>(ks.attr, cells.attr[es.attribute].size()), "attr");
  Buffer offset =
      Buffer::of<uint64_t>(ctx, std::span<const uint64_t>(ks.cellOffset, count), "cellOffset");
  Buffer stride =
      Buffer::of<int32_t>(ctx, std::span<const int32_t>(ks.cellStride, 2 * count), "cellStride");
  Buffer degree =
      Buffer::of<uint8_t>(ctx, std::span<const uint8_t>(ks.cellDegree, 3 * count), "cellDegree");
  ASSERT_LT(cells.ctrl.size(), std::size_t(1) << 32) << "scene.glsl reads 32-bit offsets";

  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, count - 1);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<uint32_t> caseCell(n);
  std::vector<T> caseUvw(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    caseCell[i] = static_cast<uint32_t>(pick(rng));
    for (int k = 0; k < 3; ++k) caseUvw[3 * i + k] = static_cast<T>(unit(rng));
  }
  Buffer bCell = Buffer::of<uint32_t>(ctx, caseCell, "caseCell");
  Buffer bUvw = Buffer::of<T>(ctx, caseUvw, "caseUvw");
  Buffer out(ctx, kEvalOut * n * sizeof(T), "out");
  ComputePipeline pipe(ctx, shader, 8, sizeof(uint32_t));
  pipe.bind({&ctrl, &attr, &offset, &stride, &degree, &bCell, &bUvw, &out});
  TimestampQueries times(ctx, 2);
  const uint32_t n32 = static_cast<uint32_t>(n);
  ctx.submitAndWait([&](VkCommandBuffer cmd) {
    times.reset(cmd);
    times.write(cmd, 0);
    pipe.dispatchWith(cmd, n32, groupsFor(n, 64));
    times.write(cmd, 1);
    computeToHostBarrier(cmd);
  });
  counts.dispatchMs += times.millis(times.ticks(), 0, 1);

  const std::span<const T> gpu = out.as<const T>();
  const T modelSize = static_cast<T>(m.size);
  for (std::size_t i = 0; i < n; ++i) {
    const CellView<T> cv = ks.cell(caseCell[i]);
    const Vec3<T> uvw(caseUvw[3 * i], caseUvw[3 * i + 1], caseUvw[3 * i + 2]);
    const int* d = cv.degree;
    if (d[0] == 2 && d[1] == 2 && d[2] == 2)
      ++counts.quadratic;
    else if (d[0] == 3 && d[1] == 3 && d[2] == 3)
      ++counts.cubic;
    else
      ++counts.generic;
    T cpu[kEvalOut];
    evalValues(evaluateCell(cv, uvw), evaluateCellWithAttribute(cv, uvw), cpu);
    const T* g = gpu.data() + kEvalOut * i;
    // Yardsticks per value (checkEval): the model size for positions; the value's own
    // magnitude for w and a; for a derivative (a J column, da), the largest component
    // magnitude of that vector.
    auto colMax = [&](int first) {
      return std::max({std::abs(cpu[first]), std::abs(cpu[first + 1]), std::abs(cpu[first + 2])});
    };
    for (std::size_t v = 0; v < kEvalOut; ++v) {
      const EvalGroup grp = kEvalGroup[v];
      T scale = std::abs(cpu[v]);
      if (grp == kX) scale = std::max(scale, modelSize);
      if (grp == kJ) scale = colMax(v < 13 ? 3 + 3 * int((v - 3) / 3) : 16 + 3 * int((v - 16) / 3));
      if (grp == kDa) scale = colMax(27);
      const bool same = sameBits(g[v], cpu[v]);
      ++counts.values;
      ++counts.groupValues[grp];
      counts.identical += same;
      counts.groupIdentical[grp] += same;
      if (same) continue;
      const double u = ulpsOf(g[v], cpu[v], scale);
      char line[512];
      std::snprintf(line, sizeof line,
                    "%s cell %u (degrees %d %d %d) uvw (%.9g, %.9g, %.9g) value %zu (%s): gpu "
                    "%.17g cpu %.17g, %.2f ulp",
                    es.name.c_str(), caseCell[i], d[0], d[1], d[2], double(uvw.x), double(uvw.y),
                    double(uvw.z), v, kGroupName[grp], double(g[v]), double(cpu[v]), u);
      if (counts.firstDifference.empty()) counts.firstDifference = line;
      if (u > counts.maxUlps || counts.worst.empty()) {
        counts.maxUlps = std::max(counts.maxUlps, u);
        counts.worst = line;
      }
    }
  }
  counts.cases += n;
}

// At least 10,000 random (cell, u, v, w) cases over every scene, evaluated by
// eval_test.comp and by evaluateCell / evaluateCellWithAttribute in the same precision
// (this file: -ffp-contract=off, like the reference renderer). The aim is agreement to
// the last bit, and the counts say how far it is reached. The test fails past 4 ulp,
// measured against a yardstick that is not the value itself where the value can be a
// cancellation: a position coordinate near 0 carries the rounding errors of control
// points of the model's size, so positions in ulp of max(|x|, model size); a Jacobian
// column and the attribute gradient are sums of differences of their vector's
// magnitude, so each component in ulp of its vector's largest component; w (a sum of
// positive terms) and a in ulp of themselves.
template <class T>
void checkEval(Context& ctx, const char* shader) {
  constexpr std::size_t kPerScene = 1500;
  const std::vector<EvalScene>& scenes = evalScenes();
  ASSERT_GE(scenes.size(), 8u);
  EvalCounts counts;
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    SCOPED_TRACE(scenes[k].name);
    runEval<T>(ctx, shader, scenes[k], kPerScene, 20240601 + k, counts);
  }
  ASSERT_GE(counts.cases, 10000u);
  std::printf(
      "%s: %zu cases (%zu tri-quadratic, %zu tri-cubic, %zu other degrees) over %zu "
      "scenes, dispatch %.1f ms; %zu of %zu values bit-identical to the CPU's\n",
      shader, counts.cases, counts.quadratic, counts.cubic, counts.generic, scenes.size(),
      counts.dispatchMs, counts.identical, counts.values);
  for (int g = 0; g < kGroups; ++g)
    std::printf("  %-2s %zu of %zu bit-identical\n", kGroupName[g], counts.groupIdentical[g],
                counts.groupValues[g]);
  if (!counts.firstDifference.empty())
    std::printf("  first difference: %s\n  largest: %s\n", counts.firstDifference.c_str(),
                counts.worst.c_str());
  ::testing::Test::RecordProperty("cases", std::to_string(counts.cases));
  ::testing::Test::RecordProperty("values", std::to_string(counts.values));
  ::testing::Test::RecordProperty("bit_identical", std::to_string(counts.identical));
  ::testing::Test::RecordProperty("max_ulps", std::to_string(counts.maxUlps));
  EXPECT_GT(counts.quadratic + counts.cubic, 0u);  // the C++'s unrolled paths are covered
  EXPECT_GT(counts.generic, 0u);                   // and its generic loop
  EXPECT_LE(counts.maxUlps, 4.0) << counts.worst;
}

TEST_F(Gpu, EvaluateCellFloatMatchesTheCpu) {
  Context ctx(options());
  checkEval<float>(ctx, "eval_test_float");
}

TEST_F(Gpu, EvaluateCellDoubleMatchesTheCpu) {
  Context ctx(options());
  checkEval<double>(ctx, "eval_test_double");
}

TEST(GpuShaders, EveryModuleIsEmbeddedAndFoundByName) {
  ASSERT_GE(embeddedShaders().size(), 2u);
  for (const char* name : {"selftest_float", "selftest_double"}) {
    const EmbeddedShader& s = embeddedShader(name);
    EXPECT_GT(s.wordCount, 5u) << name;
    EXPECT_EQ(s.words[0], 0x07230203u) << name << ": no SPIR-V magic number";
  }
  try {
    embeddedShader("no_such_shader");
    FAIL() << "found a shader that does not exist";
  } catch (const GpuError& e) {
    EXPECT_NE(std::string(e.what()).find("selftest_double"), std::string::npos) << e.what();
  }
}

DeviceInfo fakeDevice(std::string name, VkPhysicalDeviceType type, bool complete) {
  DeviceInfo d;
  d.name = std::move(name);
  d.type = type;
  d.apiVersion = VK_API_VERSION_1_3;
  for (bool& h : d.has) h = true;
  d.has[0] = complete;  // shaderFloat64: what integrated GPUs most often lack
  d.queueFamily = 0;
  d.hostVisibleHeapBytes = 1u << 30;
  return d;
}

TEST(GpuDevices, ChoiceFollowsTheDesignOrder) {
  const DeviceInfo cpu = fakeDevice("llvmpipe", VK_PHYSICAL_DEVICE_TYPE_CPU, true);
  const DeviceInfo igpu = fakeDevice("Intel Xe", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU, true);
  const DeviceInfo igpuNoF64 =
      fakeDevice("Intel Xe", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU, false);
  const DeviceInfo dgpu = fakeDevice("NVIDIA H100", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, true);
  EXPECT_EQ(chooseDevice({cpu, igpu, dgpu}, "").index, 2u);
  EXPECT_EQ(chooseDevice({cpu, igpu}, "").index, 1u);
  EXPECT_EQ(chooseDevice({cpu, dgpu, dgpu}, "").index, 1u);  // the first of a kind
  // A usable device before one that lacks a feature; among unusable ones, the order.
  EXPECT_EQ(chooseDevice({cpu, igpuNoF64}, "").index, 0u);
  DeviceInfo cpuNoF64 = cpu;
  cpuNoF64.has[0] = false;
  EXPECT_EQ(chooseDevice({cpuNoF64, igpuNoF64}, "").index, 1u);
  EXPECT_EQ(igpuNoF64.missing(), std::vector<std::string>{"shaderFloat64"});
  // --gpu NAME: the first whose name contains NAME, usable or not.
  EXPECT_EQ(chooseDevice({cpu, igpuNoF64, dgpu}, "Xe").index, 1u);
  EXPECT_EQ(chooseDevice({cpu, dgpu}, "llvm").index, 0u);
  EXPECT_THROW(chooseDevice({cpu, dgpu}, "Radeon"), GpuError);
  try {
    chooseDevice({}, "");
    FAIL() << "chose from no devices";
  } catch (const GpuError& e) {
    EXPECT_STREQ(e.what(), kNoDeviceMessage);
  }
}

struct CliResult {
  int code;
  std::string out;  // stdout and stderr together
};

CliResult runIgacast(const std::string& env, const std::string& args) {
  const std::string cmd = env + " " + IGACAST_BINARY + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return {-1, "popen failed"};
  std::string out;
  char buf[4096];
  while (std::size_t k = std::fread(buf, 1, sizeof buf, p)) out.append(buf, k);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST_F(Gpu, DevicesListsLavapipeWithEveryNeededFeature) {
  const CliResult r = runIgacast(
      std::string("VK_DRIVER_FILES=") + kLavapipeIcd + " VK_ICD_FILENAMES=" + kLavapipeIcd,
      "devices");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("* 0: llvmpipe"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("type                            cpu"), std::string::npos) << r.out;
  for (const char* f : kNeededFeatures) {
    const std::size_t at = r.out.find(std::string("    ") + f + " ");
    ASSERT_NE(at, std::string::npos) << f << " not listed:\n" << r.out;
    const std::string line = r.out.substr(at, r.out.find('\n', at) - at);
    EXPECT_TRUE(line.ends_with(" yes")) << line;
  }
  EXPECT_NE(r.out.find("maxStorageBufferRange           128 MiB"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("usable                          yes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("chosen: 0 (llvmpipe"), std::string::npos) << r.out;
}

TEST_F(Gpu, NoDeviceIsOneMessageAndExitCodeTwo) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "igacast_gpu_test";
  std::filesystem::create_directories(dir);
  const std::string empty = (dir / "empty.json").string(), braces = (dir / "braces.json").string();
  std::ofstream(empty).close();
  std::ofstream(braces) << "{}\n";
  for (const std::string& icd : {empty, braces}) {
    const CliResult r =
        runIgacast("VK_DRIVER_FILES=" + icd + " VK_ICD_FILENAMES=" + icd, "devices");
    EXPECT_EQ(r.code, 2) << icd << ":\n" << r.out;
    EXPECT_EQ(r.out, std::string("error: ") + kNoDeviceMessage + "\n") << icd;
  }
}

}  // namespace
}  // namespace igacast::gpu
