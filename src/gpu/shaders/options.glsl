// GLSL twin of src/kernel/options.h: the method enums, KernelOptions and the per-ray
// counters. The host packs a KernelOptions<T> into one storage buffer of fixed layout
// (src/gpu/kernel_options.h packKernelOptions, the only writer of that layout):
//   optInt[kOptInts]        faces, cubicCheck, sampling, maxNewton, maxBisection,
//                           maxSamples, boundary, isoCount, haveAttribute
//   optScalar[kOptScalars]  tmaxScale, stepPx, epsPx, bisectPx, domainSlack,
//                           boundaryOpacity, opacityCutoff, legendLo, legendHi, then per
//                           isovalue i at 9 + 5 i: value, color r, g, b, opacity
// in set IGACAST_SCENE_SET, binding IGACAST_BINDING_OPTIONS (define it before the
// include; without it only the types are declared). loadKernelOptions() reads it.
#ifndef IGACAST_OPTIONS_GLSL
#define IGACAST_OPTIONS_GLSL

#include "scalar.glsl"

#ifndef IGACAST_SCENE_SET
#define IGACAST_SCENE_SET 0
#endif

#ifndef IGACAST_MAX_ISOVALUES
#error "IGACAST_MAX_ISOVALUES comes from src/kernel/options.h through src/gpu/shaders.cmake"
#endif
const int kMaxIsovalues = IGACAST_MAX_ISOVALUES;

// enum class FaceMethod
const int FaceMethod_RootIso = 0;    // sampling-based root isolation + Newton (6.3)
const int FaceMethod_Heuristic = 1;  // two Newton starts from the hull entry and exit
// enum class SamplingMethod
const int SamplingMethod_Adaptive = 0;     // distance estimate (eq. 7-13)
const int SamplingMethod_Equidistant = 1;  // fixed steps of stepPx pixel footprints
// enum class BoundaryMode
const int BoundaryMode_Opaque = 0;
const int BoundaryMode_Transparent = 1;
const int BoundaryMode_Off = 2;

struct IsoStyle {
  SCALAR value;
  SCALAR3 color;
  SCALAR opacity;
};

struct KernelOptions {
  int faces;  // FaceMethod_*
  bool cubicCheck;
  int sampling;  // SamplingMethod_*
  SCALAR tmaxScale;
  SCALAR stepPx;
  SCALAR epsPx;
  SCALAR bisectPx;
  SCALAR domainSlack;
  int maxNewton;
  int maxBisection;
  int maxSamples;
  int boundary;  // BoundaryMode_*
  SCALAR boundaryOpacity;
  SCALAR opacityCutoff;
  int isoCount;
  IsoStyle iso[kMaxIsovalues];
  SCALAR legendLo, legendHi;
  bool haveAttribute;
};

const int kOptInts = 16;
const int kOptScalars = 9 + 5 * kMaxIsovalues;

#ifdef IGACAST_BINDING_OPTIONS
layout(std430, set = IGACAST_SCENE_SET, binding = IGACAST_BINDING_OPTIONS) readonly buffer
    KernelOptionsBuffer {
  int optInt[kOptInts];
  SCALAR optScalar[kOptScalars];
};

KernelOptions loadKernelOptions() {
  KernelOptions o;
  o.faces = optInt[0];
  o.cubicCheck = optInt[1] != 0;
  o.sampling = optInt[2];
  o.maxNewton = optInt[3];
  o.maxBisection = optInt[4];
  o.maxSamples = optInt[5];
  o.boundary = optInt[6];
  o.isoCount = optInt[7];
  o.haveAttribute = optInt[8] != 0;
  o.tmaxScale = optScalar[0];
  o.stepPx = optScalar[1];
  o.epsPx = optScalar[2];
  o.bisectPx = optScalar[3];
  o.domainSlack = optScalar[4];
  o.boundaryOpacity = optScalar[5];
  o.opacityCutoff = optScalar[6];
  o.legendLo = optScalar[7];
  o.legendHi = optScalar[8];
  for (int i = 0; i < kMaxIsovalues; ++i) {
    const int b = 9 + 5 * i;
    o.iso[i].value = optScalar[b];
    o.iso[i].color = SCALAR3(optScalar[b + 1], optScalar[b + 2], optScalar[b + 3]);
    o.iso[i].opacity = optScalar[b + 4];
  }
  return o;
}
#endif

// Counted per ray by the kernel, summed by the renderer. Zero it with
// RayCounters(0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u).
struct RayCounters {
  uint intervals;
  uint pointEvaluations;  // cell evaluations of any kind
  uint newtonIterations;
  uint samples;    // root-isolation and isosurface samples
  uint faceRoots;  // face hits accepted
  uint bisectionSteps;
  uint isoHits;
  uint anomalies;  // inconsistencies resolved by adjacency (6.4)
};

void addCounters(inout RayCounters c, RayCounters o) {  // RayCounters::add
  c.intervals += o.intervals;
  c.pointEvaluations += o.pointEvaluations;
  c.newtonIterations += o.newtonIterations;
  c.samples += o.samples;
  c.faceRoots += o.faceRoots;
  c.bisectionSteps += o.bisectionSteps;
  c.isoHits += o.isoHits;
  c.anomalies += o.anomalies;
}

#endif  // IGACAST_OPTIONS_GLSL
