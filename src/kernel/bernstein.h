// Bernstein basis of one direction of a Bezier cell, with its first derivative.
//
// Paper section 4 evaluates a trivariate rational Bezier cell in O(n^3) (Sederberg's
// Horner scheme adapted to three variables). We get the same cost by computing the
// n+1 basis values per direction with de Casteljau's triangle (numerically stable,
// no binomials, no powers) and contracting the control net direction by direction
// (evaluate.h). Free functions, no allocation: the GLSL twin has the same names.
#pragma once

#include "kernel/types.h"

namespace igacast {

// b[0..n] = B_{i,n}(t), d[0..n] = d/dt B_{i,n}(t), for 0 <= n <= kMaxDegree.
// Always inlined: the vectorised twin (kernel/simd/) calls it from code compiled for
// the CPU's target, where an out-of-line baseline copy cost 11% of its evaluation.
template <class T>
[[gnu::always_inline]] inline void bernsteinBasis(int n, T t, T* b, T* d) {
  const T s = T(1) - t;
  b[0] = T(1);
  // Triangle up to degree n-1 (needed for the derivative), in place from the back.
  for (int k = 1; k < n; ++k) {
    b[k] = t * b[k - 1];
    for (int j = k - 1; j > 0; --j) b[j] = s * b[j] + t * b[j - 1];
    b[0] = s * b[0];
  }
  if (n == 0) {
    d[0] = T(0);
    return;
  }
  // d/dt B_{i,n} = n (B_{i-1,n-1} - B_{i,n-1}).
  const T nn = T(n);
  d[n] = nn * b[n - 1];
  for (int j = n - 1; j > 0; --j) d[j] = nn * (b[j - 1] - b[j]);
  d[0] = -nn * b[0];
  // Last step of the triangle: degree n-1 -> n.
  b[n] = t * b[n - 1];
  for (int j = n - 1; j > 0; --j) b[j] = s * b[j] + t * b[j - 1];
  b[0] = s * b[0];
}

// Values only.
template <class T>
inline void bernsteinValues(int n, T t, T* b) {
  const T s = T(1) - t;
  b[0] = T(1);
  for (int k = 1; k <= n; ++k) {
    b[k] = t * b[k - 1];
    for (int j = k - 1; j > 0; --j) b[j] = s * b[j] + t * b[j - 1];
    b[0] = s * b[0];
  }
}

}  // namespace igacast
