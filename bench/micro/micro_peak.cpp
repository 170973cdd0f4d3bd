// Calibration: this core's multiply-add peak, so that point evaluation can be
// reported as a fraction of it. Two figures per precision:
// - BM_FmaPeak: fused multiply-add with the widest vectors this CPU has among AVX2+FMA
//   (256 bit) and AVX-512 (512 bit), 16 independent accumulators (more than latency x
//   throughput), compiled for that target in this file only and chosen at run time;
// - BM_MulAddBaseline: the same loop as the rest of the binary is compiled (x86-64
//   baseline, SSE2: separate multiply and add), the peak the kernel's code can reach.
// FLOP: a multiply-add counts 2.
#include <benchmark/benchmark.h>

#include <immintrin.h>

namespace {

constexpr int kAcc = 16;
constexpr int kInner = 256;

template <class T>
__attribute__((noinline)) T mulAddBaseline(int n, T a, T b) {
  T acc[kAcc];
  for (int i = 0; i < kAcc; ++i) acc[i] = T(i) * T(1e-3);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < kAcc; ++i) acc[i] = acc[i] * a + b;
  T s = 0;
  for (int i = 0; i < kAcc; ++i) s += acc[i];
  return s;
}

__attribute__((target("avx2,fma"), noinline)) double fma256d(int n, double a, double b) {
  __m256d acc[kAcc];
  const __m256d va = _mm256_set1_pd(a), vb = _mm256_set1_pd(b);
  for (int i = 0; i < kAcc; ++i) acc[i] = _mm256_set1_pd(i * 1e-3);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < kAcc; ++i) acc[i] = _mm256_fmadd_pd(acc[i], va, vb);
  __m256d s = acc[0];
  for (int i = 1; i < kAcc; ++i) s = _mm256_add_pd(s, acc[i]);
  return _mm256_cvtsd_f64(s);
}

__attribute__((target("avx2,fma"), noinline)) float fma256f(int n, float a, float b) {
  __m256 acc[kAcc];
  const __m256 va = _mm256_set1_ps(a), vb = _mm256_set1_ps(b);
  for (int i = 0; i < kAcc; ++i) acc[i] = _mm256_set1_ps(i * 1e-3f);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < kAcc; ++i) acc[i] = _mm256_fmadd_ps(acc[i], va, vb);
  __m256 s = acc[0];
  for (int i = 1; i < kAcc; ++i) s = _mm256_add_ps(s, acc[i]);
  return _mm256_cvtss_f32(s);
}

__attribute__((target("avx512f"), noinline)) double fma512d(int n, double a, double b) {
  __m512d acc[kAcc];
  const __m512d va = _mm512_set1_pd(a), vb = _mm512_set1_pd(b);
  for (int i = 0; i < kAcc; ++i) acc[i] = _mm512_set1_pd(i * 1e-3);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < kAcc; ++i) acc[i] = _mm512_fmadd_pd(acc[i], va, vb);
  __m512d s = acc[0];
  for (int i = 1; i < kAcc; ++i) s = _mm512_add_pd(s, acc[i]);
  double lane[8];
  _mm512_storeu_pd(lane, s);  // (GCC 12's _mm512_reduce_add_pd warns in its header)
  return lane[0] + lane[7];
}

__attribute__((target("avx512f"), noinline)) float fma512f(int n, float a, float b) {
  __m512 acc[kAcc];
  const __m512 va = _mm512_set1_ps(a), vb = _mm512_set1_ps(b);
  for (int i = 0; i < kAcc; ++i) acc[i] = _mm512_set1_ps(i * 1e-3f);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < kAcc; ++i) acc[i] = _mm512_fmadd_ps(acc[i], va, vb);
  __m512 s = acc[0];
  for (int i = 1; i < kAcc; ++i) s = _mm512_add_ps(s, acc[i]);
  float lane[16];
  _mm512_storeu_ps(lane, s);
  return lane[0] + lane[15];
}

template <class T>
void BM_FmaPeak(benchmark::State& state) {
  const bool avx512 = __builtin_cpu_supports("avx512f");
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (!avx512 && !avx2) {
    state.SkipWithError("no FMA on this CPU");
    return;
  }
  const int lanes = (avx512 ? 64 : 32) / int(sizeof(T));
  // Inputs the compiler cannot see, so that nothing is folded at compile time.
  volatile T va = T(0.999999), vb = T(1e-7);
  volatile int vn = kInner;
  for (auto _ : state) {
    const T a = va, b = vb;
    const int n = vn;
    if constexpr (sizeof(T) == 8)
      benchmark::DoNotOptimize(avx512 ? fma512d(n, a, b) : fma256d(n, a, b));
    else
      benchmark::DoNotOptimize(avx512 ? fma512f(n, a, b) : fma256f(n, a, b));
  }
  const double flops = double(state.iterations()) * kInner * kAcc * lanes * 2;
  state.counters["flops_per_s"] = benchmark::Counter(flops, benchmark::Counter::kIsRate);
  state.counters["vector_bits"] = avx512 ? 512 : 256;
  state.SetLabel(avx512 ? "avx512f" : "avx2+fma");
}
BENCHMARK_TEMPLATE(BM_FmaPeak, float);
BENCHMARK_TEMPLATE(BM_FmaPeak, double);

template <class T>
void BM_MulAddBaseline(benchmark::State& state) {
  volatile T va = T(0.999999), vb = T(1e-7);
  volatile int vn = kInner;
  for (auto _ : state) {
    const T a = va, b = vb;
    const int n = vn;
    benchmark::DoNotOptimize(mulAddBaseline<T>(n, a, b));
  }
  const double flops = double(state.iterations()) * kInner * kAcc * 2;
  state.counters["flops_per_s"] = benchmark::Counter(flops, benchmark::Counter::kIsRate);
}
BENCHMARK_TEMPLATE(BM_MulAddBaseline, float);
BENCHMARK_TEMPLATE(BM_MulAddBaseline, double);

}  // namespace

BENCHMARK_MAIN();
