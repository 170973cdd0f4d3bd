// The truth a benchmark job is compared with, and the comparison's figures: the
// brute-force render (igacast truth) cached on disk by scene file content, view,
// size, attribute, isovalues and boundary mode (a second run does not redo it), and
// the error JSON of results.json (compareImages' figures, and the depth errors in
// double). Shared by `igacast bench` (runner.cpp) and `igacast bench-peer` (peer.cpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/model.h"
#include "render/compare.h"
#include "render/framebuffer.h"
#include "render/image_io.h"
#include "setup/settings.h"

namespace igacast::bench {

struct TruthResult {
  ExrImage image;
  std::vector<double> depth, depthIso;  // in double, from the .f64 file beside the EXR
  bool cached = false;
  double ms = 0;
  std::string file;
};

// The truth of `view` (rendered and cached in `cache` unless it is there).
TruthResult truthFor(const std::string& sceneName, const Model& m,
                     const setup::ResolvedRender& view, const std::string& sceneText,
                     const std::string& sceneFile, const std::filesystem::path& cache);

// compareImages' figures as results.json holds them under "error".
nlohmann::json errorJson(const DiffReport& d);

// Depth errors in double (the EXR's float32 depths resolve about 1e-5 footprints at
// 128x128, below which every configuration looks exact): |t - t_truth| / footprint for
// the first hit where both images have the same kind, and for the first isosurface hit
// where both have one; p99 and max, into e.
void addDoubleErrors(nlohmann::json& e, const Framebuffer& fb, const TruthResult& t,
                     const Camera& camera);

// The whole "error" object of a result: fb (rendered at the error size with `view`'s
// camera) against the truth.
nlohmann::json errorAgainstTruth(const Framebuffer& fb, const TruthResult& truth,
                                 const Camera& camera);

}  // namespace igacast::bench
