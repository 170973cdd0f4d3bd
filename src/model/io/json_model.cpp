#include <cmath>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "model/error.h"
#include "model/io/model_io.h"

namespace igacast {

namespace {

using nlohmann::json;

struct Ctx {
  const std::string& file;
  int patch;
  [[noreturn]] void fail(const std::string& field, const std::string& msg) const {
    throw ModelError(file, patch, field, msg);
  }
};

const json& member(const Ctx& c, const json& j, const char* key, const std::string& field) {
  if (!j.is_object()) c.fail(field, "expected an object");
  const auto it = j.find(key);
  if (it == j.end()) c.fail(field.empty() ? key : field, "missing");
  return *it;
}

double number(const Ctx& c, const json& j, const std::string& field) {
  if (!j.is_number()) c.fail(field, fmt::format("expected a number, found {}", j.type_name()));
  return j.get<double>();
}

int integer(const Ctx& c, const json& j, const std::string& field) {
  if (!j.is_number_integer() && !(j.is_number() && j.get<double>() == std::floor(j.get<double>())))
    c.fail(field, fmt::format("expected an integer, found {}", j.dump()));
  const double v = j.get<double>();
  if (!(std::abs(v) <= 1e9)) c.fail(field, fmt::format("{} is out of range", j.dump()));
  return static_cast<int>(v);
}

const json& array(const Ctx& c, const json& j, const std::string& field) {
  if (!j.is_array()) c.fail(field, fmt::format("expected an array, found {}", j.type_name()));
  return j;
}

}  // namespace

NurbsModel readJsonModel(const std::string& content, const std::string& path) {
  json doc;
  try {
    doc = json::parse(content);
  } catch (const json::exception& e) {
    throw ModelError(path, -1, "json", e.what());
  }
  const Ctx top{path, -1};
  const json& fmtField = member(top, doc, "format", "format");
  if (!fmtField.is_string() || fmtField.get<std::string>() != "nurbs-volume-model")
    top.fail("format", fmt::format("expected \"nurbs-volume-model\", found {}", fmtField.dump()));
  const int version = integer(top, member(top, doc, "version", "version"), "version");
  if (version != 1) top.fail("version", fmt::format("version {} is not supported (1 is)", version));
  NurbsModel m;
  m.source = path;
  m.name = doc.value("name", std::string());
  if (doc.contains("attribute_names")) {
    const json& names = array(top, doc["attribute_names"], "attribute_names");
    for (size_t i = 0; i < names.size(); ++i) {
      if (!names[i].is_string())
        top.fail(fmt::format("attribute_names[{}]", i), "expected a string");
      m.attributeNames.push_back(names[i].get<std::string>());
    }
  }
  const json& patches = array(top, member(top, doc, "patches", "patches"), "patches");
  for (size_t pi = 0; pi < patches.size(); ++pi) {
    const Ctx c{path, static_cast<int>(pi)};
    const json& jp = patches[pi];
    if (!jp.is_object()) c.fail("patch", "expected an object");
    NurbsPatch p;
    const json& deg = array(c, member(c, jp, "degrees", "degrees"), "degrees");
    const json& kn = array(c, member(c, jp, "knots", "knots"), "knots");
    const json& sz = array(c, member(c, jp, "size", "size"), "size");
    if (deg.size() != 3) c.fail("degrees", fmt::format("expected 3 values, found {}", deg.size()));
    if (kn.size() != 3)
      c.fail("knots", fmt::format("expected 3 knot vectors, found {}", kn.size()));
    if (sz.size() != 3) c.fail("size", fmt::format("expected 3 values, found {}", sz.size()));
    for (int d = 0; d < 3; ++d) {
      p.degree[d] = integer(c, deg[d], fmt::format("degrees[{}]", d));
      p.size[d] = integer(c, sz[d], fmt::format("size[{}]", d));
      if (p.size[d] < 1)
        c.fail(fmt::format("size[{}]", d), fmt::format("{} is not positive", p.size[d]));
      const json& U = array(c, kn[d], fmt::format("knots[{}]", d));
      for (size_t i = 0; i < U.size(); ++i)
        p.knots[d].push_back(number(c, U[i], fmt::format("knots[{}][{}]", d, i)));
    }
    const json& cp = array(c, member(c, jp, "control_points", "control_points"), "control_points");
    for (size_t i = 0; i < cp.size(); ++i) {
      const std::string f = fmt::format("control_points[{}]", i);
      const json& q = array(c, cp[i], f);
      if (q.size() != 4) c.fail(f, fmt::format("expected [x, y, z, w], found {} values", q.size()));
      p.control.emplace_back(number(c, q[0], f), number(c, q[1], f), number(c, q[2], f),
                             number(c, q[3], f));
    }
    p.attributes.resize(m.attributeNames.size());
    if (jp.contains("attributes")) {
      const json& ja = jp["attributes"];
      if (!ja.is_object()) c.fail("attributes", "expected an object");
      for (auto it = ja.begin(); it != ja.end(); ++it) {
        const int a = m.attributeIndex(it.key());
        if (a < 0) c.fail("attributes." + it.key(), "not listed in the model's attribute_names");
        const json& vals = array(c, it.value(), "attributes." + it.key());
        for (size_t i = 0; i < vals.size(); ++i)
          p.attributes[a].push_back(
              number(c, vals[i], fmt::format("attributes.{}[{}]", it.key(), i)));
      }
    }
    for (size_t a = 0; a < m.attributeNames.size(); ++a)
      if (!jp.contains("attributes") || !jp["attributes"].contains(m.attributeNames[a]))
        c.fail("attributes." + m.attributeNames[a], "missing");
    m.patches.push_back(std::move(p));
  }
  return m;
}

std::string writeJsonModel(const NurbsModel& m) {
  std::vector<int> keep;
  for (size_t a = 0; a < m.attributeNames.size(); ++a) {
    const std::string& n = m.attributeNames[a];
    if (n != "x" && n != "y" && n != "z") keep.push_back(static_cast<int>(a));
  }
  json doc;
  doc["format"] = "nurbs-volume-model";
  doc["version"] = 1;
  doc["name"] = m.name;
  doc["convention"] =
      "control_points=[x,y,z,w] cartesian; flat index i + n0*(j + n1*k); attributes evaluated "
      "rationally with geometry weights";
  json names = json::array();
  for (int a : keep) names.push_back(m.attributeNames[a]);
  doc["attribute_names"] = names;
  json patches = json::array();
  for (const NurbsPatch& p : m.patches) {
    json jp;
    jp["degrees"] = {p.degree[0], p.degree[1], p.degree[2]};
    jp["knots"] = {p.knots[0], p.knots[1], p.knots[2]};
    jp["size"] = {p.size[0], p.size[1], p.size[2]};
    json cp = json::array();
    for (const auto& c : p.control) cp.push_back({c.x, c.y, c.z, c.w});
    jp["control_points"] = cp;
    json attrs = json::object();
    for (int a : keep) attrs[m.attributeNames[a]] = p.attributes[a];
    jp["attributes"] = attrs;
    patches.push_back(jp);
  }
  doc["patches"] = patches;
  // nlohmann writes the shortest text that reads back to the same double.
  return doc.dump() + "\n";
}

}  // namespace igacast
