// The cached truth and the error figures (truth_cache.h).
#include "truth_cache.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "model/error.h"
#include "render/camera.h"
#include "render/names.h"
#include "results_doc.h"
#include "setup/settings.h"
#include "truth/truth.h"

namespace igacast::bench {

using nlohmann::json;
namespace fs = std::filesystem;
using setup::ResolvedRender;

TruthResult truthFor(const std::string& sceneName, const Model& m, const ResolvedRender& view,
                     const std::string& sceneText, const std::string& sceneFile,
                     const fs::path& cache) {
  const std::string key = fmt::format(
      "truth{}_{}_{:016x}_{}_{}x{}_{}_{}_{}_{}.exr", kTruthRevision,
      safe(fs::path(sceneFile).stem().string()), std::hash<std::string>{}(sceneText),
      safe(view.viewName), view.camera.width, view.camera.height, safe(view.attributeName),
      safe(setup::isoValuesText(view.settings)), boundaryName(view.settings.kernel.boundary),
      view.settings.kernel.boundaryOpacity);
  TruthResult r;
  r.file = (cache / key).string();
  const std::string f64 = r.file + ".depth.f64";  // Z then Ziso, little-endian doubles
  const size_t n = static_cast<size_t>(view.camera.width) * view.camera.height;
  if (fs::exists(r.file) && fs::exists(f64) && fs::file_size(f64) == 2 * n * sizeof(double)) {
    r.image = readExr(r.file);
    std::ifstream f(f64, std::ios::binary);
    r.depth.resize(n);
    r.depthIso.resize(n);
    f.read(reinterpret_cast<char*>(r.depth.data()), std::streamsize(n * sizeof(double)));
    f.read(reinterpret_cast<char*>(r.depthIso.data()), std::streamsize(n * sizeof(double)));
    if (!f) throw ModelError(f64, -1, "", "cannot be read");
    r.cached = true;
    return r;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const TruthRenderer truth(m.nurbs, setup::truthSettings(view.settings));
  const Framebuffer fb = truth.render(view.camera);
  r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  fs::create_directories(cache);
  const std::string tmp = r.file + ".part";
  writeExr(tmp, fb, view.camera, setup::exrInfo(sceneName, view, "truth"));
  {
    std::ofstream f(f64 + ".part", std::ios::binary);
    f.write(reinterpret_cast<const char*>(fb.depth.data()), std::streamsize(n * sizeof(double)));
    f.write(reinterpret_cast<const char*>(fb.depthIso.data()), std::streamsize(n * sizeof(double)));
    if (!f) throw ModelError(f64, -1, "", "cannot be written");
  }
  fs::rename(f64 + ".part", f64);
  fs::rename(tmp, r.file);
  r.image = readExr(r.file);
  r.depth = fb.depth;
  r.depthIso = fb.depthIso;
  return r;
}

json errorJson(const DiffReport& d) {
  const double px = double(d.pixels);
  return {{"pixels", d.pixels},
          {"kind_mismatch", d.kindMismatch},
          {"kind_mismatch_fraction", px > 0 ? double(d.kindMismatch) / px : 0.0},
          {"kind_mismatch_interior", d.kindMismatchInterior},
          {"kind_mismatch_silhouette", d.kindMismatchSilhouette},
          {"depth_median_px", d.depthPx.median},
          {"depth_p99_px", d.depthPx.p99},
          {"depth_max_px", d.depthPx.max},
          {"depth_interior_max_px", d.depthInteriorPx.max},
          {"iso_p99_px", d.isoPx.p99},
          {"iso_max_px", d.isoPx.max},
          {"iso_only_render", d.isoOnlyA},
          {"iso_only_truth", d.isoOnlyB},
          {"silhouette_depth_outliers", d.silhouetteDepthOutliers}};
}

void addDoubleErrors(json& e, const Framebuffer& fb, const TruthResult& t, const Camera& camera) {
  const CameraFrame<double> k = cameraFrame(camera);
  const std::vector<float>& ka = fb.plane[kKind];
  const std::vector<float>& kb = *t.image.channel("kind");
  std::vector<double> dz, di;
  for (size_t p = 0; p < fb.depth.size(); ++p) {
    if (ka[p] == kb[p] && std::isfinite(fb.depth[p]) && std::isfinite(t.depth[p]))
      dz.push_back(std::abs(fb.depth[p] - t.depth[p]) / pixelFootprint(k, t.depth[p]));
    if (std::isfinite(fb.depthIso[p]) && std::isfinite(t.depthIso[p]))
      di.push_back(std::abs(fb.depthIso[p] - t.depthIso[p]) / pixelFootprint(k, t.depthIso[p]));
  }
  auto put = [&](std::vector<double>& v, const char* p99, const char* max) {
    std::sort(v.begin(), v.end());
    e[p99] = v.empty() ? 0.0 : v[std::min(v.size() - 1, size_t(0.99 * double(v.size())))];
    e[max] = v.empty() ? 0.0 : v.back();
  };
  put(dz, "depth_p99_px_f64", "depth_max_px_f64");
  put(di, "iso_p99_px_f64", "iso_max_px_f64");
}

json errorAgainstTruth(const Framebuffer& fb, const TruthResult& truth, const Camera& camera) {
  json e = errorJson(compareImages(toImage(fb), truth.image, camera));
  addDoubleErrors(e, fb, truth, camera);
  e["truth_file"] = truth.file;
  e["truth_cached"] = truth.cached;
  e["truth_ms"] = truth.ms;
  return e;
}

}  // namespace igacast::bench
