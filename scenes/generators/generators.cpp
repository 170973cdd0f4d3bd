#include "generators/generators.h"

#include <functional>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "model/io/json_field.h"

namespace igacast {

namespace {
// Generator parameters come from a scene's model.params: errors name the key under
// "params" (loadSceneModel puts the scene file and "model." in front).
const std::string kParamsFile = "generator";

using Generator = std::function<NurbsModel(const nlohmann::json&)>;
const std::map<std::string, Generator>& registry() {
  static const std::map<std::string, Generator> r = {
      {"block", gen::block},        {"bridge", gen::bridge},      {"degenerate", gen::degenerate},
      {"disc_ball", gen::discBall}, {"disc_pipe", gen::discPipe}, {"disc_torus", gen::discTorus},
      {"ring", gen::ring},          {"thin", gen::thin},          {"tricubic", gen::tricubic},
      {"turbine", gen::turbine},    {"twisted", gen::twisted},
  };
  return r;
}
}  // namespace

std::vector<std::string> generatorNames() {
  std::vector<std::string> n;
  for (const auto& [k, v] : registry()) n.push_back(k);
  return n;
}

NurbsModel generateModel(const std::string& name, const nlohmann::json& params) {
  const auto it = registry().find(name);
  if (it == registry().end()) {
    std::string valid;
    for (const auto& n : generatorNames()) valid += (valid.empty() ? "" : ", ") + n;
    throw std::invalid_argument(fmt::format("unknown generator '{}' (valid: {})", name, valid));
  }
  if (!params.is_null() && !params.is_object())
    throw ModelError(kParamsFile, -1, "params",
                     fmt::format("expected an object, got {}", jsonKind(params)));
  NurbsModel m = it->second(params.is_null() ? nlohmann::json::object() : params);
  m.source = "generator:" + name;
  if (m.name.empty()) m.name = name;
  return m;
}

namespace gen {

int intParam(const nlohmann::json& p, const char* key, int def, int lo, int hi) {
  return JsonField<nlohmann::json>(p, kParamsFile, "params").integer(key, def, lo, hi);
}

bool boolParam(const nlohmann::json& p, const char* key, bool def) {
  return JsonField<nlohmann::json>(p, kParamsFile, "params").boolean(key, def);
}

double realParam(const nlohmann::json& p, const char* key, double def, double lo, double hi) {
  const JsonField<nlohmann::json> f(p, kParamsFile, "params");
  const double x = f.number(key, def);
  if (!(x >= lo && x <= hi)) f.at(key).fail(fmt::format("{} is not in [{}, {}]", x, lo, hi));
  return x;
}

}  // namespace gen
}  // namespace igacast
