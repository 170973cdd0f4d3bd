// igacast's .vtu against VTK itself (ctest label vtk): VTK's point order, VTK reading
// every export and evaluating its cells as `igacast eval` does, and igacast reading the
// files VTK writes (every data mode, and Lagrange hexahedra). VTK's side is
// scripts/vtk_check.py with VTK for Python (python3-vtk9, scripts/setup.sh); without it
// the tests skip, unless IGACAST_REQUIRE_VTK is set (scripts/test.sh sets it).
#include <filesystem>
#include <fstream>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "model/io/vtk_hex.h"
#include "test_util.h"
#include "vtu_test_util.h"

namespace igacast {
namespace {

std::string python() {
  const char* p = std::getenv("IGACAST_VTK_PYTHON");
  return p && *p ? p : "/usr/bin/python3";
}

int script(const std::string& args, std::string* out = nullptr) {
  const std::string log = test::tempPath("vtk_check.txt");
  const std::string cmd = fmt::format("{} {} {} > {} 2>&1", python(),
                                      test::sourcePath("scripts/vtk_check.py"), args, log);
  const int status = std::system(cmd.c_str());
  if (out) {
    std::ifstream in(log);
    out->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool haveVtk() {
  static const int rc = script("probe");
  return rc == 0;
}

#define REQUIRE_VTK()                                                                          \
  do {                                                                                         \
    if (!haveVtk()) {                                                                          \
      const std::string why = fmt::format(                                                     \
          "VTK for Python is absent: {} cannot import vtkmodules (scripts/setup.sh "           \
          "installs python3-vtk9; IGACAST_VTK_PYTHON names another interpreter)",              \
          python());                                                                           \
      if (std::getenv("IGACAST_REQUIRE_VTK")) FAIL() << why << "; IGACAST_REQUIRE_VTK is set"; \
      GTEST_SKIP() << why;                                                                     \
    }                                                                                          \
  } while (0)

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string safeName(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

TEST(VtkCrossCheck, PointOrderIsVtks) {
  REQUIRE_VTK();
  for (const std::array<int, 3> d :
       {std::array<int, 3>{2, 3, 4}, {1, 1, 1}, {3, 2, 1}, {4, 4, 4}}) {
    SCOPED_TRACE(fmt::format("degrees {}x{}x{}", d[0], d[1], d[2]));
    std::string out;
    ASSERT_EQ(script(fmt::format("order {} {} {}", d[0], d[1], d[2]), &out), 0) << out;
    const nlohmann::json vtk = nlohmann::json::parse(out);
    size_t n = 0;
    for (int k = 0; k <= d[2]; ++k)
      for (int j = 0; j <= d[1]; ++j)
        for (int i = 0; i <= d[0]; ++i, ++n)
          EXPECT_EQ(vtkhex::pointIndex(i, j, k, d), vtk.at(n).get<int>())
              << i << "," << j << "," << k;
  }
}

struct Exported {
  std::string name, vtu, json;
  NurbsModel model;
  CellSet cells;
  double size = 0;
  std::vector<double> attrScale;
};

// Every model the project knows, exported (.vtu) and written as JSON (for igacast eval).
std::vector<Exported> exportAll() {
  std::vector<Exported> out;
  for (const test::NamedModel& nm : test::allModels()) {
    Exported e;
    e.name = nm.name;
    e.model = nm.load();
    std::vector<PatchCells> patches;
    extractCells(e.model, e.cells, patches);
    e.vtu = test::tempPath(safeName(nm.name) + ".vtu");
    e.json = test::tempPath(safeName(nm.name) + ".json");
    std::ofstream(e.vtu, std::ios::binary) << writeVtuModel(e.model, e.cells);
    std::ofstream(e.json) << writeJsonModel(e.model);
    glm::dvec3 lo(1e300), hi(-1e300);
    for (size_t c = 0; c < e.cells.count(); ++c)
      for (int q = 0; q < e.cells.controlCount(c); ++q) {
        lo = glm::min(lo, e.cells.point(c, q));
        hi = glm::max(hi, e.cells.point(c, q));
      }
    e.size = glm::length(hi - lo);
    for (const auto& a : e.cells.attr) {
      double s = 1e-300;
      for (double v : a) s = std::max(s, std::abs(v));
      e.attrScale.push_back(s);
    }
    out.push_back(std::move(e));
  }
  return out;
}

// VTK reads every export; its EvaluateLocation at random parametric points of a cell,
// and every attribute interpolated with VTK's (rational) shape functions, equal
// `igacast eval` on the original model at the same patch parameters, to 1e-12 of the
// model size and of the attribute's largest coefficient.
TEST(VtkCrossCheck, VtkEvaluatesEveryExportLikeIgacastEval) {
  REQUIRE_VTK();
  const std::vector<Exported> all = exportAll();
  std::string args = "eval 30 5";
  for (const Exported& e : all) args += " " + e.vtu + " " + e.vtu + ".eval.json";
  std::string log;
  ASSERT_EQ(script(args, &log), 0) << log;
  double worstX = 0, worstA = 0;
  size_t samples = 0;
  for (const Exported& e : all) {
    SCOPED_TRACE(e.name);
    const nlohmann::json vtk = readJson(e.vtu + ".eval.json");
    ASSERT_FALSE(vtk.empty());
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& s : vtk) {
      const size_t c = s.at("cell").get<size_t>();
      ASSERT_LT(c, e.cells.count());
      EXPECT_EQ(s.at("vtk_cell").get<size_t>(), c) << "CellData cell is the cell's index";
      EXPECT_EQ(s.at("type").get<int>(), vtkhex::kBezierHexahedron);
      nlohmann::json uvw = nlohmann::json::array();
      for (int d = 0; d < 3; ++d) {
        const glm::dvec2 b = e.cells.spanBounds[c][d];
        uvw.push_back(b.x + s.at("pcoords")[d].get<double>() * (b.y - b.x));
      }
      pts.push_back({{"patch", e.cells.patch[c]}, {"uvw", uvw}});
    }
    const std::string ptsFile = e.vtu + ".pts.json", outFile = e.vtu + ".igacast.json";
    std::ofstream(ptsFile) << pts.dump();
    const std::string cmd = fmt::format("{} eval -q {} --points {} -o {} > {}.log 2>&1",
                                        IGACAST_BINARY, e.json, ptsFile, outFile, outFile);
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const nlohmann::json ours = readJson(outFile);
    ASSERT_EQ(ours.size(), vtk.size());
    int failures = 0;
    for (size_t i = 0; i < vtk.size() && failures < 5; ++i) {
      ++samples;
      glm::dvec3 d;
      for (int k = 0; k < 3; ++k)
        d[k] = vtk[i]["xyz"][k].get<double>() - ours[i]["xyz"][k].get<double>();
      const double ex = glm::length(d) / e.size;
      worstX = std::max(worstX, ex);
      if (ex > 1e-12 && ++failures)
        ADD_FAILURE() << "cell " << vtk[i]["cell"] << ": VTK's point is " << ex
                      << " x the model size from igacast eval's";
      for (const auto& [name, value] : vtk[i]["attributes"].items()) {
        const int a = e.model.attributeIndex(name);
        ASSERT_GE(a, 0) << name;
        const double ea =
            std::abs(value.get<double>() - ours[i]["attributes"][name].get<double>()) /
            e.attrScale[a];
        worstA = std::max(worstA, ea);
        if (ea > 1e-12 && ++failures)
          ADD_FAILURE() << "cell " << vtk[i]["cell"] << ": attribute " << name << " VTK " << value
                        << ", igacast eval " << ours[i]["attributes"][name];
      }
    }
  }
  std::printf(
      "VTK vs igacast eval: %zu points of %zu models, largest error %.3g x model size "
      "(positions), %.3g x largest coefficient (attributes)\n",
      samples, all.size(), worstX, worstA);
}

// VTK reads every encoding igacast writes (compressed, plain binary and ascii; inline
// and appended raw and base64; UInt32 and UInt64 headers) as the same cells: its
// evaluations at the same points agree with those of the default export.
TEST(VtkCrossCheck, VtkReadsEveryEncodingIgacastWrites) {
  REQUIRE_VTK();
  const NurbsModel m = loadModel(test::dataPath("examples/quarter_ring.json"));
  CellSet cells;
  std::vector<PatchCells> patches;
  extractCells(m, cells, patches);
  std::string args = "eval 10 9";
  std::vector<std::string> outs;
  for (const VtuEncoding enc : {VtuEncoding::Compressed, VtuEncoding::Binary, VtuEncoding::Ascii})
    for (const int appended : {0, 1, 2})
      for (const int hb : {8, 4}) {
        if (enc == VtuEncoding::Ascii && (appended || hb == 4)) continue;
        const std::string f =
            test::tempPath(fmt::format("enc_{}_{}_{}.vtu", int(enc), appended, hb));
        std::ofstream(f, std::ios::binary)
            << writeVtuModel(m, cells, {enc, appended > 0, appended == 1, hb});
        args += " " + f + " " + f + ".json";
        outs.push_back(f + ".json");
      }
  std::string log;
  ASSERT_EQ(script(args, &log), 0) << log;
  const nlohmann::json ref = readJson(outs[0]);
  ASSERT_EQ(ref.size(), 20u);
  for (size_t k = 1; k < outs.size(); ++k) {
    SCOPED_TRACE(outs[k]);
    const nlohmann::json v = readJson(outs[k]);
    ASSERT_EQ(v.size(), ref.size());
    for (size_t i = 0; i < v.size(); ++i) {
      EXPECT_EQ(v[i]["cell"], ref[i]["cell"]);
      for (int d = 0; d < 3; ++d)
        EXPECT_NEAR(v[i]["xyz"][d].get<double>(), ref[i]["xyz"][d].get<double>(), 1e-15);
      for (const auto& [name, value] : ref[i]["attributes"].items())
        EXPECT_NEAR(v[i]["attributes"][name].get<double>(), value.get<double>(), 1e-15) << name;
    }
  }
}

// The files VTK writes of every export (appended raw and base64, inline binary, ascii,
// UInt64 headers uncompressed; Lagrange hexahedra through VTK's values at the nodes
// where the cells are polynomial) read back as the original model.
TEST(VtkCrossCheck, VtkWrittenFilesImportAsTheModel) {
  REQUIRE_VTK();
  const std::vector<Exported> all = exportAll();
  double worst = 0, worstLagrange = 0;
  int lagrange = 0, files = 0;
  for (const Exported& e : all) {
    SCOPED_TRACE(e.name);
    const std::string stem = e.vtu + ".vtk";
    std::string log;
    ASSERT_EQ(script(fmt::format("rewrite {} {}", e.vtu, stem), &log), 0) << log;
    for (const char* v :
         {"appended_raw", "appended_base64", "binary", "ascii", "uint64_plain", "lagrange"}) {
      const std::string f = fmt::format("{}_{}.vtu", stem, v);
      if (!std::filesystem::exists(f)) {
        EXPECT_STREQ(v, "lagrange") << "VTK wrote no " << f;
        continue;
      }
      SCOPED_TRACE(v);
      ++files;
      const NurbsModel m = loadModel(f);
      const double err = test::expectSameCells(e.model, m);
      if (std::string(v) == "lagrange") {
        ++lagrange;
        worstLagrange = std::max(worstLagrange, err);
      } else {
        worst = std::max(worst, err);
      }
    }
  }
  EXPECT_GE(lagrange, 3) << "models with polynomial cells written as Lagrange hexahedra";
  std::printf(
      "VTK-written files: %d read back (%d Lagrange); largest position error %.3g "
      "(Bezier), %.3g (Lagrange) x model size\n",
      files, lagrange, worst, worstLagrange);
}

// The benchmark's peer end to end (scripts/bench_peer.py, then igacast bench-peer) on
// a small frame of the pipe (a transparent boundary: both parts shown): VTK's pipelines
// give peer results with errors, Tessellate's finer boundary is nearer the truth than
// the Bezier cells' Surface at level 1, and a level predicted past the limit is skipped
// with its reason.
TEST(VtkPeer, TheBenchPeerScriptMeasuresVtksPipelinesAgainstTheTruth) {
  REQUIRE_VTK();
  namespace fs = std::filesystem;
  const fs::path dir = test::tempPath("vtk_peer");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const nlohmann::json matrix = {
      {"size", "32x32"},
      {"error_size", "16x16"},
      {"repeat", 1},
      {"max_tetrahedra", 1e4},
      {"max_triangles", 1e6},
      {"max_stage_s", 30},
      {"views", {{"scenes/data/pipe.json", {"default"}}}},
      {"configs",
       {{{"label", "vtk-contour"}, {"boundary", {{"surface", 1}}}, {"iso", {{"tess", 0}}}},
        {{"label", "vtk-tess1-contour"}, {"boundary", {{"tess", 1}}}, {"iso", {{"tess", 1}}}},
        {{"label", "vtk-tess2-contour"}, {"boundary", {{"tess", 2}}}, {"iso", {{"tess", 2}}}}}}};
  std::ofstream((dir / "peer.json").string()) << matrix.dump();
  const std::string log = (dir / "log.txt").string();
  const std::string cmd = fmt::format(
      "cd {} && {} scripts/bench_peer.py --matrix {} --out {} --cache {} --igacast {} > {} 2>&1",
      test::sourcePath(""), python(), (dir / "peer.json").string(), dir.string(),
      (dir / "cache").string(), IGACAST_BINARY, log);
  const int rc = std::system(cmd.c_str());
  std::ifstream in(log);
  const std::string out((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(rc, 0) << out;
  const nlohmann::json doc = readJson((dir / "results.json").string());
  ASSERT_EQ(doc["results"].size(), 2u) << out;
  std::map<std::string, nlohmann::json> by;
  for (const auto& r : doc["results"]) {
    EXPECT_EQ(r["group"], "peer");
    EXPECT_GT(r["stats"]["counters"]["boundary_triangles"].get<int>(), 0);
    EXPECT_GT(r["stats"]["counters"]["iso_triangles"].get<int>(), 0);
    EXPECT_GT(r["timings_ms"]["vtk"].get<double>(), 0.0);
    by[r["label"]] = r;
  }
  ASSERT_TRUE(by.count("vtk-contour") && by.count("vtk-tess1-contour")) << out;
  EXPECT_LT(by["vtk-tess1-contour"]["error"]["depth_p99_px_f64"].get<double>(),
            by["vtk-contour"]["error"]["depth_p99_px_f64"].get<double>());
  ASSERT_EQ(doc["peer_skipped"].size(), 1u);
  EXPECT_EQ(doc["peer_skipped"][0]["label"], "vtk-tess2-contour");
  EXPECT_NE(doc["peer_skipped"][0]["reason"].get<std::string>().find("tetrahedra"),
            std::string::npos);
}

}  // namespace
}  // namespace igacast
