// Ray-face intersection (paper section 6.3): Newton on the face from an initial
// guess, and the two ways of finding the guesses: sampling-based root isolation
// (rootiso) between the hull's entry and exit, or two starts at the hull's entry and
// exit (heuristic, at most two hits).
#pragma once

#include "kernel/face.h"
#include "kernel/face_miss.h"
#include "kernel/face_quarters.h"
#include "kernel/hermite.h"
#include "kernel/invert.h"
#include "kernel/ray.h"
#include "kernel/scene.h"
#include "kernel/trace.h"

namespace igacast {

inline constexpr int kMaxFaceHits = 8;

template <class T>
struct FaceHit {
  T t;               // depth along the ray
  Vec2<T> st;        // face parameters
  Vec3<T> tangents;  // C_s x C_t at the hit (orientation of the face there)
};

template <class T>
struct FaceHits {
  int count = 0;
  FaceHit<T> hit[kMaxFaceHits];
};

template <class T>
struct FaceNewtonResult {
  FaceHit<T> hit;
  T residual;
  bool converged;
};

inline constexpr int kFacePolishSteps = 4;

// Newton on face f: unknowns (s, t), equations the two planes that contain the ray,
// f_k = n_k . (C(s, t) - o) (eq. 4 restricted to the face, its own parameter fixed).
template <class T, class Trace>
inline FaceNewtonResult<T> intersectRayFace(const CellView<T>& cell, int f, const Ray<T>& ray,
                                            Vec2<T> st, T eps, int maxIterations,
                                            RayCounters& counters, Trace& trace) {
  FaceNewtonResult<T> r;
  r.converged = false;
  // Once within eps, further steps polish the root to the scalar's resolution (one
  // step where Newton converges quadratically, a few near tangential hits), so that
  // the hit does not depend on where Newton started (front ends give different
  // intervals and so different starts; their images must agree).
  FaceNewtonResult<T> best;
  int polish = -1;
  const T floor = T(16) * std::numeric_limits<T>::epsilon() *
                  (std::abs(ray.o.x) + std::abs(ray.o.y) + std::abs(ray.o.z));
  for (int it = 0;; ++it) {
    const FacePoint<T> p = evaluateFace(cell, f, st);
    ++counters.pointEvaluations;
    const Vec3<T> q = p.x - ray.o;
    const T f1 = glm::dot(ray.n1, q), f2 = glm::dot(ray.n2, q);
    r.residual = std::sqrt(f1 * f1 + f2 * f2);
    r.hit.t = glm::dot(ray.d, q);
    r.hit.st = st;
    r.hit.tangents = glm::cross(p.Cs, p.Ct);
    if constexpr (Trace::enabled)
      trace(TraceEvent::Newton, r.residual, r.hit.t, it, 1, Vec3<T>(st, T(0)));
    const T resolution = floor + T(16) * std::numeric_limits<T>::epsilon() * std::abs(r.hit.t);
    if (polish >= 0) {
      if (!(r.residual < best.residual)) return best;  // no further progress
      best = r;
      if (r.residual <= resolution || ++polish >= kFacePolishSteps) return best;
    }
    Vec2<T> step(T(0));
    const bool solved = solve2(glm::dot(ray.n1, p.Cs), glm::dot(ray.n1, p.Ct),
                               glm::dot(ray.n2, p.Cs), glm::dot(ray.n2, p.Ct), f1, f2, step);
    // Converged when the residual is below eps and so is the move the next Newton step
    // would make: near a tangential pair of roots a small residual alone can be far
    // from either root along the ray.
    const T move = solved ? glm::length(p.Cs * step.x + p.Ct * step.y) : T(0);
    if (polish < 0 && r.residual <= eps && move <= eps) {
      r.converged = true;
      best = r;
      polish = 0;
    }
    // At the resolution (Newton often overshoots into it): nothing left to polish.
    if (polish >= 0 && (!solved || move <= resolution)) return best;
    if (polish < 0 && (it >= maxIterations || !solved)) return r;
    if (!solved) return best;
    ++counters.newtonIterations;
    const T len = glm::length(step);
    if (len > T(0.5)) step *= T(0.5) / len;
    st -= step;
  }
}

// The bounding box [lo, hi] of face f's control points (cartesian), which holds the
// face (convex-hull property).
template <class T>
inline void faceControlBox(const CellView<T>& cell, int f, Vec3<T>& lo, Vec3<T>& hi) {
  const int a = faceAxisS(f), b = faceAxisT(f);
  lo = Vec3<T>(std::numeric_limits<T>::max());
  hi = Vec3<T>(-std::numeric_limits<T>::max());
  for (int j = 0; j <= cell.degree[b]; ++j)
    for (int i = 0; i <= cell.degree[a]; ++i) {
      int ijk[3];
      faceControlPoint(cell.degree, f, i, j, ijk);
      const T* q = cell.ctrl + 4 * controlIndex(cell, ijk[0], ijk[1], ijk[2]);
      const Vec3<T> p = Vec3<T>(q[0], q[1], q[2]) / q[3];
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
}

// The ray's interval inside face f's control-point box, grown by `pad` (world units)
// and by a little more than the rounding of its coordinates: [t0, t1], empty if t0 > t1.
// The box is the cell's faceBoxes entry where it has them (the same bits as
// faceControlBox: they were made by it), else made here.
template <class T>
inline void rayFaceBounds(const CellView<T>& cell, int f, const Ray<T>& ray, T pad, T& t0, T& t1) {
  Vec3<T> lo, hi;
  if (cell.faceBoxes) {
    const T* b = cell.faceBoxes + 6 * f;
    lo = Vec3<T>(b[0], b[1], b[2]);
    hi = Vec3<T>(b[3], b[4], b[5]);
  } else {
    faceControlBox(cell, f, lo, hi);
  }
  pad += T(64) * std::numeric_limits<T>::epsilon() *
         (glm::length(hi - lo) + glm::length(glm::abs(lo) + glm::abs(hi)));
  lo -= Vec3<T>(pad);
  hi += Vec3<T>(pad);
  rayBoxInterval(ray.o, ray.d, &lo.x, &hi.x, t0, t1);
}

namespace detail {

// [tIn, tOut] clipped to [c0, c1] (c0 <= c1), the face-parameter guesses interpolated to
// the new ends.
template <class T>
inline void clipInterval(T& tIn, T& tOut, Vec2<T>& stIn, Vec2<T>& stOut, T c0, T c1) {
  const T len = tOut - tIn;
  const Vec2<T> s0 = stIn, s1 = stOut;
  if (len > T(0)) {
    stIn = s0 + (s1 - s0) * ((c0 - tIn) / len);
    stOut = s0 + (s1 - s0) * ((c1 - tIn) / len);
  }
  tIn = c0;
  tOut = c1;
}

template <class T>
inline bool acceptFaceHit(const FaceNewtonResult<T>& r, T tIn, T tOut, T slackT,
                          const KernelOptions<T>& opt) {
  const T s = opt.domainSlack;
  return r.converged && r.hit.st.x >= -s && r.hit.st.x <= T(1) + s && r.hit.st.y >= -s &&
         r.hit.st.y <= T(1) + s && r.hit.t >= tIn - slackT && r.hit.t <= tOut + slackT;
}

// Whether r's hit is one of `hits` already (the same root reached twice): within dupT
// in depth and 1e-4 in the face's parameters.
template <class T>
inline bool knownFaceHit(const FaceHits<T>& hits, const FaceNewtonResult<T>& r, T dupT) {
  for (int k = 0; k < hits.count; ++k)
    if (std::abs(hits.hit[k].t - r.hit.t) <= dupT &&
        glm::length(hits.hit[k].st - r.hit.st) <= T(1e-4))
      return true;
  return false;
}

template <class T, class Trace>
inline void addFaceHit(FaceHits<T>& hits, const FaceNewtonResult<T>& r, T tIn, T tOut, T slackT,
                       T dupT, const KernelOptions<T>& opt, RayCounters& counters, Trace& trace,
                       int surface) {
  if (!acceptFaceHit(r, tIn, tOut, slackT, opt)) {
    if constexpr (Trace::enabled)
      trace(TraceEvent::FaceReject, r.hit.t, r.residual, surface, 0, Vec3<T>(r.hit.st, T(0)));
    return;
  }
  if (knownFaceHit(hits, r, dupT)) return;
  if (hits.count == kMaxFaceHits) {
    ++counters.anomalies;
    if constexpr (Trace::enabled)
      trace(TraceEvent::Anomaly, r.hit.t, r.residual, surface, kAnomalyFaceHitsFull,
            Vec3<T>(r.hit.st, T(0)));
    return;
  }
  hits.hit[hits.count++] = r.hit;
  ++counters.faceRoots;
  if constexpr (Trace::enabled)
    trace(TraceEvent::FaceRoot, r.hit.t, r.residual, surface, 0, Vec3<T>(r.hit.st, T(0)));
}

// One root-isolation sample: the ray point at t inverted in the cell, the signed
// distance g = u_d - side to the face's parameter plane and its derivative along the
// ray, dg/dt = (J^{-1} d)_d (eq. 11).
template <class T>
struct RootSample {
  T t, g, dg;
  Vec3<T> u, du;  // parameters and their derivative along the ray
  bool ok;
};

template <class T, class Trace>
inline RootSample<T> rootSample(const CellView<T>& cell, int f, const Ray<T>& ray, T t,
                                const Vec3<T>& guess, const KernelOptions<T>& opt,
                                RayCounters& counters, Trace& trace, int surface) {
  RootSample<T> s;
  s.t = t;
  const InvertResult<T> inv = invertPoint(
      cell, rayPoint(ray, t), guess, newtonTolerance(ray, t, opt.epsPx), opt.maxNewton, counters);
  ++counters.samples;
  s.u = inv.u;
  // Far outside the cell the polynomial map has other preimages of the point: such a
  // sample says nothing about this face.
  s.ok = inv.status == InvertStatus::Converged && insideUnitCube(inv.u, T(1));
  const int d = faceDirection(f);
  s.g = inv.u[d] - T(faceSide(f));
  Vec3<T> du(T(0));
  if (!solve3(inv.point.J, ray.d, du)) s.ok = false;
  s.du = du;
  s.dg = du[d];
  if constexpr (Trace::enabled) trace(TraceEvent::RootSample, t, s.g, surface, s.ok ? 1 : 0, s.u);
  return s;
}

// Newton on the face from st (clamped to the face grown by a half), to the Newton
// tolerance at the interval's start.
template <class T, class Trace>
inline FaceNewtonResult<T> faceNewton(const CellView<T>& cell, int f, const Ray<T>& ray, Vec2<T> st,
                                      T tIn, const KernelOptions<T>& opt, RayCounters& counters,
                                      Trace& trace) {
  st = glm::clamp(st, Vec2<T>(T(-0.5)), Vec2<T>(T(1.5)));
  return intersectRayFace(cell, f, ray, st, newtonTolerance(ray, tIn, opt.epsPx), opt.maxNewton,
                          counters, trace);
}

// Newton from the linearly interpolated root of a sign change between two samples.
// The root must lie in the bracket: if Newton lands outside it (it found another
// root), outside the face, on a root already found, or fails, the bracket is split on
// g and Newton starts again from the better guess, a few times (near collapsed edges
// the ray's parameters change fast and the linear guess is poor). A root already found
// counts as another: a sign change holds a root of its own, and a bracket that begins
// just past a root (within its pad) draws Newton back onto it (the cylindrical faces'
// ray 61 in tests/kernel_test.cpp lost its second root so).
template <class T, class Trace>
inline void refineBracket(const CellView<T>& cell, int f, const Ray<T>& ray, RootSample<T> a,
                          RootSample<T> b, T tIn, T tOut, T slackT, T dupT,
                          const KernelOptions<T>& opt, RayCounters& counters, Trace& trace,
                          int surface, FaceHits<T>& hits) {
  for (int refine = 0;; ++refine) {
    T w = a.g / (a.g - b.g);
    const Vec3<T> u = a.u + w * (b.u - a.u);
    const FaceNewtonResult<T> r =
        faceNewton(cell, f, ray, cellToFace(f, u), tIn, opt, counters, trace);
    // The bracket's ends are as good as the inversion's tolerance: a root within the
    // hits' resolution (dupT) of it is in it (disc_torus default at 128x128, pixel 18,92:
    // g = +1.9e-6 at the sample, the root 6e-5 before it, 2e-4 footprints).
    const T pad = T(1e-3) * (b.t - a.t) + T(1e-4) * footprint(ray, a.t) + dupT;
    const bool inBracket = r.hit.t >= a.t - pad && r.hit.t <= b.t + pad;
    if ((inBracket && acceptFaceHit(r, tIn, tOut, slackT, opt) && !knownFaceHit(hits, r, dupT)) ||
        refine == 4) {
      if (inBracket) addFaceHit(hits, r, tIn, tOut, slackT, dupT, opt, counters, trace, surface);
      return;
    }
    if constexpr (Trace::enabled)
      trace(TraceEvent::FaceReject, r.hit.t, r.residual, surface, 1, Vec3<T>(r.hit.st, T(0)));
    // Split where the line through the samples crosses zero, but never too close to
    // an end (so that the bracket shrinks).
    w = std::clamp(w, T(0.2), T(0.8));
    const T tm = a.t + w * (b.t - a.t);
    const RootSample<T> m =
        rootSample(cell, f, ray, tm, a.u + w * (b.u - a.u), opt, counters, trace, surface);
    if (!m.ok) return;
    // (A split's face parameters say nothing of where the ray crosses the face's plane:
    // no bracket is given up for them. MFEM's pipe lost a hit at s = 0.72 behind a split
    // half a cell from the plane at s = -0.35; the refinements' cap bounds the cost, 3%
    // more evaluations there, none elsewhere in the suite's views.)
    if ((m.g < T(0)) == (a.g < T(0)))
      a = m;
    else
      b = m;
  }
}

// Whether the face's net shows that the ray misses face f by more than the Newton
// tolerance at the interval's end (no point that Newton would accept is on the face).
template <class T, class Trace>
inline bool faceMissed(const CellView<T>& cell, int f, const Ray<T>& ray, T tIn, T tOut,
                       const KernelOptions<T>& opt, Trace& trace, int surface) {
  if (!rayMissesFace(cell, f, ray, newtonTolerance(ray, tOut, opt.epsPx))) return false;
  if constexpr (Trace::enabled) trace(TraceEvent::FaceMiss, tIn, tOut, surface, 0, Vec3<T>(T(0)));
  return true;
}

// Where the ray ends, as far as findFaceHits knows: at tStop (an opaque boundary hit
// already pending), or at the face's nearest hit so far where its hits end the ray
// (hitsEndRay).
template <class T>
inline T rayEndSoFar(const FaceHits<T>& hits, bool hitsEndRay, T tStop) {
  if (hitsEndRay)
    for (int k = 0; k < hits.count; ++k) tStop = std::min(tStop, hits.hit[k].t);
  return tStop;
}

}  // namespace detail

// All hits of the ray with face f of the cell inside the hull interval [tIn, tOut],
// whose hull fragments carry the face-parameter guesses stIn and stOut, up to where the
// ray ends: the sampling stops once past tStop (infinity: nowhere) or, where a hit of
// this face ends the ray (hitsEndRay: an opaque boundary), past its first hit.
template <class T, class Trace>
inline void findFaceHits(const CellView<T>& cell, int f, const Ray<T>& ray, T tIn, T tOut,
                         Vec2<T> stIn, Vec2<T> stOut, const KernelOptions<T>& opt, T tStop,
                         bool hitsEndRay, RayCounters& counters, Trace& trace, int surface,
                         FaceHits<T>& hits) {
  hits.count = 0;
  // Only where the ray is inside the face's control-point box can it meet the face: the
  // candidate interval is clipped to it (a loose proxy's interval, a grid's box, would
  // otherwise put samples far outside the cell, where the inversion is meaningless),
  // with the guesses interpolated to the new ends for the sampling (the heuristic's
  // Newton starts stay the front end's). The box is grown by the precision of the
  // front end's float depths, as the interval is below.
  const Vec2<T> startIn = stIn, startOut = stOut;
  {
    T b0, b1;
    rayFaceBounds(cell, f, ray, T(1e-6) * std::abs(tOut) + T(0.01) * footprint(ray, tIn), b0, b1);
    const T c0 = std::max(tIn, b0), c1 = std::min(tOut, b1);
    if (c0 > c1) return;
    detail::clipInterval(tIn, tOut, stIn, stOut, c0, c1);
  }
  // Where the interval is to be sampled (not a flat hull's, below) and the face has its
  // quarters' boxes (a curved face, in the vectorised kernel's arrays), it is clipped to
  // them too, with the same growth: a ray in a curved face's box but beside the face (a
  // grazing view's silhouettes) often meets none, or a shorter stretch of them, and each
  // root sample saved is an inversion (tricubic grazing at 512x512: 2.13M -> 1.34M
  // evaluations, the image the same). The scalar reference and the GLSL twin clip by the
  // face's box only. A clipped interval is sampled even where it becomes shorter than a
  // footprint: the flat-hull shortcut below holds for a flat hull, not for a stretch of a
  // curved one.
  bool sample = false;
  if (cell.faceQuarterIndex && cell.faceQuarterIndex[f] >= 0 &&
      opt.faces != FaceMethod::Heuristic && !(tOut - tIn < footprint(ray, tIn))) {
    sample = true;
    T q0, q1;
    rayQuarterBounds(
        cell.faceQuarterBoxes + size_t(kFaceQuarterBoxValues) * size_t(cell.faceQuarterIndex[f]),
        ray, T(1e-6) * std::abs(tOut) + T(0.01) * footprint(ray, tIn), q0, q1);
    const T c0 = std::max(tIn, q0), c1 = std::min(tOut, q1);
    if (c0 > c1) return;
    detail::clipInterval(tIn, tOut, stIn, stOut, c0, c1);
  }
  // A face touches its hull at its corner control points, so a hit can sit exactly at
  // the interval's ends (and the front end stores them in float): sample a little
  // beyond both.
  {
    const T pad = T(1e-3) * (tOut - tIn) + T(1e-6) * std::abs(tOut) + T(0.01) * footprint(ray, tIn);
    tIn = std::max(tIn - pad, ray.tNear);
    tOut += pad;
  }
  const T fpIn = footprint(ray, tIn);
  const T slackT = fpIn + T(1e-3) * (tOut - tIn);
  const T dupT = T(4) * opt.epsPx * fpIn + T(1e-9) * tOut;
  if (opt.faces == FaceMethod::Heuristic) {
    detail::addFaceHit(hits, detail::faceNewton(cell, f, ray, startIn, tIn, opt, counters, trace),
                       tIn, tOut, slackT, dupT, opt, counters, trace, surface);
    detail::addFaceHit(hits, detail::faceNewton(cell, f, ray, startOut, tIn, opt, counters, trace),
                       tIn, tOut, slackT, dupT, opt, counters, trace, surface);
    return;
  }
  // Flat-hull shortcut (a top view of a flat hull holds at most one hit): no sampling,
  // Newton from the mean of the two fragments' guesses.
  if (!sample && tOut - tIn < fpIn) {
    detail::addFaceHit(
        hits, detail::faceNewton(cell, f, ray, T(0.5) * (stIn + stOut), tIn, opt, counters, trace),
        tIn, tOut, slackT, dupT, opt, counters, trace, surface);
    return;
  }
  const int n = std::max(std::max(cell.degree[faceAxisS(f)], cell.degree[faceAxisT(f)]), 1);
  const T maxStep = (tOut - tIn) / T(n);  // section 8: S / n for the sampled interval
  detail::RootSample<T> prev =
      detail::rootSample(cell, f, ray, tIn, faceToCell(f, stIn), opt, counters, trace, surface);
  int samples = 1;
  // Where a sample fails to invert, the ray may pass outside the cell, and each further
  // failed inversion or transition Newton costs up to maxNewton evaluations: at the
  // first one (while no hit is found) the face's net is asked whether the ray misses
  // the face by more than the Newton tolerance (face_miss.h). Asked of every interval,
  // the test costs more than it saves where rays hit (turbine wake); asked here, it
  // cuts the evaluations of tricubic grazing from 10.6M to 3.2M.
  bool missTested = false;
  if (!prev.ok) {
    missTested = true;
    if (detail::faceMissed(cell, f, ray, tIn, tOut, opt, trace, surface)) return;
  }
  // prev is the last sample that inverted (while none has, the last sample: prev.ok
  // tells whether any has); at and lastOk are the last sample's depth and whether it
  // inverted.
  T at = prev.t;
  bool lastOk = prev.ok;
  // The sampling stops where the ray ends (early ray termination inside root
  // isolation). Every later hit is found in a bracket, or by a transition Newton, that
  // starts at the last sample that inverted (before any has, anywhere from tIn), its
  // ends widened by at most refineBracket's pad, which stopMargin bounds: once that
  // sample is past the ray's end by stopMargin no later hit can change the pixel: every
  // channel but the evaluation count stays the same to the bit (tests/face_stop_test.cpp;
  // where the pending hits overflow, an anomaly, fewer hits can change when the nearest
  // is forced out).
  const T stopMargin = T(1e-3) * (tOut - tIn) + T(1e-3) * footprint(ray, tOut) + dupT;
  while (at < tOut) {
    {
      const T end = detail::rayEndSoFar(hits, hitsEndRay, tStop);
      const T from = prev.ok ? prev.t : tIn;
      if (from - stopMargin > end) {
        if constexpr (Trace::enabled) trace(TraceEvent::FaceStop, from, end, surface, 0, prev.u);
        break;
      }
    }
    if (++samples > opt.maxSamples) {
      ++counters.anomalies;
      if constexpr (Trace::enabled)
        trace(TraceEvent::Anomaly, at, tOut, surface, kAnomalyRootSampleCap, prev.u);
      break;
    }
    // Next sample: just past the linearly extrapolated face crossing (offset of one
    // projected pixel), unless that is behind us or further than the step limit.
    // The offset is one projected pixel, but at most half the step limit: on coarse
    // images a pixel can be longer than the whole hull interval.
    // After a failed inversion (no derivative to extrapolate with) a quarter of the
    // limit from it: a pair of close roots must not hide between it and the next good
    // sample, and a run of points without a preimage in the cell (past a singular
    // corner) costs a few samples, not one per pixel footprint.
    T step = lastOk ? maxStep : T(0.25) * maxStep;
    if (lastOk && prev.dg != T(0)) {
      const T delta = -prev.g / prev.dg;
      if (delta >= T(0) && delta <= maxStep)
        step = delta + std::min(footprint(ray, prev.t), T(0.5) * maxStep);
    }
    const T t = std::min(at + std::max(step, fpIn * T(1e-3)), tOut);
    const Vec3<T> guess =
        prev.ok ? detail::extrapolateParameters(prev.u, prev.du, t - prev.t) : faceToCell(f, stOut);
    const detail::RootSample<T> cur =
        detail::rootSample(cell, f, ray, t, guess, opt, counters, trace, surface);
    if (!cur.ok && !missTested && hits.count == 0) {
      missTested = true;
      if (detail::faceMissed(cell, f, ray, tIn, tOut, opt, trace, surface)) return;
    }
    if (prev.ok && cur.ok) {
      if ((prev.g < T(0)) != (cur.g < T(0))) {
        detail::refineBracket(cell, f, ray, prev, cur, tIn, tOut, slackT, dupT, opt, counters,
                              trace, surface, hits);
      } else if (opt.cubicCheck) {
        const T h = cur.t - prev.t;
        const T s = cubicMissedCrossing(prev.g, prev.dg, cur.g, cur.dg, h);
        if (s > T(0)) {
          const detail::RootSample<T> mid = detail::rootSample(
              cell, f, ray, prev.t + s * h, detail::extrapolateParameters(prev.u, prev.du, s * h),
              opt, counters, trace, surface);
          ++samples;
          if (mid.ok && (mid.g < T(0)) != (prev.g < T(0))) {
            detail::refineBracket(cell, f, ray, prev, mid, tIn, tOut, slackT, dupT, opt, counters,
                                  trace, surface, hits);
            detail::refineBracket(cell, f, ray, mid, cur, tIn, tOut, slackT, dupT, opt, counters,
                                  trace, surface, hits);
          }
        }
      }
    }
    // Near a singular edge points of the ray may have no preimage in the cell (the
    // polynomial map folds there): where a run of samples that fail to invert begins or
    // ends, the ray can cross the face with no sign change to show it. Newton from the
    // good sample's parameters on the face looks for the crossing, accepted between the
    // good sample and the failed one beside it, or anywhere before the first good
    // sample, each end widened by the hits' resolution (dupT): the sample's parameters
    // are as good as the inversion's tolerance, and a crossing within it reads as
    // behind the sample (disc_torus default at 64x64, pixel 7,34: g = -7.5e-4 at the
    // sample, the hit 5e-5 after it, 6e-4 footprints).
    if (cur.ok != lastOk) {
      const detail::RootSample<T>& good = cur.ok ? cur : prev;
      const FaceNewtonResult<T> r =
          detail::faceNewton(cell, f, ray, cellToFace(f, good.u), tIn, opt, counters, trace);
      const T lo = cur.ok ? (prev.ok ? at : tIn) : prev.t;
      if (r.hit.t >= lo - dupT && r.hit.t <= cur.t + dupT)
        detail::addFaceHit(hits, r, tIn, tOut, slackT, dupT, opt, counters, trace, surface);
    }
    if (cur.ok || !prev.ok) prev = cur;  // a failed one keeps the last good sample
    at = cur.t;
    lastOk = cur.ok;
  }
}

}  // namespace igacast
