// Shared helpers of the test suite: paths to the reference data and the scenes.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace igacast::test {

// The reference data: $IGACAST_DATA_DIR if set, else the repository's data/.
inline std::string dataDir() {
  if (const char* env = std::getenv("IGACAST_DATA_DIR"); env && *env) return env;
  return std::string(IGACAST_SOURCE_DIR) + "/data";
}

// <data>/<rel>. A missing file fails the test with its path: a test never passes
// because its data is absent.
inline std::string dataPath(const std::string& rel) {
  const std::string p = dataDir() + "/" + rel;
  if (!std::filesystem::exists(p)) ADD_FAILURE() << "reference data file missing: " << p;
  return p;
}

// A temporary file name unique to this test process (ctest runs tests in parallel): in
// a folder of the process's own, <TempDir>/igacast_test_<pid>/, which the process
// removes as it exits (test_util.cpp) unless IGACAST_KEEP_TEMP is set; a crashed test
// leaves its files there.
std::string tempPath(const std::string& name);

// Built by appends: GCC 12's -Warray-bounds misfires on `std::string(literal) + "/"`
// where the source folder's literal is short.
inline std::string sourcePath(const std::string& rel) {
  std::string p = IGACAST_SOURCE_DIR;
  p += '/';
  p += rel;
  return p;
}

// The scene files in scenes/<dir> (dir "", "data/" or "singular/") as names below
// scenes/ without ".json" ("data/mfem_pipe"), sorted. turbine_full is left out unless
// asked for: its views are the turbine's at many times the cost.
inline std::vector<std::string> sceneNames(const std::string& dir, bool turbineFull = false) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(sourcePath("scenes/" + dir)))
    if (e.path().extension() == ".json" && (turbineFull || e.path().stem() != "turbine_full"))
      names.push_back(dir + e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// scenes/<name>.json of a name from sceneNames.
inline std::string scenePath(const std::string& name) {
  return sourcePath("scenes/" + name + ".json");
}

}  // namespace igacast::test

#include <functional>
#include <vector>

#include "model/io/model_io.h"
#include "model/nurbs.h"
#include "render/compare.h"
#include "setup/settings.h"

namespace igacast::test {

// What `igacast render SCENE [--view VIEW] [--size WxH]` renders, through the same
// path (setup::resolveRender) with the command line's defaults otherwise. An empty
// view is the scene's default view; size 0 keeps the scene's size.
// A render compared with the brute-force truth (d = compareImages(render, truth)) meets
// the tolerances of the render-vs-truth tests: no NaN; no kind mismatch away from
// silhouettes and at most 0.1% of the pixels at them (kind, or a depth error over one
// footprint where a corner sliver thinner than the truth's sampling is a matter of
// sampling); Z and Ziso p99 <= 0.1 footprint, max <= 1 footprint away from
// silhouettes; isosurface hits in one image only within the same 0.1%; and enough of
// the model (300 hits) and of a visible isosurface (20 hits) in view to mean anything.
void expectMatchesTheTruth(const DiffReport& d, const RenderSettings& settings);

// A float render compared with the double render of the same frame (d =
// compareImages(float, double)) meets the float kernel's tolerances: kind equal but for
// at most 2 pixels; depths (Z, Ziso) p99 <= 0.01 footprint; max <= 0.005 footprint away
// from silhouettes, as both kernels converge to within eps_px = 0.001 footprint of the
// same root (so they differ by at most 0.002, plus float rounding of t, ~1e-5
// footprint; measured <= 0.0018); <= 0.25 footprint anywhere, as a grazing ray's root
// moves by the rounding of the face parameters over the cosine of the grazing angle
// (measured <= 0.071, twisted's Ziso at a silhouette).
void expectFloatMatchesDouble(const DiffReport& d);

setup::ResolvedRender sceneRender(const Scene& scene, const Model& model,
                                  const std::string& view = "", int width = 0, int height = 0);

// Every model the project knows: the generators with their default parameters (the
// turbine small) and every file in data/.
struct NamedModel {
  std::string name;
  std::function<NurbsModel()> load;
};
std::vector<NamedModel> allModels();
inline void PrintTo(const NamedModel& m, std::ostream* os) {
  *os << m.name;
}
// Test-name suffix for INSTANTIATE_TEST_SUITE_P: the model name, alphanumerics only.
struct ModelTestName {
  template <class Info>
  std::string operator()(const Info& i) const {
    std::string n = i.param.name;
    for (char& ch : n)
      if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return n;
  }
};

}  // namespace igacast::test
