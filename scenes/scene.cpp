#include "scene.h"

#include <filesystem>

#include <fmt/format.h>

#include "generators/generators.h"
#include "model/error.h"
#include "render/camera.h"
#include "render/names.h"

namespace igacast {

namespace {

using nlohmann::json;

glm::dvec3 vec3(const json& j, const std::string& file, const std::string& field) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    throw ModelError(file, -1, field, "expected [x, y, z]");
  return glm::dvec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

}  // namespace

const Camera* Scene::view(const std::string& n) const {
  for (const auto& [k, c] : views)
    if (k == n) return &c;
  return nullptr;
}

bool isSceneContent(const std::string& content) {
  return content.find("\"igacast-scene\"") != std::string::npos;
}

Scene loadScene(const std::string& path) {
  const std::string content = readTextFile(path);
  json doc;
  try {
    doc = json::parse(content);
  } catch (const json::exception& e) {
    throw ModelError(path, -1, "json", e.what());
  }
  if (!doc.is_object() || doc.value("format", "") != "igacast-scene")
    throw ModelError(path, -1, "format", "expected \"igacast-scene\"");
  if (doc.value("version", 0) != 1)
    throw ModelError(path, -1, "version", "only version 1 is supported");
  Scene s;
  s.path = path;
  s.name = doc.value("name", std::filesystem::path(path).stem().string());
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (!doc.contains("model") || !doc["model"].is_object())
    throw ModelError(path, -1, "model", "missing (an object with \"file\" or \"generator\")");
  const json& jm = doc["model"];
  if (jm.contains("generator")) {
    if (!jm["generator"].is_string())
      throw ModelError(path, -1, "model.generator", "expected a name");
    s.generator = jm["generator"].get<std::string>();
    s.generatorParams = jm.value("params", json::object());
  } else if (jm.contains("file")) {
    if (!jm["file"].is_string()) throw ModelError(path, -1, "model.file", "expected a path");
    s.modelFile = (dir / jm["file"].get<std::string>()).lexically_normal().string();
    if (jm.contains("attribute_files")) {
      if (!jm["attribute_files"].is_object())
        throw ModelError(path, -1, "model.attribute_files", "expected {name: path}");
      for (auto it = jm["attribute_files"].begin(); it != jm["attribute_files"].end(); ++it)
        s.attributeFiles.push_back(
            {it.key(), (dir / it.value().get<std::string>()).lexically_normal().string()});
    }
  } else {
    throw ModelError(path, -1, "model", "needs \"file\" or \"generator\"");
  }
  s.attribute = doc.value("attribute", "");
  if (doc.contains("iso")) {
    if (!doc["iso"].is_array()) throw ModelError(path, -1, "iso", "expected an array");
    for (size_t i = 0; i < doc["iso"].size(); ++i) {
      const json& e = doc["iso"][i];
      const std::string f = fmt::format("iso[{}]", i);
      IsoStyle<double> iso;
      if (e.is_number()) {
        iso.value = e.get<double>();
      } else if (e.is_object() && e.contains("value") && e["value"].is_number()) {
        iso.value = e["value"].get<double>();
        if (e.contains("color")) iso.color = vec3(e["color"], path, f + ".color");
        iso.opacity = e.value("opacity", iso.opacity);
        if (!(iso.opacity >= 0.0 && iso.opacity <= 1.0))
          throw ModelError(path, -1, f + ".opacity", "must be in [0, 1]");
      } else {
        throw ModelError(path, -1, f, "expected a number or {\"value\": ...}");
      }
      s.iso.push_back(iso);
    }
    if (s.iso.size() > static_cast<size_t>(kMaxIsovalues))
      throw ModelError(path, -1, "iso",
                       fmt::format("{} isovalues; at most {}", s.iso.size(), kMaxIsovalues));
  }
  if (doc.contains("boundary")) {
    const int b = doc["boundary"].is_string()
                      ? valueOf(kBoundaryModeNames, doc["boundary"].get<std::string>())
                      : -1;
    if (b < 0) throw ModelError(path, -1, "boundary", "expected " + nameList(kBoundaryModeNames));
    s.boundary = static_cast<BoundaryMode>(b);
  }
  if (doc.contains("size")) {
    const json& sz = doc["size"];
    if (!sz.is_array() || sz.size() != 2 || !sz[0].is_number_integer() ||
        !sz[1].is_number_integer())
      throw ModelError(path, -1, "size", "expected [width, height]");
    s.width = sz[0].get<int>();
    s.height = sz[1].get<int>();
    if (s.width < 1 || s.height < 1 || s.width > 16384 || s.height > 16384)
      throw ModelError(path, -1, "size", "width and height must be in [1, 16384]");
  }
  if (!doc.contains("views") || !doc["views"].is_object() || doc["views"].empty())
    throw ModelError(path, -1, "views", "missing (at least one named view)");
  for (auto it = doc["views"].begin(); it != doc["views"].end(); ++it) {
    const std::string f = "views." + it.key();
    const json& v = it.value();
    Camera c;
    if (!v.is_object() || !v.contains("eye") || !v.contains("target"))
      throw ModelError(path, -1, f, "needs eye and target");
    c.eye = vec3(v["eye"], path, f + ".eye");
    c.target = vec3(v["target"], path, f + ".target");
    c.up = v.contains("up") ? vec3(v["up"], path, f + ".up") : glm::dvec3(0, 0, 1);
    c.fovYDeg = v.value("fov_y_deg", 40.0);
    c.width = s.width;
    c.height = s.height;
    try {
      cameraFrame(c);
    } catch (const std::invalid_argument& e) {
      throw ModelError(path, -1, f, e.what());
    }
    s.views.emplace_back(it.key(), c);
  }
  s.defaultView = doc.value("default_view", s.views.front().first);
  if (!s.view(s.defaultView))
    throw ModelError(path, -1, "default_view", fmt::format("no view named '{}'", s.defaultView));
  return s;
}

NurbsModel loadSceneModel(const Scene& s) {
  if (!s.modelFile.empty()) return loadModel(s.modelFile, s.attributeFiles);
  NurbsModel m;
  try {
    m = generateModel(s.generator, s.generatorParams);
  } catch (const std::invalid_argument& e) {
    throw ModelError(s.path, -1, "model", e.what());
  }
  validateModel(m);
  addCoordinateAttributes(m);
  return m;
}

}  // namespace igacast
