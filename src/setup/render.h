// One frame on the device the settings name (--device): the CPU reference
// (render/renderer.h) or the GPU twin (gpu/renderer.h) on the Vulkan device --gpu names.
// The render, trace and bench commands and the end-to-end tests all go through here.
#pragma once

#include "model/model.h"
#include "render/renderer.h"

namespace igacast::setup {

// GpuError (a std::runtime_error) when --device vulkan finds no usable device.
RenderOutput renderOn(Model& model, const Camera& camera, const RenderSettings& settings);

// The trace of pixel (row, col) on that device.
RenderOutput traceOn(Model& model, const Camera& camera, const RenderSettings& settings, int row,
                     int col, const TraceSink& sink);

}  // namespace igacast::setup
