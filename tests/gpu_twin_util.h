// Shared by the GPU twin tests of the kernel's walk functions (gpu_face_hits_twin_test.cpp,
// gpu_iso_twin_test.cpp): case push constants, the trace recorder and the comparison of
// traces, the rays through scene points, the options buffer.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu/buffer.h"
#include "gpu/compute.h"
#include "gpu/context.h"
#include "gpu/kernel_options.h"
#include "gpu_test_util.h"
#include "kernel/camera.h"
#include "kernel/evaluate.h"
#include "kernel/face_hits.h"
#include "kernel/hermite.h"
#include "kernel/iso.h"
#include "kernel/linalg.h"
#include "kernel/options.h"
#include "kernel/ray.h"
#include "kernel/shade.h"
#include "kernel/trace.h"
#include "render/camera.h"
#include "render/kernel_data.h"

namespace igacast::gpu::twin {

struct CountPush {
  uint32_t count;
};

// face_hits_test.comp and iso_test.comp: `count` cases from case `first`.
struct CasePush {
  uint32_t count;
  uint32_t first;
};

// A trace (trace.h / trace.glsl), event by event: the CPU's through this recorder, the
// GPU's from the test shader's IGACAST_TRACE variant.
struct TraceEventRecord {
  int e, i, j;
  double v[5];  // a, b, v.x, v.y, v.z (exact for float too)
  bool operator==(const TraceEventRecord& o) const {
    if (e != o.e || i != o.i || j != o.j) return false;
    for (int k = 0; k < 5; ++k)
      if (!sameBits(v[k], o.v[k])) return false;
    return true;
  }
};

struct TraceRecorder {
  static constexpr bool enabled = true;
  template <class T, class V>
  void operator()(TraceEvent e, T a, T b, int i, int j, const V& v) {
    events.push_back({int(e), i, j, {double(a), double(b), double(v.x), double(v.y), double(v.z)}});
  }
  std::vector<TraceEventRecord> events;
};

inline std::size_t differingValues(const Agreement& a) {
  std::size_t d = 0;
  for (std::size_t g = 0; g < a.values.size(); ++g) d += a.values[g] - a.identical[g];
  return d;
}

// Cases per scene: `n`, or IGACAST_TWIN_CASES if set (to look into a failure faster).
inline std::size_t casesPerScene(std::size_t n) {
  const char* v = std::getenv("IGACAST_TWIN_CASES");
  return v != nullptr ? std::strtoul(v, nullptr, 10) : n;
}

constexpr uint32_t kTraceCapacity = 1 << 14;

// Runs case `index` through `shader` (a *_trace_* variant, bindings as `bind` plus the
// two trace buffers) and returns its events.
template <class T>
std::vector<TraceEventRecord> gpuTrace(Context& ctx, ComputePipeline& shader,
                                       std::vector<Buffer*> bind, uint32_t index, double& ms) {
  Buffer ints(ctx, (3 + 3 * kTraceCapacity) * sizeof(int32_t), "traceInts");
  Buffer values(ctx, 5 * kTraceCapacity * sizeof(T), "traceValues");
  const std::span<uint32_t> header = ints.as<uint32_t>();
  header[0] = 0;
  header[1] = kTraceCapacity;
  header[2] = 0;
  bind.push_back(&ints);
  bind.push_back(&values);
  dispatchCasesOn(ctx, shader, bind, CasePush{1, index}, 1, ms);
  const std::span<const int32_t> ti = ints.as<const int32_t>();
  const std::span<const T> tv = values.as<const T>();
  EXPECT_EQ(ti[2], 0) << "trace events dropped";
  std::vector<TraceEventRecord> out;
  for (int k = 0; k < ti[0]; ++k) {
    TraceEventRecord r{ti[3 + 3 * k], ti[4 + 3 * k], ti[5 + 3 * k], {}};
    for (int q = 0; q < 5; ++q) r.v[q] = double(tv[5 * k + q]);
    out.push_back(r);
  }
  return out;
}

// Compares two traces; prints the first differing event (the step where the twin
// departs from the C++) and returns whether they are equal.
inline bool sameTrace(const std::vector<TraceEventRecord>& gpu,
                      const std::vector<TraceEventRecord>& cpu, const std::string& what) {
  const std::size_t n = std::min(gpu.size(), cpu.size());
  for (std::size_t k = 0; k <= n; ++k) {
    if (k == n && gpu.size() == cpu.size()) return true;
    if (k < n && gpu[k] == cpu[k]) continue;
    std::printf("  trace of %s: %zu GPU events, %zu CPU events; first difference at event %zu\n",
                what.c_str(), gpu.size(), cpu.size(), k);
    for (std::size_t q = k > 2 ? k - 2 : 0; q < std::min(k + 2, std::max(gpu.size(), cpu.size()));
         ++q)
      for (int side = 0; side < 2; ++side) {
        const std::vector<TraceEventRecord>& t = side == 0 ? gpu : cpu;
        if (q >= t.size()) continue;
        std::printf("    %zu %s event %d i %d j %d: %.17g %.17g (%.17g, %.17g, %.17g)\n", q,
                    side == 0 ? "gpu" : "cpu", t[q].e, t[q].i, t[q].j, t[q].v[0], t[q].v[1],
                    t[q].v[2], t[q].v[3], t[q].v[4]);
      }
    return false;
  }
  return true;
}

// The trace variant of case `index` on the GPU against the C++'s events of the same
// case: one comparison of `group` in `agree` (equal, or the first step where the twin
// departs is printed).
template <class T>
void compareGpuTrace(Context& ctx, ComputePipeline& traceShader, const std::vector<Buffer*>& bind,
                     std::size_t index, const std::vector<TraceEventRecord>& cpuEvents,
                     const std::string& caseName, std::size_t group, Agreement& agree) {
  const std::vector<TraceEventRecord> gpuEvents =
      gpuTrace<T>(ctx, traceShader, bind, static_cast<uint32_t>(index), agree.dispatchMs);
  const std::string what = caseName + " case " + std::to_string(index);
  agree.compareInt(group, sameTrace(gpuEvents, cpuEvents, what) ? 1 : 0, 1,
                   [&] { return what + " (trace)"; });
}

template <class T>
T largest(const Vec3<T>& v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

template <class T>
Buffer optionsBuffer(Context& ctx, const KernelOptions<T>& opt) {
  const PackedKernelOptions<T> p = packKernelOptions(opt);
  return Buffer::of<uint8_t>(
      ctx, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(&p), sizeof p), "options");
}

// The ray fields as the test shaders read them: o, d, n1, n2, pixelPerT, tNear.
template <class T>
void pushRay(std::vector<T>& v, const Ray<T>& r) {
  for (const Vec3<T>& x : {r.o, r.d, r.n1, r.n2})
    for (int k = 0; k < 3; ++k) v.push_back(x[k]);
  v.push_back(r.pixelPerT);
  v.push_back(r.tNear);
}

constexpr const char* kCounterNames[8] = {"intervals", "pointEvaluations", "newtonIterations",
                                          "samples",   "faceRoots",        "bisectionSteps",
                                          "isoHits",   "anomalies"};

inline void counterFields(const RayCounters& c, int out[8]) {
  const uint32_t v[8] = {c.intervals, c.pointEvaluations, c.newtonIterations, c.samples,
                         c.faceRoots, c.bisectionSteps,   c.isoHits,          c.anomalies};
  for (int k = 0; k < 8; ++k) out[k] = static_cast<int>(v[k]);
}

// A ray through world point p: three in four from one of the scene's cameras (its eye,
// its pixel footprint, its near plane), the rest from a random point 0.5 to 3 model
// sizes away in a random direction, with the camera's footprint.
template <class T>
Ray<T> rayThrough(const EvalScene& es, const glm::dvec3& p, std::mt19937_64& rng) {
  std::uniform_int_distribution<std::size_t> view(0, es.views.size() - 1);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  const CameraFrame<double> k = cameraFrame(es.views[view(rng)]);
  const glm::dvec3 centre = 0.5 * (es.model.lo + es.model.hi);
  const double tNear = nearPlaneDepth(k, es.model.size, centre);
  glm::dvec3 eye = k.eye;
  if (unit(rng) < 0.25) {
    glm::dvec3 dir;
    do dir = glm::dvec3(sym(rng), sym(rng), sym(rng));
    while (glm::length(dir) < 0.1 || glm::length(dir) > 1);
    eye = p + glm::normalize(dir) * (es.model.size * (0.5 + 2.5 * unit(rng)));
  }
  return makeRay<T>(Vec3<T>(eye), Vec3<T>(glm::normalize(p - eye)), T(pixelPerT(k)), T(tNear));
}

}  // namespace igacast::gpu::twin
