// Point inversion (paper section 5, eq. 2-5): the cell parameters u of a world point
// p, by Newton's method u_{i+1} = u_i - J^{-1} f with f the remaining distance to p.
// The paper writes f and J in the frame of three orthogonal planes through p; the
// step J^{-1} f is the same in any orthonormal frame, so world coordinates are used.
#pragma once

#include <algorithm>
#include <limits>

#include "kernel/evaluate.h"
#include "kernel/linalg.h"
#include "kernel/options.h"

namespace igacast {

// Folded: Newton converged, twice, on a folded sheet of the polynomial map (see
// invert), not at a point of the cell.
enum class InvertStatus : uint8_t { Converged = 0, NotConverged = 1, Singular = 2, Folded = 3 };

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

// Whether the Jacobian where Newton converged has the sign opposite to the cell's: the
// point lies on a folded sheet of the polynomial map, not in the cell. A det J that is
// zero to rounding (at a singular point itself, where the sheets meet) has no sign:
// |det| must exceed 16 epsilon times the product of the columns' lengths (its
// rounding error is a few epsilon of that).
template <class T>
inline bool foldedSheet(const CellView<T>& cell, const Mat3<T>& J) {
  const T det = glm::determinant(J);
  const T scale = glm::length(J[0]) * glm::length(J[1]) * glm::length(J[2]);
  const T tiny = T(16) * std::numeric_limits<T>::epsilon() * scale;
  return cell.orientation != 0 && (cell.orientation > 0 ? det < -tiny : det > tiny);
}

// The parameters dt along the ray from a sample at u with du/dt = du: the first-order
// extrapolation, its move limited to half the parameter cube (max norm). du/dt is
// unbounded near a singular point of the parametrization (J^-1 d), where the plain
// extrapolation puts Newton's start far outside the cell.
template <class T>
inline Vec3<T> extrapolateParameters(const Vec3<T>& u, const Vec3<T>& du, T dt) {
  Vec3<T> move = du * dt;
  const T len = std::max(std::max(std::abs(move.x), std::abs(move.y)), std::abs(move.z));
  if (len > T(0.5)) move *= T(0.5) / len;
  return u + move;
}

// x reflected at 0 or 1 if it lies beyond, then clamped to [0, 1].
template <class T>
inline T reflectIntoUnit(T x) {
  if (x > T(1)) x = T(2) - x;
  if (x < T(0)) x = -x;
  return std::clamp(x, T(0), T(1));
}

// Newton from `guess` until |C(u) - p| <= eps or maxIterations. A step that increases
// the residual is halved (up to 4 times); parameter steps are capped at 1 so that a
// poor guess cannot jump far outside the cell. A step that no halving makes descend is
// taken once per start: near a singular corner it crosses a fold of the map to the
// sheet that holds the root. A second such stall ends the start, NotConverged: Newton
// is oscillating across a fold around a point with no preimage nearby (a ray past the
// singular corners outside the cell), which would otherwise run to the iteration cap.
// (On the disc scenes at 128x128, no inversion that converged took more than one
// uphill step; of those that ran to the cap, nearly all took 5 to 12.) With withAttr
// every evaluation carries the attribute, so the converged one serves the isosurface
// search as it is.
//
// Near a singular point of the parametrization (det J = 0 in or on the cell: the
// square mapped onto a disc with its corners on the circle, say) the polynomial map
// folds over itself, and Newton from a guess beyond the fold converges to a preimage
// on the folded sheet, where det J has the sign opposite to the cell's: its parameters
// say nothing of where the point is in the cell (a point inside the cell then reads as
// outside a face). Newton that converges there starts again, once, from its end
// reflected at the faces of the parameter cube it lies beyond (such folds lie along the
// cell's faces, mirrored to first order); if that converges on a folded sheet too, the
// status is Folded. (From the cell's centre, Newton runs into the near-singular
// Jacobian at the corner and goes astray.) Newton that does not converge is not
// started again: its end says nothing of a sheet, and a point outside the cell, whose
// Newton runs to the cap, would pay for the cap twice.
template <class T, bool withAttr>
inline InvertResult<T> invert(const CellView<T>& cell, const Vec3<T>& p, const Vec3<T>& guess,
                              T eps, int maxIterations, RayCounters& counters) {
  InvertResult<T> r;
  r.iterations = 0;
  for (int start = 0;; ++start) {
    if (start == 0) {
      r.u = guess;
    } else {
      for (int d = 0; d < 3; ++d) r.u[d] = reflectIntoUnit(r.u[d]);
    }
    r.point = evaluateFor<T, withAttr>(cell, r.u);
    ++counters.pointEvaluations;
    r.residual = glm::length(r.point.x - p);
    r.status = InvertStatus::NotConverged;
    int iterations = 0;
    bool climbed = false;  // this start took its one uphill step
    while (r.residual > eps && iterations < maxIterations) {
      ++iterations;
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
      bool moved = false;
      for (int k = 0; k < 5; ++k) {
        const Vec3<T> u = r.u - scale * step;
        const CellSample<T> q = evaluateFor<T, withAttr>(cell, u);
        ++counters.pointEvaluations;
        const T res = glm::length(q.x - p);
        const bool descends = res < r.residual;
        if (descends || (k == 4 && !climbed)) {
          climbed = climbed || !descends;
          r.u = u;
          r.point = q;
          r.residual = res;
          moved = true;
          break;
        }
        scale *= T(0.5);
      }
      if (!moved) break;  // stalled a second time
    }
    if (r.residual <= eps) r.status = InvertStatus::Converged;
    if (r.status != InvertStatus::Converged || !foldedSheet(cell, r.point.J)) return r;
    if (start == 1) {
      r.status = InvertStatus::Folded;
      return r;
    }
  }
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
