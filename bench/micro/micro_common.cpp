// Scene models for the micro benchmarks, loaded and preprocessed once.
#include "micro_common.h"

#include <map>

#include "scene.h"

namespace igacast::micro {

std::string sourceDir() {
  return IGACAST_SOURCE_DIR;
}

const Model& sceneModel(const std::string& scene) {
  static std::map<std::string, std::unique_ptr<Model>> models;
  auto& m = models[scene];
  if (!m)
    m = std::make_unique<Model>(preprocess(loadSceneModel(loadScene(sourceDir() + "/" + scene))));
  return *m;
}

}  // namespace igacast::micro
