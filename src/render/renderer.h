// One frame: the front end's passes and the kernel, with timings and counters.
#pragma once

#include <functional>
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

struct RenderSettings {
  std::string frontEnd = defaultFrontEnd();  // its name (--accel)
  FrontEndOptions frontEndOptions;
  KernelOptions<double> kernel;  // converted for the float kernel
  Precision precision = Precision::Double;
  int attribute = -1;                 // index into the model's attributes, -1: none
  std::optional<PixelWindow> window;  // default: the whole image
  std::function<void(double)> progress;
};

struct RenderOutput {
  Framebuffer fb;
  FrontEndReport report;
  RayCounters counters;
  double totalMs = 0;  // the frame: generate + sort + cast (as measured around them)
  size_t rays = 0;
};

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
