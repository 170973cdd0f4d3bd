// Kernel options (every numerical variant is explicit, DESIGN.md) and the per-ray
// counters the caller owns.
#pragma once

#include <cstdint>

#include "kernel/types.h"

namespace igacast {

enum class FaceMethod : uint8_t {
  RootIso = 0,    // sampling-based root isolation + Newton (paper 6.3), the default
  Heuristic = 1,  // two Newton starts from the hull entry and exit ([19, 23, 28, 33])
};

enum class SamplingMethod : uint8_t {
  Adaptive = 0,     // distance estimate from the derivative along the ray (eq. 7-13)
  Equidistant = 1,  // fixed steps of stepPx pixel footprints
};

enum class BoundaryMode : uint8_t { Opaque = 0, Transparent = 1, Off = 2 };

inline constexpr int kMaxIsovalues = 8;

template <class T>
struct IsoStyle {
  T value = T(0);
  Vec3<T> color = Vec3<T>(T(0.9), T(0.6), T(0.2));
  T opacity = T(1);
};

template <class T>
struct KernelOptions {
  FaceMethod faces = FaceMethod::RootIso;
  bool cubicCheck = true;  // 6.3 / 6.5: resample at a cubic-interpolated extremum
  SamplingMethod sampling = SamplingMethod::Adaptive;
  T tmaxScale = T(1);       // t_max = tmaxScale * S / n (section 6.5)
  T stepPx = T(1);          // equidistant step, in pixel footprints
  T epsPx = T(1e-3);        // Newton: stop at |f| <= epsPx footprints (eq. 3-5)
  T bisectPx = T(1e-4);     // bracketing: stop at a bracket of bisectPx footprints
  T domainSlack = T(1e-6);  // a face hit may lie this far outside [0,1]^2
  int maxNewton = 24;
  int maxBisection = 64;
  int maxSamples = 4096;  // per face or segment: a hard bound, counted when reached
  BoundaryMode boundary = BoundaryMode::Opaque;
  T boundaryOpacity = T(0.35);  // for Transparent (Opaque forces 1)
  T opacityCutoff = T(0.995);   // early ray termination
  int isoCount = 0;
  IsoStyle<T> iso[kMaxIsovalues];
  T legendLo = T(0), legendHi = T(1);  // colour map range of the boundary attribute
  bool haveAttribute = false;
};

// Counted per ray by the kernel, summed by the renderer.
struct RayCounters {
  uint32_t intervals = 0;
  uint32_t pointEvaluations = 0;  // cell evaluations of any kind
  uint32_t newtonIterations = 0;
  uint32_t samples = 0;    // root-isolation and isosurface samples
  uint32_t faceRoots = 0;  // face hits accepted
  uint32_t bisectionSteps = 0;
  uint32_t isoHits = 0;
  uint32_t anomalies = 0;  // inconsistencies resolved by adjacency (6.4)

  void add(const RayCounters& o) {
    intervals += o.intervals;
    pointEvaluations += o.pointEvaluations;
    newtonIterations += o.newtonIterations;
    samples += o.samples;
    faceRoots += o.faceRoots;
    bisectionSteps += o.bisectionSteps;
    isoHits += o.isoHits;
    anomalies += o.anomalies;
  }
};

}  // namespace igacast
