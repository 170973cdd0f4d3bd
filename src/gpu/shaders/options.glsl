// GLSL twin of the per-ray counters of src/kernel/options.h (RayCounters). Not yet
// here: KernelOptions and the method enums.
#ifndef IGACAST_OPTIONS_GLSL
#define IGACAST_OPTIONS_GLSL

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
