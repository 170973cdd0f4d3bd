// Small dense solves for Newton steps, with a fall-back for singular Jacobians
// (collapsed edges, the axis of a tube: paper section 8).
#pragma once

#include <cmath>

#include "kernel/types.h"

namespace igacast {

// Solves J x = b. Near-singular J (|det| below 1e-12 of the column norms' product)
// takes the damped least-squares step (J^T J + lambda I) x = J^T b instead.
// Returns false if even that is degenerate.
template <class T>
inline bool solve3(const Mat3<T>& J, const Vec3<T>& b, Vec3<T>& x) {
  const T det = glm::determinant(J);
  const T scale = glm::length(J[0]) * glm::length(J[1]) * glm::length(J[2]);
  if (std::abs(det) > T(1e-12) * scale && scale > T(0)) {
    x = glm::inverse(J) * b;
    return true;
  }
  const Mat3<T> JtJ = glm::transpose(J) * J;
  const T lambda = T(1e-6) * (JtJ[0][0] + JtJ[1][1] + JtJ[2][2]);
  if (!(lambda > T(0))) return false;
  const Mat3<T> A = JtJ + Mat3<T>(lambda);
  if (!(std::abs(glm::determinant(A)) > T(0))) return false;
  x = glm::inverse(A) * (glm::transpose(J) * b);
  return true;
}

// Solves the 2x2 system [a b; c d] x = (e, f), same fall-back.
template <class T>
inline bool solve2(T a, T b, T c, T d, T e, T f, Vec2<T>& x) {
  const T det = a * d - b * c;
  const T scale = std::sqrt((a * a + c * c) * (b * b + d * d));
  if (std::abs(det) > T(1e-12) * scale && scale > T(0)) {
    x = Vec2<T>((d * e - b * f) / det, (a * f - c * e) / det);
    return true;
  }
  // Damped normal equations.
  const T m00 = a * a + c * c, m01 = a * b + c * d, m11 = b * b + d * d;
  const T lambda = T(1e-6) * (m00 + m11);
  if (!(lambda > T(0))) return false;
  const T r0 = a * e + c * f, r1 = b * e + d * f;
  const T p00 = m00 + lambda, p11 = m11 + lambda;
  const T dd = p00 * p11 - m01 * m01;
  if (!(std::abs(dd) > T(0))) return false;
  x = Vec2<T>((p11 * r0 - m01 * r1) / dd, (p00 * r1 - m01 * r0) / dd);
  return true;
}

}  // namespace igacast
