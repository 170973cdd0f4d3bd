// The GPU twins of the kernel's ray-face intersection (face_hits.glsl), shading
// (shade.glsl), the cubic check (hermite.glsl) and solve2 (linalg.glsl) against the C++
// kernel (kernel/face_hits.h, shade.h, hermite.h, linalg.h with NoTrace), value for
// value, in float and in double, on lavapipe. One case per invocation; the counts of
// bit-identical values are printed per group, and a test fails past 4 ulp of each
// value's stated yardstick, or on any integer that differs. This file is compiled with
// -ffp-contract=off (tests/CMakeLists.txt).
#include "gpu_twin_util.h"

namespace igacast::gpu {
namespace {

using namespace twin;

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

constexpr int kFhIn = 22, kFhPerMethod = 6 * kMaxFaceHits, kFhOut = 2 * kFhPerMethod + 2,
              kFhInts = 19;

struct FaceHitsStats {
  std::size_t hits[2] = {}, withHit[2] = {}, flat = 0, padded = 0, bounds = 0;
  std::size_t evaluations[2] = {}, mostEvaluations[2] = {};
  std::size_t limited = 0, stillLimited = 0;  // lavapipe's loop limiter: cases, and alone
  std::size_t missesShown = 0;                // rootiso cases the face's net ended (CPU)
  std::size_t stopped = 0;  // rootiso cases whose sampling ended where the ray does (CPU)
};

// A trace policy that counts the face-miss events (findFaceHits' arithmetic does not
// depend on the policy).
struct FaceMissCount {
  static constexpr bool enabled = true;
  std::size_t misses = 0;
  template <class T, class V>
  void operator()(TraceEvent e, T, T, int, int, const V&) {
    misses += e == TraceEvent::FaceMiss;
  }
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
    // A point on the face, a little beyond its edges now and then; in every eighth
    // case up to half a face beyond them, for rays that miss the face (face_miss.h).
    const double spread = i % 8 == 7 ? 0.5 : 0.05;
    const Vec2<T> st0(T(-spread + (1 + 2 * spread) * unit(rng)),
                      T(-spread + (1 + 2 * spread) * unit(rng)));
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
    // Where the ray ends: nowhere (a third of the cases), at the face's first hit, or
    // also at a pending hit somewhere in the interval.
    const int stopMode = static_cast<int>(i % 3);
    caseIn.push_back(stopMode == 2 ? T(tIn + T(unit(rng)) * (tOut - tIn))
                                   : std::numeric_limits<T>::infinity());
    caseIn.push_back(T(stopMode == 0 ? 0 : 1));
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
  std::size_t firstBad = n, firstMiss = n, firstStopped = n;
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
    const T tStop = in[20];
    const bool hitsEndRay = in[21] != T(0);
    for (int m = 0; m < 2; ++m) {
      opt.faces = m == 0 ? FaceMethod::RootIso : FaceMethod::Heuristic;
      RayCounters counters;
      FaceHits<T> hits;
      FaceMissCount trace;
      findFaceHits(cv, f, ray, tIn, tOut, stIn, stOut, opt, tStop, hitsEndRay, counters, trace,
                   surface, hits);
      stats.missesShown += trace.misses;
      if (trace.misses > 0 && firstMiss == n) firstMiss = i;
      if (m == 0 && (hitsEndRay || tStop < tOut)) {
        RayCounters whole;
        FaceHits<T> all;
        NoTrace none;
        findFaceHits(cv, f, ray, tIn, tOut, stIn, stOut, opt, std::numeric_limits<T>::infinity(),
                     false, whole, none, surface, all);
        if (whole.pointEvaluations > counters.pointEvaluations) {
          ++stats.stopped;
          if (firstStopped == n) firstStopped = i;
        }
      }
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
  // The trace variant on the first case, on the first that the face's net ended, on the
  // first whose sampling stopped where the ray ends and on the first that differs (if
  // any): the events of both methods equal the C++'s event for event, or the first step
  // where they part is printed.
  for (std::size_t i : {std::size_t(0), firstMiss, firstStopped, firstBad}) {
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
                   Vec2<T>(in[18], in[19]), opt, in[20], in[21] != T(0), counters, cpu,
                   caseInt[3 * i + 2], hits);
    }
    compareGpuTrace<T>(ctx, traceShader, bind, i, cpu.events, es.name, kFhTrace, agree);
  }
  agree.cases += n - stillLimited;
}

// At least 10,000 (cell, face, ray, interval) cases over every scene: a random point on
// a random face (parameters in [-0.05, 1.05]^2, in every eighth case [-0.5, 1.5]^2), a
// ray through it from one of the scene's cameras or from a random point nearby
// (rayThrough), the interval the face's control-point box (rayFaceBounds, 60 %), a box
// padded by 0.05 to 1.05 cell sizes around the point (25 %) or a flat one of under 0.6
// footprints (15 %), rounded to float as the front ends hand it over; the guesses stIn,
// stOut within 0.15 of the point's parameters, in float; where the ray ends, by case
// number: nowhere, at the face's first hit, or also at a random depth of the interval
// (tStop, hitsEndRay). Each case by rootiso and by heuristic with the default options. Compared:
// the hit count and every RayCounters field (equal); every hit's t in ulp of max(|t|, model size),
// st in ulp of max(|st|, 1), the tangents in ulp of their largest component; rayFaceBounds (pad 0)
// t0, t1 in ulp of max(|t|, model size).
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
  // None runs past 65535 iterations alone. Before the inversion stopped at its second
  // uphill stall (kernel/invert.h), rays past the disc scenes' singular corners outside
  // the cells, whose samples fail to invert, ran each inversion to the iteration cap
  // (thousands of evaluations): float 5, double 6 cases, 56 in their bundle.
  EXPECT_EQ(stats.stillLimited, 0u);
  std::printf("  intervals: %zu face box, %zu padded box, %zu flat\n", stats.bounds, stats.padded,
              stats.flat);
  for (int m = 0; m < 2; ++m)
    std::printf(
        "  %s (CPU): %zu hits, %zu of %zu cases with a hit; %zu point evaluations, at "
        "most %zu in one case\n",
        m == 0 ? "rootiso" : "heuristic", stats.hits[m], stats.withHit[m], agree.cases,
        stats.evaluations[m], stats.mostEvaluations[m]);
  std::printf("  rootiso (CPU): %zu cases ended by the face's net (face_miss.h)\n",
              stats.missesShown);
  std::printf("  rootiso (CPU): %zu cases whose sampling stopped where the ray ends\n",
              stats.stopped);
  // Two thirds of the cases stop somewhere; the sampling is cut short wherever a hit (or
  // the pending one) comes well before the interval's end. Measured: 1954 (float) and
  // 1938 (double) of 10,010 cases, one of them traced.
  EXPECT_GE(stats.stopped, agree.cases / 10);
  // The miss test's twin is compared too: it is asked where a sample fails to invert
  // (most rays beyond the face leave its box, and findFaceHits before it). Measured:
  // 27 cases in float and in double, one of them traced.
  EXPECT_GE(stats.missesShown, 20u);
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
