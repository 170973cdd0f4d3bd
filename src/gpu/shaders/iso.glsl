// GLSL twin of src/kernel/iso.h: the isosurface search inside one cell segment (paper
// section 6.5, eq. 6-13): samples along the ray placed by the distance estimate of a
// first-order extrapolation (adaptive) or at fixed steps (equidistant), a bracketing
// search (Illinois) on every sign change of Psi - rho_0, and the thin-feature check of
// a cubic interpolation between samples. The same steps in the same order as the C++; the
// Trace parameter is gone (trace.glsl). IsoSearch holds its CellView by value (the
// C++ a pointer). SCALAR: scalar.glsl.
#ifndef IGACAST_ISO_GLSL
#define IGACAST_ISO_GLSL

#include "glm.glsl"
#include "hermite.glsl"
#include "invert.glsl"
#include "linalg.glsl"
#include "options.glsl"
#include "ray.glsl"
#include "trace.glsl"

struct IsoSample {
  SCALAR t;
  SCALAR3 u;     // cell parameters
  SCALAR3 du;    // du/dt = J^{-1} d (eq. 11)
  CellSample s;  // position, Jacobian, attribute, parameter gradient
  SCALAR dPsi;   // dPsi/dt = du/dt . grad_u Psi (eq. 10, 12)
  bool ok;
};

// One point evaluation on the ray (paper section 5); epsPx < 0 takes the option's
// Newton tolerance, 0 the scalar's resolution (for polishing a root). The C++'s
// default epsPx = -1 is written out by the callers. `traced`: whether the sample is
// traced (the C++ passes its trace, or bisectIsoCrossing's NoTrace `silent`: false).
IsoSample isoSample(CellView cell, Ray ray, SCALAR t, SCALAR3 guess, KernelOptions opt,
                    inout RayCounters counters, int cellId, SCALAR epsPx, bool traced) {
  IsoSample r;
  r.t = t;
  const InvertResult inv = invertPointWithAttribute(
      cell, rayPoint(ray, t), guess, newtonTolerance(ray, t, epsPx < SCALAR(0) ? opt.epsPx : epsPx),
      opt.maxNewton, counters);
  ++counters.samples;
  r.u = inv.u;
  r.s = inv.point;
  // A polishing inversion that stalls just above the scalar's resolution still counts
  // if it met the usual tolerance.
  const bool converged = inv.status == InvertStatus_Converged ||
                         (epsPx == SCALAR(0) && inv.status == InvertStatus_NotConverged &&
                          inv.residual <= newtonTolerance(ray, t, opt.epsPx));
  r.ok = converged && solve3(r.s.J, ray.d, r.du);
  if (!r.ok) r.du = SCALAR3(SCALAR(0));
  r.dPsi = glmDot(r.du, r.s.da);
#ifdef IGACAST_TRACE
  if (traced) {
    SCALAR nearest = SCALAR(0);
    for (int i = 0; i < opt.isoCount; ++i)
      if (i == 0 || abs(r.s.a - opt.iso[i].value) < abs(nearest)) nearest = r.s.a - opt.iso[i].value;
    IGACAST_TRACE_EVENT(TraceEvent_IsoSample, t, nearest, cellId, r.ok ? 1 : 0, r.u);
  }
#endif
  return r;
}

// detail::isoStep, eq. (8)-(9): the step to the next sample. delta is the distance at
// which the linear extrapolation of Psi along the ray reaches the nearest isovalue ahead.
SCALAR isoStep(IsoSample s, SCALAR tmin, SCALAR tmax, KernelOptions opt) {
  if (opt.sampling == SamplingMethod_Equidistant) return tmin * opt.stepPx;
  SCALAR delta = SCALAR(-1);
  if (s.ok && s.dPsi != SCALAR(0))
    for (int i = 0; i < opt.isoCount; ++i) {
      const SCALAR d = (opt.iso[i].value - s.s.a) / s.dPsi;  // eq. (9)
      if (d >= SCALAR(0) && (delta < SCALAR(0) || d < delta)) delta = d;
    }
  if (delta >= SCALAR(0) && delta < tmax) return tmin < delta ? delta : tmin;  // eq. (8)
  return tmax;
}

// The search of one segment [ta, tb] of a cell: the samples so far and what is left.
struct IsoSearch {
  CellView cell;
  SCALAR tb;        // end of the segment
  SCALAR cellSize;  // S
  SCALAR tmax;      // t_max = tmaxScale S / n (section 6.5)
  int cellId;       // for the trace
  IsoSample prev;   // the last sample
  int samples;      // taken so far (bounded by maxSamples)
  bool active_;     // samples are left to take (the C++ `active`: a reserved word in GLSL)
  bool split;       // a cubic check's second half (mid, cur) is still to search
  IsoSample mid, cur;
};

// The crossings found between two samples, nearest first (at most one per isovalue).
struct IsoHits {
  IsoSample hit[kMaxIsovalues];
  int iso[kMaxIsovalues];
  int count;
};

// detail::isoSampleInCell: parameters within 1e-3 of [0,1]^3 or within a tenth of a
// pixel of the cell.
bool isoSampleInCell(IsoSample x, Ray ray, SCALAR cellSize) {
  SCALAR excess = SCALAR(0);
  for (int d = 0; d < 3; ++d) {
    const SCALAR lo = -x.u[d], hi = x.u[d] - SCALAR(1);
    const SCALAR e = lo < hi ? hi : lo;  // std::max(-u, u - 1)
    excess = excess < e ? e : excess;
  }
  // exactMul: c * footprint, footprint's product used once, is rewritten as (a * c) * b
  // by Mesa's NIR unless it is exact (docs/gpu.md).
  const SCALAR reach = exactMul(SCALAR(0.1LF), footprint(ray, x.t));
  return excess <= SCALAR(1e-3LF) || excess * cellSize <= reach;
}

// detail::bisectIsoCrossing: the crossing of isovalue i between samples a and b,
// bracketing steps (Illinois) to a bracket of bisectPx footprints, the linear
// interpolation inside it, then a Newton polish. Bracketing samples are not traced
// (the C++'s NoTrace).
// The C++'s three loops' samples (bracketing, interpolation, polish) are one loop here
// around the one isoSample call, in the same order with the same arguments: Mesa
// inlines every call, and each call site of an inversion is a copy of it. The C++'s
// break out of the bracketing is the flag `stop`.
IsoSample bisectIsoCrossing(CellView cell, Ray ray, IsoSample a, IsoSample b, int i,
                            KernelOptions opt, inout RayCounters counters, int cellId) {
  const SCALAR rho = opt.iso[i].value;
  int phase = 0;  // 0 bracketing, 1 the interpolated sample, 2 the polish
  int k = 0;      // bracketing steps, then polish steps
  IsoSample m;
  // The bracket's values (Illinois), which end was kept last, and the C++'s break.
  SCALAR ga = a.s.a - rho, gb = b.s.a - rho;
  int kept = 0;
  bool stop = false;
  for (;;) {
    SCALAR t, eps;
    SCALAR3 guess;
    if (phase == 0 && !stop && k < opt.maxBisection &&
        b.t - a.t > opt.bisectPx * footprint(ray, a.t)) {
      ++counters.bisectionSteps;
      IGACAST_TRACE_EVENT(TraceEvent_Bisection, a.t, b.t, cellId, i, a.u);
      const SCALAR w = ga / (ga - gb);
      t = exactLerp(a.t, b.t, w);  // a.t + w (b.t - a.t), a.u + w (b.u - a.u)
      guess = exactLerp(a.u, b.u, w);
      eps = SCALAR(-1);
    } else if (phase == 0) {
      phase = 1;
      const SCALAR fa = a.s.a - rho, fb = b.s.a - rho;
      const SCALAR w = (fa != fb) ? fa / (fa - fb) : SCALAR(0.5LF);
      // exactLerp: a.t + w (b.t - a.t) and a.u + w (b.u - a.u) as written (linalg.glsl).
      t = exactLerp(a.t, b.t, w);
      guess = exactLerp(a.u, b.u, w);
      eps = SCALAR(0);
    } else {
      // Polish: Newton on Psi(t) - rho while it stays inside the bracket (or a
      // footprint beyond it) and the value shrinks.
      if (!(k < 3 && m.ok && m.dPsi != SCALAR(0))) return m;
      const SCALAR tn = m.t - (m.s.a - rho) / m.dPsi;
      const SCALAR len = b.t - a.t, fp = footprint(ray, a.t);
      const SCALAR reach = len < fp ? fp : len;  // std::max(b.t - a.t, footprint)
      if (!(tn >= a.t - reach && tn <= b.t + reach)) return m;
      t = tn;
      guess = extrapolateParameters(m.u, m.du, exactSub(tn, m.t));  // exactSub: linalg.glsl
      eps = SCALAR(0);
    }
    const IsoSample x = isoSample(cell, ray, t, guess, opt, counters, cellId, eps, false);
    if (phase == 0) {
      const SCALAR gx = x.s.a - rho;
      stop = gx == SCALAR(0) || !(t > a.t && t < b.t);
      if ((x.s.a < rho) == (a.s.a < rho)) {
        a = x;
        if (!stop) {
          ga = gx;
          if (kept == 1) gb *= SCALAR(0.5LF);
          kept = 1;
        }
      } else {
        b = x;
        if (!stop) {
          gb = gx;
          if (kept == -1) ga *= SCALAR(0.5LF);
          kept = -1;
        }
      }
      ++k;
    } else if (phase == 1) {
      m = x;
      phase = 2;
      k = 0;
    } else {
      if (!x.ok || !(abs(x.s.a - rho) < abs(m.s.a - rho))) return m;
      m = x;
      ++k;
    }
  }
  return m;  // not reached
}

// detail::isoCrossings: every crossing between two consecutive samples that lies in
// the cell, nearest first. The C++'s insertion `while (k > 0 && hit[k - 1].t > r.t)
// ... --k` is a downward loop from a run-time start, written with an upward counter
// (docs/gpu.md: lavapipe miscompiles such loops): the same j = k in the same order.
void isoCrossings(IsoSearch s, Ray ray, IsoSample a, IsoSample b, KernelOptions opt,
                  inout RayCounters counters, inout IsoHits out_) {
  out_.count = 0;
  for (int i = 0; i < opt.isoCount; ++i) {
    const SCALAR rho = opt.iso[i].value;
    if ((a.s.a < rho) == (b.s.a < rho)) continue;
    const IsoSample r = bisectIsoCrossing(s.cell, ray, a, b, i, opt, counters, s.cellId);
    if (!isoSampleInCell(r, ray, s.cellSize)) continue;  // outside the cell
    const int n = out_.count++;
    int k = n;
    for (int m = 0; m < n; ++m) {
      const int j = n - m;  // k before the step: n, n - 1, .., 1
      if (!(out_.hit[j - 1].t > r.t)) break;
      out_.hit[j] = out_.hit[j - 1];
      out_.iso[j] = out_.iso[j - 1];
      k = j - 1;
    }
    out_.hit[k] = r;
    out_.iso[k] = i;
  }
}

// detail::isoAdvance: after the crossings of (prev, cur), the segment ends where the
// ray leaves the cell.
void isoAdvance(inout IsoSearch s, Ray ray, IsoSample cur) {
  if (cur.ok && !isoSampleInCell(cur, ray, s.cellSize))
    s.active_ = false;  // left the cell: the segment ends
  else
    s.prev = cur;
}

// Counts and traces crossing k of a batch as taken by the caller.
void isoHitTaken(IsoSearch s, IsoHits hits, int k, inout RayCounters counters) {
  ++counters.isoHits;
  IGACAST_TRACE_EVENT(TraceEvent_IsoHit, hits.hit[k].t, SCALAR(0), s.cellId, hits.iso[k],
                      hits.hit[k].u);
}

// Starts the search of [ta, tb] (inside the cell, entered at parameters ua) for
// crossings of every isovalue: the first sample.
IsoSearch isoSearchBegin(CellView cell, Ray ray, SCALAR ta, SCALAR tb, SCALAR3 ua, SCALAR cellSize,
                         KernelOptions opt, inout RayCounters counters, int cellId) {
  IsoSearch s;
  s.cell = cell;
  s.tb = tb;
  s.cellSize = cellSize;
  s.cellId = cellId;
  s.samples = 1;
  s.split = false;
  s.active_ = opt.isoCount > 0 && tb > ta;
  const int d01 = cell.degree[0] < cell.degree[1] ? cell.degree[1] : cell.degree[0];
  const int d2 = cell.degree[2] < 1 ? 1 : cell.degree[2];
  const int n = d01 < d2 ? d2 : d01;
  s.tmax = opt.tmaxScale * cellSize / SCALAR(n);  // t_max = S / n (section 6.5)
  if (s.active_) s.prev = isoSample(cell, ray, ta, ua, opt, counters, cellId, SCALAR(-1), true);
  return s;
}

// The next batch of crossings (count >= 1), front to back; false when the segment
// holds no more. The caller takes them in order (isoHitTaken for each).
// The C++'s steps in the same order, as states of one loop with one isoSample call
// (the next sample, or a cubic check's middle one) and one isoCrossings call (the
// split's second half, a sign change, or a cubic check's halves): Mesa inlines every
// call, and each inlined isoCrossings holds a bisection with its inversions.
const int kIsLoop = 0, kIsAfterCur = 1, kIsAfterMid = 2, kIsAfterFirstHalf = 3,
          kIsAdvance = 4, kIsSplitAdvance = 5;

bool isoSearchNext(inout IsoSearch s, Ray ray, KernelOptions opt, inout RayCounters counters,
                   out IsoHits hits) {
  hits.count = 0;  // (the C++ leaves it as it was when it returns false at once)
  IsoSample prev, cur, mid, sampled, crossA, crossB;
  int state = kIsLoop, midIso = 0;
  bool wantSample = false, wantCrossings = false;
  SCALAR reqT = SCALAR(0);
  SCALAR3 reqGuess = SCALAR3(SCALAR(0));
  if (s.split) {  // the second half of a cubic check's pair of crossings
    s.split = false;
    crossA = s.mid, crossB = s.cur;
    wantCrossings = true;
    state = kIsSplitAdvance;
  }
  for (;;) {
    if (!wantCrossings) {
      if (state == kIsLoop) {
        if (!(s.active_ && s.prev.t < s.tb)) return false;
        if (++s.samples > opt.maxSamples) {
          ++counters.anomalies;
          IGACAST_TRACE_EVENT(TraceEvent_Anomaly, s.prev.t, s.tb, s.cellId, kAnomalyIsoSampleCap,
                              s.prev.u);
          s.active_ = false;
          return false;
        }
        prev = s.prev;
        const SCALAR tmin = footprint(ray, prev.t);  // one pixel (6.5)
        const SCALAR ahead = prev.t + isoStep(prev, tmin, s.tmax, opt);
        reqT = s.tb < ahead ? s.tb : ahead;
        reqGuess = extrapolateParameters(prev.u, prev.du, exactSub(reqT, prev.t));
        wantSample = true;
        state = kIsAfterCur;
      } else if (state == kIsAfterCur) {
        cur = sampled;
        hits.count = 0;
        state = kIsAdvance;
        if (prev.ok && cur.ok) {
          bool any = false;
          for (int i = 0; i < opt.isoCount; ++i)
            any = any || ((prev.s.a < opt.iso[i].value) != (cur.s.a < opt.iso[i].value));
          if (any) {
            crossA = prev, crossB = cur;
            wantCrossings = true;
          } else if (opt.cubicCheck) {
            // Thin features: an extremum of the cubic through both samples' values and
            // derivatives that crosses an isovalue means a pair of crossings in between.
            const SCALAR h = cur.t - prev.t;
            for (int i = 0; i < opt.isoCount; ++i) {
              const SCALAR rho = opt.iso[i].value;
              const SCALAR sc =
                  cubicMissedCrossing(prev.s.a - rho, prev.dPsi, cur.s.a - rho, cur.dPsi, h);
              if (sc < SCALAR(0)) continue;
              reqT = prev.t + sc * h;
              reqGuess = extrapolateParameters(prev.u, prev.du, sc * h);
              wantSample = true;
              midIso = i;
              state = kIsAfterMid;
              break;
            }
          }
        }
        if (!wantSample && !wantCrossings) continue;
      } else if (state == kIsAfterMid) {
        mid = sampled;
        ++s.samples;
        state = kIsAdvance;
        const SCALAR rho = opt.iso[midIso].value;
        if (mid.ok && (mid.s.a < rho) != (prev.s.a < rho)) {
          crossA = prev, crossB = mid;
          wantCrossings = true;
          state = kIsAfterFirstHalf;
        }
        if (!wantCrossings) continue;
      } else if (state == kIsAfterFirstHalf) {
        s.mid = mid;
        s.cur = cur;
        s.split = true;
        if (hits.count > 0) return true;
        // none in the first half: the second half now
        s.split = false;
        crossA = mid, crossB = cur;
        wantCrossings = true;
        state = kIsAdvance;
      } else if (state == kIsAdvance) {
        isoAdvance(s, ray, cur);
        if (hits.count > 0) return true;
        state = kIsLoop;
        continue;
      } else {  // kIsSplitAdvance
        isoAdvance(s, ray, s.cur);
        if (hits.count > 0) return true;
        state = kIsLoop;
        continue;
      }
    }
    // The one call of each.
    if (wantSample) {
      sampled = isoSample(s.cell, ray, reqT, reqGuess, opt, counters, s.cellId, SCALAR(-1), true);
      wantSample = false;
    }
    if (wantCrossings) {
      isoCrossings(s, ray, crossA, crossB, opt, counters, hits);
      wantCrossings = false;
    }
  }
  return false;  // not reached
}

#endif  // IGACAST_ISO_GLSL
