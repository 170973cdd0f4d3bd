// One frame: the front end's passes and the kernel, with timings and counters.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "accel/accel.h"
#include "kernel/camera.h"
#include "kernel/options.h"
#include "kernel/trace.h"
#include "render/framebuffer.h"

namespace igacast {

enum class Precision { Float = 0, Double = 1 };  // render/names.h spells them
// Where the frame is rendered: the CPU reference, or the GPU twin on a Vulkan device
// (gpu/renderer.h; setup/render.h picks). render/names.h spells them.
enum class Device { Cpu = 0, Vulkan = 1 };
// The CPU kernel's point evaluation (--kernel): the scalar reference the GLSL twin
// mirrors, or its vectorised twin (kernel/simd/). render/names.h spells them.
enum class CpuKernel { Scalar = 0, Simd = 1 };
// simd where this CPU evaluates double with vectors (AVX2 or better), else scalar.
CpuKernel defaultCpuKernel();

struct RenderSettings {
  std::string frontEnd = defaultFrontEnd();  // its name (--accel)
  FrontEndOptions frontEndOptions;
  KernelOptions<double> kernel;  // converted for the float kernel
  Precision precision = Precision::Double;
  Device device = Device::Cpu;               // --device
  CpuKernel cpuKernel = defaultCpuKernel();  // --kernel (the CPU's; the GPU mirrors scalar)
  std::string gpu;                           // --gpu NAME: the Vulkan device whose name contains it
  int attribute = -1;                        // index into the model's attributes, -1: none
  std::optional<PixelWindow> window;         // default: the whole image
  std::function<void(double)> progress;
};

struct RenderOutput {
  Framebuffer fb;
  FrontEndReport report;
  RayCounters counters;
  double totalMs = 0;  // the frame: generate + sort + cast (as measured around them)
  size_t rays = 0;
  // Where it ran: "cpu", or "vulkan" with the device's name and the host's clock of
  // what the timestamps do not cover (ms): upload, readback, and cast_wall and
  // passes_wall (generate + sort) around the submits, since lavapipe's timestamps do
  // not wait for a compute dispatch to finish (docs/gpu.md). The stats add them to the
  // pass timings.
  std::string device = "cpu";
  std::string deviceName;
  std::map<std::string, double> hostTimingsMs;
};

// The kernel's options in its scalar (the settings hold them in double).
template <class T>
inline KernelOptions<T> convertOptions(const KernelOptions<double>& o) {
  KernelOptions<T> r;
  r.faces = o.faces;
  r.cubicCheck = o.cubicCheck;
  r.sampling = o.sampling;
  r.tmaxScale = T(o.tmaxScale);
  r.stepPx = T(o.stepPx);
  r.epsPx = T(o.epsPx);
  r.bisectPx = T(o.bisectPx);
  r.domainSlack = T(o.domainSlack);
  r.maxNewton = o.maxNewton;
  r.maxBisection = o.maxBisection;
  r.maxSamples = o.maxSamples;
  r.boundary = o.boundary;
  r.boundaryOpacity = T(o.boundaryOpacity);
  r.opacityCutoff = T(o.opacityCutoff);
  r.isoCount = o.isoCount;
  for (int i = 0; i < o.isoCount; ++i) {
    r.iso[i].value = T(o.iso[i].value);
    r.iso[i].color = Vec3<T>(o.iso[i].color);
    r.iso[i].opacity = T(o.iso[i].opacity);
  }
  r.legendLo = T(o.legendLo);
  r.legendHi = T(o.legendHi);
  r.haveAttribute = o.haveAttribute;
  return r;
}

// The frame every device renders: camera frame, near plane, window, isovalues and the
// front end's options, from the settings (one definition for the CPU and the GPU).
FrameSetup makeFrameSetup(Model& model, const Camera& camera, const RenderSettings& settings);

// Renders with no trace. Throws std::invalid_argument for an unknown front end.
RenderOutput renderFrame(Model& model, const Camera& camera, const RenderSettings& settings);

// One kernel step, as `igacast trace` prints it (kernel/trace.h says what a, b, i, j
// and v mean for each event).
struct TraceRecord {
  TraceEvent event;
  double a, b;
  int i, j;
  glm::dvec3 v;
};
using TraceSink = std::function<void(const TraceRecord&)>;

// The trace policy that hands every record to a sink.
struct SinkTrace {
  static constexpr bool enabled = true;
  TraceSink sink;
  template <class T, class V>
  void operator()(TraceEvent e, T a, T b, int i, int j, const V& v) {
    sink({e, double(a), double(b), i, j, glm::dvec3(double(v.x), double(v.y), double(v.z))});
  }
};

// The same passes for the one pixel (row, col), single-threaded, every kernel step
// handed to `sink`.
RenderOutput traceFrame(Model& model, const Camera& camera, const RenderSettings& settings, int row,
                        int col, const TraceSink& sink);

}  // namespace igacast
