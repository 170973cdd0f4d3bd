// The per-ray walk (paper Fig. 3, third pass, and sections 6.3-6.5): candidate
// intervals arrive front to back, their face hits are found and kept in depth order;
// a hit is final once no later interval can start before it. Each final hit is
// classified (6.4) as entering or leaving the cells of its surface, by the face's
// orientation in the cell, with the ray state and adjacency as fall-back; a segment
// between the entry and the exit of a cell whose attribute bounds hold an isovalue is
// searched for the isosurface; hits are shaded and composited front to back until
// the pixel's opacity saturates (early ray termination).
//
// Plain state plus free functions, no allocation (fixed-size arrays), templated on
// the scalar and on the trace policy: the GLSL twin has the same functions.
#pragma once

#include <limits>

#include "kernel/face_hits.h"
#include "kernel/iso.h"
#include "kernel/scene.h"
#include "kernel/shade.h"

namespace igacast {

inline constexpr int kMaxPendingHits = 32;
inline constexpr int kMaxOpenCells = 8;

enum PixelKind : int { kPixelMiss = 0, kPixelBoundary = 1, kPixelIso = 2 };

template <class T>
struct PixelResult {
  Vec4<T> rgba{T(0)};                           // premultiplied colour and opacity
  T z = std::numeric_limits<T>::infinity();     // depth of the first composited hit
  T ziso = std::numeric_limits<T>::infinity();  // depth of the first isosurface hit
  int kind = kPixelMiss;                        // kind of the first composited hit
  Vec3<T> normal{T(0)};                         // its world normal, facing the viewer
  int32_t cell = -1;                            // its cell
  Vec3<T> uvw{T(0)};                            // its cell parameters
};

template <class T>
struct PendingHit {
  T t;
  uint32_t surface;
  Vec2<T> st;        // parameters of the surface's primary face
  Vec3<T> tangents;  // C_s x C_t there
};

template <class T>
struct OpenCell {
  uint32_t cell;
  T t;        // where the ray entered it
  Vec3<T> u;  // its parameters there
};

template <class T>
struct RayState {
  Ray<T> ray;
  PixelResult<T> result;
  RayCounters counters;
  bool done = false;
  PendingHit<T> pending[kMaxPendingHits];
  int pendingCount = 0;
  OpenCell<T> open[kMaxOpenCells];
  int openCount = 0;
  T lastEventT = T(0);
  // The last transition without a twin processed (coveredContact): its depth and cell.
  T lastTransitionT = -std::numeric_limits<T>::infinity();
  uint32_t lastTransitionCell = 0;
};

template <class T>
inline bool cellHoldsIsovalue(const KernelScene<T>& sc, const KernelOptions<T>& opt, uint32_t c) {
  if (!sc.attr) return false;
  const T lo = sc.attrBounds[2 * c], hi = sc.attrBounds[2 * c + 1];
  for (int i = 0; i < opt.isoCount; ++i)
    if (lo <= opt.iso[i].value && opt.iso[i].value <= hi) return true;
  return false;
}

// 6.4 by orientation: the ray enters the cell through face f (u_d = side) where u_d
// grows along it for side 0 and falls for side 1. grad u_d = sigma_d (C_s x C_t) / det J
// with sigma = +1, -1, +1 for d = 0, 1, 2; the sign of det J is the cell's orientation.
// +1 entering, -1 leaving, 0 undecided (a collapsed point of the face).
template <class T>
inline int entersCell(const KernelScene<T>& sc, uint32_t c, int f, const Vec3<T>& tangents,
                      const Ray<T>& ray) {
  const T along = glm::dot(ray.d, tangents);
  const T scale = glm::length(tangents);
  if (!(std::abs(along) > T(1e-9) * scale)) return 0;
  const int d = faceDirection(f);
  const int sigma = d == 1 ? -1 : 1;
  const int side = faceSide(f) == 0 ? 1 : -1;
  const int sign = sigma * side * sc.cellOrientation[c] * (along > T(0) ? 1 : -1);
  return sign > 0 ? 1 : -1;
}

namespace detail {

template <class T, class Trace>
inline void composite(RayState<T>& st, const KernelOptions<T>& opt, Trace& trace,
                      const Vec3<T>& color, T alpha, T t, int kind, const Vec3<T>& n, uint32_t cell,
                      const Vec3<T>& uvw) {
  if (st.result.kind == kPixelMiss) {
    st.result.kind = kind;
    st.result.z = t;
    st.result.normal = n;
    st.result.cell = static_cast<int32_t>(cell);
    st.result.uvw = uvw;
  }
  compositeFrontToBack(st.result.rgba, color, alpha);
  if (st.result.rgba.a >= opt.opacityCutoff) {
    st.done = true;
    if constexpr (Trace::enabled)
      trace(TraceEvent::Terminate, st.result.rgba.a, t, 0, 0, Vec3<T>(T(0)));
  }
}

template <class T, class Trace>
inline void shadeBoundary(RayState<T>& st, const KernelScene<T>& sc, const KernelOptions<T>& opt,
                          Trace& trace, uint32_t cell, int f, const PendingHit<T>& h) {
  const Vec3<T> uvw = faceToCell(f, h.st);
  Vec3<T> base(T(0.7));
  if (sc.attr && opt.haveAttribute) {
    const CellSample<T> s = evaluateCellWithAttribute(sc.cell(cell), uvw);
    ++st.counters.pointEvaluations;
    const T range = opt.legendHi - opt.legendLo;
    base = colormap(range > T(0) ? (s.a - opt.legendLo) / range : T(0.5));
  }
  Vec3<T> n = h.tangents;
  const Vec3<T> color = headlight(base, n, st.ray.d);
  const T alpha = opt.boundary == BoundaryMode::Opaque ? T(1) : opt.boundaryOpacity;
  if constexpr (Trace::enabled) trace(TraceEvent::BoundaryHit, h.t, alpha, cell, f, uvw);
  composite(st, opt, trace, color, alpha, h.t, kPixelBoundary, n, cell, uvw);
}

// An isosurface hit of isovalue i: its normal is the world gradient of Psi,
// J^{-T} grad_u Psi (the ray's reverse where that is singular).
template <class T, class Trace>
inline void shadeIsoHit(RayState<T>& st, const KernelOptions<T>& opt, Trace& trace, uint32_t cell,
                        int i, const IsoSample<T>& s) {
  Vec3<T> n = -st.ray.d;
  Vec3<T> g;
  if (solve3(glm::transpose(s.s.J), s.s.da, g)) n = g;
  const Vec3<T> color = headlight(opt.iso[i].color, n, st.ray.d);
  if (!(st.result.ziso <= s.t)) st.result.ziso = s.t;
  composite(st, opt, trace, color, opt.iso[i].opacity, s.t, kPixelIso, n, cell, s.u);
}

template <class T, class Trace>
inline void searchSegment(RayState<T>& st, const KernelScene<T>& sc, const KernelOptions<T>& opt,
                          Trace& trace, uint32_t cell, T ta, T tb, const Vec3<T>& ua) {
  if constexpr (Trace::enabled) trace(TraceEvent::Segment, ta, tb, static_cast<int>(cell), 0, ua);
  const CellView<T> view = sc.cell(cell);
  IsoSearch<T> search = isoSearchBegin(view, st.ray, ta, tb, ua, sc.cellSize[cell], opt,
                                       st.counters, trace, static_cast<int>(cell));
  IsoHits<T> hits;
  while (!st.done && isoSearchNext(search, st.ray, opt, st.counters, trace, hits))
    for (int k = 0; k < hits.count && !st.done; ++k) {
      isoHitTaken(search, hits, k, st.counters, trace);
      shadeIsoHit(st, opt, trace, cell, hits.iso[k], hits.hit[k]);
    }
}

// An inner face without a twin: a transition on a non-conforming interface (faces.cpp),
// whose processing enters or leaves its own cell only.
template <class T>
inline bool transitionWithoutTwin(const KernelScene<T>& sc, uint32_t F) {
  return sc.faceKind[F] == kKindInner && sc.faceTwin[F] < 0;
}

// Whether the hit h on a partial-contact face of `cell` lies where another patch covers
// the face: a transition without a twin of another cell, processed or pending, within a
// pixel footprint of h along the ray (the two faces are one surface there, to the face
// matcher's tolerance; the image cannot tell layers a footprint apart). The ray is
// inside the model there, and the face is no boundary (the bridge's deck where a pier
// stands on it: without this, a transparent boundary showed the pier's foot).
template <class T>
inline bool coveredContact(const RayState<T>& st, const KernelScene<T>& sc, uint32_t cell,
                           const PendingHit<T>& h) {
  const T near = footprint(st.ray, h.t);
  if (st.lastTransitionCell != cell && std::abs(st.lastTransitionT - h.t) <= near) return true;
  for (int k = 0; k < st.pendingCount; ++k) {
    if (!(std::abs(st.pending[k].t - h.t) <= near)) continue;
    const uint32_t G = sc.surfaceFace[st.pending[k].surface];
    if (transitionWithoutTwin(sc, G) && G / kFacesPerCell != cell) return true;
  }
  return false;
}

template <class T>
inline int findOpen(const RayState<T>& st, uint32_t cell) {
  for (int k = 0; k < st.openCount; ++k)
    if (st.open[k].cell == cell) return k;
  return -1;
}

template <class T>
inline void removeOpen(RayState<T>& st, int k) {
  for (int j = k + 1; j < st.openCount; ++j) st.open[j - 1] = st.open[j];
  --st.openCount;
}

// One final hit: leave cells (searching their segments), composite the boundary,
// enter cells.
template <class T, class Trace>
inline void processHit(RayState<T>& st, const KernelScene<T>& sc, const KernelOptions<T>& opt,
                       Trace& trace, const PendingHit<T>& h) {
  const uint32_t F = sc.surfaceFace[h.surface];
  const uint32_t cellA = F / kFacesPerCell;
  const int fa = static_cast<int>(F % kFacesPerCell);
  const uint8_t kind = sc.faceKind[F];
  const bool outer =
      kind == kKindOuter || (kind == kKindPartialContact && !coveredContact(st, sc, cellA, h));
  // The cells of this surface with their parameters at the hit and direction.
  uint32_t cells[2];
  Vec3<T> uvw[2];
  int enter[2];
  int n = 0;
  const int ea = entersCell(sc, cellA, fa, h.tangents, st.ray);
  cells[n] = cellA;
  uvw[n] = faceToCell(fa, h.st);
  enter[n++] = ea;
  const int32_t twin = sc.faceTwin[F];
  if (!outer && twin >= 0) {
    cells[n] = static_cast<uint32_t>(twin) / kFacesPerCell;
    const int fb = twin % kFacesPerCell;
    uvw[n] = faceToCell(fb, toTwinFace(sc.twinOrientation[F], h.st));
    enter[n++] = -ea;
  }
  // Resolve undecided directions by the ray state (open or not), count the rest.
  for (int k = 0; k < n; ++k) {
    if (!cellHoldsIsovalue(sc, opt, cells[k])) {
      enter[k] = 0;
      continue;
    }
    const int open = findOpen(st, cells[k]);
    if (enter[k] == 0) enter[k] = open >= 0 ? -1 : 1;
    if constexpr (Trace::enabled)
      trace(TraceEvent::Classify, h.t, T(0), static_cast<int>(cells[k]), enter[k] > 0 ? 1 : 0,
            uvw[k]);
  }
  // Leaving: the segment from the entry to here.
  for (int k = 0; k < n && !st.done; ++k) {
    if (enter[k] >= 0) continue;
    const int open = findOpen(st, cells[k]);
    if (open >= 0) {
      const OpenCell<T> oc = st.open[open];
      removeOpen(st, open);
      searchSegment(st, sc, opt, trace, oc.cell, oc.t, h.t, oc.u);
    } else {
      // Missed entry: the segment starts no earlier than the previous event and than the
      // ray's entry into the cell's bounding box.
      ++st.counters.anomalies;
      T b0, b1;
      rayBoxInterval(st.ray.o, st.ray.d, sc.cellLo + 3 * cells[k], sc.cellHi + 3 * cells[k], b0,
                     b1);
      const T start = std::max(st.lastEventT, b0);
      if constexpr (Trace::enabled)
        trace(TraceEvent::Anomaly, h.t, start, static_cast<int>(cells[k]), kAnomalyMissedEntry,
              uvw[k]);
      if (start < h.t) searchSegment(st, sc, opt, trace, cells[k], start, h.t, uvw[k]);
    }
  }
  if (outer && opt.boundary != BoundaryMode::Off && !st.done)
    shadeBoundary(st, sc, opt, trace, cellA, fa, h);
  // Entering. Cells do not overlap: any other cell still open was left unnoticed.
  for (int k = 0; k < n && !st.done; ++k) {
    if (enter[k] <= 0) continue;
    int open = findOpen(st, cells[k]);
    for (int j = st.openCount - 1; j >= 0 && !st.done; --j) {
      if (j == open) continue;
      bool sameSurface = false;
      for (int q = 0; q < n; ++q) sameSurface = sameSurface || st.open[j].cell == cells[q];
      if (sameSurface) continue;
      ++st.counters.anomalies;
      const OpenCell<T> oc = st.open[j];
      removeOpen(st, j);
      if (j < open) --open;
      if constexpr (Trace::enabled)
        trace(TraceEvent::Anomaly, h.t, oc.t, static_cast<int>(oc.cell), kAnomalyLeftUnnoticed,
              oc.u);
      searchSegment(st, sc, opt, trace, oc.cell, oc.t, h.t, oc.u);
    }
    if (st.done) break;
    if (open >= 0) {
      ++st.counters.anomalies;  // entered twice: keep the later entry
      if constexpr (Trace::enabled)
        trace(TraceEvent::Anomaly, h.t, st.open[open].t, static_cast<int>(cells[k]),
              kAnomalyEnteredTwice, uvw[k]);
      st.open[open].t = h.t;
      st.open[open].u = uvw[k];
    } else if (st.openCount < kMaxOpenCells) {
      st.open[st.openCount++] = {cells[k], h.t, uvw[k]};
    } else {
      ++st.counters.anomalies;
      if constexpr (Trace::enabled)
        trace(TraceEvent::Anomaly, h.t, h.t, static_cast<int>(cells[k]), kAnomalyOpenCellsFull,
              uvw[k]);
    }
  }
  st.lastEventT = h.t;
  if (transitionWithoutTwin(sc, F)) {
    st.lastTransitionT = h.t;
    st.lastTransitionCell = cellA;
  }
}

}  // namespace detail

template <class T>
inline void walkBegin(RayState<T>& st, const Ray<T>& ray) {
  st.ray = ray;
  st.result = PixelResult<T>();
  st.counters = RayCounters();
  st.done = false;
  st.pendingCount = 0;
  st.openCount = 0;
  st.lastEventT = ray.tNear;
  st.lastTransitionT = -std::numeric_limits<T>::infinity();
  st.lastTransitionCell = 0;
}

namespace detail {
template <class T, class Trace>
inline void processNearest(RayState<T>& st, const KernelScene<T>& sc, const KernelOptions<T>& opt,
                           Trace& trace) {
  const PendingHit<T> h = st.pending[0];
  for (int k = 1; k < st.pendingCount; ++k) st.pending[k - 1] = st.pending[k];
  --st.pendingCount;
  processHit(st, sc, opt, trace, h);
}

// Whether the nearest pending hit is final before tSafe: no interval still to come
// starts before it. A partial-contact hit waits for the hits within its footprint
// (coveredContact), whose intervals start up to a footprint after it, and up to the
// precision of the front end's float depths later still (findFaceHits grows the face's
// box by 1e-6 of the depth and 0.01 footprints for it).
template <class T>
inline bool nearestFinal(const RayState<T>& st, const KernelScene<T>& sc, T tSafe) {
  const PendingHit<T>& h = st.pending[0];
  if (sc.faceKind[sc.surfaceFace[h.surface]] != kKindPartialContact) return h.t < tSafe;
  return h.t + (T(1.01) * footprint(st.ray, h.t) + T(1e-6) * std::abs(h.t)) < tSafe;
}
}  // namespace detail

// Processes every pending hit that is final before tSafe (no interval still to come can
// start before it).
template <class T, class Trace>
inline void walkFlush(RayState<T>& st, const KernelScene<T>& sc, const KernelOptions<T>& opt,
                      Trace& trace, T tSafe) {
  while (st.pendingCount > 0 && !st.done && detail::nearestFinal(st, sc, tSafe))
    detail::processNearest(st, sc, opt, trace);
}

// An interval from the front end: its face hits join the pending hits in depth order.
template <class T, class Trace>
inline void walkAdd(RayState<T>& st, const KernelScene<T>& sc, const KernelOptions<T>& opt,
                    Trace& trace, const Interval& iv) {
  if (st.done) return;
  ++st.counters.intervals;
  if constexpr (Trace::enabled)
    trace(TraceEvent::Interval, T(iv.tIn), T(iv.tOut), static_cast<int>(iv.surface), 0,
          Vec3<T>(T(iv.stIn[0]), T(iv.stIn[1]), T(0)));
  const uint32_t F = sc.surfaceFace[iv.surface];
  const T tIn = std::max(T(iv.tIn), st.ray.tNear);
  const T tOut = std::max(T(iv.tOut), tIn);
  // Where the ray ends: an opaque boundary hit composites opacity 1 (the pixel's
  // opacity becomes 1 exactly, (1 - a) + a, so it reaches any cutoff up to 1), and
  // nothing behind the nearest pending one, or behind this face's first hit if it is a
  // boundary, can change the pixel.
  const bool boundaryEndsRay = opt.boundary == BoundaryMode::Opaque && opt.opacityCutoff <= T(1);
  T tStop = std::numeric_limits<T>::infinity();
  if (boundaryEndsRay)
    for (int k = 0; k < st.pendingCount; ++k)
      if (sc.faceKind[sc.surfaceFace[st.pending[k].surface]] == kKindOuter) {
        tStop = st.pending[k].t;  // the pending hits are in depth order
        break;
      }
  FaceHits<T> hits;
  findFaceHits(sc.cell(F / kFacesPerCell), static_cast<int>(F % kFacesPerCell), st.ray, tIn, tOut,
               Vec2<T>(T(iv.stIn[0]), T(iv.stIn[1])), Vec2<T>(T(iv.stOut[0]), T(iv.stOut[1])), opt,
               tStop, boundaryEndsRay && sc.faceKind[F] == kKindOuter, st.counters, trace,
               static_cast<int>(iv.surface), hits);
  for (int k = 0; k < hits.count; ++k) {
    if (st.pendingCount == kMaxPendingHits) {
      ++st.counters.anomalies;  // too many overlapping hulls: finalize the nearest hit
      if constexpr (Trace::enabled)
        trace(TraceEvent::Anomaly, hits.hit[k].t, hits.hit[k].t, static_cast<int>(iv.surface),
              kAnomalyPendingHitsFull, Vec3<T>(hits.hit[k].st, T(0)));
      detail::processNearest(st, sc, opt, trace);
      if (st.done) return;
    }
    const PendingHit<T> h = {hits.hit[k].t, iv.surface, hits.hit[k].st, hits.hit[k].tangents};
    int j = st.pendingCount++;
    while (j > 0 && (st.pending[j - 1].t > h.t ||
                     (st.pending[j - 1].t == h.t && st.pending[j - 1].surface > h.surface))) {
      st.pending[j] = st.pending[j - 1];
      --j;
    }
    st.pending[j] = h;
  }
}

template <class T, class Trace>
inline void walkEnd(RayState<T>& st, const KernelScene<T>& sc, const KernelOptions<T>& opt,
                    Trace& trace) {
  walkFlush(st, sc, opt, trace, std::numeric_limits<T>::infinity());
}

}  // namespace igacast
