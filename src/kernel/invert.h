// Point inversion (paper section 5, eq. 2-5): the cell parameters u of a world point
// p, by Newton's method u_{i+1} = u_i - J^{-1} f with f the remaining distance to p.
// The paper writes f and J in the frame of three orthogonal planes through p; the
// step J^{-1} f is the same in any orthonormal frame, so world coordinates are used.
#pragma once

#include "kernel/evaluate.h"
#include "kernel/linalg.h"
#include "kernel/options.h"

namespace igacast {

enum class InvertStatus : uint8_t { Converged = 0, NotConverged = 1, Singular = 2 };

template <class T>
struct InvertResult {
  Vec3<T> u;            // cell parameters (may lie outside [0,1]^3: extrapolation)
  CellSample<T> point;  // the cell evaluated at u (attribute fields only if requested)
  T residual;           // |C(u) - p|
  int iterations;
  InvertStatus status;
};

namespace detail {

template <class T, bool withAttr>
inline CellSample<T> evaluateFor(const CellView<T>& cell, const Vec3<T>& u) {
  if constexpr (withAttr) {
    return evaluateCellWithAttribute(cell, u);
  } else {
    const CellPoint<T> p = evaluateCell(cell, u);
    CellSample<T> s;
    s.x = p.x;
    s.J = p.J;
    s.w = p.w;
    s.a = T(0);
    s.da = Vec3<T>(T(0));
    return s;
  }
}

// Newton from `guess` until |C(u) - p| <= eps or maxIterations. A step that increases
// the residual is halved (up to 4 times); parameter steps are capped at 1 so that a
// poor guess cannot jump far outside the cell. With withAttr every evaluation carries
// the attribute, so the converged one serves the isosurface search as it is.
template <class T, bool withAttr>
inline InvertResult<T> invert(const CellView<T>& cell, const Vec3<T>& p, const Vec3<T>& guess,
                              T eps, int maxIterations, RayCounters& counters) {
  InvertResult<T> r;
  r.u = guess;
  r.point = evaluateFor<T, withAttr>(cell, r.u);
  ++counters.pointEvaluations;
  r.residual = glm::length(r.point.x - p);
  r.iterations = 0;
  r.status = InvertStatus::NotConverged;
  while (r.residual > eps && r.iterations < maxIterations) {
    ++r.iterations;
    ++counters.newtonIterations;
    Vec3<T> step;
    if (!solve3(r.point.J, r.point.x - p, step)) {
      r.status = InvertStatus::Singular;
      return r;
    }
    const T len = glm::length(step);
    if (len > T(1)) step *= T(1) / len;
    T scale = T(1);
    for (int k = 0; k < 5; ++k) {
      const Vec3<T> u = r.u - scale * step;
      const CellSample<T> q = evaluateFor<T, withAttr>(cell, u);
      ++counters.pointEvaluations;
      const T res = glm::length(q.x - p);
      if (res < r.residual || k == 4) {
        r.u = u;
        r.point = q;
        r.residual = res;
        break;
      }
      scale *= T(0.5);
    }
  }
  if (r.residual <= eps) r.status = InvertStatus::Converged;
  return r;
}

}  // namespace detail

// Point inversion: the cell parameters of p (geometry only).
template <class T>
inline InvertResult<T> invertPoint(const CellView<T>& cell, const Vec3<T>& p, const Vec3<T>& guess,
                                   T eps, int maxIterations, RayCounters& counters) {
  return detail::invert<T, false>(cell, p, guess, eps, maxIterations, counters);
}

// Point evaluation (paper section 5): inversion plus the attribute at the point.
template <class T>
inline InvertResult<T> invertPointWithAttribute(const CellView<T>& cell, const Vec3<T>& p,
                                                const Vec3<T>& guess, T eps, int maxIterations,
                                                RayCounters& counters) {
  return detail::invert<T, true>(cell, p, guess, eps, maxIterations, counters);
}

template <class T>
inline bool insideUnitCube(const Vec3<T>& u, T slack) {
  return u.x >= -slack && u.x <= T(1) + slack && u.y >= -slack && u.y <= T(1) + slack &&
         u.z >= -slack && u.z <= T(1) + slack;
}

}  // namespace igacast
