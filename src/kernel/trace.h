// The kernel's trace hook: `igacast trace` prints every step of one ray through the
// same code path that renders. The kernel is templated on a Trace policy; NoTrace
// compiles every call away (and the GLSL twin has none).
#pragma once

namespace igacast {

enum class TraceEvent : int {
  Interval,     // a candidate interval from the front end: a = tIn, b = tOut, i = surface
  RootSample,   // root isolation sample: a = t, b = signed distance g, v = cell params
  IsoSample,    // isosurface sample: a = t, b = attribute - nearest isovalue, v = params
  Newton,       // one Newton iteration: a = residual, i = iteration, j = 0 point, 1 face
  FaceRoot,     // a face hit: a = t, v.xy = face params, i = surface
  FaceReject,   // a Newton result rejected: a = t, b = residual, v.xy = face params
  Classify,     // a hit classified: i = cell, j = 1 entering / 0 leaving, a = t
  Segment,      // a segment inside a cell: a = tIn, b = tOut, i = cell
  Bisection,    // one bracketing step (Illinois, iso.h): a = t0, b = t1
  IsoHit,       // an isosurface hit: a = t, i = isovalue index, v = params
  BoundaryHit,  // a boundary hit composited: a = t, i = cell
  Anomaly,      // an inconsistency (RayCounters::anomalies): j = its kind (below), a = t
  Terminate,    // early ray termination: a = accumulated opacity
  FaceMiss,     // the face's net shows the ray misses it (face_miss.h): a = tIn, b = tOut,
                // i = surface
  FaceStop,     // root isolation stops where the ray ends (face_hits.h): a = the last
                // sample that inverted (tIn if none has), b = the ray's end, i = surface
};

// The kinds of TraceEvent::Anomaly (j), one per place that counts an anomaly; b, i and v
// as each says.
inline constexpr int kAnomalyMissedEntry = 0;      // left without an entry: i cell, b start
inline constexpr int kAnomalyLeftUnnoticed = 1;    // still open at another entry: i cell, b entry
inline constexpr int kAnomalyEnteredTwice = 2;     // i cell, b the first entry (the later kept)
inline constexpr int kAnomalyOpenCellsFull = 3;    // i cell, entry dropped
inline constexpr int kAnomalyPendingHitsFull = 4;  // i surface: the nearest hit finalized
inline constexpr int kAnomalyFaceHitsFull = 5;     // i surface, b residual: hit dropped
inline constexpr int kAnomalyRootSampleCap = 6;    // i surface, b tOut: root isolation ends
inline constexpr int kAnomalyIsoSampleCap = 7;     // i cell, b segment end: iso search ends

struct NoTrace {
  static constexpr bool enabled = false;
  template <class T, class V>
  void operator()(TraceEvent, T, T, int, int, const V&) {}
};

}  // namespace igacast
