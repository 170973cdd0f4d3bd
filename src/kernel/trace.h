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
  Bisection,    // one bisection step: a = t0, b = t1
  IsoHit,       // an isosurface hit: a = t, i = isovalue index, v = params
  BoundaryHit,  // a boundary hit composited: a = t, i = cell
  Anomaly,      // an inconsistency resolved by adjacency (6.4): i = cell, a = t
  Terminate,    // early ray termination: a = accumulated opacity
};

struct NoTrace {
  static constexpr bool enabled = false;
  template <class T, class V>
  void operator()(TraceEvent, T, T, int, int, const V&) {}
};

}  // namespace igacast
