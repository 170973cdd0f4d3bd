// Scene files: every one in scenes/ loads, its model preprocesses, its views are
// valid cameras; bad scene files give clear errors.
#include <filesystem>
#include <fstream>

#include "model/error.h"
#include "model/model.h"
#include "render/camera.h"
#include "scene.h"
#include "test_util.h"

namespace igacast {
namespace {

TEST(Scenes, EverySceneFileLoadsAndPreprocesses) {
  // turbine_full (705k cells) is the benchmark's only.
  const auto names = test::sceneNames("");
  ASSERT_GE(names.size(), 8u);
  for (const std::string& n : names) {
    const std::string f = test::scenePath(n);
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

// The cells Bezier extraction makes of a patch, counted from its knots alone: the
// product over the three directions of the non-empty knot spans.
size_t knotSpanCells(const NurbsPatch& p) {
  size_t cells = 1;
  for (int d = 0; d < 3; ++d) {
    size_t spans = 0;
    for (int i = p.degree[d]; i < p.size[d]; ++i)
      if (p.knots[d][i] < p.knots[d][i + 1]) ++spans;
    cells *= spans;
  }
  return cells;
}

size_t knotSpanCells(const NurbsModel& m) {
  size_t cells = 0;
  for (const NurbsPatch& p : m.patches) cells += knotSpanCells(p);
  return cells;
}

// The paper's bridge (16 patches, about 6,300 cells) and wind turbine (120 solids,
// 705,550 cells), as the generators make them from the scene files' parameters.
TEST(Scenes, GeneratorsMatchThePapersSizes) {
  const Model bridge =
      preprocess(loadSceneModel(loadScene(test::sourcePath("scenes/bridge.json"))));
  EXPECT_EQ(bridge.nurbs.patches.size(), 16u);
  EXPECT_NEAR(double(bridge.cells.count()), 6300.0, 200.0);
  // Counting knot spans is what extraction does (checked here, where it is cheap).
  EXPECT_EQ(knotSpanCells(bridge.nurbs), bridge.cells.count());
  // The full turbine is generated, not preprocessed. Generating it builds its 120 refined
  // patches (971,520 control points with three sampled attributes), measured on the 2
  // shared cores: about 0.5-1 s and 80 MB in a release build, 4.5-6.5 s and 220 MB under
  // ASan+UBSan (-O1), affordable beside the suite's slowest tests. Preprocessing would
  // add Bezier extraction, faces, adjacency and a convex hull per face: scaled linearly
  // from scenes/turbine.json (17,280 cells: 0.24 s, 72 MB), about 10 s and 3 GB for
  // 705,600 cells in release, several times the time under ASan. The generator exposes
  // no cell count of its own, so the cells are counted from the generated patches'
  // knots, the count extraction makes (checked on the bridge above).
  const Scene turbine = loadScene(test::sourcePath("scenes/turbine_full.json"));
  const NurbsModel full = loadSceneModel(turbine);
  EXPECT_EQ(full.patches.size(), 120u);
  const size_t cells = knotSpanCells(full);
  EXPECT_EQ(cells, static_cast<size_t>(turbine.generatorParams.value("cells", 0)))
      << "the generator does not make the cells the scene asks for";
  EXPECT_NEAR(double(cells), 705550.0, 0.001 * 705550.0);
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
