#include "render/renderer.h"

#include <chrono>

#include <fmt/format.h>

#include "kernel/simd/simd.h"
#include "render/camera.h"
#include "render/caster.h"
#include "render/kernel_data.h"

namespace igacast {

namespace {

template <class T, class Trace>
RenderOutput run(Model& model, const Camera& camera, const RenderSettings& s, Trace& trace) {
  RenderOutput out;
  const FrameSetup setup = makeFrameSetup(model, camera, s);
  std::unique_ptr<FrontEnd> fe = makeFrontEnd(s.frontEnd);
  fe->build(model, setup, out.report);

  KernelData<T> data;
  makeKernelData(model, s.attribute, data);
  if (s.cpuKernel == CpuKernel::Simd) useSimdKernel(model, s.attribute, data);
  out.report.counters["kernel_arrays_ms"] = data.arraysMs;
  const KernelOptions<T> opt = convertOptions<T>(s.kernel);
  out.fb.resize(camera.width, camera.height);
  const T tNear = T(setup.tNear);
  KernelCaster<T, Trace> caster(data.scene, opt, setup.camera, tNear, setup.window, out.fb, trace);
  const auto t0 = std::chrono::steady_clock::now();
  fe->render(setup, caster, out.report);
  out.totalMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  out.counters = caster.totals();
  out.rays = static_cast<size_t>(setup.window.row1 - setup.window.row0) *
             static_cast<size_t>(setup.window.col1 - setup.window.col0);
  return out;
}

}  // namespace

CpuKernel defaultCpuKernel() {
  static const CpuKernel k = simd::vectorised(true) ? CpuKernel::Simd : CpuKernel::Scalar;
  return k;
}

FrameSetup makeFrameSetup(Model& model, const Camera& camera, const RenderSettings& s) {
  FrameSetup setup;
  setup.model = &model;
  setup.camera = cameraFrame(camera);
  setup.tNear = nearPlaneDepth(setup.camera, model.size, 0.5 * (model.lo + model.hi));
  setup.window = s.window.value_or(PixelWindow::image(camera.width, camera.height));
  setup.attribute = s.attribute;
  for (int i = 0; i < s.kernel.isoCount; ++i) setup.isovalues.push_back(s.kernel.iso[i].value);
  setup.boundary = s.kernel.boundary != BoundaryMode::Off;
  setup.options = s.frontEndOptions;
  setup.options.hullGuesses = s.kernel.faces == FaceMethod::Heuristic;
  setup.progress = s.progress;
  return setup;
}

RenderOutput renderFrame(Model& model, const Camera& camera, const RenderSettings& s) {
  NoTrace none;
  if (s.precision == Precision::Float) return run<float>(model, camera, s, none);
  return run<double>(model, camera, s, none);
}

RenderOutput traceFrame(Model& model, const Camera& camera, const RenderSettings& settings, int row,
                        int col, const TraceSink& sink) {
  SinkTrace trace{sink};
  RenderSettings s = settings;
  s.window = PixelWindow::pixel(row, col);
  s.progress = nullptr;
  if (s.precision == Precision::Float) return run<float>(model, camera, s, trace);
  return run<double>(model, camera, s, trace);
}

}  // namespace igacast
