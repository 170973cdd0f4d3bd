#include "setup/render.h"

#include "gpu/context.h"
#include "gpu/renderer.h"

namespace igacast::setup {

namespace {

gpu::ContextOptions contextOptions(const RenderSettings& s) {
  gpu::ContextOptions o;
  o.gpuName = s.gpu;
  return o;
}

}  // namespace

RenderOutput renderOn(Model& model, const Camera& camera, const RenderSettings& settings) {
  if (settings.device == Device::Cpu) return renderFrame(model, camera, settings);
  gpu::Context context(contextOptions(settings));
  return gpu::renderFrameVulkan(context, model, camera, settings);
}

RenderOutput traceOn(Model& model, const Camera& camera, const RenderSettings& settings, int row,
                     int col, const TraceSink& sink) {
  if (settings.device == Device::Cpu) return traceFrame(model, camera, settings, row, col, sink);
  gpu::Context context(contextOptions(settings));
  return gpu::traceFrameVulkan(context, model, camera, settings, row, col, sink);
}

}  // namespace igacast::setup
