// GLSL twin of src/kernel/face_hits.h: ray-face intersection (paper section 6.3),
// Newton on the face from an initial guess, and the two ways of finding the guesses:
// sampling-based root isolation (rootiso) between the hull's entry and exit, or two
// starts at the hull's entry and exit (heuristic, at most two hits). The same steps in
// the same order as the C++; the Trace parameter is gone (trace.glsl's
// IGACAST_TRACE_EVENT). std::max(a, b) is a < b ? b : a, std::min(a, b) b < a ? b : a,
// glm's vector min / max / clamp the same per component; dot, cross and length are
// glm's (glm.glsl, and glmDot / glmLength of a 2-vector below). SCALAR: scalar.glsl.
//
// Reads the scene through cell.glsl (the face's control points, the cell evaluation).
//
// Every product of a constant and a footprint is exactMul (docs/gpu.md): Mesa's NIR
// rewrites an unmarked c * (a * b), footprint's a * b used once, as (a * c) * b, which
// rounds differently; a `precise` (NoContraction) product is exact in NIR, where that
// rule does not apply. The `precise` sits in the small function: on a local of
// findFaceHits, glslang's precise propagation over the inlined-size body ran out of
// memory (over 3 GB).
#ifndef IGACAST_FACE_HITS_GLSL
#define IGACAST_FACE_HITS_GLSL

#include "evaluate.glsl"
#include "face.glsl"
#include "face_miss.glsl"
#include "glm.glsl"
#include "hermite.glsl"
#include "invert.glsl"
#include "linalg.glsl"
#include "options.glsl"
#include "ray.glsl"
#include "scene.glsl"
#include "trace.glsl"

// kernel/face_hits.h's limits, passed by the shader build (shaders.cmake).
#ifndef IGACAST_MAX_FACE_HITS
#error "IGACAST_MAX_FACE_HITS comes from src/kernel/face_hits.h through src/gpu/shaders.cmake"
#endif
#ifndef IGACAST_FACE_POLISH_STEPS
#error "IGACAST_FACE_POLISH_STEPS comes from src/kernel/face_hits.h through src/gpu/shaders.cmake"
#endif
const int kMaxFaceHits = IGACAST_MAX_FACE_HITS;
const int kFacePolishSteps = IGACAST_FACE_POLISH_STEPS;

// std::numeric_limits<SCALAR>::max(), exactly.
#if SCALAR_IS_DOUBLE
const double kScalarMax = 1.7976931348623157081452742373170435679807056752584e308LF;  // (2-2^-52) 2^1023
#else
const float kScalarMax = 3.4028234663852885981170418348451692544e38;  // (2-2^-23) 2^127
#endif

// glm's dot and length of a 2-vector (func_geometric.inl: tmp = a * b; tmp.x + tmp.y).
SCALAR glmDot(SCALAR2 a, SCALAR2 b) {
  const SCALAR2 tmp = a * b;
  return tmp.x + tmp.y;
}
SCALAR glmLength(SCALAR2 v) {
  return sqrt(glmDot(v, v));
}

struct FaceHit {
  SCALAR t;          // depth along the ray
  SCALAR2 st;        // face parameters
  SCALAR3 tangents;  // C_s x C_t at the hit (orientation of the face there)
};

struct FaceHits {
  int count;
  FaceHit hit[kMaxFaceHits];
};

struct FaceNewtonResult {
  FaceHit hit;
  SCALAR residual;
  bool converged;
};

// Newton on face f: unknowns (s, t), equations the two planes that contain the ray,
// f_k = n_k . (C(s, t) - o) (eq. 4 restricted to the face, its own parameter fixed).
// Once within eps, further steps polish the root to the scalar's resolution. (The
// C++'s local `floor` is `lowest` here: floor is a GLSL built-in.)
FaceNewtonResult intersectRayFace(CellView cell, int f, Ray ray, SCALAR2 st, SCALAR eps,
                                  int maxIterations, inout RayCounters counters) {
  FaceNewtonResult r;
  r.converged = false;
  FaceNewtonResult best;
  int polish = -1;
  const SCALAR lowest =
      SCALAR(16) * kScalarEpsilon * (abs(ray.o.x) + abs(ray.o.y) + abs(ray.o.z));
  for (int it = 0;; ++it) {
    const FacePoint p = evaluateFace(cell, f, st);
    ++counters.pointEvaluations;
    const SCALAR3 q = p.x - ray.o;
    const SCALAR f1 = glmDot(ray.n1, q), f2 = glmDot(ray.n2, q);
    r.residual = sqrt(f1 * f1 + f2 * f2);
    r.hit.t = glmDot(ray.d, q);
    r.hit.st = st;
    r.hit.tangents = glmCross(p.Cs, p.Ct);
    IGACAST_TRACE_EVENT(TraceEvent_Newton, r.residual, r.hit.t, it, 1, SCALAR3(st, SCALAR(0)));
    const SCALAR resolution = lowest + SCALAR(16) * kScalarEpsilon * abs(r.hit.t);
    if (polish >= 0) {
      if (!(r.residual < best.residual)) return best;  // no further progress
      best = r;
      if (r.residual <= resolution || ++polish >= kFacePolishSteps) return best;
    }
    SCALAR2 step = SCALAR2(SCALAR(0));
    const bool solved = solve2(glmDot(ray.n1, p.Cs), glmDot(ray.n1, p.Ct), glmDot(ray.n2, p.Cs),
                               glmDot(ray.n2, p.Ct), f1, f2, step);
    // Converged when the residual is below eps and so is the move the next Newton step
    // would make.
    const SCALAR move = solved ? glmLength(p.Cs * step.x + p.Ct * step.y) : SCALAR(0);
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
    const SCALAR len = glmLength(step);
    if (len > SCALAR(0.5LF)) step *= SCALAR(0.5LF) / len;
    st -= step;
  }
  return r;  // not reached
}

// The bounding box [lo, hi] of face f's control points (cartesian).
void faceControlBox(CellView cell, int f, out SCALAR3 lo, out SCALAR3 hi) {
  const int a = faceAxisS(f), b = faceAxisT(f);
  lo = SCALAR3(kScalarMax);
  hi = SCALAR3(-kScalarMax);
  for (int j = 0; j <= cell.degree[b]; ++j)
    for (int i = 0; i <= cell.degree[a]; ++i) {
      int ijk[3];
      faceControlPoint(cell.degree, f, i, j, ijk);
      const uint q = cell.ctrl + 4u * uint(controlIndex(cell, ijk[0], ijk[1], ijk[2]));
      const SCALAR3 p =
          SCALAR3(sceneCtrl[q], sceneCtrl[q + 1u], sceneCtrl[q + 2u]) / sceneCtrl[q + 3u];
      for (int k = 0; k < 3; ++k) {
        lo[k] = p[k] < lo[k] ? p[k] : lo[k];  // glm::min(lo, p)
        hi[k] = hi[k] < p[k] ? p[k] : hi[k];  // glm::max(hi, p)
      }
    }
}

// The ray's interval inside face f's control-point box, grown by `pad` and by a little
// more than the rounding of its coordinates: [t0, t1], empty if t0 > t1.
void rayFaceBounds(CellView cell, int f, Ray ray, SCALAR pad, out SCALAR t0, out SCALAR t1) {
  SCALAR3 lo, hi;
  faceControlBox(cell, f, lo, hi);
  pad += SCALAR(64) * kScalarEpsilon * (glmLength(hi - lo) + glmLength(abs(lo) + abs(hi)));
  lo -= SCALAR3(pad);
  hi += SCALAR3(pad);
  rayBoxInterval(ray.o, ray.d, lo, hi, t0, t1);
}

// detail::acceptFaceHit
bool acceptFaceHit(FaceNewtonResult r, SCALAR tIn, SCALAR tOut, SCALAR slackT, KernelOptions opt) {
  const SCALAR s = opt.domainSlack;
  return r.converged && r.hit.st.x >= -s && r.hit.st.x <= SCALAR(1) + s && r.hit.st.y >= -s &&
         r.hit.st.y <= SCALAR(1) + s && r.hit.t >= tIn - slackT && r.hit.t <= tOut + slackT;
}

// detail::knownFaceHit: whether r's hit is one of hits already (the same root reached
// twice).
bool knownFaceHit(FaceHits hits, FaceNewtonResult r, SCALAR dupT) {
  for (int k = 0; k < hits.count; ++k)
    if (abs(hits.hit[k].t - r.hit.t) <= dupT &&
        glmLength(hits.hit[k].st - r.hit.st) <= SCALAR(1e-4LF))
      return true;
  return false;
}

// detail::addFaceHit
void addFaceHit(inout FaceHits hits, FaceNewtonResult r, SCALAR tIn, SCALAR tOut, SCALAR slackT,
                SCALAR dupT, KernelOptions opt, inout RayCounters counters, int surface) {
  if (!acceptFaceHit(r, tIn, tOut, slackT, opt)) {
    IGACAST_TRACE_EVENT(TraceEvent_FaceReject, r.hit.t, r.residual, surface, 0,
                        SCALAR3(r.hit.st, SCALAR(0)));
    return;
  }
  if (knownFaceHit(hits, r, dupT)) return;
  if (hits.count == kMaxFaceHits) {
    ++counters.anomalies;
    IGACAST_TRACE_EVENT(TraceEvent_Anomaly, r.hit.t, r.residual, surface, kAnomalyFaceHitsFull,
                        SCALAR3(r.hit.st, SCALAR(0)));
    return;
  }
  hits.hit[hits.count++] = r.hit;
  ++counters.faceRoots;
  IGACAST_TRACE_EVENT(TraceEvent_FaceRoot, r.hit.t, r.residual, surface, 0,
                      SCALAR3(r.hit.st, SCALAR(0)));
}

// detail::RootSample: one root-isolation sample, the ray point at t inverted in the
// cell, the signed distance g = u_d - side to the face's parameter plane and its
// derivative along the ray, dg/dt = (J^{-1} d)_d (eq. 11).
struct RootSample {
  SCALAR t, g, dg;
  SCALAR3 u, du;  // parameters and their derivative along the ray
  bool ok;
};

// detail::rootSample
RootSample rootSample(CellView cell, int f, Ray ray, SCALAR t, SCALAR3 guess, KernelOptions opt,
                      inout RayCounters counters, int surface) {
  RootSample s;
  s.t = t;
  const InvertResult inv = invertPoint(cell, rayPoint(ray, t), guess,
                                       newtonTolerance(ray, t, opt.epsPx), opt.maxNewton, counters);
  ++counters.samples;
  s.u = inv.u;
  // Far outside the cell the polynomial map has other preimages of the point.
  s.ok = inv.status == InvertStatus_Converged && insideUnitCube(inv.u, SCALAR(1));
  const int d = faceDirection(f);
  s.g = inv.u[d] - SCALAR(faceSide(f));
  SCALAR3 du = SCALAR3(SCALAR(0));
  if (!solve3(inv.point.J, ray.d, du)) s.ok = false;
  s.du = du;
  s.dg = du[d];
  IGACAST_TRACE_EVENT(TraceEvent_RootSample, t, s.g, surface, s.ok ? 1 : 0, s.u);
  return s;
}

// detail::faceNewton: Newton on the face from st (clamped to the face grown by a
// halfStep, glm::clamp = min(max(st, lo), hi) per component), to the Newton tolerance at
// the interval's start.
FaceNewtonResult faceNewton(CellView cell, int f, Ray ray, SCALAR2 st, SCALAR tIn,
                            KernelOptions opt, inout RayCounters counters) {
  for (int k = 0; k < 2; ++k) {
    const SCALAR lo = SCALAR(-0.5LF), hi = SCALAR(1.5LF);
    const SCALAR m = st[k] < lo ? lo : st[k];
    st[k] = hi < m ? hi : m;
  }
  return intersectRayFace(cell, f, ray, st, newtonTolerance(ray, tIn, opt.epsPx), opt.maxNewton,
                          counters);
}

// detail::faceMissed
bool faceMissed(CellView cell, int f, Ray ray, SCALAR tIn, SCALAR tOut, KernelOptions opt,
                int surface) {
  if (!rayMissesFace(cell, f, ray, newtonTolerance(ray, tOut, opt.epsPx))) return false;
  IGACAST_TRACE_EVENT(TraceEvent_FaceMiss, tIn, tOut, surface, 0, SCALAR3(SCALAR(0)));
  return true;
}

// detail::rayEndSoFar
SCALAR rayEndSoFar(FaceHits hits, bool hitsEndRay, SCALAR tStop) {
  if (hitsEndRay)
    for (int k = 0; k < hits.count; ++k)
      tStop = hits.hit[k].t < tStop ? hits.hit[k].t : tStop;  // std::min
  return tStop;
}

// findFaceHits below is the C++'s findFaceHits with detail::refineBracket written as
// states of one loop: Mesa inlines every call, so each call site of faceNewton (a
// Newton loop of face evaluations) or rootSample (an inversion) is a copy of it, and
// the C++'s six sites of each made the cast shader take minutes to compile on
// lavapipe. Here each is called from one place, in the same order with the same
// arguments as the C++ calls them.
const int kFhHeuristicIn = 0, kFhHeuristicOut = 1, kFhFlat = 2, kFhFirstSample = 3,
          kFhNextSample = 4, kFhAfterSample = 5, kFhAfterMid = 6, kFhAdvance = 7,
          kFhRefineNewton = 8, kFhRefineAfterNewton = 9, kFhRefineAfterSample = 10,
          kFhRefineSecond = 11, kFhEntryNewton = 12, kFhDone = 13, kFhTransition = 14;

// All hits of the ray with face f of the cell inside the hull interval [tIn, tOut],
// whose hull fragments carry the face-parameter guesses stIn and stOut, up to where the
// ray ends: past tStop or, where hitsEndRay, past the face's first hit.
void findFaceHits(CellView cell, int f, Ray ray, SCALAR tIn, SCALAR tOut, SCALAR2 stIn,
                  SCALAR2 stOut, KernelOptions opt, SCALAR tStop, bool hitsEndRay,
                  inout RayCounters counters, int surface, out FaceHits hits) {
  hits.count = 0;
  // The candidate interval clipped to the face's control-point box, the guesses
  // interpolated to the new ends for the sampling.
  const SCALAR2 startIn = stIn, startOut = stOut;
  {
    SCALAR b0, b1;
    const SCALAR boxPad = SCALAR(1e-6LF) * abs(tOut) + exactMul(SCALAR(0.01LF), footprint(ray, tIn));
    rayFaceBounds(cell, f, ray, boxPad, b0, b1);
    const SCALAR c0 = tIn < b0 ? b0 : tIn, c1 = b1 < tOut ? b1 : tOut;
    if (c0 > c1) return;
    const SCALAR len = tOut - tIn;
    const SCALAR2 s0 = stIn, s1 = stOut;
    if (len > SCALAR(0)) {
      stIn = s0 + (s1 - s0) * ((c0 - tIn) / len);
      stOut = s0 + (s1 - s0) * ((c1 - tIn) / len);
    }
    tIn = c0;
    tOut = c1;
  }
  // Sample a little beyond both ends.
  {
    const SCALAR pad = SCALAR(1e-3LF) * (tOut - tIn) + SCALAR(1e-6LF) * abs(tOut) +
                       exactMul(SCALAR(0.01LF), footprint(ray, tIn));
    const SCALAR t0 = tIn - pad;
    tIn = t0 < ray.tNear ? ray.tNear : t0;
    tOut += pad;
  }
  const SCALAR fpIn = footprint(ray, tIn);
  const SCALAR slackT = fpIn + SCALAR(1e-3LF) * (tOut - tIn);
  const SCALAR dupT = SCALAR(4) * opt.epsPx * fpIn + SCALAR(1e-9LF) * tOut;
  const int ns = cell.degree[faceAxisS(f)], nt = cell.degree[faceAxisT(f)];
  const int n0 = ns < nt ? nt : ns;
  const int n = n0 < 1 ? 1 : n0;
  const SCALAR maxStep = (tOut - tIn) / SCALAR(n);  // section 8: S / n
  const SCALAR stopMargin = SCALAR(1e-3LF) * (tOut - tIn) +
                            exactMul(SCALAR(1e-3LF), footprint(ray, tOut)) + dupT;

  int state = opt.faces == FaceMethod_Heuristic ? kFhHeuristicIn
              : tOut - tIn < fpIn               ? kFhFlat  // flat-hull shortcut
                                                : kFhFirstSample;
  // The requests of a state: Newton from reqSt, or a root sample at reqT from reqGuess;
  // their results for the next state.
  bool wantNewton = false, wantSample = false;
  SCALAR2 reqSt = SCALAR2(SCALAR(0));
  SCALAR reqT = SCALAR(0);
  SCALAR3 reqGuess = SCALAR3(SCALAR(0));
  FaceNewtonResult newton;
  RootSample sampled;
  // The sampling loop's state, and refineBracket's (bracket a, b; its continuation).
  RootSample prev, cur, mid, a, b;
  int samples = 0, refine = 0, afterRefine = kFhTransition;
  // prev is the last sample that inverted (while none has, the last sample: prev.ok
  // tells whether any has); at and lastOk are the last sample's depth and whether it
  // inverted.
  SCALAR at = SCALAR(0);
  bool lastOk = false;
  bool missTested = false;
  SCALAR w = SCALAR(0);
  for (;;) {
    wantNewton = false;
    wantSample = false;
    if (state == kFhDone) {
      return;
    } else if (state == kFhHeuristicIn) {
      // Heuristic: two Newton starts, the hull's entry and exit.
      reqSt = startIn;
      wantNewton = true;
    } else if (state == kFhHeuristicOut) {
      addFaceHit(hits, newton, tIn, tOut, slackT, dupT, opt, counters, surface);
      reqSt = startOut;
      wantNewton = true;
    } else if (state == kFhFlat) {
      reqSt = SCALAR(0.5LF) * (stIn + stOut);
      wantNewton = true;
    } else if (state == kFhFirstSample) {
      reqT = tIn;
      reqGuess = faceToCell(f, stIn);
      wantSample = true;
    } else if (state == kFhNextSample) {
      if (!(at < tOut)) {
        state = kFhDone;
        continue;
      }
      // Where the ray ends (the C++'s stopMargin explains the margin).
      const SCALAR end = rayEndSoFar(hits, hitsEndRay, tStop);
      const SCALAR from = prev.ok ? prev.t : tIn;
      if (from - stopMargin > end) {
        IGACAST_TRACE_EVENT(TraceEvent_FaceStop, from, end, surface, 0, prev.u);
        state = kFhDone;
        continue;
      }
      if (++samples > opt.maxSamples) {
        ++counters.anomalies;
        IGACAST_TRACE_EVENT(TraceEvent_Anomaly, at, tOut, surface, kAnomalyRootSampleCap, prev.u);
        state = kFhDone;
        continue;
      }
      // Next sample: just past the linearly extrapolated face crossing, unless that is
      // behind us or further than the step limit; a quarter of the limit from a
      // failed inversion.
      SCALAR step = lastOk ? maxStep : SCALAR(0.25LF) * maxStep;
      if (lastOk && prev.dg != SCALAR(0)) {
        const SCALAR delta = -prev.g / prev.dg;
        if (delta >= SCALAR(0) && delta <= maxStep) {
          const SCALAR fp = footprint(ray, prev.t), halfStep = SCALAR(0.5LF) * maxStep;
          step = delta + (halfStep < fp ? halfStep : fp);
        }
      }
      const SCALAR least = exactMul(fpIn, SCALAR(1e-3LF));
      const SCALAR ahead = at + (step < least ? least : step);
      reqT = tOut < ahead ? tOut : ahead;
      reqGuess = prev.ok ? extrapolateParameters(prev.u, prev.du, reqT - prev.t)
                         : faceToCell(f, stOut);
      wantSample = true;
    } else if (state == kFhAfterSample) {
      cur = sampled;
      state = kFhTransition;
      if (prev.ok && cur.ok) {
        if ((prev.g < SCALAR(0)) != (cur.g < SCALAR(0))) {
          a = prev, b = cur, refine = 0, afterRefine = kFhTransition;  // refineBracket(prev, cur)
          state = kFhRefineNewton;
        } else if (opt.cubicCheck) {
          const SCALAR h = cur.t - prev.t;
          const SCALAR sc = cubicMissedCrossing(prev.g, prev.dg, cur.g, cur.dg, h);
          if (sc > SCALAR(0)) {
            reqT = prev.t + sc * h;
            reqGuess = extrapolateParameters(prev.u, prev.du, sc * h);
            wantSample = true;
            state = kFhAfterMid;
          }
        }
      }
      if (!wantSample) continue;
    } else if (state == kFhAfterMid) {
      ++samples;
      state = kFhTransition;
      if (mid.ok && (mid.g < SCALAR(0)) != (prev.g < SCALAR(0))) {
        a = prev, b = mid, refine = 0, afterRefine = kFhRefineSecond;  // refineBracket(prev, mid)
        state = kFhRefineNewton;
      }
      continue;
    } else if (state == kFhRefineSecond) {
      a = mid, b = cur, refine = 0, afterRefine = kFhTransition;  // refineBracket(mid, cur)
      state = kFhRefineNewton;
      continue;
    } else if (state == kFhTransition) {
      // Near a singular edge points of the ray may have no preimage in the cell: where a
      // run of samples that fail to invert begins or ends, Newton from the good
      // sample's parameters on the face looks for a crossing with no sign change to
      // show it.
      state = kFhAdvance;
      if (cur.ok == lastOk) continue;
      reqSt = cellToFace(f, cur.ok ? cur.u : prev.u);
      wantNewton = true;
      state = kFhEntryNewton;
    } else if (state == kFhAdvance) {
      if (cur.ok || !prev.ok) prev = cur;  // a failed one keeps the last good sample
      at = cur.t;
      lastOk = cur.ok;
      state = kFhNextSample;
      continue;
    } else if (state == kFhRefineNewton) {
      // refineBracket: Newton from the linearly interpolated root of the sign change.
      w = a.g / (a.g - b.g);
      const SCALAR3 u = exactLerp(a.u, b.u, w);  // a.u + w (b.u - a.u) (linalg.glsl)
      reqSt = cellToFace(f, u);
      wantNewton = true;
    } else if (state == kFhRefineAfterNewton) {
      const FaceNewtonResult r = newton;
      const SCALAR pad =
          SCALAR(1e-3LF) * (b.t - a.t) + exactMul(SCALAR(1e-4LF), footprint(ray, a.t)) + dupT;
      const bool inBracket = r.hit.t >= a.t - pad && r.hit.t <= b.t + pad;
      if ((inBracket && acceptFaceHit(r, tIn, tOut, slackT, opt) && !knownFaceHit(hits, r, dupT)) ||
          refine == 4) {
        if (inBracket) addFaceHit(hits, r, tIn, tOut, slackT, dupT, opt, counters, surface);
        state = afterRefine;
        continue;
      }
      IGACAST_TRACE_EVENT(TraceEvent_FaceReject, r.hit.t, r.residual, surface, 1,
                          SCALAR3(r.hit.st, SCALAR(0)));
      // Split where the line through the samples crosses zero, but never too close to
      // an end (std::clamp(w, 0.2, 0.8)).
      w = w < SCALAR(0.2LF) ? SCALAR(0.2LF) : (SCALAR(0.8LF) < w ? SCALAR(0.8LF) : w);
      reqT = exactLerp(a.t, b.t, w);
      reqGuess = exactLerp(a.u, b.u, w);
      wantSample = true;
    } else if (state == kFhRefineAfterSample) {
      const RootSample m = sampled;
      state = afterRefine;
      if (!m.ok) continue;
      if ((m.g < SCALAR(0)) == (a.g < SCALAR(0)))
        a = m;
      else
        b = m;
      ++refine;
      state = kFhRefineNewton;
      continue;
    }

    // The one call of each.
    if (wantNewton) newton = faceNewton(cell, f, ray, reqSt, tIn, opt, counters);
    if (wantSample) sampled = rootSample(cell, f, ray, reqT, reqGuess, opt, counters, surface);
    // At the first sample that fails to invert, the first or a next one, while no hit is
    // found: the face's net asked whether the ray misses the face (the C++ asks after
    // its first sample and after each next one).
    if (wantSample && (state == kFhFirstSample || state == kFhNextSample) && !sampled.ok &&
        !missTested && hits.count == 0) {
      missTested = true;
      if (faceMissed(cell, f, ray, tIn, tOut, opt, surface)) return;
    }

    // Where each request's result goes.
    if (state == kFhHeuristicIn) {
      state = kFhHeuristicOut;
    } else if (state == kFhHeuristicOut || state == kFhFlat) {
      addFaceHit(hits, newton, tIn, tOut, slackT, dupT, opt, counters, surface);
      state = kFhDone;
    } else if (state == kFhFirstSample) {
      prev = sampled;
      samples = 1;
      at = prev.t;
      lastOk = prev.ok;
      state = kFhNextSample;
    } else if (state == kFhNextSample) {
      state = kFhAfterSample;
    } else if (state == kFhAfterMid) {
      mid = sampled;
    } else if (state == kFhRefineNewton) {
      state = kFhRefineAfterNewton;
    } else if (state == kFhRefineAfterNewton) {
      state = kFhRefineAfterSample;
    } else if (state == kFhEntryNewton) {
      // Between the good sample and the failed one beside it, or before the first good
      // sample, to the hits' resolution.
      const SCALAR lo = cur.ok ? (prev.ok ? at : tIn) : prev.t;
      if (newton.hit.t >= lo - dupT && newton.hit.t <= cur.t + dupT)
        addFaceHit(hits, newton, tIn, tOut, slackT, dupT, opt, counters, surface);
      state = kFhAdvance;
    }
  }
}

#endif  // IGACAST_FACE_HITS_GLSL
