// The cubic interpolation between two samples that both root isolation (6.3) and the
// isosurface search (6.5) use to find pairs of roots that fall between samples.
#pragma once

#include <cmath>

namespace igacast {

// Cubic Hermite interpolation of a function g between two samples, from g0, g0' at 0
// and g1, g1' at h (paper Fig. 6): the first interior extremum whose value has the
// other sign than the samples (a missed pair of roots), as a fraction of h, or -1.
template <class T>
inline T cubicMissedCrossing(T g0, T m0, T g1, T m1, T h) {
  const T A = T(6) * (g0 - g1) + T(3) * h * (m0 + m1);
  const T B = T(-6) * (g0 - g1) - h * (T(4) * m0 + T(2) * m1);
  const T C = h * m0;
  T roots[2];
  int n = 0;
  if (std::abs(A) > T(1e-12) * (std::abs(B) + std::abs(C))) {
    const T disc = B * B - T(4) * A * C;
    if (disc < T(0)) return T(-1);
    const T sq = std::sqrt(disc);
    // Numerically stable pair of roots.
    const T q = T(-0.5) * (B + (B >= T(0) ? sq : -sq));
    if (q != T(0))
      roots[n++] = q / A, roots[n++] = C / q;
    else
      roots[n++] = T(0);
  } else if (B != T(0)) {
    roots[n++] = -C / B;
  }
  if (n == 2 && roots[1] < roots[0]) {
    const T x = roots[0];
    roots[0] = roots[1];
    roots[1] = x;
  }
  for (int k = 0; k < n; ++k) {
    const T s = roots[k];
    if (!(s > T(0) && s < T(1))) continue;
    const T s2 = s * s, s3 = s2 * s;
    const T p = (T(2) * s3 - T(3) * s2 + T(1)) * g0 + (s3 - T(2) * s2 + s) * h * m0 +
                (T(-2) * s3 + T(3) * s2) * g1 + (s3 - s2) * h * m1;
    if ((p < T(0)) != (g0 < T(0))) return s;
  }
  return T(-1);
}

}  // namespace igacast
