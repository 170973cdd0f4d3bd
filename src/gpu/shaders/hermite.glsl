// GLSL twin of src/kernel/hermite.h: the cubic interpolation between two samples that
// root isolation (6.3) and the isosurface search (6.5) use to find pairs of roots that
// fall between samples. Same steps in the same order as the C++.
#ifndef IGACAST_HERMITE_GLSL
#define IGACAST_HERMITE_GLSL

#include "scalar.glsl"

// Cubic Hermite interpolation of a function g between two samples, from g0, g0' at 0
// and g1, g1' at h (paper Fig. 6): the first interior extremum whose value has the
// other sign than the samples (a missed pair of roots), as a fraction of h, or -1.
SCALAR cubicMissedCrossing(SCALAR g0, SCALAR m0, SCALAR g1, SCALAR m1, SCALAR h) {
  const SCALAR A = SCALAR(6) * (g0 - g1) + SCALAR(3) * h * (m0 + m1);
  const SCALAR B = SCALAR(-6) * (g0 - g1) - h * (SCALAR(4) * m0 + SCALAR(2) * m1);
  const SCALAR C = h * m0;
  SCALAR roots[2];
  int n = 0;
  if (abs(A) > SCALAR(1e-12LF) * (abs(B) + abs(C))) {
    const SCALAR disc = B * B - SCALAR(4) * A * C;
    if (disc < SCALAR(0)) return SCALAR(-1);
    const SCALAR sq = sqrt(disc);
    // Numerically stable pair of roots.
    const SCALAR q = SCALAR(-0.5LF) * (B + (B >= SCALAR(0) ? sq : -sq));
    if (q != SCALAR(0)) {
      roots[n++] = q / A;
      roots[n++] = C / q;
    } else {
      roots[n++] = SCALAR(0);
    }
  } else if (B != SCALAR(0)) {
    roots[n++] = -C / B;
  }
  if (n == 2 && roots[1] < roots[0]) {
    const SCALAR x = roots[0];
    roots[0] = roots[1];
    roots[1] = x;
  }
  for (int k = 0; k < n; ++k) {
    const SCALAR s = roots[k];
    if (!(s > SCALAR(0) && s < SCALAR(1))) continue;
    const SCALAR s2 = s * s, s3 = s2 * s;
    const SCALAR p = (SCALAR(2) * s3 - SCALAR(3) * s2 + SCALAR(1)) * g0 +
                     (s3 - SCALAR(2) * s2 + s) * h * m0 + (SCALAR(-2) * s3 + SCALAR(3) * s2) * g1 +
                     (s3 - s2) * h * m1;
    if ((p < SCALAR(0)) != (g0 < SCALAR(0))) return s;
  }
  return SCALAR(-1);
}

#endif  // IGACAST_HERMITE_GLSL
