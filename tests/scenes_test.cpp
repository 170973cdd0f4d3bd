// Scene files: every one in scenes/ loads, its model preprocesses, its views are
// valid cameras; bad scene files give clear errors.
#include <filesystem>
#include <fstream>

#include "model/error.h"
#include "model/model.h"
#include "scene.h"
#include "test_util.h"
#include "render/camera.h"

namespace igacast {
namespace {

std::vector<std::string> sceneFiles() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(test::sourcePath("scenes")))
    if (e.path().extension() == ".json") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Scenes, EverySceneFileLoadsAndPreprocesses) {
  const auto files = sceneFiles();
  ASSERT_GE(files.size(), 8u);
  for (const std::string& f : files) {
    if (f.find("turbine_full") != std::string::npos) continue;  // 705k cells: bench only
    SCOPED_TRACE(f);
    const Scene s = loadScene(f);
    EXPECT_FALSE(s.views.empty());
    EXPECT_TRUE(s.view(s.defaultView));
    const Model m = preprocess(loadSceneModel(s));
    EXPECT_GT(m.cells.count(), 0u);
    if (!s.attribute.empty()) {
      const int a = m.nurbs.attributeIndex(s.attribute);
      ASSERT_GE(a, 0) << "scene attribute " << s.attribute;
      for (const IsoStyle<double>& iso : s.iso) {
        EXPECT_GE(iso.value, m.attributeRange[a].x) << "isovalue outside the attribute range";
        EXPECT_LE(iso.value, m.attributeRange[a].y) << "isovalue outside the attribute range";
      }
    }
  }
}

TEST(Scenes, GeneratorsMatchThePapersSizes) {
  const Model bridge =
      preprocess(loadSceneModel(loadScene(test::sourcePath("scenes/bridge.json"))));
  EXPECT_EQ(bridge.nurbs.patches.size(), 16u);
  EXPECT_NEAR(double(bridge.cells.count()), 6300.0, 200.0);
  const Scene turbine = loadScene(test::sourcePath("scenes/turbine_full.json"));
  EXPECT_EQ(turbine.generatorParams.value("cells", 0), 705600);
}

// thin: g = (x - x0)^2 exactly, so g = iso is the pair of planes x = x0 +- sqrt(iso).
// Along the default view's rays through the slab they are less than a pixel apart.
TEST(Scenes, ThinFeatureIsBelowOnePixelInTheDefaultView) {
  const Scene s = loadScene(test::sourcePath("scenes/thin.json"));
  const double x0 = s.generatorParams.value("x0", 0.0);
  ASSERT_EQ(s.iso.size(), 1u);
  const double half = std::sqrt(s.iso[0].value);
  const CameraFrame<double> k = cameraFrame(*s.view(s.defaultView));
  int rays = 0;
  for (int row = 0; row < k.height; row += 37)
    for (int col = 0; col < k.width; col += 37) {
      const glm::dvec3 d = rayDirection(k, row, col);
      const double t0 = (x0 - half - k.eye.x) / d.x, t1 = (x0 + half - k.eye.x) / d.x;
      const glm::dvec3 p = k.eye + d * t0;
      if (p.y < 0 || p.y > 3 || p.z < 0 || p.z > 1) continue;  // misses the slab there
      const double pixel = pixelFootprint(k, std::min(t0, t1));
      EXPECT_LT(std::abs(t1 - t0), 0.6 * pixel) << "pixel " << row << "," << col;
      EXPECT_GT(std::abs(t1 - t0), 0.1 * pixel);
      ++rays;
    }
  EXPECT_GT(rays, 20);
}

TEST(Scenes, BadSceneFilesGiveClearErrors) {
  const std::string path = test::tempPath("bad_scene.json");
  auto expectError = [&](const std::string& content, const std::string& field) {
    std::ofstream(path) << content;
    try {
      loadSceneModel(loadScene(path));
      ADD_FAILURE() << "no error for " << content;
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  const std::string head = R"({"format": "igacast-scene", "version": 1, )";
  expectError(
      head +
          R"("model": {"generator": "nope"}, "views": {"a": {"eye": [5,0,0], "target": [0,0,0]}}})",
      "unknown generator 'nope' (valid: block, bridge");
  expectError(
      head +
          R"("model": {"generator": "ring"}, "views": {"a": {"eye": [0,0,5], "target": [0,0,5]}}})",
      "views.a");
  expectError(head + R"("model": {"generator": "ring"}, "views": {}})", "views");
  expectError(
      head +
          R"("model": {"generator": "ring", "params": {"spans_r": 0}}, "views": {"a": {"eye": [5,0,0], "target": [0,0,0]}}})",
      "spans_r");
}

}  // namespace
}  // namespace igacast
