#version 460
// The bit-level check of face_hits.glsl (tests/gpu_face_hits_twin_test.cpp
// Gpu.FaceHits*): per case i, face caseInt[3i + 1] of cell caseInt[3i] (surface id
// caseInt[3i + 2], for the trace), the ray caseIn[kIn i ..] = o, d, n1, n2 (3 each),
// pixelPerT, tNear, then tIn, tOut, stIn (2), stOut (2), tStop, hitsEndRay (0 or 1);
// findFaceHits by rootiso and by heuristic with the options buffer's other fields, and
// rayFaceBounds with pad 0.
// outValues[kOut i ..]: per method m (at m kPerMethod), per hit h < kMaxFaceHits (at 6 h)
// t, st (2), tangents (3); then rayFaceBounds' t0, t1. outInts[kInts i ..]: per method
// (at 9 m) the hit count and the 8 RayCounters fields; last (18), 1 if lavapipe's loop
// limiter was hit (loop_limit.glsl).
// Bindings 0..5: the scene; 6: the KernelOptions; 7..10: cases and results; with
// IGACAST_TRACE (the trace variant, which traces every case it runs) 11, 12:
// the trace buffers (trace.glsl).
#define IGACAST_BINDING_OPTIONS 6
#ifdef IGACAST_TRACE
#define IGACAST_BINDING_TRACE_INTS 11
#define IGACAST_BINDING_TRACE_VALUES 12
#endif

#include "face_hits.glsl"
#include "loop_limit.glsl"

layout(local_size_x = 64) in;

layout(std430, set = 0, binding = 7) readonly buffer CaseInt { int caseInt[]; };
layout(std430, set = 0, binding = 8) readonly buffer CaseIn { SCALAR caseIn[]; };
layout(std430, set = 0, binding = 9) writeonly buffer Out { SCALAR outValues[]; };
layout(std430, set = 0, binding = 10) writeonly buffer OutInts { int outInts[]; };

// first: the case of invocation 0 (the trace variant runs one traced case).
layout(push_constant) uniform Push {
  uint count;
  uint first;
};

const uint kIn = 22u;
const uint kPerMethod = uint(6 * kMaxFaceHits);
const uint kOut = 2u * kPerMethod + 2u;
const uint kInts = 19u;  // + whether the loop limiter was hit

SCALAR3 in3(uint b) { return SCALAR3(caseIn[b], caseIn[b + 1u], caseIn[b + 2u]); }

void main() {
  if (gl_GlobalInvocationID.x >= count) return;
  const uint i = gl_GlobalInvocationID.x + first;
#ifdef IGACAST_TRACE
  gTraceOn = true;
#endif
  const CellView cell = sceneCell(uint(caseInt[3u * i]), false);
  const int f = caseInt[3u * i + 1u], surface = caseInt[3u * i + 2u];
  const uint b = kIn * i;
  Ray ray;
  ray.o = in3(b);
  ray.d = in3(b + 3u);
  ray.n1 = in3(b + 6u);
  ray.n2 = in3(b + 9u);
  ray.pixelPerT = caseIn[b + 12u];
  ray.tNear = caseIn[b + 13u];
  const SCALAR tIn = caseIn[b + 14u], tOut = caseIn[b + 15u];
  const SCALAR2 stIn = SCALAR2(caseIn[b + 16u], caseIn[b + 17u]);
  const SCALAR2 stOut = SCALAR2(caseIn[b + 18u], caseIn[b + 19u]);
  const SCALAR tStop = caseIn[b + 20u];
  const bool hitsEndRay = caseIn[b + 21u] != SCALAR(0);
  KernelOptions opt = loadKernelOptions();
  for (int m = 0; m < 2; ++m) {
    opt.faces = m == 0 ? FaceMethod_RootIso : FaceMethod_Heuristic;
    RayCounters c = RayCounters(0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
    FaceHits hits;
    findFaceHits(cell, f, ray, tIn, tOut, stIn, stOut, opt, tStop, hitsEndRay, c, surface, hits);
    const uint o = kOut * i + uint(m) * kPerMethod;
    for (int h = 0; h < kMaxFaceHits; ++h) {
      const uint q = o + uint(6 * h);
      const bool valid = h < hits.count;
      outValues[q] = valid ? hits.hit[h].t : SCALAR(0);
      outValues[q + 1u] = valid ? hits.hit[h].st.x : SCALAR(0);
      outValues[q + 2u] = valid ? hits.hit[h].st.y : SCALAR(0);
      for (int k = 0; k < 3; ++k) outValues[q + 3u + uint(k)] = valid ? hits.hit[h].tangents[k] : SCALAR(0);
    }
    const uint oi = kInts * i + 9u * uint(m);
    outInts[oi] = hits.count;
    outInts[oi + 1u] = int(c.intervals);
    outInts[oi + 2u] = int(c.pointEvaluations);
    outInts[oi + 3u] = int(c.newtonIterations);
    outInts[oi + 4u] = int(c.samples);
    outInts[oi + 5u] = int(c.faceRoots);
    outInts[oi + 6u] = int(c.bisectionSteps);
    outInts[oi + 7u] = int(c.isoHits);
    outInts[oi + 8u] = int(c.anomalies);
  }
  SCALAR t0, t1;
  rayFaceBounds(cell, f, ray, SCALAR(0), t0, t1);
  outValues[kOut * i + 2u * kPerMethod] = t0;
  outValues[kOut * i + 2u * kPerMethod + 1u] = t1;
  outInts[kInts * i + 18u] = loopLimitHit() ? 1 : 0;
}
