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
#include "gpu_test_util.h"
#include "kernel/camera.h"
#include "kernel/evaluate.h"
#include "kernel/face.h"
#include "kernel/invert.h"
#include "kernel/linalg.h"
#include "kernel/options.h"
#include "kernel/ray.h"
#include "render/camera.h"
#include "render/kernel_data.h"
#include "scene.h"

namespace igacast::gpu {
namespace {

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
  EXPECT_TRUE(atLimit.bindable());
  // Past the limit by device address (the fragment pool): made, with an address, but
  // refused as a binding.
  Buffer pool(ctx, limit + 4, "fragment pool", BufferAccess::DeviceAddress);
  EXPECT_NE(pool.address(), 0u);
  EXPECT_FALSE(pool.bindable());
  ComputePipeline pipe(ctx, "selftest_float", 6, 4);
  Buffer small(ctx, 16, "small");
  try {
    pipe.bind({&pool, &small, &small, &small, &small, &small});
    FAIL() << "a buffer past maxStorageBufferRange was bound";
  } catch (const GpuError& e) {
    EXPECT_NE(std::string(e.what()).find("'fragment pool'"), std::string::npos) << e.what();
  }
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

// Cases per C++ contraction path (the unrolled tri-quadratic and tri-cubic ones, the
// generic loop): the test must cover each.
struct EvalPaths {
  std::size_t quadratic = 0, cubic = 0, generic = 0;
};

template <class T>
void runEval(Context& ctx, const char* shader, const EvalScene& es, std::size_t n, uint64_t seed,
             Agreement& agree, EvalPaths& paths) {
  SceneOnGpu<T> sg(ctx, es);
  const std::size_t count = es.model.cells.count();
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
  std::vector<Buffer*> bind;
  for (Buffer& b : sg.buffers) bind.push_back(&b);
  for (Buffer* b : {&bCell, &bUvw, &out}) bind.push_back(b);
  dispatchCases(ctx, shader, bind, static_cast<uint32_t>(n), n, agree.dispatchMs);

  const std::span<const T> gpu = out.as<const T>();
  const T modelSize = static_cast<T>(es.model.size);
  for (std::size_t i = 0; i < n; ++i) {
    const CellView<T> cv = sg.scene().cell(caseCell[i]);
    const Vec3<T> uvw(caseUvw[3 * i], caseUvw[3 * i + 1], caseUvw[3 * i + 2]);
    const int* d = cv.degree;
    if (d[0] == 2 && d[1] == 2 && d[2] == 2)
      ++paths.quadratic;
    else if (d[0] == 3 && d[1] == 3 && d[2] == 3)
      ++paths.cubic;
    else
      ++paths.generic;
    T cpu[kEvalOut];
    evalValues(evaluateCell(cv, uvw), evaluateCellWithAttribute(cv, uvw), cpu);
    const T* g = gpu.data() + kEvalOut * i;
    auto what = [&] {
      char line[256];
      std::snprintf(line, sizeof line, "%s cell %u (degrees %d %d %d) uvw (%.9g, %.9g, %.9g)",
                    es.name.c_str(), caseCell[i], d[0], d[1], d[2], double(uvw.x), double(uvw.y),
                    double(uvw.z));
      return std::string(line);
    };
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
      agree.compare(grp, g[v], cpu[v], scale, what);
    }
  }
  agree.cases += n;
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
  Agreement agree({kGroupName, kGroupName + kGroups});
  EvalPaths paths;
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    SCOPED_TRACE(scenes[k].name);
    runEval<T>(ctx, shader, scenes[k], kPerScene, 20240601 + k, agree, paths);
  }
  ASSERT_GE(agree.cases, 10000u);
  std::printf("%s: %zu tri-quadratic, %zu tri-cubic, %zu other degrees over %zu scenes\n", shader,
              paths.quadratic, paths.cubic, paths.generic, scenes.size());
  agree.report(shader, "(cell, u, v, w)");
  EXPECT_GT(paths.quadratic + paths.cubic, 0u);  // the C++'s unrolled paths are covered
  EXPECT_GT(paths.generic, 0u);                  // and its generic loop
}

TEST_F(Gpu, EvaluateCellFloatMatchesTheCpu) {
  Context ctx(options());
  checkEval<float>(ctx, "eval_test_float");
}

TEST_F(Gpu, EvaluateCellDoubleMatchesTheCpu) {
  Context ctx(options());
  checkEval<double>(ctx, "eval_test_double");
}

// The degree variants (evaluate.glsl IGACAST_DEGREE_VARIANTS, contract.glsl's unrolled
// tri-quadratic and tri-cubic contractions, as the cast pass uses them on GPUs): the
// same cases, bit-identical to the CPU's too.
TEST_F(Gpu, EvaluateCellDegreeVariantsMatchTheCpu) {
  Context ctx(options());
  checkEval<float>(ctx, "eval_test_variants_float");
  checkEval<double>(ctx, "eval_test_variants_double");
}

// ---- the other twins: face.glsl and evaluateFace, invert.glsl (with linalg.glsl and
// glm.glsl), camera.glsl and ray.glsl -------------------------------------------------

template <class T>
T vecMax(const Vec3<T>& v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

// face_test.comp: evaluateFace and the face.h helpers on random (cell, face, s, t).
enum FaceGroup { kFaceX, kFaceCs, kFaceCt, kFaceW, kFaceToCell, kCellToFace, kFaceInts };

template <class T>
void runFace(Context& ctx, const char* shader, const EvalScene& es, std::size_t n, uint64_t seed,
             Agreement& agree) {
  SceneOnGpu<T> sg(ctx, es);
  const std::size_t count = es.model.cells.count();
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, count - 1);
  std::uniform_int_distribution<int> face(0, kFacesPerCell - 1);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<uint32_t> caseCell(n);
  std::vector<int32_t> caseFace(n);
  std::vector<T> caseSt(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    caseCell[i] = static_cast<uint32_t>(pick(rng));
    caseFace[i] = face(rng);
    for (int k = 0; k < 2; ++k) caseSt[2 * i + k] = static_cast<T>(unit(rng));
  }
  constexpr std::size_t kOut = 15, kInts = 7;
  Buffer bCell = Buffer::of<uint32_t>(ctx, caseCell, "caseCell");
  Buffer bFace = Buffer::of<int32_t>(ctx, caseFace, "caseFace");
  Buffer bSt = Buffer::of<T>(ctx, caseSt, "caseSt");
  Buffer out(ctx, kOut * n * sizeof(T), "out"), outInts(ctx, kInts * n * sizeof(int32_t), "ints");
  std::vector<Buffer*> bind;
  for (Buffer& b : sg.buffers) bind.push_back(&b);
  for (Buffer* b : {&bCell, &bFace, &bSt, &out, &outInts}) bind.push_back(b);
  dispatchCases(ctx, shader, bind, static_cast<uint32_t>(n), n, agree.dispatchMs);

  const std::span<const T> gpu = out.as<const T>();
  const std::span<const int32_t> gpuInts = outInts.as<const int32_t>();
  const T modelSize = static_cast<T>(es.model.size);
  for (std::size_t i = 0; i < n; ++i) {
    const CellView<T> cv = sg.scene().cell(caseCell[i]);
    const int f = caseFace[i];
    const Vec2<T> st(caseSt[2 * i], caseSt[2 * i + 1]);
    const FacePoint<T> p = evaluateFace(cv, f, st);
    const Vec3<T> uvw = faceToCell(f, st);
    const Vec2<T> back = cellToFace(f, uvw);
    const T* g = gpu.data() + kOut * i;
    const int32_t* gi = gpuInts.data() + kInts * i;
    auto what = [&] {
      char line[256];
      std::snprintf(line, sizeof line, "%s cell %u (degrees %d %d %d) face %d st (%.9g, %.9g)",
                    es.name.c_str(), caseCell[i], cv.degree[0], cv.degree[1], cv.degree[2], f,
                    double(st.x), double(st.y));
      return std::string(line);
    };
    for (int r = 0; r < 3; ++r) {
      agree.compare(kFaceX, g[r], p.x[r], std::max(std::abs(p.x[r]), modelSize), what);
      agree.compare(kFaceCs, g[3 + r], p.Cs[r], vecMax(p.Cs), what);
      agree.compare(kFaceCt, g[6 + r], p.Ct[r], vecMax(p.Ct), what);
      agree.compare(kFaceToCell, g[10 + r], uvw[r], std::abs(uvw[r]), what);
    }
    agree.compare(kFaceW, g[9], p.w, std::abs(p.w), what);
    for (int r = 0; r < 2; ++r)
      agree.compare(kCellToFace, g[13 + r], back[r], std::abs(back[r]), what);
    int ijk[3];
    faceControlPoint(cv.degree, f, 1, cv.degree[faceAxisT(f)], ijk);
    const int ints[kInts] = {faceDirection(f), faceSide(f), faceAxisS(f), faceAxisT(f),
                             ijk[0],           ijk[1],      ijk[2]};
    for (std::size_t k = 0; k < kInts; ++k) agree.compareInt(kFaceInts, gi[k], ints[k], what);
  }
  agree.cases += n;
}

// At least 10,000 random (cell, face, s, t) over every scene: evaluateFace's x, Cs, Ct,
// w, and faceToCell, cellToFace, faceDirection, faceSide, faceAxisS/T and
// faceControlPoint. Yardsticks as checkEval's: x in ulp of max(|x|, model size), a
// tangent's components in ulp of its largest component, w and the face.h values in
// their own ulp (those are copies: they must be equal), integers equal.
template <class T>
void checkFace(Context& ctx, const char* shader) {
  const std::vector<EvalScene>& scenes = evalScenes();
  ASSERT_GE(scenes.size(), 8u);
  Agreement agree({"evaluateFace x", "evaluateFace Cs", "evaluateFace Ct", "evaluateFace w",
                   "faceToCell", "cellToFace", "face indices (ints)"});
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    SCOPED_TRACE(scenes[k].name);
    runFace<T>(ctx, shader, scenes[k], 1500, 20240701 + k, agree);
  }
  ASSERT_GE(agree.cases, 10000u);
  agree.report(shader, "(cell, face, s, t)");
}

TEST_F(Gpu, EvaluateFaceFloatMatchesTheCpu) {
  Context ctx(options());
  checkFace<float>(ctx, "face_test_float");
}

TEST_F(Gpu, EvaluateFaceDoubleMatchesTheCpu) {
  Context ctx(options());
  checkFace<double>(ctx, "face_test_double");
}

TEST_F(Gpu, EvaluateFaceDegreeVariantsMatchTheCpu) {
  Context ctx(options());
  checkFace<float>(ctx, "face_test_variants_float");
  checkFace<double>(ctx, "face_test_variants_double");
}

// linalg_test.comp: solve3 on general, rank-deficient, near-singular and zero matrices,
// and the glm functions the twins write out (glm.glsl) on the same inputs.
enum LinalgGroup {
  kSolveX,
  kSolveOk,
  kGlmDet,
  kGlmInverse,
  kGlmJtJ,
  kGlmNormalize,
  kGlmCross,
  kGlmLength,
  kGlmDot,
  kGlmMulVec
};

// At least 10,000 random 3x3 systems J x = b, entries scaled by 10^[-3, 3]: half of
// them general, a fifth with the third column a combination of the others (rounded in
// the test's precision: the damped fall-back), some near-singular (a relative
// perturbation of 1e-13 in double, 1e-6 in float), some with a zero column, some zero
// (solve3 fails). Compared: solve3's result (equal) and x, and determinant, inverse,
// transpose(J) J, normalize, cross, length, dot and J b. Yardsticks: x and every
// vector or matrix column in ulp of its largest component, the determinant in ulp of
// the product of the column lengths (its size when J is well conditioned), length and
// dot in their own ulp.
template <class T>
void checkSolve3(Context& ctx, const char* shader) {
  constexpr std::size_t n = 12000;
  std::mt19937_64 rng(20241001);
  std::uniform_real_distribution<double> unit(-1, 1), expo(-3, 3), kind(0, 1);
  std::vector<T> caseIn(12 * n);
  std::vector<Mat3<T>> Js(n);
  std::vector<Vec3<T>> bs(n);
  const double tiny = sizeof(T) == 4 ? 1e-6 : 1e-13;
  for (std::size_t i = 0; i < n; ++i) {
    const double scale = std::pow(10.0, expo(rng));
    Mat3<T> J;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) J[c][r] = static_cast<T>(scale * unit(rng));
    const double k = kind(rng);
    if (k >= 0.5 && k < 0.7) {
      J[2] = T(unit(rng)) * J[0] + T(unit(rng)) * J[1];
    } else if (k >= 0.7 && k < 0.85) {
      for (int r = 0; r < 3; ++r)
        J[2][r] = static_cast<T>(double(J[0][r]) * (1 + tiny * unit(rng)));
    } else if (k >= 0.85 && k < 0.95) {
      J[int(kind(rng) * 3) % 3] = Vec3<T>(T(0));
    } else if (k >= 0.95) {
      J = Mat3<T>(T(0));
    }
    Vec3<T> b;
    for (int r = 0; r < 3; ++r) b[r] = static_cast<T>(scale * unit(rng));
    Js[i] = J;
    bs[i] = b;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) caseIn[12 * i + 3 * c + r] = J[c][r];
    for (int r = 0; r < 3; ++r) caseIn[12 * i + 9 + r] = b[r];
  }
  constexpr std::size_t kOut = 33;
  Buffer bIn = Buffer::of<T>(ctx, caseIn, "caseIn");
  Buffer out(ctx, kOut * n * sizeof(T), "out"), outInts(ctx, n * sizeof(int32_t), "ints");
  Agreement agree({"solve3 x", "solve3 result", "determinant", "inverse", "transpose(J) J",
                   "normalize", "cross", "length", "dot", "J b"});
  dispatchCases(ctx, shader, {&bIn, &out, &outInts}, static_cast<uint32_t>(n), n, agree.dispatchMs);
  const std::span<const T> gpu = out.as<const T>();
  const std::span<const int32_t> gpuInts = outInts.as<const int32_t>();
  std::size_t direct = 0, damped = 0, failed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Mat3<T>& J = Js[i];
    const Vec3<T>& b = bs[i];
    auto what = [&] {
      char line[96];
      std::snprintf(line, sizeof line, "case %zu (J[0][0] %.9g)", i, double(J[0][0]));
      return std::string(line);
    };
    const T* g = gpu.data() + kOut * i;
    Vec3<T> x = b;
    const bool ok = solve3(J, b, x);
    const T det = glm::determinant(J);
    const T colProduct = glm::length(J[0]) * glm::length(J[1]) * glm::length(J[2]);
    if (!ok)
      ++failed;
    else if (std::abs(det) > T(1e-12) * colProduct && colProduct > T(0))
      ++direct;
    else
      ++damped;
    agree.compareInt(kSolveOk, gpuInts[i], ok ? 1 : 0, what);
    auto vec = [&](std::size_t group, const T* gv, const Vec3<T>& c) {
      for (int r = 0; r < 3; ++r) agree.compare(group, gv[r], c[r], vecMax(c), what);
    };
    auto mat = [&](std::size_t group, const T* gm, const Mat3<T>& c) {
      for (int col = 0; col < 3; ++col) vec(group, gm + 3 * col, c[col]);
    };
    vec(kSolveX, g, x);
    agree.compare(kGlmDet, g[3], det, std::max(std::abs(det), colProduct), what);
    mat(kGlmInverse, g + 4, det != T(0) ? glm::inverse(J) : Mat3<T>(T(0)));
    mat(kGlmJtJ, g + 13, glm::transpose(J) * J);
    vec(kGlmNormalize, g + 22, glm::normalize(J[0]));
    vec(kGlmCross, g + 25, glm::cross(J[0], J[1]));
    const T len = glm::length(J[2]), dot = glm::dot(J[0], b);
    agree.compare(kGlmLength, g[28], len, len, what);
    agree.compare(kGlmDot, g[29], dot, std::abs(dot), what);
    vec(kGlmMulVec, g + 30, J * b);
  }
  agree.cases = n;
  agree.report(shader, "(J, b)");
  std::printf("  solve3 (CPU): %zu direct, %zu damped least squares, %zu failed\n", direct, damped,
              failed);
  EXPECT_GT(direct, 0u);  // every path is covered
  EXPECT_GT(damped, 0u);
  EXPECT_GT(failed, 0u);
}

TEST_F(Gpu, Solve3FloatMatchesTheCpu) {
  Context ctx(options());
  checkSolve3<float>(ctx, "linalg_test_float");
}

TEST_F(Gpu, Solve3DoubleMatchesTheCpu) {
  Context ctx(options());
  checkSolve3<double>(ctx, "linalg_test_double");
}

// invert_test.comp: invertPoint and invertPointWithAttribute from a perturbed guess.
enum InvertGroup {
  kInvU,
  kInvResidual,
  kInvX,
  kInvJ,
  kInvW,
  kInvA,
  kInvDa,
  kInvStatus,
  kInvIterations,
  kInvCounters,
  kInvInside,
  kInvGroups
};

struct InvertPush {
  uint32_t count;
  int32_t maxIterations;
};

template <class T>
void runInvert(Context& ctx, const char* shader, const EvalScene& es, std::size_t n, uint64_t seed,
               Agreement& agree, std::size_t statusCount[2][4]) {
  SceneOnGpu<T> sg(ctx, es);
  const KernelScene<T>& ks = sg.scene();
  const std::size_t count = es.model.cells.count();
  const int maxIterations = KernelOptions<T>{}.maxNewton;
  const T epsPx = KernelOptions<T>{}.epsPx;
  // The kernel's tolerance at the point's depth from the scene's first camera, as the
  // walk computes it (newtonTolerance of the pixel's ray).
  const CameraFrame<double> k = cameraFrame(es.views.at(0));
  const double tNear = nearPlaneDepth(k, es.model.size, 0.5 * (es.model.lo + es.model.hi));
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, count - 1);
  std::uniform_real_distribution<double> unit(0, 1), perturb(-0.25, 0.25);
  std::vector<uint32_t> caseCell(n);
  std::vector<T> caseIn(7 * n);
  for (std::size_t i = 0; i < n; ++i) {
    caseCell[i] = static_cast<uint32_t>(pick(rng));
    Vec3<T> u0, guess;
    for (int c = 0; c < 3; ++c) {
      u0[c] = static_cast<T>(unit(rng));
      guess[c] = static_cast<T>(double(u0[c]) + perturb(rng));
    }
    const Vec3<T> p = evaluateCell(ks.cell(caseCell[i]), u0).x;
    const glm::dvec3 toP = glm::dvec3(p) - k.eye;
    const Ray<T> ray =
        makeRay<T>(Vec3<T>(k.eye), Vec3<T>(glm::normalize(toP)), T(pixelPerT(k)), T(tNear));
    // The last fifth with eps = 0: Newton runs to the cap (or to a residual of exactly
    // 0), step halving included. Together, so that they share workgroups: a workgroup
    // takes as long as its slowest invocation.
    const T eps = i >= n - n / 5 ? T(0) : newtonTolerance(ray, T(glm::length(toP)), epsPx);
    for (int c = 0; c < 3; ++c) {
      caseIn[7 * i + c] = p[c];
      caseIn[7 * i + 3 + c] = guess[c];
    }
    caseIn[7 * i + 6] = eps;
  }
  constexpr std::size_t kOut = 42, kInts = 10;
  Buffer bCell = Buffer::of<uint32_t>(ctx, caseCell, "caseCell");
  Buffer bIn = Buffer::of<T>(ctx, caseIn, "caseIn");
  Buffer out(ctx, kOut * n * sizeof(T), "out"), outInts(ctx, kInts * n * sizeof(int32_t), "ints");
  std::vector<Buffer*> bind;
  for (Buffer& b : sg.buffers) bind.push_back(&b);
  for (Buffer* b : {&bCell, &bIn, &out, &outInts}) bind.push_back(b);
  dispatchCases(ctx, shader, bind, InvertPush{static_cast<uint32_t>(n), maxIterations}, n,
                agree.dispatchMs);

  const std::span<const T> gpu = out.as<const T>();
  const std::span<const int32_t> gpuInts = outInts.as<const int32_t>();
  const T modelSize = static_cast<T>(es.model.size);
  for (std::size_t i = 0; i < n; ++i) {
    const T* in = caseIn.data() + 7 * i;
    const Vec3<T> p(in[0], in[1], in[2]), guess(in[3], in[4], in[5]);
    const T eps = in[6];
    for (int withAttr = 0; withAttr < 2; ++withAttr) {
      CellView<T> cv = ks.cell(caseCell[i]);
      RayCounters counters;
      InvertResult<T> r;
      if (withAttr) {
        r = invertPointWithAttribute(cv, p, guess, eps, maxIterations, counters);
      } else {
        cv.attr = nullptr;  // as sceneCell(c, false)
        r = invertPoint(cv, p, guess, eps, maxIterations, counters);
      }
      ++statusCount[withAttr][int(r.status)];
      const T* g = gpu.data() + kOut * i + 21 * withAttr;
      const int32_t* gi = gpuInts.data() + kInts * i + 5 * withAttr;
      auto what = [&] {
        char line[320];
        std::snprintf(line, sizeof line,
                      "%s cell %u (degrees %d %d %d) %s guess (%.9g, %.9g, %.9g) eps %.3g",
                      es.name.c_str(), caseCell[i], cv.degree[0], cv.degree[1], cv.degree[2],
                      withAttr ? "invertPointWithAttribute" : "invertPoint", double(guess.x),
                      double(guess.y), double(guess.z), double(eps));
        return std::string(line);
      };
      const CellSample<T>& q = r.point;
      for (int c = 0; c < 3; ++c) {
        agree.compare(kInvU, g[c], r.u[c], std::max(std::abs(r.u[c]), T(1)), what);
        agree.compare(kInvX, g[4 + c], q.x[c], std::max(std::abs(q.x[c]), modelSize), what);
        for (int row = 0; row < 3; ++row)
          agree.compare(kInvJ, g[7 + 3 * c + row], q.J[c][row], vecMax(q.J[c]), what);
        agree.compare(kInvDa, g[18 + c], q.da[c], vecMax(q.da), what);
      }
      agree.compare(kInvResidual, g[3], r.residual, std::max(r.residual, modelSize), what);
      agree.compare(kInvW, g[16], q.w, std::abs(q.w), what);
      agree.compare(kInvA, g[17], q.a, std::abs(q.a), what);
      agree.compareInt(kInvStatus, gi[0], int(r.status), what);
      agree.compareInt(kInvIterations, gi[1], r.iterations, what);
      agree.compareInt(kInvCounters, gi[2], int(counters.pointEvaluations), what);
      agree.compareInt(kInvCounters, gi[3], int(counters.newtonIterations), what);
      agree.compareInt(kInvInside, gi[4], insideUnitCube(r.u, T(1e-6)) ? 1 : 0, what);
    }
  }
  agree.cases += n;
}

// At least 10,000 random inversions over every scene: a random parameter point's world
// position (evaluateCell on the CPU, in the test's precision) inverted from a guess
// perturbed by up to 0.25 per parameter, with the kernel's iteration cap (maxNewton) and
// its tolerance at the point's depth (newtonTolerance of the pixel ray from the scene's
// first camera, epsPx), a fifth of the cases with eps = 0 so that Newton runs to the cap;
// each case by invertPoint and by invertPointWithAttribute. Compared: status,
// iterations, the counters, insideUnitCube (all equal), u in ulp of max(|u|, 1) (the
// cell's parameter range), the residual and x in ulp of max(|value|, model size), J
// columns and da in ulp of their largest component, w and a in their own ulp.
template <class T>
void checkInvert(Context& ctx, const char* shader) {
  const std::vector<EvalScene>& scenes = evalScenes();
  ASSERT_GE(scenes.size(), 8u);
  Agreement agree({"u", "residual", "point.x", "point.J", "point.w", "point.a", "point.da",
                   "status", "iterations", "counters", "insideUnitCube"});
  std::size_t statusCount[2][4] = {};
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    SCOPED_TRACE(scenes[k].name);
    runInvert<T>(ctx, shader, scenes[k], 1500, 20240801 + k, agree, statusCount);
  }
  ASSERT_GE(agree.cases, 10000u);
  agree.report(shader, "(cell, point, guess) x 2 inversions");
  for (int a = 0; a < 2; ++a)
    std::printf("  %s (CPU): %zu converged, %zu not converged, %zu singular, %zu folded\n",
                a ? "invertPointWithAttribute" : "invertPoint", statusCount[a][0],
                statusCount[a][1], statusCount[a][2], statusCount[a][3]);
  EXPECT_GT(statusCount[0][0], 0u);  // both outcomes are covered
  EXPECT_GT(statusCount[0][1], 0u);
}

TEST_F(Gpu, InvertPointFloatMatchesTheCpu) {
  Context ctx(options());
  checkInvert<float>(ctx, "invert_test_float");
}

TEST_F(Gpu, InvertPointDoubleMatchesTheCpu) {
  Context ctx(options());
  checkInvert<double>(ctx, "invert_test_double");
}

// camera_test.comp: the camera's rays for random pixels, and the ray built from them.
enum CameraGroup {
  kCamDir,
  kCamPpt,
  kCamFootprint,
  kCamNear,
  kRayO,
  kRayD,
  kRayN1,
  kRayN2,
  kRayPpt,
  kRayNear,
  kRayFootprint,
  kRayTolerance,
  kRayPoint
};

template <class T>
void checkCamera(Context& ctx, const char* shader) {
  const std::vector<EvalScene>& scenes = evalScenes();
  ASSERT_GE(scenes.size(), 8u);
  // Every view of every scene at the scene's image size and at a random other size
  // (aspect != 1, odd sizes), with the scene's model size and centre.
  struct Cam {
    CameraFrame<double> k;
    double size;
    glm::dvec3 centre;
    std::size_t scene;
  };
  std::vector<Cam> cams;
  std::mt19937_64 rng(20240901);
  std::uniform_int_distribution<int> side(1, 4000);
  for (std::size_t s = 0; s < scenes.size(); ++s)
    for (Camera c : scenes[s].views) {
      const glm::dvec3 centre = 0.5 * (scenes[s].model.lo + scenes[s].model.hi);
      cams.push_back({cameraFrame(c), scenes[s].model.size, centre, s});
      c.width = side(rng), c.height = side(rng);
      cams.push_back({cameraFrame(c), scenes[s].model.size, centre, s});
    }
  std::vector<double> camData;
  for (const Cam& c : cams) {
    for (const glm::dvec3& v : {c.k.eye, c.k.f, c.k.r, c.k.u})
      for (int r = 0; r < 3; ++r) camData.push_back(v[r]);
    for (double v : {c.k.tanHalf, c.k.aspect, double(c.k.width), double(c.k.height), c.size})
      camData.push_back(v);
    for (int r = 0; r < 3; ++r) camData.push_back(c.centre[r]);
  }
  ASSERT_EQ(camData.size(), 20 * cams.size());
  // 1,500 pixels per scene over its cameras; depths from 0 to twice the far side of the
  // model, one in ten below 2 tNear (footprint's clamp), tolerances epsPx in [1e-4, 1e-2].
  const std::size_t n = 1500 * scenes.size();
  std::uniform_int_distribution<std::size_t> pick(0, cams.size() - 1);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<int32_t> casePixel(3 * n);
  std::vector<double> caseTd(n);
  std::vector<T> caseTs(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c = pick(rng);
    const CameraFrame<double>& k = cams[c].k;
    casePixel[3 * i] = static_cast<int32_t>(c);
    casePixel[3 * i + 1] = std::min(k.height - 1, int(unit(rng) * k.height));
    casePixel[3 * i + 2] = std::min(k.width - 1, int(unit(rng) * k.width));
    const double far = glm::length(k.eye - cams[c].centre) + cams[c].size;
    const double tNear = nearPlaneDepth(k, cams[c].size, cams[c].centre);
    caseTd[i] = i % 10 == 9 ? 2 * tNear * unit(rng) : 2 * far * unit(rng);
    caseTs[2 * i] = static_cast<T>(caseTd[i]);
    caseTs[2 * i + 1] = static_cast<T>(std::pow(10.0, -4 + 2 * unit(rng)));
  }
  constexpr std::size_t kOutD = 6, kOut = 19;
  Buffer bCam = Buffer::of<double>(ctx, camData, "cameras");
  Buffer bPixel = Buffer::of<int32_t>(ctx, casePixel, "casePixel");
  Buffer bTd = Buffer::of<double>(ctx, caseTd, "caseTd");
  Buffer bTs = Buffer::of<T>(ctx, caseTs, "caseTs");
  Buffer outD(ctx, kOutD * n * sizeof(double), "outDouble"), out(ctx, kOut * n * sizeof(T), "out");
  Agreement agree({"rayDirection (double)", "pixelPerT (double)", "pixelFootprint (double)",
                   "nearPlaneDepth (double)", "makeRay o", "makeRay d", "makeRay n1", "makeRay n2",
                   "makeRay pixelPerT", "makeRay tNear", "footprint", "newtonTolerance",
                   "rayPoint"});
  dispatchCases(ctx, shader, {&bCam, &bPixel, &bTd, &bTs, &outD, &out}, static_cast<uint32_t>(n), n,
                agree.dispatchMs);

  const std::span<const double> gpuD = outD.as<const double>();
  const std::span<const T> gpu = out.as<const T>();
  for (std::size_t i = 0; i < n; ++i) {
    const Cam& cam = cams[casePixel[3 * i]];
    const CameraFrame<double>& k = cam.k;
    const int row = casePixel[3 * i + 1], col = casePixel[3 * i + 2];
    auto what = [&] {
      char line[256];
      std::snprintf(line, sizeof line, "%s camera %d (%dx%d) pixel (%d, %d) t %.9g",
                    scenes[cam.scene].name.c_str(), casePixel[3 * i], k.width, k.height, row, col,
                    caseTd[i]);
      return std::string(line);
    };
    // The CPU side as the renderer does it (render/caster.h, renderer.cpp).
    const glm::dvec3 d = rayDirection(k, row, col);
    const double ppt = pixelPerT(k);
    const double tNear = nearPlaneDepth(k, cam.size, cam.centre);
    const double* gd = gpuD.data() + kOutD * i;
    for (int r = 0; r < 3; ++r) agree.compare(kCamDir, gd[r], d[r], vecMax(d), what);
    agree.compare(kCamPpt, gd[3], ppt, ppt, what);
    const double fp = pixelFootprint(k, caseTd[i]);
    agree.compare(kCamFootprint, gd[4], fp, std::abs(fp), what);
    agree.compare(kCamNear, gd[5], tNear, tNear, what);

    const Ray<T> ray = makeRay<T>(Vec3<T>(k.eye), Vec3<T>(d), T(ppt), T(tNear));
    const T t = caseTs[2 * i], epsPx = caseTs[2 * i + 1];
    const T* g = gpu.data() + kOut * i;
    const Vec3<T> x = rayPoint(ray, t);
    const T size = static_cast<T>(cam.size);
    for (int r = 0; r < 3; ++r) {
      agree.compare(kRayO, g[r], ray.o[r], std::abs(ray.o[r]), what);
      agree.compare(kRayD, g[3 + r], ray.d[r], std::abs(ray.d[r]), what);
      agree.compare(kRayN1, g[6 + r], ray.n1[r], vecMax(ray.n1), what);
      agree.compare(kRayN2, g[9 + r], ray.n2[r], vecMax(ray.n2), what);
      agree.compare(kRayPoint, g[16 + r], x[r], std::max(std::abs(x[r]), size), what);
    }
    agree.compare(kRayPpt, g[12], ray.pixelPerT, ray.pixelPerT, what);
    agree.compare(kRayNear, g[13], ray.tNear, ray.tNear, what);
    const T fpr = footprint(ray, t), tol = newtonTolerance(ray, t, epsPx);
    agree.compare(kRayFootprint, g[14], fpr, fpr, what);
    agree.compare(kRayTolerance, g[15], tol, tol, what);
  }
  agree.cases = n;
  ASSERT_GE(agree.cases, 10000u);
  agree.report(shader, "(camera, pixel, t)");
}

// At least 10,000 random pixels of every scene's cameras (at the scene's size and at a
// random one): rayDirection, pixelPerT, pixelFootprint and nearPlaneDepth in double (the
// renderer's CameraFrame<double>; the float module computes them in double too), and
// makeRay from them converted to the test's precision as render/caster.h does, with
// footprint, newtonTolerance and rayPoint. Yardsticks: a unit vector's components (the
// direction, n1, n2) in ulp of its largest component, rayPoint in ulp of max(|x|, model
// size), the copies (o, d, pixelPerT, tNear) and the scalars in their own ulp.
TEST_F(Gpu, CameraRaysFloatMatchTheCpu) {
  Context ctx(options());
  checkCamera<float>(ctx, "camera_test_float");
}

TEST_F(Gpu, CameraRaysDoubleMatchTheCpu) {
  Context ctx(options());
  checkCamera<double>(ctx, "camera_test_double");
}

TEST(GpuShaders, EveryModuleIsEmbeddedAndFoundByName) {
  ASSERT_GE(embeddedShaders().size(), 2u);
  for (const char* name :
       {"selftest_float", "selftest_double", "eval_test_float", "eval_test_double",
        "face_test_float", "face_test_double", "invert_test_float", "invert_test_double",
        "camera_test_float", "camera_test_double", "linalg_test_float", "linalg_test_double",
        "eval_test_variants_float", "face_test_variants_double", "cast_float", "cast_double",
        "cast_variants_float", "cast_variants_double"}) {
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
  const std::string empty = test::tempPath("empty_icd.json"),
                    braces = test::tempPath("braces_icd.json");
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
