// The stats JSON of a render (DESIGN.md): scene, view, front end, options, image
// size, threads, counts, timings per pass, counters, pixels by kind and memory.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "model/model.h"
#include "render/framebuffer.h"
#include "render/renderer.h"

namespace igacast {

struct StatsContext {
  std::string scene, view, input;
  int threads = 1;
  double preprocessMs = 0;
  nlohmann::json options;  // the resolved settings, as given on the command line
};

// Pixels of each kind (miss, boundary, iso) and the point evaluations spent on them,
// from the framebuffer's kind and evals channels: where a frame's work goes (tricubic
// grazing at 512x512: 66% of its evaluations on pixels inside a face's hull that show
// nothing).
nlohmann::json pixelsByKind(const Framebuffer& fb);

nlohmann::json renderStats(const StatsContext& ctx, const Model& model, const Camera& camera,
                           const RenderSettings& settings, const RenderOutput& out);

}  // namespace igacast
