// The GPU twins of the kernel's ray-face intersection (face_hits.glsl), isosurface search
// (iso.glsl), shading (shade.glsl), the cubic check (hermite.glsl) and solve2
// (linalg.glsl) against the C++ kernel (kernel/face_hits.h, iso.h, shade.h, hermite.h,
// linalg.h with NoTrace), value for value, in float and in double, on lavapipe. One
// case per invocation; the counts of bit-identical values are printed per group, and a
// test fails past 4 ulp of each value's stated yardstick, or on any integer that
// differs. This file is compiled with -ffp-contract=off (tests/CMakeLists.txt).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu/buffer.h"
#include "gpu/compute.h"
#include "gpu/context.h"
#include "gpu/kernel_options.h"
#include "gpu_test_util.h"
#include "kernel/camera.h"
#include "kernel/evaluate.h"
#include "kernel/face_hits.h"
#include "kernel/hermite.h"
#include "kernel/iso.h"
#include "kernel/linalg.h"
#include "kernel/options.h"
#include "kernel/ray.h"
#include "kernel/shade.h"
#include "kernel/trace.h"
#include "render/camera.h"
#include "render/kernel_data.h"

namespace igacast::gpu {
namespace {

struct CountPush {
  uint32_t count;
};

// face_hits_test.comp and iso_test.comp: `count` cases from case `first`.
struct CasePush {
  uint32_t count;
  uint32_t first;
};

// A trace (trace.h / trace.glsl), event by event: the CPU's through this recorder, the
// GPU's from the test shader's IGACAST_TRACE variant.
struct TraceEventRecord {
  int e, i, j;
  double v[5];  // a, b, v.x, v.y, v.z (exact for float too)
  bool operator==(const TraceEventRecord& o) const {
    if (e != o.e || i != o.i || j != o.j) return false;
    for (int k = 0; k < 5; ++k)
      if (!sameBits(v[k], o.v[k])) return false;
    return true;
  }
};

struct TraceRecorder {
  static constexpr bool enabled = true;
  template <class T, class V>
  void operator()(TraceEvent e, T a, T b, int i, int j, const V& v) {
    events.push_back({int(e), i, j, {double(a), double(b), double(v.x), double(v.y), double(v.z)}});
  }
  std::vector<TraceEventRecord> events;
};

inline std::size_t differingValues(const Agreement& a) {
  std::size_t d = 0;
  for (std::size_t g = 0; g < a.values.size(); ++g) d += a.values[g] - a.identical[g];
  return d;
}

// Cases per scene: `n`, or IGACAST_TWIN_CASES if set (to look into a failure faster).
inline std::size_t casesPerScene(std::size_t n) {
  const char* v = std::getenv("IGACAST_TWIN_CASES");
  return v != nullptr ? std::strtoul(v, nullptr, 10) : n;
}

constexpr uint32_t kTraceCapacity = 1 << 14;

// Runs case `index` through `shader` (a *_trace_* variant, bindings as `bind` plus the
// two trace buffers) and returns its events.
template <class T>
std::vector<TraceEventRecord> gpuTrace(Context& ctx, ComputePipeline& shader,
                                       std::vector<Buffer*> bind, uint32_t index, double& ms) {
  Buffer ints(ctx, (3 + 3 * kTraceCapacity) * sizeof(int32_t), "traceInts");
  Buffer values(ctx, 5 * kTraceCapacity * sizeof(T), "traceValues");
  const std::span<uint32_t> header = ints.as<uint32_t>();
  header[0] = 0;
  header[1] = kTraceCapacity;
  header[2] = 0;
  bind.push_back(&ints);
  bind.push_back(&values);
  dispatchCasesOn(ctx, shader, bind, CasePush{1, index}, 1, ms);
  const std::span<const int32_t> ti = ints.as<const int32_t>();
  const std::span<const T> tv = values.as<const T>();
  EXPECT_EQ(ti[2], 0) << "trace events dropped";
  std::vector<TraceEventRecord> out;
  for (int k = 0; k < ti[0]; ++k) {
    TraceEventRecord r{ti[3 + 3 * k], ti[4 + 3 * k], ti[5 + 3 * k], {}};
    for (int q = 0; q < 5; ++q) r.v[q] = double(tv[5 * k + q]);
    out.push_back(r);
  }
  return out;
}

// Compares two traces; prints the first differing event (the step where the twin
// departs from the C++) and returns whether they are equal.
inline bool sameTrace(const std::vector<TraceEventRecord>& gpu,
                      const std::vector<TraceEventRecord>& cpu, const std::string& what) {
  const std::size_t n = std::min(gpu.size(), cpu.size());
  for (std::size_t k = 0; k <= n; ++k) {
    if (k == n && gpu.size() == cpu.size()) return true;
    if (k < n && gpu[k] == cpu[k]) continue;
    std::printf("  trace of %s: %zu GPU events, %zu CPU events; first difference at event %zu\n",
                what.c_str(), gpu.size(), cpu.size(), k);
    for (std::size_t q = k > 2 ? k - 2 : 0; q < std::min(k + 2, std::max(gpu.size(), cpu.size()));
         ++q)
      for (int side = 0; side < 2; ++side) {
        const std::vector<TraceEventRecord>& t = side == 0 ? gpu : cpu;
        if (q >= t.size()) continue;
        std::printf("    %zu %s event %d i %d j %d: %.17g %.17g (%.17g, %.17g, %.17g)\n", q,
                    side == 0 ? "gpu" : "cpu", t[q].e, t[q].i, t[q].j, t[q].v[0], t[q].v[1],
                    t[q].v[2], t[q].v[3], t[q].v[4]);
      }
    return false;
  }
  return true;
}

template <class T>
T largest(const Vec3<T>& v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

template <class T>
Buffer optionsBuffer(Context& ctx, const KernelOptions<T>& opt) {
  const PackedKernelOptions<T> p = packKernelOptions(opt);
  return Buffer::of<uint8_t>(
      ctx, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(&p), sizeof p), "options");
}

// The ray fields as the test shaders read them: o, d, n1, n2, pixelPerT, tNear.
template <class T>
void pushRay(std::vector<T>& v, const Ray<T>& r) {
  for (const Vec3<T>& x : {r.o, r.d, r.n1, r.n2})
    for (int k = 0; k < 3; ++k) v.push_back(x[k]);
  v.push_back(r.pixelPerT);
  v.push_back(r.tNear);
}

constexpr const char* kCounterNames[8] = {"intervals", "pointEvaluations", "newtonIterations",
                                          "samples",   "faceRoots",        "bisectionSteps",
                                          "isoHits",   "anomalies"};

void counterFields(const RayCounters& c, int out[8]) {
  const uint32_t v[8] = {c.intervals, c.pointEvaluations, c.newtonIterations, c.samples,
                         c.faceRoots, c.bisectionSteps,   c.isoHits,          c.anomalies};
  for (int k = 0; k < 8; ++k) out[k] = static_cast<int>(v[k]);
}

// A ray through world point p: three in four from one of the scene's cameras (its eye,
// its pixel footprint, its near plane), the rest from a random point 0.5 to 3 model
// sizes away in a random direction, with the camera's footprint.
template <class T>
Ray<T> rayThrough(const EvalScene& es, const glm::dvec3& p, std::mt19937_64& rng) {
  std::uniform_int_distribution<std::size_t> view(0, es.views.size() - 1);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  const CameraFrame<double> k = cameraFrame(es.views[view(rng)]);
  const glm::dvec3 centre = 0.5 * (es.model.lo + es.model.hi);
  const double tNear = nearPlaneDepth(k, es.model.size, centre);
  glm::dvec3 eye = k.eye;
  if (unit(rng) < 0.25) {
    glm::dvec3 dir;
    do dir = glm::dvec3(sym(rng), sym(rng), sym(rng));
    while (glm::length(dir) < 0.1 || glm::length(dir) > 1);
    eye = p + glm::normalize(dir) * (es.model.size * (0.5 + 2.5 * unit(rng)));
  }
  return makeRay<T>(Vec3<T>(eye), Vec3<T>(glm::normalize(p - eye)), T(pixelPerT(k)), T(tNear));
}

// ---------------------------------------------------------------------------------------
// face_hits_test.comp: findFaceHits by rootiso and by heuristic, and rayFaceBounds.

enum FaceHitsGroup {
  kFhCount,
  kFhT,
  kFhSt,
  kFhTangents,
  kFhCounters,
  kFhBounds,
  kFhTrace,
  kFhGroups
};

constexpr int kFhIn = 20, kFhPerMethod = 6 * kMaxFaceHits, kFhOut = 2 * kFhPerMethod + 2,
              kFhInts = 19;

struct FaceHitsStats {
  std::size_t hits[2] = {}, withHit[2] = {}, flat = 0, padded = 0, bounds = 0;
  std::size_t evaluations[2] = {}, mostEvaluations[2] = {};
  std::size_t limited = 0, stillLimited = 0;  // lavapipe's loop limiter: cases, and alone
};

template <class T>
void runFaceHits(Context& ctx, ComputePipeline& shader, ComputePipeline& traceShader,
                 const EvalScene& es, std::size_t n, uint64_t seed, Agreement& agree,
                 FaceHitsStats& stats) {
  SceneOnGpu<T> sg(ctx, es);
  const KernelScene<T>& ks = sg.scene();
  const std::size_t count = es.model.cells.count();
  KernelOptions<T> opt;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, count - 1);
  std::uniform_int_distribution<int> face(0, kFacesPerCell - 1);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  std::vector<int32_t> caseInt;
  std::vector<T> caseIn;
  std::vector<Ray<T>> rays;
  for (std::size_t i = 0; i < n; ++i) {
    const uint32_t c = static_cast<uint32_t>(pick(rng));
    const int f = face(rng);
    const CellView<T> cv = ks.cell(c);
    // A point on the face, a little beyond its edges now and then.
    const Vec2<T> st0(T(-0.05 + 1.1 * unit(rng)), T(-0.05 + 1.1 * unit(rng)));
    const Vec3<T> p = evaluateFace(cv, f, st0).x;
    const Ray<T> ray = rayThrough<T>(es, glm::dvec3(p), rng);
    const T tp = glm::dot(ray.d, p - ray.o);
    const T size = ks.cellSize[c];
    T tIn, tOut;
    const double mode = unit(rng);
    if (mode < 0.6) {  // the face's own box, as a tight proxy gives
      rayFaceBounds(cv, f, ray, T(0), tIn, tOut);
      ++stats.bounds;
    } else if (mode < 0.85) {  // a padded box around the point
      tIn = tp - size * T(0.05 + unit(rng));
      tOut = tp + size * T(0.05 + unit(rng));
      ++stats.padded;
    } else {  // a flat hull seen from above: the flat-hull shortcut
      tIn = tp - T(0.3 * unit(rng)) * footprint(ray, tp);
      tOut = tp + T(0.3 * unit(rng)) * footprint(ray, tp);
      ++stats.flat;
    }
    // The front ends hand float depths and face parameters to the kernel.
    tIn = T(float(tIn));
    tOut = T(float(tOut));
    caseInt.push_back(static_cast<int32_t>(c));
    caseInt.push_back(f);
    caseInt.push_back(static_cast<int32_t>(kFacesPerCell * c + f));
    pushRay(caseIn, ray);
    caseIn.push_back(tIn);
    caseIn.push_back(tOut);
    for (int k = 0; k < 4; ++k) caseIn.push_back(T(float(st0[k % 2] + 0.15 * sym(rng))));
    rays.push_back(ray);
  }
  Buffer bOpt = optionsBuffer(ctx, opt);
  Buffer bInt = Buffer::of<int32_t>(ctx, caseInt, "caseInt");
  Buffer bIn = Buffer::of<T>(ctx, caseIn, "caseIn");
  Buffer out(ctx, kFhOut * n * sizeof(T), "out"),
      outInts(ctx, kFhInts * n * sizeof(int32_t), "ints");
  std::vector<Buffer*> bind;
  for (Buffer& b : sg.buffers) bind.push_back(&b);
  for (Buffer* b : {&bOpt, &bInt, &bIn, &out, &outInts}) bind.push_back(b);
  dispatchCasesOn(ctx, shader, bind, CasePush{static_cast<uint32_t>(n), 0}, n, agree.dispatchMs);
  const std::span<const T> gpu = out.as<const T>();
  const std::span<const int32_t> gpuInts = outInts.as<const int32_t>();
  // Cases whose bundle ran into lavapipe's loop limiter (loop_limit.glsl) run again
  // alone; those that hit it even alone are left out of the comparison and counted.
  const auto limitHit = [&](std::size_t i) { return gpuInts[kFhInts * i + kFhInts - 1] != 0; };
  const LimitCounts lc =
      recastLimited<CasePush>(ctx, shader, bind, gpuInts, kFhInts, n, agree.dispatchMs);
  const std::size_t stillLimited = lc.stillLimited;
  stats.limited += lc.limited;
  stats.stillLimited += stillLimited;
  const T modelSize = static_cast<T>(es.model.size);
  std::size_t firstBad = n;
  for (std::size_t i = 0; i < n; ++i) {
    if (limitHit(i)) continue;
    const std::size_t before = differingValues(agree);
    const uint32_t c = static_cast<uint32_t>(caseInt[3 * i]);
    const int f = caseInt[3 * i + 1], surface = caseInt[3 * i + 2];
    CellView<T> cv = ks.cell(c);
    cv.attr = nullptr;  // as sceneCell(c, false)
    const Ray<T>& ray = rays[i];
    const T* in = caseIn.data() + kFhIn * i;
    const T tIn = in[14], tOut = in[15];
    const Vec2<T> stIn(in[16], in[17]), stOut(in[18], in[19]);
    for (int m = 0; m < 2; ++m) {
      opt.faces = m == 0 ? FaceMethod::RootIso : FaceMethod::Heuristic;
      RayCounters counters;
      FaceHits<T> hits;
      NoTrace trace;
      findFaceHits(cv, f, ray, tIn, tOut, stIn, stOut, opt, counters, trace, surface, hits);
      stats.hits[m] += hits.count;
      stats.withHit[m] += hits.count > 0;
      stats.evaluations[m] += counters.pointEvaluations;
      stats.mostEvaluations[m] =
          std::max<std::size_t>(stats.mostEvaluations[m], counters.pointEvaluations);
      auto what = [&] {
        char line[400];
        std::snprintf(line, sizeof line,
                      "%s case %zu cell %u face %d %s tIn %.9g tOut %.9g stIn (%.6g, %.6g) "
                      "stOut (%.6g, %.6g)",
                      es.name.c_str(), i, c, f, m == 0 ? "rootiso" : "heuristic", double(tIn),
                      double(tOut), double(stIn.x), double(stIn.y), double(stOut.x),
                      double(stOut.y));
        return std::string(line);
      };
      const T* g = gpu.data() + kFhOut * i + kFhPerMethod * m;
      const int32_t* gi = gpuInts.data() + kFhInts * i + 9 * m;
      agree.compareInt(kFhCount, gi[0], hits.count, what);
      int cpuCounters[8];
      counterFields(counters, cpuCounters);
      for (int k = 0; k < 8; ++k) agree.compareInt(kFhCounters, gi[1 + k], cpuCounters[k], what);
      if (gi[0] != hits.count) continue;
      for (int h = 0; h < hits.count; ++h) {
        const FaceHit<T>& x = hits.hit[h];
        const T* gh = g + 6 * h;
        agree.compare(kFhT, gh[0], x.t, std::max(std::abs(x.t), modelSize), what);
        for (int k = 0; k < 2; ++k)
          agree.compare(kFhSt, gh[1 + k], x.st[k], std::max(std::abs(x.st[k]), T(1)), what);
        for (int k = 0; k < 3; ++k)
          agree.compare(kFhTangents, gh[3 + k], x.tangents[k], largest(x.tangents), what);
      }
    }
    T t0, t1;
    rayFaceBounds(cv, f, ray, T(0), t0, t1);
    auto whatBounds = [&] {
      return es.name + " case " + std::to_string(i) + " rayFaceBounds cell " + std::to_string(c) +
             " face " + std::to_string(f);
    };
    const T* gb = gpu.data() + kFhOut * i + 2 * kFhPerMethod;
    agree.compare(kFhBounds, gb[0], t0, std::max(std::abs(t0), modelSize), whatBounds);
    agree.compare(kFhBounds, gb[1], t1, std::max(std::abs(t1), modelSize), whatBounds);
    if (firstBad == n && differingValues(agree) > before) firstBad = i;
  }
  // The trace variant on the first case and on the first that differs (if any): the
  // events of both methods equal the C++'s event for event, or the first step where
  // they part is printed.
  for (std::size_t i : {std::size_t(0), firstBad}) {
    if (i >= n || limitHit(i)) continue;
    const uint32_t c = static_cast<uint32_t>(caseInt[3 * i]);
    CellView<T> cv = ks.cell(c);
    cv.attr = nullptr;
    const T* in = caseIn.data() + kFhIn * i;
    TraceRecorder cpu;
    for (int m = 0; m < 2; ++m) {
      opt.faces = m == 0 ? FaceMethod::RootIso : FaceMethod::Heuristic;
      RayCounters counters;
      FaceHits<T> hits;
      findFaceHits(cv, caseInt[3 * i + 1], rays[i], in[14], in[15], Vec2<T>(in[16], in[17]),
                   Vec2<T>(in[18], in[19]), opt, counters, cpu, caseInt[3 * i + 2], hits);
    }
    const std::vector<TraceEventRecord> gpuEvents =
        gpuTrace<T>(ctx, traceShader, bind, static_cast<uint32_t>(i), agree.dispatchMs);
    const std::string what = es.name + " case " + std::to_string(i);
    agree.compareInt(kFhTrace, sameTrace(gpuEvents, cpu.events, what) ? 1 : 0, 1,
                     [&] { return what + " (trace)"; });
  }
  agree.cases += n - stillLimited;
}

// At least 10,000 (cell, face, ray, interval) cases over every scene: a random point on
// a random face (parameters in [-0.05, 1.05]^2), a ray through it from one of the
// scene's cameras or from a random point nearby (rayThrough), the interval the face's
// control-point box (rayFaceBounds, 60 %), a box padded by 0.05 to 1.05 cell sizes
// around the point (25 %) or a flat one of under 0.6 footprints (15 %), rounded to float
// as the front ends hand it over; the guesses stIn, stOut within 0.15 of the point's
// parameters, in float. Each case by rootiso and by heuristic with the default
// options. Compared: the hit count and every RayCounters field (equal); every hit's t
// in ulp of max(|t|, model size), st in ulp of max(|st|, 1), the tangents in ulp of
// their largest component; rayFaceBounds (pad 0) t0, t1 in ulp of max(|t|, model size).
template <class T>
void checkFaceHits(Context& ctx, const char* shader, const char* traceShader) {
  const std::vector<EvalScene>& scenes = evalScenes();
  ASSERT_GE(scenes.size(), 8u);
  Agreement agree(
      {"count", "t", "st", "tangents", "counters", "rayFaceBounds", "traced cases equal"});
  ComputePipeline pipe(ctx, shader, 11, sizeof(CasePush)),
      tracePipe(ctx, traceShader, 13, sizeof(CasePush));
  FaceHitsStats stats;
  const std::size_t perScene = casesPerScene((10000 + scenes.size() - 1) / scenes.size());
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    SCOPED_TRACE(scenes[k].name);
    runFaceHits<T>(ctx, pipe, tracePipe, scenes[k], perScene, 20241001 + k, agree, stats);
  }
  const std::size_t tried = agree.cases + stats.stillLimited;
  EXPECT_GE(tried, 10000u);
  agree.report(shader, "(cell, face, ray, interval) x {rootiso, heuristic}");
  std::printf(
      "  lavapipe's loop limiter: %zu of %zu cases hit it in their bundle and ran again alone; "
      "%zu hit it alone too and are not compared\n",
      stats.limited, tried, stats.stillLimited);
  // Only rays that pass the disc scenes' singular corners outside the cells, whose
  // samples fail to invert by running to the iteration cap (thousands of evaluations),
  // run past 65535 iterations alone.
  EXPECT_LE(stats.stillLimited, tried / 100);
  std::printf("  intervals: %zu face box, %zu padded box, %zu flat\n", stats.bounds, stats.padded,
              stats.flat);
  for (int m = 0; m < 2; ++m)
    std::printf(
        "  %s (CPU): %zu hits, %zu of %zu cases with a hit; %zu point evaluations, at "
        "most %zu in one case\n",
        m == 0 ? "rootiso" : "heuristic", stats.hits[m], stats.withHit[m], agree.cases,
        stats.evaluations[m], stats.mostEvaluations[m]);
  EXPECT_GT(stats.withHit[0], agree.cases / 2);  // hits exist in most cases
  EXPECT_GT(stats.withHit[1], agree.cases / 2);
}

TEST_F(Gpu, FaceHitsFloatMatchTheCpu) {
  Context ctx(options());
  checkFaceHits<float>(ctx, "face_hits_test_float", "face_hits_test_trace_float");
}

TEST_F(Gpu, FaceHitsDoubleMatchTheCpu) {
  Context ctx(options());
  checkFaceHits<double>(ctx, "face_hits_test_double", "face_hits_test_trace_double");
}

// ---------------------------------------------------------------------------------------
// iso_test.comp: the segment search of walk.h detail::searchSegment.

enum IsoGroup {
  kIsoTaken,
  kIsoT,
  kIsoU,
  kIsoA,
  kIsoX,
  kIsoDPsi,
  kIsoIndex,
  kIsoCounters,
  kIsoTrace,
  kIsoGroups
};

constexpr int kIsoMax = 3, kIsoTake = 6, kIsoIn = 20 + kIsoMax, kIsoPerMethod = 9 * kIsoTake,
              kIsoOut = 2 * kIsoPerMethod, kIsoIntsPer = 9 + kIsoTake,
              kIsoInts = 2 * kIsoIntsPer + 1;

struct IsoStats {
  std::size_t hits[2] = {}, withHit[2] = {}, capped[2] = {};
  std::size_t limited = 0, stillLimited = 0;  // lavapipe's loop limiter: cases, and alone
};

template <class T>
void runIso(Context& ctx, ComputePipeline& shader, ComputePipeline& traceShader,
            const EvalScene& es, std::size_t n, uint64_t seed, Agreement& agree, IsoStats& stats) {
  SceneOnGpu<T> sg(ctx, es);
  const KernelScene<T>& ks = sg.scene();
  const std::size_t count = es.model.cells.count();
  KernelOptions<T> opt;
  opt.haveAttribute = true;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, count - 1);
  std::uniform_int_distribution<int> isoCount(1, kIsoMax);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<int32_t> caseInt;
  std::vector<T> caseIn;
  std::vector<Ray<T>> rays;
  for (std::size_t i = 0; i < n; ++i) {
    const uint32_t c = static_cast<uint32_t>(pick(rng));
    const CellView<T> cv = ks.cell(c);
    Vec3<T> u0;
    for (int k = 0; k < 3; ++k) u0[k] = T(0.02 + 0.96 * unit(rng));
    const Vec3<T> p = evaluateCell(cv, u0).x;
    const Ray<T> ray = rayThrough<T>(es, glm::dvec3(p), rng);
    const T size = ks.cellSize[c];
    const T ta = glm::dot(ray.d, p - ray.o);
    const T tb = ta + size * T(0.1 + 1.4 * unit(rng));
    const int m = isoCount(rng);
    const double lo = ks.attrBounds[2 * c], hi = ks.attrBounds[2 * c + 1];
    caseInt.push_back(static_cast<int32_t>(c));
    caseInt.push_back(m);
    pushRay(caseIn, ray);
    caseIn.push_back(ta);
    caseIn.push_back(tb);
    for (int k = 0; k < 3; ++k) caseIn.push_back(u0[k]);
    caseIn.push_back(size);
    for (int k = 0; k < kIsoMax; ++k)
      caseIn.push_back(k < m ? T(lo + (hi - lo) * (0.05 + 0.9 * unit(rng))) : T(0));
    rays.push_back(ray);
  }
  Buffer bOpt = optionsBuffer(ctx, opt);
  Buffer bInt = Buffer::of<int32_t>(ctx, caseInt, "caseInt");
  Buffer bIn = Buffer::of<T>(ctx, caseIn, "caseIn");
  Buffer out(ctx, kIsoOut * n * sizeof(T), "out"),
      outInts(ctx, kIsoInts * n * sizeof(int32_t), "ints");
  std::vector<Buffer*> bind;
  for (Buffer& b : sg.buffers) bind.push_back(&b);
  for (Buffer* b : {&bOpt, &bInt, &bIn, &out, &outInts}) bind.push_back(b);
  dispatchCasesOn(ctx, shader, bind, CasePush{static_cast<uint32_t>(n), 0}, n, agree.dispatchMs);
  const std::span<const T> gpu = out.as<const T>();
  const std::span<const int32_t> gpuInts = outInts.as<const int32_t>();
  // Cases whose bundle ran into lavapipe's loop limiter (loop_limit.glsl) run again
  // alone; those that hit it even alone are left out of the comparison and counted.
  const auto limitHit = [&](std::size_t i) { return gpuInts[kIsoInts * i + kIsoInts - 1] != 0; };
  const LimitCounts lc =
      recastLimited<CasePush>(ctx, shader, bind, gpuInts, kIsoInts, n, agree.dispatchMs);
  const std::size_t stillLimited = lc.stillLimited;
  stats.limited += lc.limited;
  stats.stillLimited += stillLimited;
  if (stillLimited > 0)
    std::printf("  %s: %zu of %zu segments hit the loop limiter alone\n", es.name.c_str(),
                stillLimited, n);
  const T modelSize = static_cast<T>(es.model.size);
  // The search of one case by the C++ kernel, by adaptive (m = 0) or equidistant
  // sampling, with `trace`.
  auto search = [&](std::size_t i, int m, auto& trace, RayCounters& counters,
                    IsoSample<T>(&taken)[kIsoTake], int(&takenIso)[kIsoTake]) {
    const uint32_t c = static_cast<uint32_t>(caseInt[2 * i]);
    const T* in = caseIn.data() + kIsoIn * i;
    opt.isoCount = caseInt[2 * i + 1];
    for (int k = 0; k < kIsoMax; ++k) opt.iso[k].value = in[20 + k];
    opt.sampling = m == 0 ? SamplingMethod::Adaptive : SamplingMethod::Equidistant;
    const CellView<T> cv = ks.cell(c);
    IsoSearch<T> s = isoSearchBegin(cv, rays[i], in[14], in[15], Vec3<T>(in[16], in[17], in[18]),
                                    in[19], opt, counters, trace, static_cast<int>(c));
    IsoHits<T> hits;
    int nTaken = 0;
    while (nTaken < kIsoTake && isoSearchNext(s, rays[i], opt, counters, trace, hits))
      for (int k = 0; k < hits.count && nTaken < kIsoTake; ++k) {
        isoHitTaken(s, hits, k, counters, trace);
        taken[nTaken] = hits.hit[k];
        takenIso[nTaken++] = hits.iso[k];
      }
    return nTaken;
  };
  std::size_t firstBad = n;
  for (std::size_t i = 0; i < n; ++i) {
    if (limitHit(i)) continue;  // truncated by lavapipe even alone: not comparable
    const std::size_t before = differingValues(agree);
    const uint32_t c = static_cast<uint32_t>(caseInt[2 * i]);
    const T* in = caseIn.data() + kIsoIn * i;
    const T ta = in[14], tb = in[15];
    const Vec3<T> ua(in[16], in[17], in[18]);
    opt.isoCount = caseInt[2 * i + 1];
    for (int k = 0; k < kIsoMax; ++k) opt.iso[k].value = in[20 + k];
    const T attrScale =
        std::max(std::abs(ks.attrBounds[2 * c]), std::abs(ks.attrBounds[2 * c + 1]));
    for (int m = 0; m < 2; ++m) {
      RayCounters counters;
      NoTrace trace;
      IsoSample<T> taken[kIsoTake];
      int takenIso[kIsoTake];
      const int nTaken = search(i, m, trace, counters, taken, takenIso);
      stats.hits[m] += nTaken;
      stats.withHit[m] += nTaken > 0;
      stats.capped[m] += nTaken == kIsoTake;
      auto what = [&] {
        char line[400];
        std::snprintf(line, sizeof line,
                      "%s case %zu cell %u %s ta %.9g tb %.9g, %d isovalues (%.6g, %.6g, %.6g)",
                      es.name.c_str(), i, c, m == 0 ? "adaptive" : "equidistant", double(ta),
                      double(tb), opt.isoCount, double(in[20]), double(in[21]), double(in[22]));
        return std::string(line);
      };
      const T* g = gpu.data() + kIsoOut * i + kIsoPerMethod * m;
      const int32_t* gi = gpuInts.data() + kIsoInts * i + kIsoIntsPer * m;
      agree.compareInt(kIsoTaken, gi[0], nTaken, what);
      int cpuCounters[8];
      counterFields(counters, cpuCounters);
      for (int k = 0; k < 8; ++k)
        agree.compareInt(kIsoCounters, gi[1 + k], cpuCounters[k],
                         [&] { return what() + " " + kCounterNames[k]; });
      const int both = std::min(gi[0], nTaken);
      for (int h = 0; h < both; ++h) {
        const IsoSample<T>& x = taken[h];
        const T* gh = g + 9 * h;
        agree.compare(kIsoT, gh[0], x.t, std::abs(x.t), what);
        for (int k = 0; k < 3; ++k) {
          agree.compare(kIsoU, gh[1 + k], x.u[k], std::max(std::abs(x.u[k]), T(1)), what);
          agree.compare(kIsoX, gh[5 + k], x.s.x[k], std::max(std::abs(x.s.x[k]), modelSize), what);
        }
        agree.compare(kIsoA, gh[4], x.s.a, std::max(std::abs(x.s.a), attrScale), what);
        agree.compare(kIsoDPsi, gh[8], x.dPsi, std::abs(x.dPsi), what);
        agree.compareInt(kIsoIndex, gi[9 + h], takenIso[h], what);
      }
    }
    if (firstBad == n && differingValues(agree) > before) firstBad = i;
  }
  // With IGACAST_TWIN_TRACE=1, the trace variant on the first case that differs (if
  // any), to show where the twin departs. Not by default: lavapipe's LLVM takes minutes
  // to compile iso_test's trace variant (in its coroutine pass, CoroSplit).
  const char* traceEnv = std::getenv("IGACAST_TWIN_TRACE");
  const bool traceDiffering = traceEnv != nullptr && std::strcmp(traceEnv, "1") == 0;
  for (std::size_t i : {firstBad}) {
    if (i >= n || !traceDiffering) continue;
    TraceRecorder cpu;
    for (int m = 0; m < 2; ++m) {
      RayCounters counters;
      IsoSample<T> taken[kIsoTake];
      int takenIso[kIsoTake];
      search(i, m, cpu, counters, taken, takenIso);
    }
    const std::vector<TraceEventRecord> gpuEvents =
        gpuTrace<T>(ctx, traceShader, bind, static_cast<uint32_t>(i), agree.dispatchMs);
    const std::string what = es.name + " case " + std::to_string(i);
    agree.compareInt(kIsoTrace, sameTrace(gpuEvents, cpu.events, what) ? 1 : 0, 1,
                     [&] { return what + " (trace)"; });
  }
  agree.cases += n - stillLimited;
}

// At least 10,000 segments over every scene (each has an attribute: its own, else the
// coordinates): a random cell, a random parameter point u0 in [0.02, 0.98]^3, a ray
// through its world point (rayThrough), the segment from the point's depth ta to ta +
// 0.1 to 1.5 cell sizes, entered at u0, with 1 to 3 isovalues in the middle 90 % of the
// cell's attribute bounds. The search of walk.h detail::searchSegment (isoSearchBegin,
// then isoSearchNext and isoHitTaken for each hit) up to 6 hits, by adaptive and by
// equidistant sampling, the other options the defaults. Compared: the number of hits
// taken, their isovalue indices and every RayCounters field (equal); each hit's t in
// ulp of |t|, u in ulp of max(|u|, 1), the attribute value in ulp of max(|a|, the
// cell's largest |bound|), x in ulp of max(|x|, model size), dPsi in its own ulp.
template <class T>
void checkIso(Context& ctx, const char* shader, const char* traceShader) {
  const std::vector<EvalScene>& scenes = evalScenes();
  ASSERT_GE(scenes.size(), 8u);
  Agreement agree({"hits taken", "t", "u", "attribute", "x", "dPsi", "isovalue index", "counters",
                   "traced cases equal"});
  ComputePipeline pipe(ctx, shader, 11, sizeof(CasePush)),
      tracePipe(ctx, traceShader, 13, sizeof(CasePush));
  IsoStats stats;
  const std::size_t perScene = casesPerScene((10000 + scenes.size() - 1) / scenes.size());
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    SCOPED_TRACE(scenes[k].name);
    runIso<T>(ctx, pipe, tracePipe, scenes[k], perScene, 20241101 + k, agree, stats);
  }
  const std::size_t tried = agree.cases + stats.stillLimited;
  EXPECT_GE(tried, 10000u);
  agree.report(shader, "segments x {adaptive, equidistant}");
  for (int m = 0; m < 2; ++m)
    std::printf("  %s (CPU): %zu hits, %zu of %zu segments with a hit, %zu with %d\n",
                m == 0 ? "adaptive" : "equidistant", stats.hits[m], stats.withHit[m], agree.cases,
                stats.capped[m], kIsoTake);
  std::printf(
      "  lavapipe's loop limiter: %zu of %zu segments hit it in their bundle and ran again "
      "alone; %zu hit it alone too and are not compared\n",
      stats.limited, tried, stats.stillLimited);
  // Only long searches run past 65535 iterations alone: the tricubic scene's
  // equidistant ones (a few hundred degree-3 evaluations, each of nested run-time
  // loops) and the disc scenes' (scenes/singular/; double: tricubic 41, disc_torus 41,
  // disc_pipe 36, disc_ball 2, degenerate 2 of 910 each, 122 of 10,010 in all).
  EXPECT_LE(stats.stillLimited, tried / 50);
  EXPECT_EQ(differingValues(agree), 0u) << "the twin must agree to the last bit";
  EXPECT_GT(stats.withHit[0], agree.cases / 4);
  EXPECT_GT(stats.withHit[1], agree.cases / 4);
}

// Every compared value bit-identical to the CPU's (the 4 ulp of Agreement::report are
// not needed). Two things stood in the way (docs/gpu.md): NIR's rewrite of (a + x) - a
// as x in the polish's step (exactSub), and lavapipe's loop limiter, which truncated
// the long equidistant searches of the tricubic cell (the cases run again alone).
TEST_F(Gpu, IsoSearchFloatMatchesTheCpu) {
  Context ctx(options());
  checkIso<float>(ctx, "iso_test_float", "iso_test_trace_float");
}

TEST_F(Gpu, IsoSearchDoubleMatchesTheCpu) {
  Context ctx(options());
  checkIso<double>(ctx, "iso_test_double", "iso_test_trace_double");
}

// ---------------------------------------------------------------------------------------
// shade_test.comp: colormap, headlight, compositeFrontToBack, cubicMissedCrossing, solve2.

enum ShadeGroup {
  kShColormap,
  kShHeadlight,
  kShNormal,
  kShComposite,
  kShCubic,
  kShSolve2X,
  kShSolve2Ok,
  kShGroups
};

constexpr int kShIn = 31, kShOut = 16;

// 12,000 random inputs: colormap's x in [-0.1, 1.1] (one in ten exactly k/16, one in a
// hundred NaN); headlight's base in [0,1]^3, a normal of length 1e-3 to 1e3 (one in
// twenty zero), a unit dir; compositeFrontToBack's acc, color and alpha in [0, 1];
// cubicMissedCrossing's samples of one sign with random slopes, half of them steep
// enough towards each other that the cubic dips through zero, h from 1e-3 to 10;
// solve2's systems general, rank-deficient (one in five), near-singular (one in ten) or
// zero (one in fifty), x set before the call (kept when it fails). Compared in ulp of:
// colormap, headlight and acc their largest component, the normal 1, the crossing 1,
// solve2's x its largest component; solve2's result equal.
template <class T>
void checkShade(Context& ctx, const char* shader) {
  const std::size_t n = 12000;
  std::mt19937_64 rng(20241201);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  auto unitVec = [&] {
    glm::dvec3 v;
    do v = glm::dvec3(sym(rng), sym(rng), sym(rng));
    while (glm::length(v) < 0.1 || glm::length(v) > 1);
    return glm::normalize(v);
  };
  std::vector<T> caseIn;
  for (std::size_t i = 0; i < n; ++i) {
    double x = -0.1 + 1.2 * unit(rng);
    if (i % 10 == 3) x = double(i % 17) / 16;
    if (i % 100 == 7) x = std::numeric_limits<double>::quiet_NaN();
    caseIn.push_back(T(x));
    for (int k = 0; k < 3; ++k) caseIn.push_back(T(unit(rng)));
    const glm::dvec3 normal =
        i % 20 == 5 ? glm::dvec3(0) : unitVec() * std::pow(10.0, 6 * unit(rng) - 3);
    const glm::dvec3 dir = unitVec();
    for (int k = 0; k < 3; ++k) caseIn.push_back(T(normal[k]));
    for (int k = 0; k < 3; ++k) caseIn.push_back(T(dir[k]));
    for (int k = 0; k < 8; ++k) caseIn.push_back(T(unit(rng)));
    const double h = std::pow(10.0, 4 * unit(rng) - 3);
    const double sign = unit(rng) < 0.5 ? -1 : 1;
    const double g0 = sign * (0.01 + unit(rng)), g1 = sign * (0.01 + unit(rng));
    double m0 = sym(rng) * 3 / h, m1 = sym(rng) * 3 / h;
    if (i % 2 == 0) {  // steep towards each other: a dip through zero in between
      m0 = -sign * (1 + 10 * unit(rng)) / h;
      m1 = sign * (1 + 10 * unit(rng)) / h;
    }
    for (double v : {g0, m0, g1, m1, h}) caseIn.push_back(T(v));
    double a = sym(rng), b = sym(rng), c = sym(rng), d = sym(rng);
    if (i % 5 == 1) {
      const double s = sym(rng);
      c = s * a, d = s * b;
    } else if (i % 10 == 2) {
      const double s = sym(rng);
      c = s * a, d = s * b * (1 + 1e-9 * sym(rng));
    } else if (i % 50 == 9) {
      a = b = c = d = 0;
    }
    for (double v : {a, b, c, d, sym(rng), sym(rng), sym(rng), sym(rng)}) caseIn.push_back(T(v));
  }
  ASSERT_EQ(caseIn.size(), kShIn * n);
  Buffer bIn = Buffer::of<T>(ctx, caseIn, "caseIn");
  Buffer out(ctx, kShOut * n * sizeof(T), "out"), outInts(ctx, n * sizeof(int32_t), "ints");
  Agreement agree({"colormap", "headlight", "headlight normal", "compositeFrontToBack",
                   "cubicMissedCrossing", "solve2 x", "solve2 result"});
  dispatchCases(ctx, shader, {&bIn, &out, &outInts}, CountPush{static_cast<uint32_t>(n)}, n,
                agree.dispatchMs);
  const std::span<const T> gpu = out.as<const T>();
  const std::span<const int32_t> gpuInts = outInts.as<const int32_t>();
  std::size_t roots = 0, solved = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const T* in = caseIn.data() + kShIn * i;
    const T* g = gpu.data() + kShOut * i;
    auto what = [&] { return "case " + std::to_string(i); };
    const Vec3<T> cm = colormap(in[0]);
    Vec3<T> normal(in[4], in[5], in[6]);
    const Vec3<T> hl =
        headlight(Vec3<T>(in[1], in[2], in[3]), normal, Vec3<T>(in[7], in[8], in[9]));
    Vec4<T> acc(in[10], in[11], in[12], in[13]);
    compositeFrontToBack(acc, Vec3<T>(in[14], in[15], in[16]), in[17]);
    const T s = cubicMissedCrossing(in[18], in[19], in[20], in[21], in[22]);
    roots += s > T(0);
    Vec2<T> x(in[29], in[30]);
    const bool ok = solve2(in[23], in[24], in[25], in[26], in[27], in[28], x);
    solved += ok;
    for (int k = 0; k < 3; ++k) {
      agree.compare(kShColormap, g[k], cm[k], largest(cm), what);
      agree.compare(kShHeadlight, g[3 + k], hl[k], largest(hl), what);
      agree.compare(kShNormal, g[6 + k], normal[k], T(1), what);
    }
    const T accScale = std::max(largest(Vec3<T>(acc)), std::abs(acc.a));
    for (int k = 0; k < 4; ++k) agree.compare(kShComposite, g[9 + k], acc[k], accScale, what);
    agree.compare(kShCubic, g[13], s, T(1), what);
    const T xScale = std::max(std::abs(x.x), std::abs(x.y));
    for (int k = 0; k < 2; ++k) agree.compare(kShSolve2X, g[14 + k], x[k], xScale, what);
    agree.compareInt(kShSolve2Ok, gpuInts[i], ok ? 1 : 0, what);
  }
  agree.cases = n;
  agree.report(shader, "(colormap, headlight, compositeFrontToBack, cubicMissedCrossing, solve2)");
  std::printf("  cubicMissedCrossing (CPU): %zu of %zu return a root; solve2: %zu solved\n", roots,
              n, solved);
  EXPECT_GT(roots, n / 10);
  EXPECT_GT(solved, n / 2);
  EXPECT_LT(solved, n);
}

TEST_F(Gpu, ShadeHermiteSolve2FloatMatchTheCpu) {
  Context ctx(options());
  checkShade<float>(ctx, "shade_test_float");
}

TEST_F(Gpu, ShadeHermiteSolve2DoubleMatchTheCpu) {
  Context ctx(options());
  checkShade<double>(ctx, "shade_test_double");
}

}  // namespace
}  // namespace igacast::gpu
