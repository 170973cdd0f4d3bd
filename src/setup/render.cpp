#include "setup/render.h"

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "gpu/context.h"
#include "gpu/renderer.h"

namespace igacast::setup {

namespace {

// One context per --gpu name for the process: it keeps the compiled pipelines
// (Context::pipeline), so that the bench's repeats and a command's several frames
// compile the cast pass once (about a minute on lavapipe).
gpu::Context& contextFor(const RenderSettings& s) {
  static std::map<std::string, std::unique_ptr<gpu::Context>> contexts;
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<gpu::Context>& c = contexts[s.gpu];
  if (!c) {
    gpu::ContextOptions o;
    o.gpuName = s.gpu;
    c = std::make_unique<gpu::Context>(o);
  }
  return *c;
}

}  // namespace

RenderOutput renderOn(Model& model, const Camera& camera, const RenderSettings& settings) {
  if (settings.device == Device::Cpu) return renderFrame(model, camera, settings);
  return gpu::renderFrameVulkan(contextFor(settings), model, camera, settings);
}

RenderOutput traceOn(Model& model, const Camera& camera, const RenderSettings& settings, int row,
                     int col, const TraceSink& sink) {
  if (settings.device == Device::Cpu) return traceFrame(model, camera, settings, row, col, sink);
  return gpu::traceFrameVulkan(contextFor(settings), model, camera, settings, row, col, sink);
}

}  // namespace igacast::setup
