// Isosurface search inside one cell segment (paper section 6.5, eq. 6-13): samples
// along the ray placed by the distance estimate of a first-order extrapolation
// (adaptive) or at fixed steps (equidistant), a bracketing search (the paper's
// bisection, by Illinois' false position) on every sign change of Psi - rho_0, and the
// thin-feature check of a cubic interpolation between samples.
#pragma once

#include "kernel/hermite.h"
#include "kernel/invert.h"
#include "kernel/ray.h"
#include "kernel/trace.h"

namespace igacast {

template <class T>
struct IsoSample {
  T t;
  Vec3<T> u;        // cell parameters
  Vec3<T> du;       // du/dt = J^{-1} d (eq. 11)
  CellSample<T> s;  // position, Jacobian, attribute, parameter gradient
  T dPsi;           // dPsi/dt = du/dt . grad_u Psi (eq. 10, 12)
  bool ok;
};

// One point evaluation on the ray (paper section 5); epsPx < 0 takes the option's
// Newton tolerance, 0 the scalar's resolution (for polishing a root).
template <class T, class Trace>
inline IsoSample<T> isoSample(const CellView<T>& cell, const Ray<T>& ray, T t, const Vec3<T>& guess,
                              const KernelOptions<T>& opt, RayCounters& counters, Trace& trace,
                              int cellId, T epsPx = T(-1)) {
  IsoSample<T> r;
  r.t = t;
  const InvertResult<T> inv = invertPointWithAttribute(
      cell, rayPoint(ray, t), guess, newtonTolerance(ray, t, epsPx < T(0) ? opt.epsPx : epsPx),
      opt.maxNewton, counters);
  ++counters.samples;
  r.u = inv.u;
  r.s = inv.point;
  // A polishing inversion that stalls just above the scalar's resolution still counts
  // if it met the usual tolerance (where it stalls depends on the last bits of t).
  const bool converged = inv.status == InvertStatus::Converged ||
                         (epsPx == T(0) && inv.status == InvertStatus::NotConverged &&
                          inv.residual <= newtonTolerance(ray, t, opt.epsPx));
  r.ok = converged && solve3(r.s.J, ray.d, r.du);
  if (!r.ok) r.du = Vec3<T>(T(0));
  r.dPsi = glm::dot(r.du, r.s.da);
  if constexpr (Trace::enabled) {
    T nearest = T(0);
    for (int i = 0; i < opt.isoCount; ++i)
      if (i == 0 || std::abs(r.s.a - opt.iso[i].value) < std::abs(nearest))
        nearest = r.s.a - opt.iso[i].value;
    trace(TraceEvent::IsoSample, t, nearest, cellId, r.ok ? 1 : 0, r.u);
  }
  return r;
}

namespace detail {

// Eq. (8)-(9): the step to the next sample. delta is the distance at which the linear
// extrapolation of Psi along the ray reaches the nearest isovalue ahead.
template <class T>
inline T isoStep(const IsoSample<T>& s, T tmin, T tmax, const KernelOptions<T>& opt) {
  if (opt.sampling == SamplingMethod::Equidistant) return tmin * opt.stepPx;
  T delta = T(-1);
  if (s.ok && s.dPsi != T(0))
    for (int i = 0; i < opt.isoCount; ++i) {
      const T d = (opt.iso[i].value - s.s.a) / s.dPsi;  // eq. (9)
      if (d >= T(0) && (delta < T(0) || d < delta)) delta = d;
    }
  if (delta >= T(0) && delta < tmax) return std::max(tmin, delta);  // eq. (8)
  return tmax;
}

}  // namespace detail

// The search of one segment [ta, tb] of a cell: the samples so far and what is left.
// The caller asks for the crossings batch by batch (isoSearchNext), nearest first, and
// stops asking when the pixel is saturated: no callback, the same steps as a loop.
template <class T>
struct IsoSearch {
  const CellView<T>* cell;
  T tb;               // end of the segment
  T cellSize;         // S
  T tmax;             // t_max = tmaxScale S / n (section 6.5)
  int cellId;         // for the trace
  IsoSample<T> prev;  // the last sample
  int samples;        // taken so far (bounded by maxSamples)
  bool active;        // samples are left to take
  bool split;         // a cubic check's second half (mid, cur) is still to search
  IsoSample<T> mid, cur;
};

// The crossings found between two samples, nearest first (at most one per isovalue).
template <class T>
struct IsoHits {
  IsoSample<T> hit[kMaxIsovalues];
  int iso[kMaxIsovalues];
  int count;
};

namespace detail {

// A sample belongs to the cell if its parameters are within 1e-3 of [0,1]^3 or it is
// within a tenth of a pixel of the cell (rays grazing a face shared by two cells
// find the crossing a hair outside either: either cell gives it to 0.1 px).
template <class T>
inline bool isoSampleInCell(const IsoSample<T>& x, const Ray<T>& ray, T cellSize) {
  T excess = T(0);
  for (int d = 0; d < 3; ++d) excess = std::max(excess, std::max(-x.u[d], x.u[d] - T(1)));
  return excess <= T(1e-3) || excess * cellSize <= T(0.1) * footprint(ray, x.t);
}

// The crossing of isovalue i between samples a and b: bracketing steps (6.5's
// bisection, by Illinois' false position) to a bracket of bisectPx footprints, then
// the linear interpolation inside it, then a Newton polish. Bracketing samples are
// traced as steps (`bisection`), not as samples.
template <class T, class Trace>
inline IsoSample<T> bisectIsoCrossing(const CellView<T>& cell, const Ray<T>& ray, IsoSample<T> a,
                                      IsoSample<T> b, int i, const KernelOptions<T>& opt,
                                      RayCounters& counters, Trace& trace, int cellId) {
  NoTrace silent;
  const T rho = opt.iso[i].value;
  // The bracketing steps are Illinois' (Dowell and Jarratt 1971) rather than plain
  // bisection's midpoints: the zero of the secant through the bracket's values, where
  // the value of an end kept twice in a row is halved, so that both ends close in on
  // the root superlinearly. The same bracket of bisectPx footprints in about 3 steps a
  // crossing where bisection took 14 to 15 (turbine wake 512x512: 685,527 -> 155,805
  // steps for 47,583 hits; the images stay the same, as the polish ends at the
  // scalar's resolution).
  // A sample exactly on the isovalue, or one the rounding puts on an end (no
  // progress), ends them.
  T ga = a.s.a - rho, gb = b.s.a - rho;
  int kept = 0;  // +1: b was kept by the last step, -1: a
  for (int k = 0; k < opt.maxBisection && b.t - a.t > opt.bisectPx * footprint(ray, a.t); ++k) {
    ++counters.bisectionSteps;
    if constexpr (Trace::enabled) trace(TraceEvent::Bisection, a.t, b.t, cellId, i, a.u);
    const T w = ga / (ga - gb);
    const T tm = a.t + w * (b.t - a.t);
    const IsoSample<T> m =
        isoSample(cell, ray, tm, a.u + w * (b.u - a.u), opt, counters, silent, cellId);
    const T gm = m.s.a - rho;
    const bool stop = gm == T(0) || !(tm > a.t && tm < b.t);
    if ((m.s.a < rho) == (a.s.a < rho)) {
      a = m;
      if (!stop) {
        ga = gm;
        if (kept == 1) gb *= T(0.5);
        kept = 1;
      }
    } else {
      b = m;
      if (!stop) {
        gb = gm;
        if (kept == -1) ga *= T(0.5);
        kept = -1;
      }
    }
    if (stop) break;
  }
  const T fa = a.s.a - rho, fb = b.s.a - rho;
  const T w = (fa != fb) ? fa / (fa - fb) : T(0.5);
  IsoSample<T> m = isoSample(cell, ray, a.t + w * (b.t - a.t), a.u + w * (b.u - a.u), opt, counters,
                             silent, cellId, T(0));
  // Polish: Newton on Psi(t) - rho (points inverted to the scalar's resolution) while
  // it stays inside the bracket and the value shrinks, so that the root does not
  // depend on where the samples fell (front ends must give the same image).
  for (int k = 0; k < 3 && m.ok && m.dPsi != T(0); ++k) {
    const T tn = m.t - (m.s.a - rho) / m.dPsi;
    // The bracket's ends carry the looser tolerance: their values are off by the
    // attribute's change over the Newton tolerance, which can put the root a little
    // outside; a step of up to one pixel footprint beyond the bracket is allowed.
    const T reach = std::max(b.t - a.t, footprint(ray, a.t));
    if (!(tn >= a.t - reach && tn <= b.t + reach)) break;
    const IsoSample<T> next =
        isoSample(cell, ray, tn, detail::extrapolateParameters(m.u, m.du, tn - m.t), opt, counters,
                  silent, cellId, T(0));
    if (!next.ok || !(std::abs(next.s.a - rho) < std::abs(m.s.a - rho))) break;
    m = next;
  }
  return m;
}

// Every crossing between two consecutive samples that lies in the cell, nearest first.
template <class T, class Trace>
inline void isoCrossings(const IsoSearch<T>& s, const Ray<T>& ray, const IsoSample<T>& a,
                         const IsoSample<T>& b, const KernelOptions<T>& opt, RayCounters& counters,
                         Trace& trace, IsoHits<T>& out) {
  out.count = 0;
  for (int i = 0; i < opt.isoCount; ++i) {
    const T rho = opt.iso[i].value;
    if ((a.s.a < rho) == (b.s.a < rho)) continue;
    const IsoSample<T> r = bisectIsoCrossing(*s.cell, ray, a, b, i, opt, counters, trace, s.cellId);
    if (!isoSampleInCell(r, ray, s.cellSize)) continue;  // outside the cell: not its isosurface
    int k = out.count++;
    while (k > 0 && out.hit[k - 1].t > r.t) {
      out.hit[k] = out.hit[k - 1];
      out.iso[k] = out.iso[k - 1];
      --k;
    }
    out.hit[k] = r;
    out.iso[k] = i;
  }
}

// After the crossings of (prev, cur): the segment ends where the ray leaves the cell.
template <class T>
inline void isoAdvance(IsoSearch<T>& s, const Ray<T>& ray, const IsoSample<T>& cur) {
  if (cur.ok && !isoSampleInCell(cur, ray, s.cellSize))
    s.active = false;  // left the cell: the segment ends
  else
    s.prev = cur;
}

}  // namespace detail

// Counts and traces crossing k of a batch as taken by the caller.
template <class T, class Trace>
inline void isoHitTaken(const IsoSearch<T>& s, const IsoHits<T>& hits, int k, RayCounters& counters,
                        Trace& trace) {
  ++counters.isoHits;
  if constexpr (Trace::enabled)
    trace(TraceEvent::IsoHit, hits.hit[k].t, T(0), s.cellId, hits.iso[k], hits.hit[k].u);
}

// Starts the search of [ta, tb] (inside the cell, entered at parameters ua) for
// crossings of every isovalue: the first sample.
template <class T, class Trace>
inline IsoSearch<T> isoSearchBegin(const CellView<T>& cell, const Ray<T>& ray, T ta, T tb,
                                   const Vec3<T>& ua, T cellSize, const KernelOptions<T>& opt,
                                   RayCounters& counters, Trace& trace, int cellId) {
  IsoSearch<T> s;
  s.cell = &cell;
  s.tb = tb;
  s.cellSize = cellSize;
  s.cellId = cellId;
  s.samples = 1;
  s.split = false;
  s.active = opt.isoCount > 0 && tb > ta;
  const int n = std::max(std::max(cell.degree[0], cell.degree[1]), std::max(cell.degree[2], 1));
  s.tmax = opt.tmaxScale * cellSize / T(n);  // t_max = S / n (section 6.5)
  if (s.active) s.prev = isoSample(cell, ray, ta, ua, opt, counters, trace, cellId);
  return s;
}

// The next batch of crossings (count >= 1), front to back; false when the segment
// holds no more. The caller takes them in order (isoHitTaken for each), until the
// pixel is saturated.
template <class T, class Trace>
inline bool isoSearchNext(IsoSearch<T>& s, const Ray<T>& ray, const KernelOptions<T>& opt,
                          RayCounters& counters, Trace& trace, IsoHits<T>& out) {
  const CellView<T>& cell = *s.cell;
  if (s.split) {  // the second half of a cubic check's pair of crossings
    s.split = false;
    detail::isoCrossings(s, ray, s.mid, s.cur, opt, counters, trace, out);
    detail::isoAdvance(s, ray, s.cur);
    if (out.count > 0) return true;
  }
  while (s.active && s.prev.t < s.tb) {
    if (++s.samples > opt.maxSamples) {
      ++counters.anomalies;
      if constexpr (Trace::enabled)
        trace(TraceEvent::Anomaly, s.prev.t, s.tb, s.cellId, kAnomalyIsoSampleCap, s.prev.u);
      s.active = false;
      break;
    }
    const IsoSample<T>& prev = s.prev;
    const T tmin = footprint(ray, prev.t);  // one pixel (6.5)
    const T t = std::min(prev.t + detail::isoStep(prev, tmin, s.tmax, opt), s.tb);
    const IsoSample<T> cur =
        isoSample(cell, ray, t, detail::extrapolateParameters(prev.u, prev.du, t - prev.t), opt,
                  counters, trace, s.cellId);
    out.count = 0;
    if (prev.ok && cur.ok) {
      bool any = false;
      for (int i = 0; i < opt.isoCount; ++i)
        any = any || ((prev.s.a < opt.iso[i].value) != (cur.s.a < opt.iso[i].value));
      if (any) {
        detail::isoCrossings(s, ray, prev, cur, opt, counters, trace, out);
      } else if (opt.cubicCheck) {
        // Thin features: an extremum of the cubic through both samples' values and
        // derivatives that crosses an isovalue means a pair of crossings in between.
        const T h = cur.t - prev.t;
        for (int i = 0; i < opt.isoCount; ++i) {
          const T rho = opt.iso[i].value;
          const T sc = cubicMissedCrossing(prev.s.a - rho, prev.dPsi, cur.s.a - rho, cur.dPsi, h);
          if (sc < T(0)) continue;
          const IsoSample<T> mid = isoSample(cell, ray, prev.t + sc * h,
                                             detail::extrapolateParameters(prev.u, prev.du, sc * h),
                                             opt, counters, trace, s.cellId);
          ++s.samples;
          if (mid.ok && (mid.s.a < rho) != (prev.s.a < rho)) {
            detail::isoCrossings(s, ray, prev, mid, opt, counters, trace, out);
            s.mid = mid;
            s.cur = cur;
            s.split = true;
            if (out.count > 0) return true;
            // none in the first half: the second half now
            s.split = false;
            detail::isoCrossings(s, ray, mid, cur, opt, counters, trace, out);
          }
          break;
        }
      }
    }
    detail::isoAdvance(s, ray, cur);
    if (out.count > 0) return true;
  }
  return false;
}

}  // namespace igacast
