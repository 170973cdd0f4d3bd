// The points file of `igacast eval`: a JSON list of {"patch": i, "uvw": [u, v, w]},
// each checked against the model (an existing patch, parameters inside its knot range).
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "model/nurbs.h"

namespace igacast {

struct EvalPoint {
  int patch = 0;
  glm::dvec3 uvw{0.0};
};

// Throws ModelError naming the file and the entry ("[3].uvw[1]").
std::vector<EvalPoint> readEvalPoints(const std::string& content, const std::string& path,
                                      const NurbsModel& model);

}  // namespace igacast
