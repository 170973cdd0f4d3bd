// Micro benchmarks of the cell kernel, in float and double: point evaluation of
// degrees 1-4 (with a FLOP estimate, reported against the FMA peak of micro_peak.cpp),
// face evaluation, point inversion, ray-face intersection (rootiso vs heuristic), the
// face-miss test and isosurface search (adaptive vs equidistant) on synthetic rational
// Bezier cells.
#include <benchmark/benchmark.h>

#include "kernel/face_hits.h"
#include "kernel/iso.h"
#include "kernel/simd/simd.h"
#include "micro_common.h"
#include "micro_multiversion.h"

namespace igacast::micro {
namespace {

template <class T>
std::vector<Vec3<T>> randomPoints(size_t n, double lo, double hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(lo, hi);
  std::vector<Vec3<T>> p(n);
  for (auto& x : p) x = Vec3<T>(T(U(rng)), T(U(rng)), T(U(rng)));
  return p;
}

// ---- Point evaluation (paper section 4, eq. 12-13) -------------------------------

// Arg 1: the kernel (0 scalar, the reference; 1 simd, kernel/simd/; 2 the scalar
// contraction multiversioned by the compiler, micro_multiversion.h).
template <class T>
void BM_EvaluateCell(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int kernel = static_cast<int>(state.range(1));
  const SyntheticCell<T> c = syntheticCell<T>(n);
  CellView<T> v = c.view();
  v.simd = kernel == 1;
  const auto pts = randomPoints<T>(1024, 0.0, 1.0, 3);
  size_t i = 0;
  if (kernel == 2) {
    for (auto _ : state) {
      benchmark::DoNotOptimize(evaluateCellMultiversioned(v, pts[i]));
      i = (i + 1) & 1023;
    }
  } else {
    for (auto _ : state) {
      benchmark::DoNotOptimize(evaluateCellWithAttribute(v, pts[i]));
      i = (i + 1) & 1023;
    }
  }
  const double evals = double(state.iterations());
  state.counters["evals_per_s"] = benchmark::Counter(evals, benchmark::Counter::kIsRate);
  state.counters["flops_per_eval"] = evaluateFlops(n, true);
  state.counters["flops_per_s"] =
      benchmark::Counter(evals * evaluateFlops(n, true), benchmark::Counter::kIsRate);
  if (kernel == 1) state.SetLabel(simd::targetName());
  if (kernel == 2) state.SetLabel(multiversionTarget());
}
BENCHMARK_TEMPLATE(BM_EvaluateCell, float)
    ->ArgsProduct({{1, 2, 3, 4}, {0, 1, 2}})
    ->ArgNames({"degree", "simd"});
BENCHMARK_TEMPLATE(BM_EvaluateCell, double)
    ->ArgsProduct({{1, 2, 3, 4}, {0, 1, 2}})
    ->ArgNames({"degree", "simd"});

// Arg 1: the kernel, as BM_EvaluateCell.
template <class T>
void BM_EvaluateFace(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const SyntheticCell<T> c = syntheticCell<T>(n);
  CellView<T> v = c.view();
  v.simd = state.range(1) != 0;
  const auto pts = randomPoints<T>(1024, 0.0, 1.0, 4);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluateFace(v, int(i % 6), Vec2<T>(pts[i].x, pts[i].y)));
    i = (i + 1) & 1023;
  }
  state.counters["evals_per_s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  if (v.simd) state.SetLabel(simd::targetName());
}
BENCHMARK_TEMPLATE(BM_EvaluateFace, float)
    ->ArgsProduct({{1, 2, 3, 4}, {0, 1}})
    ->ArgNames({"degree", "simd"});
BENCHMARK_TEMPLATE(BM_EvaluateFace, double)
    ->ArgsProduct({{1, 2, 3, 4}, {0, 1}})
    ->ArgNames({"degree", "simd"});

// ---- Point inversion (section 5, eq. 2-5) ----------------------------------------
// From a guess 0.05 away in every parameter, as the ray walk's continuation gives.

template <class T>
void BM_Invert(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const SyntheticCell<T> c = syntheticCell<T>(n);
  const CellView<T> v = c.view();
  const auto us = randomPoints<T>(1024, 0.1, 0.9, 5);
  std::vector<Vec3<T>> xs;
  for (const auto& u : us) xs.push_back(evaluateCell(v, u).x);
  RayCounters counters;
  const T eps = std::is_same_v<T, float> ? T(1e-5) : T(1e-10);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(invertPoint(v, xs[i], us[i] + Vec3<T>(T(0.05)), eps, 24, counters));
    i = (i + 1) & 1023;
  }
  state.counters["inversions_per_s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["newton_per_inversion"] =
      double(counters.newtonIterations) / double(state.iterations());
}
BENCHMARK_TEMPLATE(BM_Invert, float)->Arg(2)->Arg(3)->ArgName("degree");
BENCHMARK_TEMPLATE(BM_Invert, double)->Arg(2)->Arg(3)->ArgName("degree");

// ---- Ray-face intersection (section 6.3) -----------------------------------------
// Rays from above towards random points of face w = 1 of a tricubic cell, the
// candidate interval the control-point box, the guesses 0.05 off the hit (as hull
// crossings give them). Arg 0: rootiso, 1: heuristic.

template <class T>
void BM_FaceHits(benchmark::State& state) {
  const SyntheticCell<T> c = syntheticCell<T>(3);
  const CellView<T> v = c.view();
  KernelOptions<T> opt;
  opt.faces = state.range(0) == 0 ? FaceMethod::RootIso : FaceMethod::Heuristic;
  struct Case {
    Ray<T> ray;
    T tIn, tOut;
    Vec2<T> st;
  };
  std::vector<Case> cases;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.05, 0.95), D(-0.3, 0.3);
  while (cases.size() < 256) {
    const Vec2<T> st(T(U(rng)), T(U(rng)));
    const Vec3<T> x = evaluateFace(v, 5, st).x;
    const Vec3<T> eye = x + Vec3<T>(T(D(rng)), T(D(rng)), T(1)) * T(3);
    const Vec3<T> d = glm::normalize(x - eye);
    Case k{makeRay(eye, d, T(1e-3), T(1e-3)), T(0), T(0), st};
    Vec3<T> lo(T(-0.2)), hi(T(1.2));
    rayBoxInterval(k.ray.o, k.ray.d, &lo.x, &hi.x, k.tIn, k.tOut);
    if (k.tIn < k.tOut) cases.push_back(k);
  }
  RayCounters counters;
  NoTrace trace;
  FaceHits<T> hits;
  size_t i = 0, found = 0;
  for (auto _ : state) {
    const Case& k = cases[i];
    findFaceHits(v, 5, k.ray, k.tIn, k.tOut, k.st + T(0.05), k.st - T(0.05), opt,
                 std::numeric_limits<T>::infinity(), false, counters, trace, 0, hits);
    found += hits.count;
    i = (i + 1) & 255;
  }
  const double calls = double(state.iterations());
  state.counters["calls_per_s"] = benchmark::Counter(calls, benchmark::Counter::kIsRate);
  state.counters["evals_per_call"] = double(counters.pointEvaluations) / calls;
  state.counters["hits_per_call"] = double(found) / calls;
}
BENCHMARK_TEMPLATE(BM_FaceHits, float)->Arg(0)->Arg(1)->ArgName("heuristic");
BENCHMARK_TEMPLATE(BM_FaceHits, double)->Arg(0)->Arg(1)->ArgName("heuristic");

// ---- The face-miss test (face_miss.h) ------------------------------------------
// Rays from above a tricubic cell's face w = 1 through points of the face's polynomial
// extension past its edge s = 1 (s in [1.01, 1.1]): they pass the face near its edge,
// as grazing rays through a curved face's hull do (tricubic grazing asks this of 60%
// of its candidate intervals), and are shown to miss after a few quarterings. Arg 0:
// those near misses; 1: rays through the face (the test gives up at its first piece at
// the finest level that may hold the hit).

template <class T>
void BM_FaceMiss(benchmark::State& state) {
  const SyntheticCell<T> c = syntheticCell<T>(3);
  const CellView<T> v = c.view();
  const bool through = state.range(0) != 0;
  std::vector<Ray<T>> rays;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0.05, 0.95), Out(1.01, 1.1), D(-0.3, 0.3);
  while (rays.size() < 256) {
    const Vec2<T> st(T(through ? U(rng) : Out(rng)), T(U(rng)));
    const Vec3<T> x = evaluateFace(v, 5, st).x;
    const Vec3<T> eye = x + Vec3<T>(T(D(rng)), T(D(rng)), T(1)) * T(3);
    rays.push_back(makeRay(eye, glm::normalize(x - eye), T(1e-3), T(1e-3)));
  }
  const T margin = T(1e-4);
  size_t i = 0, missed = 0;
  for (auto _ : state) {
    const bool m = rayMissesFace(v, 5, rays[i], margin);
    benchmark::DoNotOptimize(m);
    missed += m ? 1 : 0;
    i = (i + 1) & 255;
  }
  const double calls = double(state.iterations());
  state.counters["calls_per_s"] = benchmark::Counter(calls, benchmark::Counter::kIsRate);
  state.counters["shown_missed"] = double(missed) / calls;
}
BENCHMARK_TEMPLATE(BM_FaceMiss, float)->Arg(0)->Arg(1)->ArgName("through");
BENCHMARK_TEMPLATE(BM_FaceMiss, double)->Arg(0)->Arg(1)->ArgName("through");

// ---- Isosurface search (section 6.5, eq. 6-13) -----------------------------------
// Random chords through a triquadratic cell with a random attribute, isovalue 0.5.
// Arg 0: adaptive, 1: equidistant (one footprint).

template <class T>
void BM_IsoSearch(benchmark::State& state) {
  const SyntheticCell<T> c = syntheticCell<T>(2);
  const CellView<T> v = c.view();
  KernelOptions<T> opt;
  opt.isoCount = 1;
  opt.iso[0].value = T(0.5);
  opt.sampling = state.range(0) == 0 ? SamplingMethod::Adaptive : SamplingMethod::Equidistant;
  struct Case {
    Ray<T> ray;
    Vec3<T> u0;
  };
  std::vector<Case> cases;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(0.2, 0.8), D(-1.0, 1.0);
  RayCounters scratch;
  while (cases.size() < 256) {
    const Vec3<T> u0(T(U(rng)), T(U(rng)), T(U(rng)));
    const Vec3<T> x0 = evaluateCell(v, u0).x;
    const Vec3<T> d = glm::normalize(Vec3<T>(T(D(rng)), T(D(rng)), T(D(rng))));
    Case k{makeRay(Vec3<T>(x0 - d * T(0.5)), d, T(1e-3), T(1e-3)), u0};
    cases.push_back(k);
  }
  RayCounters counters;
  NoTrace trace;
  size_t i = 0, roots = 0;
  for (auto _ : state) {
    const Case& k = cases[i];
    IsoSearch<T> s =
        isoSearchBegin(v, k.ray, T(0.5), T(1.5), k.u0, T(1.7), opt, counters, trace, 0);
    IsoHits<T> hits;
    while (isoSearchNext(s, k.ray, opt, counters, trace, hits)) roots += hits.count;
    i = (i + 1) & 255;
  }
  const double calls = double(state.iterations());
  state.counters["segments_per_s"] = benchmark::Counter(calls, benchmark::Counter::kIsRate);
  state.counters["evals_per_segment"] = double(counters.pointEvaluations) / calls;
  state.counters["roots_per_segment"] = double(roots) / calls;
}
BENCHMARK_TEMPLATE(BM_IsoSearch, float)->Arg(0)->Arg(1)->ArgName("equidistant");
BENCHMARK_TEMPLATE(BM_IsoSearch, double)->Arg(0)->Arg(1)->ArgName("equidistant");

}  // namespace
}  // namespace igacast::micro
