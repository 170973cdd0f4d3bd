// GLSL twin of src/kernel/walk.h: the per-ray walk (paper Fig. 3, third pass, and
// sections 6.3-6.5). Candidate intervals arrive front to back, their face hits are
// kept in depth order, a hit is final once no later interval can start before it;
// each final hit is classified (6.4) as entering or leaving its surface's cells, a
// segment between the entry and the exit of a cell whose attribute bounds hold an
// isovalue is searched for the isosurface, hits are shaded and composited front to
// back until the pixel's opacity saturates.
//
// Differences of form, not of steps, from the C++:
//   - the ray state is the invocation's global `st` (the C++ passes RayState& st), so
//     that its fixed-size arrays are not copied in and out of every call;
//   - the scene (the C++'s `const KernelScene<T>& sc`) is scene.glsl's buffers, with
//     IGACAST_WALK_TABLES, and gSceneHasAttr for the C++'s `sc.attr != nullptr`;
//   - the trace is trace.glsl's IGACAST_TRACE_EVENT;
//   - downward loops with a run-time start are upward counters over the same indices
//     (docs/gpu.md: lavapipe miscompiles the downward form);
//   - walkFlush, walkAdd and walkEnd are the stages of walkIntervals, and processHit's
//     loops one resumable loop, so that processHit and searchSegment are each called
//     from one place (Mesa inlines every call: see walkIntervals).
#ifndef IGACAST_WALK_GLSL
#define IGACAST_WALK_GLSL

#include "face_hits.glsl"
#include "iso.glsl"
#include "scene.glsl"
#include "shade.glsl"
#include "trace.glsl"

#if !defined(IGACAST_MAX_PENDING_HITS) || !defined(IGACAST_MAX_OPEN_CELLS)
#error "IGACAST_MAX_PENDING_HITS and IGACAST_MAX_OPEN_CELLS come from src/kernel/walk.h"
#endif
const int kMaxPendingHits = IGACAST_MAX_PENDING_HITS;
const int kMaxOpenCells = IGACAST_MAX_OPEN_CELLS;

// enum PixelKind
const int kPixelMiss = 0, kPixelBoundary = 1, kPixelIso = 2;

// std::numeric_limits<SCALAR>::infinity()
SCALAR scalarInfinity() {
#if SCALAR_IS_DOUBLE
  return packDouble2x32(uvec2(0u, 0x7ff00000u));
#else
  return uintBitsToFloat(0x7f800000u);
#endif
}

struct PixelResult {
  SCALAR4 rgba;    // premultiplied colour and opacity
  SCALAR z;        // depth of the first composited hit
  SCALAR ziso;     // depth of the first isosurface hit
  int kind;        // kind of the first composited hit
  SCALAR3 normal;  // its world normal, facing the viewer
  int cell;        // its cell
  SCALAR3 uvw;     // its cell parameters
};

PixelResult pixelResult() {  // PixelResult<T>()
  PixelResult r;
  r.rgba = SCALAR4(SCALAR(0));
  r.z = scalarInfinity();
  r.ziso = scalarInfinity();
  r.kind = kPixelMiss;
  r.normal = SCALAR3(SCALAR(0));
  r.cell = -1;
  r.uvw = SCALAR3(SCALAR(0));
  return r;
}

struct PendingHit {
  SCALAR t;
  uint surface;
  SCALAR2 st;        // parameters of the surface's primary face
  SCALAR3 tangents;  // C_s x C_t there
};

struct OpenCell {
  uint cell;
  SCALAR t;   // where the ray entered it
  SCALAR3 u;  // its parameters there
};

struct RayState {
  Ray ray;
  PixelResult result;
  RayCounters counters;
  bool done;
  PendingHit pending[kMaxPendingHits];
  int pendingCount;
  OpenCell open[kMaxOpenCells];
  int openCount;
  SCALAR lastEventT;
  // The last transition without a twin processed (coveredContact): its depth and cell.
  SCALAR lastTransitionT;
  uint lastTransitionCell;
};

RayState st;
bool gSceneHasAttr = false;

bool cellHoldsIsovalue(KernelOptions opt, uint c) {
  if (!gSceneHasAttr) return false;
  const SCALAR lo = sceneAttrBounds[2u * c], hi = sceneAttrBounds[2u * c + 1u];
  for (int i = 0; i < opt.isoCount; ++i)
    if (lo <= opt.iso[i].value && opt.iso[i].value <= hi) return true;
  return false;
}

// 6.4 by orientation: +1 entering, -1 leaving, 0 undecided (walk.h entersCell).
int entersCell(uint c, int f, SCALAR3 tangents, Ray ray) {
  const SCALAR along = glmDot(ray.d, tangents);
  const SCALAR scale = glmLength(tangents);
  if (!(abs(along) > SCALAR(1e-9LF) * scale)) return 0;
  const int d = faceDirection(f);
  const int sigma = d == 1 ? -1 : 1;
  const int side = faceSide(f) == 0 ? 1 : -1;
  const int sign = sigma * side * sceneCellOrientation(c) * (along > SCALAR(0) ? 1 : -1);
  return sign > 0 ? 1 : -1;
}

// ---- detail:: ----------------------------------------------------------------------

void composite(KernelOptions opt, SCALAR3 color, SCALAR alpha, SCALAR t, int kind, SCALAR3 n,
               uint cell, SCALAR3 uvw) {
  if (st.result.kind == kPixelMiss) {
    st.result.kind = kind;
    st.result.z = t;
    st.result.normal = n;
    st.result.cell = int(cell);
    st.result.uvw = uvw;
  }
  compositeFrontToBack(st.result.rgba, color, alpha);
  if (st.result.rgba.a >= opt.opacityCutoff) {
    st.done = true;
    IGACAST_TRACE_EVENT(TraceEvent_Terminate, st.result.rgba.a, t, 0, 0, SCALAR3(SCALAR(0)));
  }
}

void shadeBoundary(KernelOptions opt, uint cell, int f, PendingHit h) {
  const SCALAR3 uvw = faceToCell(f, h.st);
  SCALAR3 base = SCALAR3(SCALAR(0.7LF));
  if (gSceneHasAttr && opt.haveAttribute) {
    const CellSample s = evaluateCellWithAttribute(sceneCell(cell, true), uvw);
    ++st.counters.pointEvaluations;
    const SCALAR range = opt.legendHi - opt.legendLo;
    base = colormap(range > SCALAR(0) ? (s.a - opt.legendLo) / range : SCALAR(0.5LF));
  }
  SCALAR3 n = h.tangents;
  const SCALAR3 color = headlight(base, n, st.ray.d);
  const SCALAR alpha = opt.boundary == BoundaryMode_Opaque ? SCALAR(1) : opt.boundaryOpacity;
  IGACAST_TRACE_EVENT(TraceEvent_BoundaryHit, h.t, alpha, int(cell), f, uvw);
  composite(opt, color, alpha, h.t, kPixelBoundary, n, cell, uvw);
}

// An isosurface hit of isovalue i: its normal is the world gradient of Psi,
// J^{-T} grad_u Psi (the ray's reverse where that is singular).
void shadeIsoHit(KernelOptions opt, uint cell, int i, IsoSample s) {
  SCALAR3 n = -st.ray.d;
  SCALAR3 g = SCALAR3(SCALAR(0));  // uninitialised in the C++; solve3 sets it when true
  if (solve3(glmTranspose(s.s.J), s.s.da, g)) n = g;
  const SCALAR3 color = headlight(opt.iso[i].color, n, st.ray.d);
  if (!(st.result.ziso <= s.t)) st.result.ziso = s.t;
  composite(opt, color, opt.iso[i].opacity, s.t, kPixelIso, n, cell, s.u);
}

void searchSegment(KernelOptions opt, uint cell, SCALAR ta, SCALAR tb, SCALAR3 ua) {
  IGACAST_TRACE_EVENT(TraceEvent_Segment, ta, tb, int(cell), 0, ua);
#ifndef EXPERIMENT_NO_ISO
  const CellView view = sceneCell(cell, gSceneHasAttr);
  IsoSearch search = isoSearchBegin(view, st.ray, ta, tb, ua, sceneCellSize[cell], opt,
                                    st.counters, int(cell));
  IsoHits hits;
  while (!st.done && isoSearchNext(search, st.ray, opt, st.counters, hits))
    for (int k = 0; k < hits.count && !st.done; ++k) {
      isoHitTaken(search, hits, k, st.counters);
      shadeIsoHit(opt, cell, hits.iso[k], hits.hit[k]);
    }
#endif
}

// An inner face without a twin: a transition on a non-conforming interface
// (walk.h transitionWithoutTwin).
bool transitionWithoutTwin(uint F) {
  return sceneFaceKind(F) == kKindInner && sceneFaceTwin[F] < 0;
}

// Whether the hit h on a partial-contact face of `cell` lies where another patch covers
// the face: a transition without a twin of another cell, processed or pending, within a
// pixel footprint of h along the ray (walk.h coveredContact).
bool coveredContact(uint cell, PendingHit h) {
  const SCALAR near = footprint(st.ray, h.t);
  if (st.lastTransitionCell != cell && abs(st.lastTransitionT - h.t) <= near) return true;
  for (int k = 0; k < st.pendingCount; ++k) {
    if (!(abs(st.pending[k].t - h.t) <= near)) continue;
    const uint G = sceneSurfaceFace[st.pending[k].surface];
    if (transitionWithoutTwin(G) && G / uint(kFacesPerCell) != cell) return true;
  }
  return false;
}

int findOpen(uint cell) {
  for (int k = 0; k < st.openCount; ++k)
    if (st.open[k].cell == cell) return k;
  return -1;
}

void removeOpen(int k) {
  for (int j = k + 1; j < st.openCount; ++j) st.open[j - 1] = st.open[j];
  --st.openCount;
}

// One final hit: leave cells (searching their segments), composite the boundary,
// enter cells. The C++'s three loops (leaving, boundary, entering with the cells left
// unnoticed) are one resumable loop here whose single searchSegment call serves all
// of them, in the same order: Mesa inlines every call, and three copies of the
// isosurface search (each with its inversions and evaluations) made the cast shader
// too large to compile.
void processHit(KernelOptions opt, PendingHit h) {
  const uint F = sceneSurfaceFace[h.surface];
  const uint cellA = F / uint(kFacesPerCell);
  const int fa = int(F % uint(kFacesPerCell));
  const uint kind = sceneFaceKind(F);
  const bool outer =
      kind == kKindOuter || (kind == kKindPartialContact && !coveredContact(cellA, h));
  // The cells of this surface with their parameters at the hit and direction.
  uint cells[2];
  SCALAR3 uvw[2];
  int enter[2];
  int n = 0;
  const int ea = entersCell(cellA, fa, h.tangents, st.ray);
  cells[n] = cellA;
  uvw[n] = faceToCell(fa, h.st);
  enter[n++] = ea;
  const int twin = sceneFaceTwin[F];
  if (!outer && twin >= 0) {
    cells[n] = uint(twin) / uint(kFacesPerCell);
    const int fb = twin % kFacesPerCell;
    uvw[n] = faceToCell(fb, toTwinFace(sceneTwinOrientation(F), h.st));
    enter[n++] = -ea;
  }
  // Resolve undecided directions by the ray state (open or not), count the rest.
  for (int k = 0; k < n; ++k) {
    if (!cellHoldsIsovalue(opt, cells[k])) {
      enter[k] = 0;
      continue;
    }
    const int open = findOpen(cells[k]);
    if (enter[k] == 0) enter[k] = open >= 0 ? -1 : 1;
    IGACAST_TRACE_EVENT(TraceEvent_Classify, h.t, SCALAR(0), int(cells[k]), enter[k] > 0 ? 1 : 0,
                        uvw[k]);
  }
  // phase 0: leaving, for (k = 0; k < n && !st.done; ++k);
  // phase 1: the boundary;
  // phase 2: entering, for (k = 0; k < n && !st.done; ++k), with m counting the C++'s
  //          inner for (j = last; j >= 0 && !st.done; --j) upward (m < 0: not begun).
  int phase = 0;
  int k = 0, m = -1, last = -1, open = -1;
  uint segCell = 0u;
  SCALAR segA = SCALAR(0), segB = SCALAR(0);
  SCALAR3 segU = SCALAR3(SCALAR(0));
  for (;;) {
    bool search = false;
    if (phase == 0) {
      if (!(k < n && !st.done)) {
        phase = 1;
        continue;
      }
      const int q = k++;
      if (enter[q] >= 0) continue;
      const int o = findOpen(cells[q]);
      if (o >= 0) {
        // Leaving: the segment from the entry to here.
        const OpenCell oc = st.open[o];
        removeOpen(o);
        segCell = oc.cell, segA = oc.t, segB = h.t, segU = oc.u;
        search = true;
      } else {
        // Missed entry: the segment starts no earlier than the previous event and than
        // the ray's entry into the cell's bounding box.
        ++st.counters.anomalies;
        SCALAR b0, b1;
        rayBoxInterval(st.ray.o, st.ray.d, sceneCellLoOf(cells[q]), sceneCellHiOf(cells[q]), b0,
                       b1);
        const SCALAR start = st.lastEventT < b0 ? b0 : st.lastEventT;  // std::max
        IGACAST_TRACE_EVENT(TraceEvent_Anomaly, h.t, start, int(cells[q]), kAnomalyMissedEntry,
                            uvw[q]);
        if (start < h.t) {
          segCell = cells[q], segA = start, segB = h.t, segU = uvw[q];
          search = true;
        }
      }
    } else if (phase == 1) {
      if (outer && opt.boundary != BoundaryMode_Off && !st.done) shadeBoundary(opt, cellA, fa, h);
      phase = 2;
      k = 0;
      m = -1;
      continue;
    } else if (m < 0) {
      // Entering. Cells do not overlap: any other cell still open was left unnoticed.
      if (!(k < n && !st.done)) break;
      if (enter[k] <= 0) {
        ++k;
        continue;
      }
      open = findOpen(cells[k]);
      last = st.openCount - 1;
      m = 0;
      continue;
    } else if (m <= last && !st.done) {
      const int j = last - m;
      ++m;
      if (j == open) continue;
      bool sameSurface = false;
      for (int q = 0; q < n; ++q) sameSurface = sameSurface || st.open[j].cell == cells[q];
      if (sameSurface) continue;
      ++st.counters.anomalies;
      const OpenCell oc = st.open[j];
      removeOpen(j);
      if (j < open) --open;
      IGACAST_TRACE_EVENT(TraceEvent_Anomaly, h.t, oc.t, int(oc.cell), kAnomalyLeftUnnoticed, oc.u);
      segCell = oc.cell, segA = oc.t, segB = h.t, segU = oc.u;
      search = true;
    } else {
      // After the inner loop.
      if (st.done) break;
      if (open >= 0) {
        ++st.counters.anomalies;  // entered twice: keep the later entry
        IGACAST_TRACE_EVENT(TraceEvent_Anomaly, h.t, st.open[open].t, int(cells[k]),
                            kAnomalyEnteredTwice, uvw[k]);
        st.open[open].t = h.t;
        st.open[open].u = uvw[k];
      } else if (st.openCount < kMaxOpenCells) {
        st.open[st.openCount++] = OpenCell(cells[k], h.t, uvw[k]);
      } else {
        ++st.counters.anomalies;
        IGACAST_TRACE_EVENT(TraceEvent_Anomaly, h.t, h.t, int(cells[k]), kAnomalyOpenCellsFull,
                            uvw[k]);
      }
      ++k;
      m = -1;
      continue;
    }
    if (search) searchSegment(opt, segCell, segA, segB, segU);
  }
  st.lastEventT = h.t;
  if (transitionWithoutTwin(F)) {
    st.lastTransitionT = h.t;
    st.lastTransitionCell = cellA;
  }
}

// ---- the walk ----------------------------------------------------------------------

void walkBegin(Ray ray) {
  st.ray = ray;
  st.result = pixelResult();
  st.counters = RayCounters(0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
  st.done = false;
  st.pendingCount = 0;
  st.openCount = 0;
  st.lastEventT = ray.tNear;
  st.lastTransitionT = -scalarInfinity();
  st.lastTransitionCell = 0u;
}

void processNearest(KernelOptions opt) {  // detail::processNearest
  const PendingHit h = st.pending[0];
  for (int k = 1; k < st.pendingCount; ++k) st.pending[k - 1] = st.pending[k];
  --st.pendingCount;
  processHit(opt, h);
}

// Whether the nearest pending hit is final before tSafe (walk.h detail::nearestFinal): a
// partial-contact hit waits for the hits within its footprint.
bool nearestFinal(SCALAR tSafe) {
  const PendingHit h = st.pending[0];
  if (sceneFaceKind(sceneSurfaceFace[h.surface]) != kKindPartialContact) return h.t < tSafe;
  return h.t + (exactMul(SCALAR(1.01LF), footprint(st.ray, h.t)) +
                exactMul(SCALAR(1e-6LF), abs(h.t))) < tSafe;
}

// walkAdd's insertion of a hit in depth order, ties by surface:
//   int j = st.pendingCount++; while (j > 0 && later(j - 1)) { pending[j] = pending[j - 1]; --j; }
// as an upward counter over the same j (docs/gpu.md).
void insertPending(PendingHit h) {
  const int top = st.pendingCount++;
  int j = top;
  for (int m = 0; m < top; ++m) {
    const int q = top - m;
    if (!(st.pending[q - 1].t > h.t ||
          (st.pending[q - 1].t == h.t && st.pending[q - 1].surface > h.surface)))
      break;
    st.pending[q] = st.pending[q - 1];
    j = q - 1;
  }
  st.pending[j] = h;
}

// walkAdd's first part: the interval counted, traced, and its face hits found.
void walkAddHits(KernelOptions opt, Interval iv, out FaceHits hits) {
  ++st.counters.intervals;
  IGACAST_TRACE_EVENT(TraceEvent_Interval, SCALAR(iv.tIn), SCALAR(iv.tOut), int(iv.surface), 0,
                      SCALAR3(SCALAR(iv.stIn[0]), SCALAR(iv.stIn[1]), SCALAR(0)));
  const uint F = sceneSurfaceFace[iv.surface];
  const SCALAR tIn = SCALAR(iv.tIn) < st.ray.tNear ? st.ray.tNear : SCALAR(iv.tIn);  // std::max
  const SCALAR tOut = SCALAR(iv.tOut) < tIn ? tIn : SCALAR(iv.tOut);                  // std::max
  // Where the ray ends: the nearest pending opaque boundary hit, and this face's first
  // hit if it is a boundary.
  const bool boundaryEndsRay =
      opt.boundary == BoundaryMode_Opaque && opt.opacityCutoff <= SCALAR(1);
  SCALAR tStop = scalarInfinity();
  if (boundaryEndsRay)
    for (int k = 0; k < st.pendingCount; ++k)
      if (sceneFaceKind(sceneSurfaceFace[st.pending[k].surface]) == kKindOuter) {
        tStop = st.pending[k].t;
        break;
      }
  findFaceHits(sceneCell(F / uint(kFacesPerCell), gSceneHasAttr), int(F % uint(kFacesPerCell)),
               st.ray, tIn, tOut, SCALAR2(SCALAR(iv.stIn[0]), SCALAR(iv.stIn[1])),
               SCALAR2(SCALAR(iv.stOut[0]), SCALAR(iv.stOut[1])), opt, tStop,
               boundaryEndsRay && sceneFaceKind(F) == kKindOuter, st.counters, int(iv.surface),
               hits);
}

// The interval i of the pixel being walked; the including shader defines it.
Interval walkInterval(uint i);

// A multi-pass front end's walk of one pixel (accel/common/intervals.cpp castTile with
// render/caster.h KernelWalker): intervals b .. e - 1 in order,
//   for (i = b; i < e && !st.done; ++i) { walkFlush(tIn_i); walkAdd(interval i); }
//   walkEnd();
// with walk.h's
//   walkFlush(tSafe): while (pending && !done && nearestFinal(tSafe)) processNearest;
//   walkAdd(iv): if (done) return; count, trace, findFaceHits; per hit: if the pending
//                hits are full { ++anomalies; processNearest; if (done) return; }
//                insert;
//   walkEnd: walkFlush(infinity).
// The same steps in the same order as one loop whose only processNearest is at its end
// (one inlined copy of processHit instead of three).
const int kStageFlush = 0, kStageAdd = 1;

void walkIntervals(KernelOptions opt, uint b, uint e) {
  uint i = b;
  int stage = kStageFlush;
  FaceHits hits;
  hits.count = 0;
  int k = 0;
  uint surface = 0u;
  for (;;) {
    if (stage == kStageFlush) {
      const bool more = i < e && !st.done;  // castTile's condition; else walkEnd's flush
      const SCALAR tSafe = more ? SCALAR(walkInterval(i).tIn) : scalarInfinity();
      if (!(st.pendingCount > 0 && !st.done && nearestFinal(tSafe))) {
        if (!more) return;
        const Interval iv = walkInterval(i);
        ++i;
        surface = iv.surface;
        walkAddHits(opt, iv, hits);  // (not done: `more`)
        k = 0;
        stage = kStageAdd;
        continue;
      }
    } else {
      if (k == hits.count) {
        stage = kStageFlush;
        continue;
      }
      if (st.pendingCount != kMaxPendingHits) {
        insertPending(PendingHit(hits.hit[k].t, surface, hits.hit[k].st, hits.hit[k].tangents));
        ++k;
        continue;
      }
      ++st.counters.anomalies;  // too many overlapping hulls: finalize the nearest hit
      IGACAST_TRACE_EVENT(TraceEvent_Anomaly, hits.hit[k].t, hits.hit[k].t, int(surface),
                          kAnomalyPendingHitsFull, SCALAR3(hits.hit[k].st, SCALAR(0)));
    }
    processNearest(opt);
    if (stage == kStageAdd && st.done) stage = kStageFlush;  // walkAdd returns
  }
}

#endif  // IGACAST_WALK_GLSL
