// See micro_multiversion.h. Each version is flattened: the scalar contraction it calls
// (defined in the kernel's headers, compiled here for the baseline) is inlined into it
// and so compiled with its target's instructions.
#include "micro_multiversion.h"

namespace igacast::micro {
namespace {

template <class T>
inline CellSample<T> contracted(const CellView<T>& cell, const Vec3<T>& uvw) {
  Vec4<T> H[4];
  T A[4];
  detail::contractCell<T, true>(cell, uvw, H, A);
  return detail::cellSampleFrom(H, A);
}

// The versions, as GCC's multiversioning wants them: one name (no templates), one
// target each, and a default.
#define IGACAST_VERSIONS(T)                                                                       \
  __attribute__((target("default"), flatten)) CellSample<T> versioned(const CellView<T>& c,       \
                                                                      const Vec3<T>& u) {         \
    return contracted(c, u);                                                                      \
  }                                                                                               \
  __attribute__((target("avx2,fma"), flatten)) CellSample<T> versioned(const CellView<T>& c,      \
                                                                       const Vec3<T>& u) {        \
    return contracted(c, u);                                                                      \
  }                                                                                               \
  __attribute__((target("avx512f,avx512vl,avx512dq,avx2,fma"), flatten)) CellSample<T> versioned( \
      const CellView<T>& c, const Vec3<T>& u) {                                                   \
    return contracted(c, u);                                                                      \
  }
IGACAST_VERSIONS(double)
IGACAST_VERSIONS(float)
#undef IGACAST_VERSIONS

}  // namespace

CellSample<double> evaluateCellMultiversioned(const CellView<double>& cell,
                                              const Vec3<double>& uvw) {
  return versioned(cell, uvw);
}
CellSample<float> evaluateCellMultiversioned(const CellView<float>& cell, const Vec3<float>& uvw) {
  return versioned(cell, uvw);
}

const char* multiversionTarget() {
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
      __builtin_cpu_supports("avx512dq"))
    return "avx512";
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return "avx2+fma";
  return "baseline";
}

}  // namespace igacast::micro
