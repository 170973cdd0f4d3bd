#include "scene.h"

#include <filesystem>

#include <fmt/format.h>

#include "generators/generators.h"
#include "model/error.h"
#include "model/io/json_field.h"
#include "render/camera.h"
#include "render/names.h"

namespace igacast {

namespace {

using nlohmann::json;
using Field = JsonField<json>;

glm::dvec3 vec3(const Field& f) {
  f.array(3);
  return glm::dvec3(f.at(0).number(), f.at(1).number(), f.at(2).number());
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
  const json doc = parseJsonFile(readTextFile(path), path);
  const Field top(doc, path);
  top.object();
  if (top.string("format", "") != "igacast-scene")
    top.at("format").fail("expected \"igacast-scene\"");
  if (top.at("version").integer() != 1) top.at("version").fail("only version 1 is supported");
  Scene s;
  s.path = path;
  s.name = top.string("name", std::filesystem::path(path).stem().string());
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  const Field jm = top.at("model");
  jm.object();
  if (jm.has("generator")) {
    s.generator = jm.at("generator").string();
    s.generatorParams = jm.has("params") ? jm.at("params").object() : json::object();
  } else if (jm.has("file")) {
    s.modelFile = (dir / jm.at("file").string()).lexically_normal().string();
    if (jm.has("attribute_files"))
      for (const auto& [name, file] : jm.at("attribute_files").members())
        s.attributeFiles.push_back({name, (dir / file.string()).lexically_normal().string()});
  } else {
    jm.fail("needs \"file\" or \"generator\"");
  }
  s.attribute = top.string("attribute", "");
  if (top.has("iso")) {
    const Field isos = top.at("iso");
    for (size_t i = 0; i < isos.size(); ++i) {
      const Field e = isos.at(i);
      IsoStyle<double> iso;
      if (e.json().is_number()) {
        iso.value = e.number();
      } else if (e.json().is_object()) {
        iso.value = e.at("value").number();
        if (e.has("color")) iso.color = vec3(e.at("color"));
        iso.opacity = e.number("opacity", iso.opacity);
        if (!(iso.opacity >= 0.0 && iso.opacity <= 1.0)) e.at("opacity").fail("must be in [0, 1]");
      } else {
        e.fail(fmt::format("expected a number or {{\"value\": ...}}, got {}", jsonKind(e.json())));
      }
      s.iso.push_back(iso);
    }
    if (s.iso.size() > static_cast<size_t>(kMaxIsovalues))
      isos.fail(fmt::format("{} isovalues; at most {}", s.iso.size(), kMaxIsovalues));
  }
  if (top.has("boundary")) {
    const int b = valueOf(kBoundaryModeNames, top.at("boundary").string());
    if (b < 0) top.at("boundary").fail("expected " + nameList(kBoundaryModeNames));
    s.boundary = static_cast<BoundaryMode>(b);
  }
  if (top.has("size")) {
    const Field sz = top.at("size");
    sz.array(2);
    s.width = sz.at(0).integer(1, 16384);
    s.height = sz.at(1).integer(1, 16384);
  }
  const Field views = top.at("views");
  if (views.object().empty()) views.fail("missing (at least one named view)");
  for (const auto& [name, v] : views.members()) {
    Camera c;
    c.eye = vec3(v.at("eye"));
    c.target = vec3(v.at("target"));
    c.up = v.has("up") ? vec3(v.at("up")) : glm::dvec3(0, 0, 1);
    c.fovYDeg = v.number("fov_y_deg", 40.0);
    c.width = s.width;
    c.height = s.height;
    try {
      cameraFrame(c);
    } catch (const CameraError& e) {
      // The key of the field to blame: eye (at the target), up, fov_y_deg.
      v.at(e.field() == CameraField::Up    ? "up"
           : e.field() == CameraField::Fov ? "fov_y_deg"
                                           : "eye")
          .fail(e.what());
    }
    s.views.emplace_back(name, c);
  }
  s.defaultView = top.string("default_view", s.views.front().first);
  if (!s.view(s.defaultView))
    top.at("default_view").fail(fmt::format("no view named '{}'", s.defaultView));
  return s;
}

NurbsModel loadSceneModel(const Scene& s) {
  if (!s.modelFile.empty()) return loadModel(s.modelFile, s.attributeFiles);
  NurbsModel m;
  try {
    m = generateModel(s.generator, s.generatorParams);
  } catch (const ModelError& e) {  // a parameter: its key under model.params
    throw ModelError(s.path, -1, "model." + e.field(), e.message());
  } catch (const std::invalid_argument& e) {
    throw ModelError(s.path, -1, "model", e.what());
  }
  validateModel(m);
  addCoordinateAttributes(m);
  return m;
}

}  // namespace igacast
