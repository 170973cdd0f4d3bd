// Scene files (scenes/*.json): a model (a file or a generator with parameters), the
// attribute and isovalue(s) to show, named views and a default image size: only what
// a render needs.
//
// { "format": "igacast-scene", "version": 1, "name": "bridge",
//   "model": {"generator": "bridge", "params": {...}}
//          | {"file": "path relative to the scene file", "attribute_files": {"u": "x.gf"}},
//   "attribute": "strain",
//   "iso": [{"value": 0.5, "color": [r, g, b], "opacity": 1.0}, ...],
//   "boundary": "opaque" | "transparent" | "off",
//   "views": {"total": {"eye": [x,y,z], "target": [...], "up": [...], "fov_y_deg": 35}},
//   "default_view": "total", "size": [W, H] }
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "kernel/camera.h"
#include "kernel/options.h"
#include "model/io/model_io.h"
#include "model/model.h"
#include "model/nurbs.h"

namespace igacast {

struct Scene {
  std::string name;
  std::string path;       // the scene file
  std::string modelFile;  // resolved path, or empty for a generator
  std::vector<AttributeFile> attributeFiles;
  std::string generator;
  nlohmann::json generatorParams;
  std::string attribute;
  std::vector<IsoStyle<double>> iso;  // at most kMaxIsovalues
  BoundaryMode boundary = BoundaryMode::Opaque;
  std::vector<std::pair<std::string, Camera>> views;  // in file order
  std::string defaultView;
  int width = 512, height = 512;

  const Camera* view(const std::string& name) const;
};

bool isSceneContent(const std::string& content);

// Throws ModelError naming the scene file and the field.
Scene loadScene(const std::string& path);

// The scene's model (generated or read, validated, with the coordinate attributes).
NurbsModel loadSceneModel(const Scene& scene);

}  // namespace igacast
