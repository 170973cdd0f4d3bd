// One path from a scene and the command line to the settings of a frame: the
// camera, what is shown and how, for the renderer and for the truth. Every command,
// the bench runner and the tests go through resolveRender.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "model/model.h"
#include "render/renderer.h"
#include "render/stats.h"
#include "scene.h"
#include "setup/options.h"
#include "truth/truth.h"

namespace igacast::setup {

struct ResolvedRender {
  Camera camera;
  std::string viewName;       // the scene view used, or "custom" / "auto"
  std::string attributeName;  // empty: none
  RenderSettings settings;    // front end, kernel (isovalues, boundary, legend), precision
};

// The scene's defaults (its default view, attribute, isovalues, boundary) where the
// command line says nothing; `scene` may be null (a model file: an automatic view).
// Throws ModelError naming the file or the option and the value.
ResolvedRender resolveRender(const Scene* scene, const Model& model, const ViewOptions& view,
                             const KernelCliOptions& kernel);

// The truth of the same frame: attribute, isovalues, boundary and colour map of r.
TruthSettings truthSettings(const RenderSettings& r, double stepPx = TruthSettings().stepPx);

// The memory available to a frame: Linux's MemAvailable (else the physical memory), or
// less where a cgroup limit or ulimit (-v, -d) says so. resolveRender refuses images,
// list budgets and grids past 90% of it.
uint64_t usableMemoryBytes();

// "WxH" (or "WXH") with 1 <= W, H <= 16384.
bool parseImageSize(const std::string& s, int& width, int& height);

// The isovalues, comma-separated ("0.5,0.8").
std::string isoValuesText(const RenderSettings& s);

// The resolved options as the stats JSON records them ("options").
nlohmann::json optionsJson(const ResolvedRender& r, const KernelCliOptions& k);

// The stats JSON's context of a render of `scene` (its name) from `input` (the file).
StatsContext statsContext(const std::string& scene, const std::string& input,
                          const ResolvedRender& r, const KernelCliOptions& k, const Model& m,
                          int threads);

// The EXR header's info: producer (render or truth), scene, view, front end, ...
std::map<std::string, std::string> exrInfo(const std::string& scene, const ResolvedRender& r,
                                           const std::string& producer);

// The TBB thread limit for this process while it lives (0: all cores).
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;
  int threads() const { return threads_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int threads_;
};

}  // namespace igacast::setup
