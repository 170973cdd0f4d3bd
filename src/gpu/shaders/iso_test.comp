#version 460
// The bit-level check of iso.glsl (tests/gpu_iso_twin_test.cpp Gpu.IsoSearch*): per
// case i, a segment of cell caseInt[2i] with caseInt[2i + 1] isovalues, and
// caseIn[kIn i ..] = the ray's o, d, n1, n2 (3 each), pixelPerT, tNear, then ta, tb,
// ua (3), cellSize, the isovalues (kMaxIso). The search of walk.h
// detail::searchSegment (isoSearchBegin, isoSearchNext, isoHitTaken), stopping after
// kTake hits, by adaptive and by equidistant sampling (the options buffer's other
// fields). outValues[kOut i ..]: per method m (at m kPerMethod), per hit h < kTake (at
// 9 h) t, u (3), s.a, s.x (3), dPsi. outInts[kInts i ..]: per method (at kIntsPer m)
// the hit count, the 8 RayCounters fields, the hits' isovalue indices (kTake); last,
// 1 if lavapipe's loop limiter was hit (loop_limit.glsl).
// Bindings 0..5: the scene; 6: the KernelOptions; 7..10: cases and results; with
// IGACAST_TRACE (the trace variant, which traces every case it runs) 11, 12:
// the trace buffers (trace.glsl).
#define IGACAST_BINDING_OPTIONS 6
#ifdef IGACAST_TRACE
#define IGACAST_BINDING_TRACE_INTS 11
#define IGACAST_BINDING_TRACE_VALUES 12
#endif

#include "iso.glsl"
#include "loop_limit.glsl"
#include "scene.glsl"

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

const int kMaxIso = 3;
const int kTake = 6;
const uint kIn = 20u + uint(kMaxIso);
const uint kPerMethod = uint(9 * kTake);
const uint kOut = 2u * kPerMethod;
const uint kIntsPer = uint(9 + kTake);
const uint kInts = 2u * kIntsPer + 1u;  // + whether the loop limiter was hit

SCALAR3 in3(uint b) { return SCALAR3(caseIn[b], caseIn[b + 1u], caseIn[b + 2u]); }

void main() {
  if (gl_GlobalInvocationID.x >= count) return;
  const uint i = gl_GlobalInvocationID.x + first;
#ifdef IGACAST_TRACE
  gTraceOn = true;
#endif
  const int cellId = caseInt[2u * i];
  const CellView cell = sceneCell(uint(cellId), true);
  const uint b = kIn * i;
  Ray ray;
  ray.o = in3(b);
  ray.d = in3(b + 3u);
  ray.n1 = in3(b + 6u);
  ray.n2 = in3(b + 9u);
  ray.pixelPerT = caseIn[b + 12u];
  ray.tNear = caseIn[b + 13u];
  const SCALAR ta = caseIn[b + 14u], tb = caseIn[b + 15u];
  const SCALAR3 ua = in3(b + 16u);
  const SCALAR cellSize = caseIn[b + 19u];
  KernelOptions opt = loadKernelOptions();
  opt.isoCount = caseInt[2u * i + 1u];
  for (int k = 0; k < kMaxIso; ++k) opt.iso[k].value = caseIn[b + 20u + uint(k)];
  for (int m = 0; m < 2; ++m) {
    opt.sampling = m == 0 ? SamplingMethod_Adaptive : SamplingMethod_Equidistant;
    RayCounters c = RayCounters(0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
    const uint o = kOut * i + uint(m) * kPerMethod;
    const uint oi = kInts * i + kIntsPer * uint(m);
    for (uint q = 0u; q < kPerMethod; ++q) outValues[o + q] = SCALAR(0);
    for (int h = 0; h < kTake; ++h) outInts[oi + 9u + uint(h)] = -1;
    IsoSearch s = isoSearchBegin(cell, ray, ta, tb, ua, cellSize, opt, c, cellId);
    IsoHits hits;
    int taken = 0;
    while (taken < kTake && isoSearchNext(s, ray, opt, c, hits))
      for (int k = 0; k < hits.count && taken < kTake; ++k) {
        isoHitTaken(s, hits, k, c);
        const IsoSample x = hits.hit[k];
        const uint q = o + uint(9 * taken);
        outValues[q] = x.t;
        for (int d = 0; d < 3; ++d) outValues[q + 1u + uint(d)] = x.u[d];
        outValues[q + 4u] = x.s.a;
        for (int d = 0; d < 3; ++d) outValues[q + 5u + uint(d)] = x.s.x[d];
        outValues[q + 8u] = x.dPsi;
        outInts[oi + 9u + uint(taken)] = hits.iso[k];
        ++taken;
      }
    outInts[oi] = taken;
    outInts[oi + 1u] = int(c.intervals);
    outInts[oi + 2u] = int(c.pointEvaluations);
    outInts[oi + 3u] = int(c.newtonIterations);
    outInts[oi + 4u] = int(c.samples);
    outInts[oi + 5u] = int(c.faceRoots);
    outInts[oi + 6u] = int(c.bisectionSteps);
    outInts[oi + 7u] = int(c.isoHits);
    outInts[oi + 8u] = int(c.anomalies);
  }
  outInts[kInts * i + 2u * kIntsPer] = loopLimitHit() ? 1 : 0;
}
