#version 460
// Pass 3, cast (paper Fig. 3): per pixel, the kernel's walk (walk.glsl) over the
// pixel's sorted intervals from the sort pass, exactly as accel/common/intervals.cpp
// castTile and render/caster.h KernelWalker do on the CPU: a pixel without intervals
// stays a miss (nothing written); otherwise walkBegin with the pixel's ray, for each
// interval until done walkFlush(tIn) and walkAdd, then walkEnd, and the result
// written as KernelCaster::write converts it.
//
// Bindings (set 0): 0..4 the cells (cell.glsl, scene.glsl; 0 and 1 unused: the control
// points and attribute values are reached by the device addresses in the push
// constants, IGACAST_SCENE_BY_ADDRESS, as a large model's exceed one binding), 5..13 the walk's tables
// (scene.glsl IGACAST_WALK_TABLES; the cells' orientation, which sceneCell reads, at 7), 14 the kernel options (options.glsl), 15..16 the
// trace buffers (trace variant only), 17 the frame (doubles: eye, f, r, u, tanHalf,
// aspect, tNear), 18..20 the sort pass's intervalBegin, intervalCount, intervals,
// 21..23 the results: outChannels (float, kChannels per pixel in framebuffer.h's
// channel order), outDepth (SCALAR: z, ziso per pixel), outCounters (uint, 8 per pixel:
// RayCounters in its field order), 24 outLimited (uint per pixel: 1 if its bundle ran
// into lavapipe's loop limiter, loop_limit.glsl; the host casts those pixels again
// alone).
#define IGACAST_SCENE_BY_ADDRESS
#define IGACAST_WALK_TABLES
#define IGACAST_BINDING_CELL_ORIENTATION 7  // among the walk's tables (renderer.cpp's order)
#define IGACAST_BINDING_OPTIONS 14
#define IGACAST_BINDING_TRACE_INTS 15
#define IGACAST_BINDING_TRACE_VALUES 16

#include "camera.glsl"
#include "lists.glsl"  // GpuInterval, as the sort pass writes it
#include "loop_limit.glsl"
#include "options.glsl"
#include "ray.glsl"
#include "walk.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(std430, set = 0, binding = 17) readonly buffer Frame { double frame[]; };
layout(std430, set = 0, binding = 18) readonly buffer IntervalBegin { uint intervalBegin[]; };
layout(std430, set = 0, binding = 19) readonly buffer IntervalCount { uint intervalCount[]; };
layout(std430, set = 0, binding = 20) readonly buffer Intervals { GpuInterval intervals[]; };
layout(std430, set = 0, binding = 21) writeonly buffer OutChannels { float outChannels[]; };
layout(std430, set = 0, binding = 22) writeonly buffer OutDepth { SCALAR outDepth[]; };
layout(std430, set = 0, binding = 23) writeonly buffer OutCounters { uint outCounters[]; };
layout(std430, set = 0, binding = 24) writeonly buffer OutLimited { uint outLimited[]; };

layout(push_constant) uniform Push {
  uint64_t ctrlAddress, attrAddress;  // cell.glsl's sceneCtrl, sceneAttr (by address)
  int width, height;
  int row0, row1, col0, col1;  // the window (PixelWindow)
  uint hasAttr;                // the scene has the shown attribute
  int traceRow, traceCol;      // the traced pixel (trace variant)
};

const uint kChannels = 15u;  // kChannelCount (framebuffer.h); checked on the host

Interval walkInterval(uint i) {
  const GpuInterval g = intervals[i];
  Interval iv;
  iv.surface = g.surface;
  iv.tIn = g.tIn;
  iv.tOut = g.tOut;
  iv.stIn = vec2(g.stIn[0], g.stIn[1]);
  iv.stOut = vec2(g.stOut[0], g.stOut[1]);
  return iv;
}

dvec3 frameVec(uint at) {
  return dvec3(frame[at], frame[at + 1u], frame[at + 2u]);
}

void main() {
  const int col = int(gl_GlobalInvocationID.x) + col0;
  const int row = int(gl_GlobalInvocationID.y) + row0;
  if (col >= col1 || row >= row1) return;
  const uint p = uint(row) * uint(width) + uint(col);
  const uint b = intervalBegin[p], e = b + intervalCount[p];
  if (b == e) return;  // no candidate: the pixel stays a miss
  gSceneHasAttr = hasAttr != 0u;
  gSceneCtrl = SceneScalars(ctrlAddress);
  gSceneAttr = SceneScalars(attrAddress);
#ifdef IGACAST_TRACE
  gTraceOn = row == traceRow && col == traceCol;
#endif
  CameraFrame k;
  k.eye = frameVec(0u);
  k.f = frameVec(3u);
  k.r = frameVec(6u);
  k.u = frameVec(9u);
  k.tanHalf = frame[12];
  k.aspect = frame[13];
  k.width = width;
  k.height = height;
  const SCALAR tNear = SCALAR(frame[14]);
  const KernelOptions opt = loadKernelOptions();

  // KernelWalker::begin
  const dvec3 d = rayDirection(k, row, col);
  walkBegin(makeRay(SCALAR3(k.eye), SCALAR3(d), SCALAR(pixelPerT(k)), tNear));
  // castTile
  walkIntervals(opt, b, e);

  // KernelCaster::write
  const PixelResult r = st.result;
  const uint o = kChannels * p;
  outChannels[o + 0u] = float(r.rgba.r);
  outChannels[o + 1u] = float(r.rgba.g);
  outChannels[o + 2u] = float(r.rgba.b);
  outChannels[o + 3u] = float(r.rgba.a);
  outChannels[o + 4u] = float(r.z);
  outChannels[o + 5u] = float(r.kind);
  outChannels[o + 6u] = float(r.normal.x);
  outChannels[o + 7u] = float(r.normal.y);
  outChannels[o + 8u] = float(r.normal.z);
  outChannels[o + 9u] = float(r.cell);
  outChannels[o + 10u] = float(r.uvw.x);
  outChannels[o + 11u] = float(r.uvw.y);
  outChannels[o + 12u] = float(r.uvw.z);
  outChannels[o + 13u] = float(st.counters.pointEvaluations);
  outChannels[o + 14u] = float(r.ziso);
  outDepth[2u * p] = r.z;
  outDepth[2u * p + 1u] = r.ziso;
  const uint c = 8u * p;
  outCounters[c + 0u] = st.counters.intervals;
  outCounters[c + 1u] = st.counters.pointEvaluations;
  outCounters[c + 2u] = st.counters.newtonIterations;
  outCounters[c + 3u] = st.counters.samples;
  outCounters[c + 4u] = st.counters.faceRoots;
  outCounters[c + 5u] = st.counters.bisectionSteps;
  outCounters[c + 6u] = st.counters.isoHits;
  outCounters[c + 7u] = st.counters.anomalies;
  outLimited[p] = loopLimitHit() ? 1u : 0u;
}
