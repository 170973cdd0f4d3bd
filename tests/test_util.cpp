#include "test_util.h"

#include <sys/types.h>
#include <unistd.h>

#include <system_error>

#include "generators/generators.h"

namespace igacast::test {

namespace {

// The process's temporary folder, made on first use and removed at exit by the process
// that made it (a child that exits is not its owner). A folder of the same name left by
// an earlier process (one that crashed, or ran with IGACAST_KEEP_TEMP) with the same pid
// is emptied first: no live process can own it, and a test must not start with its files
// (a truth cache it asserts is cold, say).
class ProcessTempDir {
 public:
  ProcessTempDir()
      : owner_(::getpid()),
        path_(std::filesystem::path(testing::TempDir()) /
              ("igacast_test_" + std::to_string(owner_))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ProcessTempDir() {
    if (::getpid() != owner_ || std::getenv("IGACAST_KEEP_TEMP")) return;
    std::error_code ec;  // (nothing to report at exit: a file left is the worst case)
    std::filesystem::remove_all(path_, ec);
  }
  ProcessTempDir(const ProcessTempDir&) = delete;
  ProcessTempDir& operator=(const ProcessTempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  pid_t owner_;
  std::filesystem::path path_;
};

}  // namespace

std::string tempPath(const std::string& name) {
  static const ProcessTempDir dir;
  return (dir.path() / name).string();
}

void expectMatchesTheTruth(const DiffReport& d, const RenderSettings& settings) {
  const double budget = 0.001 * d.pixels;
  EXPECT_EQ(d.nanPixels, 0u);
  EXPECT_EQ(d.kindMismatchInterior, 0u);
  EXPECT_LE(double(d.kindMismatchSilhouette + d.silhouetteDepthOutliers), budget);
  EXPECT_LE(d.depthPx.p99, 0.1);
  EXPECT_LE(d.isoPx.p99, 0.1);
  EXPECT_LE(d.depthInteriorPx.max, 1.0);
  EXPECT_LE(d.isoInteriorPx.max, 1.0);
  EXPECT_LE(double(d.isoOnlyA + d.isoOnlyB), budget) << "isosurface hits in one image only";
  // Colour: away from silhouettes both see the same layers (the bridge's partial-contact
  // faces showed the piers' feet through its transparent boundary on 329 pixels of the
  // closeup at 96x96 before walk.h's coveredContact).
  EXPECT_LE(double(d.colourMismatchInterior), budget)
      << d.colourMismatchInterior << " pixels differ in colour away from silhouettes ("
      << d.colourMismatch << " in all)";
  EXPECT_GT(d.depth.count, 300u) << "the view shows too little of the model to test anything";
  if (settings.kernel.isoCount > 0 && settings.kernel.boundary != BoundaryMode::Opaque) {
    EXPECT_GT(d.iso.count, 20u) << "the isosurface is barely visible";
  }
}

void expectFloatMatchesDouble(const DiffReport& d) {
  EXPECT_LE(d.kindMismatch, 2u);
  EXPECT_LE(d.depthPx.p99, 0.01);
  EXPECT_LE(d.isoPx.p99, 0.01);
  EXPECT_LE(d.depthInteriorPx.max, 0.005);
  EXPECT_LE(d.isoInteriorPx.max, 0.005);
  EXPECT_LE(d.depthPx.max, 0.25);
  EXPECT_LE(d.isoPx.max, 0.25);
}

setup::ResolvedRender sceneRender(const Scene& scene, const Model& model, const std::string& view,
                                  int width, int height) {
  setup::ViewOptions v;
  v.view = view;
  if (width > 0) v.size = std::to_string(width) + "x" + std::to_string(height);
  const setup::KernelCliOptions defaults;  // (a named object: GCC 12 warns of the temporary)
  return setup::resolveRender(&scene, model, v, defaults);
}

std::vector<NamedModel> allModels() {
  std::vector<NamedModel> out;
  for (const std::string& g : generatorNames()) {
    out.push_back({"generator " + g, [g] {
                     NurbsModel m = generateModel(g, nlohmann::json::object());
                     validateModel(m);
                     addCoordinateAttributes(m);
                     return m;
                   }});
  }
  const char* files[] = {"examples/quarter_ring.json",
                         "examples/quarter_ring_mfem.mesh",
                         "examples/quarter_ring.vtu",
                         "gismo/GshapedVolume.xml",
                         "gismo/cube.xml",
                         "gismo/cylinder.xml",
                         "gismo/fichera.xml",
                         "gismo/linear_elasticity_example.xml",
                         "gismo/twisted_fichera.xml",
                         "mfem/ball-nurbs.mesh",
                         "mfem/beam-hex-nurbs.mesh",
                         "mfem/cube-nurbs.mesh",
                         "mfem/nc-nurbs3d.mesh",
                         "mfem/pipe-nurbs.mesh"};
  for (const char* f : files) {
    const std::string p = dataPath(f);
    out.push_back({f, [p] { return loadModel(p); }});
  }
  return out;
}

}  // namespace igacast::test
