#include "generators/generators.h"

#include <functional>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

namespace igacast {

namespace {
using Generator = std::function<NurbsModel(const nlohmann::json&)>;
const std::map<std::string, Generator>& registry() {
  static const std::map<std::string, Generator> r = {
      {"block", gen::block},     {"bridge", gen::bridge},   {"degenerate", gen::degenerate},
      {"ring", gen::ring},       {"thin", gen::thin},       {"tricubic", gen::tricubic},
      {"turbine", gen::turbine}, {"twisted", gen::twisted},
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
    throw std::invalid_argument(fmt::format("generator '{}': params must be an object", name));
  NurbsModel m = it->second(params.is_null() ? nlohmann::json::object() : params);
  m.source = "generator:" + name;
  if (m.name.empty()) m.name = name;
  return m;
}

namespace gen {

int intParam(const nlohmann::json& p, const char* key, int def, int lo, int hi) {
  if (!p.contains(key)) return def;
  const auto& v = p[key];
  if (!v.is_number_integer())
    throw std::invalid_argument(fmt::format("parameter '{}' must be an integer", key));
  const int x = v.get<int>();
  if (x < lo || x > hi)
    throw std::invalid_argument(
        fmt::format("parameter '{}' = {} is not in [{}, {}]", key, x, lo, hi));
  return x;
}

double realParam(const nlohmann::json& p, const char* key, double def, double lo, double hi) {
  if (!p.contains(key)) return def;
  const auto& v = p[key];
  if (!v.is_number())
    throw std::invalid_argument(fmt::format("parameter '{}' must be a number", key));
  const double x = v.get<double>();
  if (!(x >= lo && x <= hi))
    throw std::invalid_argument(
        fmt::format("parameter '{}' = {} is not in [{}, {}]", key, x, lo, hi));
  return x;
}

}  // namespace gen
}  // namespace igacast
