#include "model/io/eval_points.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "model/error.h"
#include "model/io/json_field.h"

namespace igacast {

std::vector<EvalPoint> readEvalPoints(const std::string& content, const std::string& path,
                                      const NurbsModel& model) {
  const nlohmann::json pts = parseJsonFile(content, path);
  const JsonField<nlohmann::json> list(pts, path);
  std::vector<EvalPoint> out;
  for (size_t i = 0; i < list.size(); ++i) {
    const JsonField<nlohmann::json> e = list.at(i);
    EvalPoint p;
    p.patch = e.at("patch").integer();
    if (p.patch < 0 || p.patch >= static_cast<int>(model.patches.size()))
      e.at("patch").fail(
          fmt::format("patch {} does not exist (the model has {})", p.patch, model.patches.size()));
    const JsonField<nlohmann::json> juvw = e.at("uvw");
    juvw.array(3);
    for (int d = 0; d < 3; ++d) {
      p.uvw[d] = juvw.at(d).number();
      const auto r = knotRange(model.patches[p.patch], d);
      if (!(p.uvw[d] >= r[0] && p.uvw[d] <= r[1]))
        juvw.at(d).fail(fmt::format("{} is outside the knot range [{}, {}] of patch {}", p.uvw[d],
                                    r[0], r[1], p.patch));
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace igacast
