// The procedural scenes' models, by name, with their parameters from the scene file.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/nurbs.h"

namespace igacast {

// Throws std::invalid_argument for an unknown name (listing the valid ones) and
// ModelError for a bad parameter (field "params.KEY", file "generator").
NurbsModel generateModel(const std::string& name, const nlohmann::json& params);

std::vector<std::string> generatorNames();

namespace gen {
// One function per generator (generators/<name>.cpp; the disc_* ones in singular.cpp).
NurbsModel ring(const nlohmann::json& params);
NurbsModel bridge(const nlohmann::json& params);
NurbsModel turbine(const nlohmann::json& params);
NurbsModel tricubic(const nlohmann::json& params);
NurbsModel twisted(const nlohmann::json& params);
NurbsModel degenerate(const nlohmann::json& params);
NurbsModel thin(const nlohmann::json& params);
NurbsModel block(const nlohmann::json& params);
NurbsModel discPipe(const nlohmann::json& params);
NurbsModel discTorus(const nlohmann::json& params);
NurbsModel discBall(const nlohmann::json& params);

// Parameter access with a clear error naming the parameter (JsonField).
int intParam(const nlohmann::json& p, const char* key, int def, int lo, int hi);
bool boolParam(const nlohmann::json& p, const char* key, bool def);
double realParam(const nlohmann::json& p, const char* key, double def, double lo, double hi);
}  // namespace gen

}  // namespace igacast
