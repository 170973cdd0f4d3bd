// Point evaluation of a rational Bezier cell (paper section 4 and eq. 13):
// position, Jacobian, and optionally one attribute with its parameter gradient.
//
// The control net is contracted one direction at a time (u, then v, then w), which
// costs O(n^3) multiply-adds for degree n, like the paper's trivariate Horner scheme.
// Free functions over plain structs, no allocation; evaluate.glsl mirrors them.
#pragma once

#include "kernel/bernstein.h"
#include "kernel/cell.h"

namespace igacast {

template <class T>
struct CellPoint {
  Vec3<T> x;  // world point C(u)
  Mat3<T> J;  // J[c] = d C / d u_c (column c), eq. (13)
  T w;        // rational weight sum at u (> 0 for valid cells)
};

template <class T>
struct CellSample {
  Vec3<T> x;
  Mat3<T> J;
  T w;
  T a;         // attribute value Psi(u)
  Vec3<T> da;  // d Psi / d u_c, eq. (12)
};

namespace detail {

// Homogeneous sums H = sum B w P (4 comps) and A = sum B w a with their three
// parameter derivatives. withAttr selects whether the attribute is accumulated.
template <class T, bool withAttr>
inline void contractCell(const CellView<T>& cell, const Vec3<T>& uvw, Vec4<T> H[4], T A[4]) {
  const int n0 = cell.degree[0], n1 = cell.degree[1], n2 = cell.degree[2];
  T bu[kMaxOrder], du[kMaxOrder], bv[kMaxOrder], dv[kMaxOrder], bw[kMaxOrder], dw[kMaxOrder];
  bernsteinBasis(n0, uvw.x, bu, du);
  bernsteinBasis(n1, uvw.y, bv, dv);
  bernsteinBasis(n2, uvw.z, bw, dw);
  for (int q = 0; q < 4; ++q) {
    H[q] = Vec4<T>(T(0));
    A[q] = T(0);
  }
  const T* P = cell.ctrl;
  const T* a = cell.attr;
  for (int k = 0; k <= n2; ++k) {
    Vec4<T> hk(T(0)), huk(T(0)), hvk(T(0));
    T ak = T(0), auk = T(0), avk = T(0);
    for (int j = 0; j <= n1; ++j) {
      Vec4<T> hj(T(0)), huj(T(0));
      T aj = T(0), auj = T(0);
      const int row = j * cell.stride[0] + k * cell.stride[1];
      for (int i = 0; i <= n0; ++i) {
        const int idx = row + i;
        const Vec4<T> p(P[4 * idx], P[4 * idx + 1], P[4 * idx + 2], P[4 * idx + 3]);
        hj += bu[i] * p;
        huj += du[i] * p;
        if constexpr (withAttr) {
          const T wa = p.w * a[idx];
          aj += bu[i] * wa;
          auj += du[i] * wa;
        }
      }
      hk += bv[j] * hj;
      huk += bv[j] * huj;
      hvk += dv[j] * hj;
      if constexpr (withAttr) {
        ak += bv[j] * aj;
        auk += bv[j] * auj;
        avk += dv[j] * aj;
      }
    }
    H[0] += bw[k] * hk;
    H[1] += bw[k] * huk;
    H[2] += bw[k] * hvk;
    H[3] += dw[k] * hk;
    if constexpr (withAttr) {
      A[0] += bw[k] * ak;
      A[1] += bw[k] * auk;
      A[2] += bw[k] * avk;
      A[3] += dw[k] * ak;
    }
  }
}

}  // namespace detail

// Position and Jacobian at local parameters uvw in [0,1]^3 (extrapolates outside).
template <class T>
inline CellPoint<T> evaluateCell(const CellView<T>& cell, const Vec3<T>& uvw) {
  Vec4<T> H[4];
  T A[4];
  detail::contractCell<T, false>(cell, uvw, H, A);
  CellPoint<T> r;
  r.w = H[0].w;
  const T inv = T(1) / r.w;
  r.x = Vec3<T>(H[0]) * inv;
  // Quotient rule: d(h/w) = (dh - x dw) / w.
  for (int c = 0; c < 3; ++c) r.J[c] = (Vec3<T>(H[c + 1]) - r.x * H[c + 1].w) * inv;
  return r;
}

// Position, Jacobian, attribute value and its parameter gradient (cell.attr set).
template <class T>
inline CellSample<T> evaluateCellWithAttribute(const CellView<T>& cell, const Vec3<T>& uvw) {
  Vec4<T> H[4];
  T A[4];
  detail::contractCell<T, true>(cell, uvw, H, A);
  CellSample<T> r;
  r.w = H[0].w;
  const T inv = T(1) / r.w;
  r.x = Vec3<T>(H[0]) * inv;
  r.a = A[0] * inv;
  for (int c = 0; c < 3; ++c) {
    r.J[c] = (Vec3<T>(H[c + 1]) - r.x * H[c + 1].w) * inv;
    r.da[c] = (A[c + 1] - r.a * H[c + 1].w) * inv;
  }
  return r;
}

}  // namespace igacast
