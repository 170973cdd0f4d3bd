#include <cmath>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "model/error.h"
#include "model/io/json_field.h"
#include "model/io/model_io.h"

namespace igacast {

using nlohmann::json;

NurbsModel readJsonModel(const std::string& content, const std::string& path) {
  const json doc = parseJsonFile(content, path);
  const JsonField<json> top(doc, path);
  if (top.at("format").string() != "nurbs-volume-model")
    top.at("format").fail(
        fmt::format("expected \"nurbs-volume-model\", found {}", doc["format"].dump()));
  const int version = top.at("version").integer();
  if (version != 1)
    top.at("version").fail(fmt::format("version {} is not supported (1 is)", version));
  NurbsModel m;
  m.source = path;
  m.name = top.string("name", std::string());
  if (top.has("attribute_names")) {
    const JsonField<json> names = top.at("attribute_names");
    for (size_t i = 0; i < names.size(); ++i) m.attributeNames.push_back(names.at(i).string());
  }
  const JsonField<json> patches = top.at("patches");
  for (size_t pi = 0; pi < patches.size(); ++pi) {
    const JsonField<json> jp = patches.at(pi).patch(static_cast<int>(pi));
    jp.object();
    NurbsPatch p;
    const JsonField<json> deg = jp.at("degrees"), kn = jp.at("knots"), sz = jp.at("size");
    deg.array(3);
    kn.array(3);
    sz.array(3);
    for (int d = 0; d < 3; ++d) {
      p.degree[d] = deg.at(d).integer();
      p.size[d] = sz.at(d).integer();
      if (p.size[d] < 1) sz.at(d).fail(fmt::format("{} is not positive", p.size[d]));
      const JsonField<json> U = kn.at(d);
      for (size_t i = 0; i < U.size(); ++i) p.knots[d].push_back(U.at(i).number());
    }
    const JsonField<json> cp = jp.at("control_points");
    for (size_t i = 0; i < cp.size(); ++i) {
      const JsonField<json> q = cp.at(i);
      if (q.size() != 4)
        q.fail(fmt::format("expected [x, y, z, w], found {} values", q.json().size()));
      p.control.emplace_back(q.at(0).number(), q.at(1).number(), q.at(2).number(),
                             q.at(3).number());
    }
    p.attributes.resize(m.attributeNames.size());
    if (jp.has("attributes")) {
      for (const auto& [name, vals] : jp.at("attributes").members()) {
        const int a = m.attributeIndex(name);
        if (a < 0) vals.fail("not listed in the model's attribute_names");
        for (size_t i = 0; i < vals.size(); ++i) p.attributes[a].push_back(vals.at(i).number());
      }
    }
    for (size_t a = 0; a < m.attributeNames.size(); ++a)
      if (!jp.has("attributes") || !jp.at("attributes").has(m.attributeNames[a]))
        jp.at("attributes").at(m.attributeNames[a]);  // names it as missing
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
