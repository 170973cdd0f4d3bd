// The GPU twin of the kernel's isosurface search (iso.glsl) against the C++ kernel
// (kernel/iso.h, the loop of walk.h searchSegment, with NoTrace and traced), value for
// value, in float and in double, on lavapipe: every value bit-identical. This file is
// compiled with -ffp-contract=off (tests/CMakeLists.txt).
#include "gpu_twin_util.h"

namespace igacast::gpu {
namespace {

using namespace twin;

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
    compareGpuTrace<T>(ctx, traceShader, bind, i, cpu.events, es.name, kIsoTrace, agree);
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
  // loops) and the disc scenes' (scenes/singular/; double: tricubic 32, disc_torus 32,
  // disc_pipe 33, disc_ball 2, degenerate 2 of 910 each, 101 of 10,010 in all; before
  // the inversion stopped at its second uphill stall, 122).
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

}  // namespace
}  // namespace igacast::gpu
