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

// enum class InvertStatus : uint8_t
const int InvertStatus_Converged = 0;
const int InvertStatus_NotConverged = 1;
const int InvertStatus_Singular = 2;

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

// detail::invert<T, withAttr>: Newton from `guess` until |C(u) - p| <= eps or
// maxIterations. A step that increases the residual is halved (up to 4 times);
// parameter steps are capped at 1.
//
// The same evaluations in the same order as the C++, written as one loop around the
// one call of evaluateFor: Mesa inlines every call, so each call site of an evaluation
// is a copy of it, and a shader with the walk's hundreds of copies does not compile in
// reasonable time or memory. The loop's first pass is the C++'s evaluation at the
// guess; each later pass one try of the step-halving loop.
InvertResult invert(CellView cell, SCALAR3 p, SCALAR3 guess, SCALAR eps, int maxIterations,
                    bool withAttr, inout RayCounters counters) {
  InvertResult r;
  r.u = guess;
  r.iterations = 0;
  r.status = InvertStatus_NotConverged;
  bool first = true;
  SCALAR3 step = SCALAR3(SCALAR(0));  // the C++ leaves it uninitialised; solve3 sets it
  SCALAR scale = SCALAR(1);
  int k = 0;
  for (;;) {
    const SCALAR3 u = first ? r.u : r.u - scale * step;
    const CellSample q = evaluateFor(cell, u, withAttr);
    ++counters.pointEvaluations;
    const SCALAR res = glmLength(q.x - p);
    if (first) {
      r.point = q;
      r.residual = res;
      first = false;
    } else if (res < r.residual || k == 4) {
      r.u = u;
      r.point = q;
      r.residual = res;
    } else {
      scale *= SCALAR(0.5LF);
      ++k;
      continue;
    }
    // The C++'s while: the next Newton iteration, if any.
    if (!(r.residual > eps && r.iterations < maxIterations)) break;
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
  if (r.residual <= eps) r.status = InvertStatus_Converged;
  return r;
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
