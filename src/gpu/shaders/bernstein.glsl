// GLSL twin of src/kernel/bernstein.h: the Bernstein basis of one direction of a
// Bezier cell with its first derivative, by de Casteljau's triangle. The same names,
// the same operations in the same order as the C++, so that float results agree with
// the CPU reference (-ffp-contract=off) to the last bit. SCALAR: scalar.glsl.
#ifndef IGACAST_BERNSTEIN_GLSL
#define IGACAST_BERNSTEIN_GLSL

#include "scalar.glsl"
#include "types.glsl"

// b[0..n] = B_{i,n}(t), d[0..n] = d/dt B_{i,n}(t), for 0 <= n <= kMaxDegree.
// Entries past n are left as they were (the C++ leaves them uninitialised).
//
// The C++'s downward loops `for (j = k - 1; j > 0; --j)` are written here with an
// upward counter m and j = k - m: the same j in the same order, so the same operations.
// lavapipe (Mesa 22.3.6) miscompiles the downward form when its start is not a
// compile-time constant (the degree read from a buffer): the store b[j] lands in
// b[j - 1] (found by tests/gpu_test.cpp Gpu.EvaluateCell*: with n = 2 from a buffer it
// returned b = (2 s^2 t, t, t^2)); with a constant n, or with the upward counter, the
// results are right.
void bernsteinBasis(int n, SCALAR t, inout SCALAR b[kMaxOrder], inout SCALAR d[kMaxOrder]) {
  const SCALAR s = SCALAR(1) - t;
  b[0] = SCALAR(1);
  // Triangle up to degree n-1 (needed for the derivative), in place from the back.
  for (int k = 1; k < n; ++k) {
    b[k] = t * b[k - 1];
    for (int m = 1; m < k; ++m) {  // j = k - 1 down to 1
      const int j = k - m;
      b[j] = s * b[j] + t * b[j - 1];
    }
    b[0] = s * b[0];
  }
  if (n == 0) {
    d[0] = SCALAR(0);
    return;
  }
  // d/dt B_{i,n} = n (B_{i-1,n-1} - B_{i,n-1}).
  const SCALAR nn = SCALAR(n);
  d[n] = nn * b[n - 1];
  for (int m = 1; m < n; ++m) {  // j = n - 1 down to 1
    const int j = n - m;
    d[j] = nn * (b[j - 1] - b[j]);
  }
  d[0] = -nn * b[0];
  // Last step of the triangle: degree n-1 -> n.
  b[n] = t * b[n - 1];
  for (int m = 1; m < n; ++m) {  // j = n - 1 down to 1
    const int j = n - m;
    b[j] = s * b[j] + t * b[j - 1];
  }
  b[0] = s * b[0];
}

// Values only (the downward loop written as in bernsteinBasis).
void bernsteinValues(int n, SCALAR t, inout SCALAR b[kMaxOrder]) {
  const SCALAR s = SCALAR(1) - t;
  b[0] = SCALAR(1);
  for (int k = 1; k <= n; ++k) {
    b[k] = t * b[k - 1];
    for (int m = 1; m < k; ++m) {  // j = k - 1 down to 1
      const int j = k - m;
      b[j] = s * b[j] + t * b[j - 1];
    }
    b[0] = s * b[0];
  }
}

#endif  // IGACAST_BERNSTEIN_GLSL
