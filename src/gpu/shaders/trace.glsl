// GLSL twin of src/kernel/trace.h: the kernel's trace events. The C++ kernel is
// templated on a Trace policy and writes
//     if constexpr (Trace::enabled) trace(TraceEvent::X, a, b, i, j, v);
// the twins write
//     IGACAST_TRACE_EVENT(TraceEvent_X, a, b, i, j, v);
// which is nothing unless the shader is compiled with IGACAST_TRACE (the trace variant
// of the cast pass, `igacast trace --device vulkan`). There it appends the event to
// the trace buffers while gTraceOn is true (the cast shader sets it for the selected
// pixel only). Where the C++ passes a NoTrace (bisection samples), the twin passes
// `traced = false` and guards the event with it.
//
// Trace buffers (IGACAST_TRACE only), set IGACAST_SCENE_SET:
//   binding IGACAST_BINDING_TRACE_INTS    uint traceCount, traceCapacity, traceDropped,
//                                         then int traceInt[3 k ..] = event, i, j
//   binding IGACAST_BINDING_TRACE_VALUES  SCALAR traceValue[5 k ..] = a, b, v.x, v.y, v.z
// Events past traceCapacity are counted in traceDropped, not written.
#ifndef IGACAST_TRACE_GLSL
#define IGACAST_TRACE_GLSL

#include "scalar.glsl"

#ifndef IGACAST_SCENE_SET
#define IGACAST_SCENE_SET 0
#endif

// enum class TraceEvent, in its order.
const int TraceEvent_Interval = 0;     // a = tIn, b = tOut, i = surface
const int TraceEvent_RootSample = 1;   // a = t, b = signed distance g, v = cell params
const int TraceEvent_IsoSample = 2;    // a = t, b = attribute - nearest isovalue, v = params
const int TraceEvent_Newton = 3;       // a = residual, i = iteration, j = 0 point, 1 face
const int TraceEvent_FaceRoot = 4;     // a = t, v.xy = face params, i = surface
const int TraceEvent_FaceReject = 5;   // a = t, b = residual, v.xy = face params
const int TraceEvent_Classify = 6;     // i = cell, j = 1 entering / 0 leaving, a = t
const int TraceEvent_Segment = 7;      // a = tIn, b = tOut, i = cell
const int TraceEvent_Bisection = 8;    // a = t0, b = t1
const int TraceEvent_IsoHit = 9;       // a = t, i = isovalue index, v = params
const int TraceEvent_BoundaryHit = 10; // a = t, i = cell
const int TraceEvent_Anomaly = 11;     // j = its kind (kernel/trace.h), a = t
// kernel/trace.h's anomaly kinds (j of TraceEvent_Anomaly).
const int kAnomalyMissedEntry = 0, kAnomalyLeftUnnoticed = 1, kAnomalyEnteredTwice = 2,
          kAnomalyOpenCellsFull = 3, kAnomalyPendingHitsFull = 4, kAnomalyFaceHitsFull = 5,
          kAnomalyRootSampleCap = 6, kAnomalyIsoSampleCap = 7;
const int TraceEvent_Terminate = 12;   // a = accumulated opacity
const int TraceEvent_FaceMiss = 13;    // a = tIn, b = tOut, i = surface (face_miss.glsl)
const int TraceEvent_FaceStop = 14;    // a = last inverted sample (tIn if none), b = ray's end

#ifdef IGACAST_TRACE
layout(std430, set = IGACAST_SCENE_SET, binding = IGACAST_BINDING_TRACE_INTS) buffer TraceInts {
  uint traceCount;
  uint traceCapacity;
  uint traceDropped;
  int traceInt[];
};
layout(std430, set = IGACAST_SCENE_SET,
       binding = IGACAST_BINDING_TRACE_VALUES) writeonly buffer TraceValues {
  SCALAR traceValue[];
};

bool gTraceOn = false;

// Trace::operator(): one event of the traced pixel (one invocation writes: no atomics).
void traceEvent(int e, SCALAR a, SCALAR b, int i, int j, SCALAR3 v) {
  if (!gTraceOn) return;
  const uint k = traceCount;
  if (k >= traceCapacity) {
    ++traceDropped;
    return;
  }
  traceCount = k + 1u;
  traceInt[3u * k] = e;
  traceInt[3u * k + 1u] = i;
  traceInt[3u * k + 2u] = j;
  traceValue[5u * k] = a;
  traceValue[5u * k + 1u] = b;
  traceValue[5u * k + 2u] = v.x;
  traceValue[5u * k + 3u] = v.y;
  traceValue[5u * k + 4u] = v.z;
}
#define IGACAST_TRACE_EVENT(e, a, b, i, j, v) traceEvent(e, a, b, i, j, v)
#else
#define IGACAST_TRACE_EVENT(e, a, b, i, j, v)
#endif

#endif  // IGACAST_TRACE_GLSL
