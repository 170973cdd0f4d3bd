// `--device vulkan`: the paper's three passes on a Vulkan device (DESIGN.md "The GPU
// twin"): generate and sort (gpu/lists_passes.h, the twin of the lists front end), then
// cast (shaders/cast.comp, the kernel's walk in GLSL). The same RenderOutput as the
// CPU's renderFrame: framebuffer, counters, pass times (Vulkan timestamps), transfers
// and the memory of every buffer; traceFrameVulkan the GPU's trace events of one pixel.
#pragma once

#include <cstdint>
#include <vector>

#include "gpu/context.h"
#include "model/model.h"
#include "render/renderer.h"

namespace igacast::gpu {

// Throws GpuError (no device, a missing feature, a buffer past a limit) and
// std::invalid_argument for settings the GPU twin does not render (a front end other
// than lists).
RenderOutput renderFrameVulkan(Context& context, Model& model, const Camera& camera,
                               const RenderSettings& settings);

// The GPU's trace of pixel (row, col): the events the trace variant of the cast shader
// records for it, handed to `sink` in order, as traceFrame does on the CPU. The
// framebuffer holds the whole frame's render.
RenderOutput traceFrameVulkan(Context& context, Model& model, const Camera& camera,
                              const RenderSettings& settings, int row, int col,
                              const TraceSink& sink);

// Pass 3 alone: the cast of intervals given by the host (pixel p = row * width + col
// owns intervals[begin[p] .. begin[p] + count[p]), in the order the kernel takes them),
// e.g. the CPU lists front end's, to tell the cast's differences from the first two
// passes'. Timings and memory as renderFrameVulkan's, without generate and sort.
RenderOutput castIntervalsVulkan(Context& context, Model& model, const Camera& camera,
                                 const RenderSettings& settings,
                                 const std::vector<uint32_t>& intervalBegin,
                                 const std::vector<uint32_t>& intervalCount,
                                 const std::vector<Interval>& intervals);

}  // namespace igacast::gpu
