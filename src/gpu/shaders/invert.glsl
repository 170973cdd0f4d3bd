// GLSL twin of src/kernel/invert.h: point inversion (paper section 5, eq. 2-5), the
// cell parameters u of a world point p by Newton's method u_{i+1} = u_i - J^{-1} f.
// The same steps in the same order as the C++; withAttr is a run-time bool here (a
// template parameter of detail::invert there). length is glm's (glm.glsl).
#ifndef IGACAST_INVERT_GLSL
#define IGACAST_INVERT_GLSL

#include "evaluate.glsl"
#include "glm.glsl"
#include "linalg.glsl"
#include "options.glsl"
#include "ray.glsl"  // kScalarEpsilon

// enum class InvertStatus : uint8_t
const int InvertStatus_Converged = 0;
const int InvertStatus_NotConverged = 1;
const int InvertStatus_Singular = 2;
const int InvertStatus_Folded = 3;  // Newton converged, twice, on a folded sheet (invert)

struct InvertResult {
  SCALAR3 u;           // cell parameters (may lie outside [0,1]^3: extrapolation)
  CellSample point;    // the cell evaluated at u (attribute fields only if requested)
  SCALAR residual;     // |C(u) - p|
  int iterations;
  int status;          // InvertStatus_*
};

// detail::evaluateFor<T, withAttr>
CellSample evaluateFor(CellView cell, SCALAR3 u, bool withAttr) {
  if (withAttr) return evaluateCellWithAttribute(cell, u);
  const CellPoint p = evaluateCell(cell, u);
  CellSample s;
  s.x = p.x;
  s.J = p.J;
  s.w = p.w;
  s.a = SCALAR(0);
  s.da = SCALAR3(SCALAR(0));
  return s;
}

// detail::foldedSheet: whether the Jacobian where Newton ended has the sign opposite
// to the cell's (beyond rounding): the point lies on a folded sheet of the polynomial
// map. exactMul: the constant times a product used once (linalg.glsl).
bool foldedSheet(CellView cell, SCALARMAT3 J) {
  const SCALAR det = glmDeterminant(J);
  const SCALAR scale = glmLength(J[0]) * glmLength(J[1]) * glmLength(J[2]);
  const SCALAR tiny = exactMul(SCALAR(16) * kScalarEpsilon, scale);
  return cell.orientation != 0 && (cell.orientation > 0 ? det < -tiny : det > tiny);
}

// detail::extrapolateParameters: the parameters dt along the ray from a sample at u
// with du/dt = du, the move limited to half the parameter cube (max norm; std::max(a,
// b) is a < b ? b : a).
SCALAR3 extrapolateParameters(SCALAR3 u, SCALAR3 du, SCALAR dt) {
  SCALAR3 move = du * dt;
  const SCALAR ax = abs(move.x), ay = abs(move.y), az = abs(move.z);
  const SCALAR mxy = ax < ay ? ay : ax;
  const SCALAR len = mxy < az ? az : mxy;
  if (len > SCALAR(0.5LF)) move *= SCALAR(0.5LF) / len;
  return u + move;
}

// detail::reflectIntoUnit: x reflected at 0 or 1 if it lies beyond, then clamped to
// [0, 1] (std::clamp(x, 0, 1) = x < 0 ? 0 : (1 < x ? 1 : x)).
SCALAR reflectIntoUnit(SCALAR x) {
  if (x > SCALAR(1)) x = SCALAR(2) - x;
  if (x < SCALAR(0)) x = -x;
  return x < SCALAR(0) ? SCALAR(0) : (SCALAR(1) < x ? SCALAR(1) : x);
}

// detail::invert<T, withAttr>: Newton from `guess` until |C(u) - p| <= eps or
// maxIterations. A step that increases the residual is halved (up to 4 times);
// parameter steps are capped at 1. A step that no halving makes descend is taken once
// per start; a second such stall ends the start (the C++ says why). Newton that converges on a folded sheet of the map
// (foldedSheet) starts again, once, from its end reflected into the unit cube; if that
// converges on a folded sheet too, the status is Folded (the C++ says why).
//
// The same evaluations in the same order as the C++, written as one loop around the
// one call of evaluateFor: Mesa inlines every call, so each call site of an evaluation
// is a copy of it, and a shader with the walk's hundreds of copies does not compile in
// reasonable time or memory. A start's first pass is the C++'s evaluation at its
// guess; each later pass one try of the step-halving loop. The C++'s loop over the two
// starts is the branch where a start's Newton ends.
InvertResult invert(CellView cell, SCALAR3 p, SCALAR3 guess, SCALAR eps, int maxIterations,
                    bool withAttr, inout RayCounters counters) {
  InvertResult r;
  r.u = guess;
  r.iterations = 0;
  r.status = InvertStatus_NotConverged;
  int start = 0;
  int iterations = 0;  // this start's
  bool first = true;
  SCALAR3 step = SCALAR3(SCALAR(0));  // the C++ leaves it uninitialised; solve3 sets it
  SCALAR scale = SCALAR(1);
  int k = 0;
  bool climbed = false;  // this start took its one uphill step
  bool stalled = false;  // this start stalled a second time (it ends)
  for (;;) {
    const SCALAR3 u = first ? r.u : r.u - scale * step;
    const CellSample q = evaluateFor(cell, u, withAttr);
    ++counters.pointEvaluations;
    const SCALAR res = glmLength(q.x - p);
    if (first) {
      r.point = q;
      r.residual = res;
      first = false;
    } else if (res < r.residual || (k == 4 && !climbed)) {
      climbed = climbed || !(res < r.residual);
      r.u = u;
      r.point = q;
      r.residual = res;
    } else if (k < 4) {
      scale *= SCALAR(0.5LF);
      ++k;
      continue;
    } else {
      stalled = true;  // the C++'s break: stalled a second time
    }
    // The C++'s while: the next Newton iteration, if any.
    if (stalled || !(r.residual > eps && iterations < maxIterations)) {
      // This start's Newton ended.
      if (r.residual <= eps) r.status = InvertStatus_Converged;
      if (r.status != InvertStatus_Converged || !foldedSheet(cell, r.point.J)) return r;
      if (start == 1) {
        r.status = InvertStatus_Folded;
        return r;
      }
      // The second start: from the end reflected into the unit cube.
      start = 1;
      for (int d = 0; d < 3; ++d) r.u[d] = reflectIntoUnit(r.u[d]);
      r.status = InvertStatus_NotConverged;
      iterations = 0;
      climbed = false;
      first = true;
      continue;
    }
    ++iterations;
    ++r.iterations;
    ++counters.newtonIterations;
    step = SCALAR3(SCALAR(0));
    if (!solve3(r.point.J, r.point.x - p, step)) {
      r.status = InvertStatus_Singular;
      return r;
    }
    const SCALAR len = glmLength(step);
    if (len > SCALAR(1)) step *= SCALAR(1) / len;
    scale = SCALAR(1);
    k = 0;
  }
  return r;  // not reached
}

// Point inversion: the cell parameters of p (geometry only).
InvertResult invertPoint(CellView cell, SCALAR3 p, SCALAR3 guess, SCALAR eps, int maxIterations,
                         inout RayCounters counters) {
  return invert(cell, p, guess, eps, maxIterations, false, counters);
}

// Point evaluation (paper section 5): inversion plus the attribute at the point.
InvertResult invertPointWithAttribute(CellView cell, SCALAR3 p, SCALAR3 guess, SCALAR eps,
                                      int maxIterations, inout RayCounters counters) {
  return invert(cell, p, guess, eps, maxIterations, true, counters);
}

bool insideUnitCube(SCALAR3 u, SCALAR slack) {
  return u.x >= -slack && u.x <= SCALAR(1) + slack && u.y >= -slack && u.y <= SCALAR(1) + slack &&
         u.z >= -slack && u.z <= SCALAR(1) + slack;
}

#endif  // IGACAST_INVERT_GLSL
