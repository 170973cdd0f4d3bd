#include "model/io/eval_points.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "model/error.h"

namespace igacast {

std::vector<EvalPoint> readEvalPoints(const std::string& content, const std::string& path,
                                      const NurbsModel& model) {
  nlohmann::json pts;
  try {
    pts = nlohmann::json::parse(content);
  } catch (const nlohmann::json::exception& e) {
    throw ModelError(path, -1, "json", e.what());
  }
  if (!pts.is_array()) throw ModelError(path, -1, "points", "expected a list of {patch, uvw}");
  std::vector<EvalPoint> out;
  for (size_t i = 0; i < pts.size(); ++i) {
    const nlohmann::json& e = pts[i];
    const std::string f = fmt::format("[{}]", i);
    if (!e.is_object() || !e.contains("patch") || !e["patch"].is_number_integer())
      throw ModelError(path, -1, f + ".patch", "expected an integer patch index");
    const int patch = e["patch"].get<int>();
    if (patch < 0 || patch >= static_cast<int>(model.patches.size()))
      throw ModelError(
          path, -1, f + ".patch",
          fmt::format("patch {} does not exist (the model has {})", patch, model.patches.size()));
    if (!e.contains("uvw") || !e["uvw"].is_array() || e["uvw"].size() != 3)
      throw ModelError(path, patch, f + ".uvw", "expected [u, v, w]");
    EvalPoint p;
    p.patch = patch;
    for (int d = 0; d < 3; ++d) {
      if (!e["uvw"][d].is_number()) throw ModelError(path, patch, f + ".uvw", "not a number");
      p.uvw[d] = e["uvw"][d].get<double>();
      const auto r = knotRange(model.patches[patch], d);
      if (!(p.uvw[d] >= r[0] && p.uvw[d] <= r[1]))
        throw ModelError(
            path, patch, fmt::format("{}.uvw[{}]", f, d),
            fmt::format("{} is outside the knot range [{}, {}]", p.uvw[d], r[0], r[1]));
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace igacast
