// The stats JSON of a render (DESIGN.md): scene, view, front end, options, image
// size, threads, counts, timings per pass, counters and memory.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "model/model.h"
#include "render/renderer.h"

namespace igacast {

struct StatsContext {
  std::string scene, view, input;
  int threads = 1;
  double preprocessMs = 0;
  nlohmann::json options;  // the resolved settings, as given on the command line
};

nlohmann::json renderStats(const StatsContext& ctx, const Model& model, const Camera& camera,
                           const RenderSettings& settings, const RenderOutput& out);

}  // namespace igacast
