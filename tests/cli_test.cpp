// The igacast executable end to end: info on every scene and every shared data file,
// eval against the oracle, and the error convention (one message, exit code 2).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "accel/accel.h"
#include "model/io/model_io.h"
#include "render/exr_header.h"
#include "render/image_io.h"
#include "scene.h"
#include "test_util.h"

namespace igacast {
namespace {

struct CliResult {
  int code;
  std::string out;
};

// `shellPrefix`: shell commands before igacast's (a ulimit).
CliResult run(const std::string& args, const std::string& shellPrefix = "") {
  const std::string outFile = test::tempPath("cli_out.txt");
  const std::string cmd =
      shellPrefix + std::string(IGACAST_BINARY) + " " + args + " > " + outFile + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(outFile);
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, s};
}

// The same under `ulimit -v kb` (the memory checks read the limit).
CliResult runLimited(long kb, const std::string& args) {
  return run(args, fmt::format("ulimit -v {}; ", kb));
}

std::string text(const glm::dvec3& v) {
  return fmt::format("({}, {}, {})", v.x, v.y, v.z);
}

// The camera a render wrote (read back from its EXR) is `expected` at size w x h. Exact:
// the CLI copies the scene's doubles, and EXR keeps them as doubles.
void expectSameCamera(const Camera& got, const Camera& expected, int w, int h) {
  EXPECT_EQ(got.eye, expected.eye) << "eye " << text(got.eye) << ", scene " << text(expected.eye);
  EXPECT_EQ(got.target, expected.target)
      << "target " << text(got.target) << ", scene " << text(expected.target);
  EXPECT_EQ(got.up, expected.up) << "up " << text(got.up) << ", scene " << text(expected.up);
  EXPECT_EQ(got.fovYDeg, expected.fovYDeg) << "fov";
  EXPECT_EQ(got.width, w);
  EXPECT_EQ(got.height, h);
}

TEST(Cli, InfoRunsOnEverySceneAndDataFile) {
  std::vector<std::string> inputs;
  for (const std::string& n : test::sceneNames("")) inputs.push_back(test::scenePath(n));
  for (const char* f :
       {"examples/quarter_ring.json", "examples/quarter_ring_mfem.mesh",
        "examples/quarter_ring.vtu", "gismo/GshapedVolume.xml", "gismo/cube.xml",
        "gismo/cylinder.xml", "gismo/fichera.xml", "gismo/linear_elasticity_example.xml",
        "gismo/twisted_fichera.xml", "mfem/ball-nurbs.mesh", "mfem/beam-hex-nurbs.mesh",
        "mfem/cube-nurbs.mesh", "mfem/nc-nurbs3d.mesh", "mfem/pipe-nurbs.mesh"})
    inputs.push_back(test::dataPath(f));
  ASSERT_GE(inputs.size(), 20u);
  for (const std::string& in : inputs) {
    const CliResult r = run("info --json -q " + in);
    ASSERT_EQ(r.code, 0) << in << "\n" << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out.substr(r.out.find('{')));
    EXPECT_GT(j["cells"].get<int>(), 0) << in;
    EXPECT_TRUE(j["timings_ms"].contains("extract")) << in;
    EXPECT_TRUE(j["attributes"].contains("x")) << in;
    const CliResult text = run("info -q " + in);
    EXPECT_EQ(text.code, 0);
    EXPECT_NE(text.out.find("faces       outer"), std::string::npos) << text.out;
  }
}

TEST(Cli, EvalReproducesTheOracle) {
  const nlohmann::json oracle =
      nlohmann::json::parse(readTextFile(test::dataPath("examples/quarter_ring_oracle.json")));
  nlohmann::json pts = nlohmann::json::array();
  const auto& P = oracle["points"];
  for (size_t i = 0; i < P["uvw"].size(); ++i)
    pts.push_back({{"patch", P["patch"][i]}, {"uvw", P["uvw"][i]}});
  const std::string ptsFile = test::tempPath("pts.json");
  const std::string outFile = test::tempPath("vals.json");
  std::ofstream(ptsFile) << pts.dump();
  const CliResult r = run("eval -q " + test::dataPath("examples/quarter_ring.json") + " --points " +
                          ptsFile + " -o " + outFile);
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json out = nlohmann::json::parse(readTextFile(outFile));
  ASSERT_EQ(out.size(), pts.size());
  // 1e-12 x model size (3.46), as in the in-memory oracle test; JSON text keeps doubles.
  const double tol = 1e-12 * 3.4641016;
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i]["patch"], P["patch"][i]);
    for (int row = 0; row < 3; ++row) {
      EXPECT_NEAR(out[i]["xyz"][row].get<double>(), P["xyz"][i][row].get<double>(), tol);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(out[i]["jacobian"][row][c].get<double>(),
                    P["jacobian"][i][row][c].get<double>(), tol);
    }
    for (const char* a : {"u", "g_cp"}) {
      EXPECT_NEAR(out[i]["attributes"][a].get<double>(), P["attributes"][a][i].get<double>(), tol);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(out[i]["attribute_gradient_uvw"][a][c].get<double>(),
                    P["attribute_gradient_uvw"][a][i][c].get<double>(), tol);
    }
  }
}

TEST(Cli, BadInputGivesOneMessageAndExitCode2) {
  const std::string bad = test::tempPath("bad.json");
  std::ofstream(bad) << R"({"format": "nurbs-volume-model", "version": 1, "patches": [
    {"degrees": [1, 1, 1], "knots": [[0, 0, 1, 1], [0, 0, 1, 1], [0, 1, 0, 1]], "size": [2, 2, 2],
     "control_points": [[0,0,0,1],[1,0,0,1],[0,1,0,1],[1,1,0,1],[0,0,1,1],[1,0,1,1],[0,1,1,1],[1,1,1,1]]}]})";
  const CliResult r = run("info -q " + bad);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("error: " + bad + ": patch 0: knots[2]:"), std::string::npos) << r.out;
  const std::string pts = test::tempPath("outside.json");
  std::ofstream(pts) << R"([{"patch": 0, "uvw": [0.5, 1.5, 0.5]}])";
  const CliResult e = run("eval -q " + test::dataPath("examples/quarter_ring.json") + " --points " +
                          pts + " -o " + test::tempPath("x.json"));
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.out.find("outside the knot range [0, 1]"), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("[0].uvw[1]"), std::string::npos) << e.out;
  const CliResult u = run("info --no-such-option " + test::dataPath("examples/quarter_ring.json"));
  EXPECT_NE(u.code, 0);
  const CliResult w = run("info -q " + test::sourcePath("tests/data/mfem/c200.mesh"));
  EXPECT_EQ(w.code, 0);
  EXPECT_NE(w.out.find("warning: "), std::string::npos) << w.out;
}

// A scene file whose `edit` (a Python-free string replacement) is applied to ring.json.
std::string editedRing(const std::string& name, const std::string& from, const std::string& to) {
  std::string s = readTextFile(test::sourcePath("scenes/ring.json"));
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  const std::string path = test::tempPath(name);
  std::ofstream(path) << s;
  return path;
}

void expectError(const CliResult& r, const std::vector<std::string>& words) {
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "one message: " << r.out;
  for (const std::string& w : words)
    EXPECT_NE(r.out.find(w), std::string::npos) << w << ": " << r.out;
}

// Every JSON reader names the file and the key path of a value of the wrong type.
TEST(Cli, JsonValueOfTheWrongTypeNamesTheFileAndTheKey) {
  const std::string fov =
      editedRing("wrong_fov.json", "\"fov_y_deg\": 40}", "\"fov_y_deg\": \"wide\"}");
  expectError(run("info -q " + fov),
              {"error: " + fov + ": views.default.fov_y_deg: expected a number, got a string"});
  const std::string param = editedRing("wrong_param.json", "\"spans_r\": 3", "\"spans_r\": \"3\"");
  expectError(run("info -q " + param),
              {"error: " + param + ": model.params.spans_r: expected an integer, got a string"});
  const std::string opacity =
      editedRing("wrong_opacity.json", "\"opacity\": 1.0", "\"opacity\": [1]");
  expectError(run("info -q " + opacity),
              {"error: " + opacity + ": iso[0].opacity: expected a number, got an array"});
  const std::string name = editedRing("wrong_name.json", "\"name\": \"ring\"", "\"name\": 7");
  expectError(run("info -q " + name),
              {"error: " + name + ": name: expected a string, got a number"});
  const std::string model = test::tempPath("wrong_type_model.json");
  std::ofstream(model)
      << R"({"format": "nurbs-volume-model", "version": 1, "name": ["q"], "patches": []})";
  expectError(run("info -q " + model),
              {"error: " + model + ": name: expected a string, got an array"});
  const std::string pts = test::tempPath("wrong_type_points.json");
  std::ofstream(pts) << R"([{"patch": 0, "uvw": [0.5, "half", 0.5]}])";
  expectError(run("eval -q " + test::dataPath("examples/quarter_ring.json") + " --points " + pts +
                  " -o " + test::tempPath("x.json")),
              {"error: " + pts + ": [0].uvw[1]: expected a number, got a string"});
}

// A non-finite GridFunction value is the .gf file's, at its line (not the mesh's).
TEST(Cli, NonFiniteGridFunctionValueNamesTheGridFunctionFileAndLine) {
  std::istringstream in(readTextFile(test::dataPath("examples/quarter_ring_u.gf")));
  const std::string gf = test::tempPath("nan_value.gf");
  {
    std::ofstream out(gf);
    int n = 0;
    for (std::string line; std::getline(in, line);) out << (++n == 12 ? "nan" : line) << "\n";
  }
  const std::string mesh = test::dataPath("examples/quarter_ring_mfem.mesh");
  const CliResult r = run("info -q " + mesh + " --attribute-file u=" + gf);
  expectError(r, {"error: " + gf + ":12: ", "'nan' is not a finite number"});
  EXPECT_EQ(r.out.find(mesh), std::string::npos) << r.out;
}

// A GridFunction on an order-elevated space with one weight too few: exit 2, one message
// naming the .gf file, the NURBS_weights line and the counts.
TEST(Cli, ElevatedSpaceGridFunctionWithTooFewWeightsNamesFileLineAndField) {
  std::istringstream in(readTextFile(test::sourcePath("tests/data/mfem/var-223-o3w.gf")));
  const std::string gf = test::tempPath("few_weights.gf");
  {
    std::ofstream out(gf);
    int n = 0;
    for (std::string line; std::getline(in, line);)
      if (++n != 8) out << line << "\n";
  }
  const std::string mesh = test::sourcePath("tests/data/mfem/var-223-nurbs.mesh");
  const CliResult r = run("info -q " + mesh + " --attribute-file u=" + gf);
  expectError(r, {"error: " + gf + ":7: NURBS_weights: has 79 weights, but the space has 80 dofs"});
  // The file itself is read, attribute and all.
  const CliResult ok = run("info -q " + mesh + " --attribute-file u=" +
                           test::sourcePath("tests/data/mfem/var-223-o3w.gf"));
  EXPECT_EQ(ok.code, 0) << ok.out;
}

// An impossible camera names the option and its value, or the scene file and the key.
TEST(Cli, ImpossibleCameraNamesTheOptionOrTheKey) {
  const std::string scene = test::sourcePath("scenes/ring.json"),
                    out = " -o " + test::tempPath("x.exr");
  expectError(run("render -q " + scene + " --eye 1,2,3 --target 1,2,3" + out),
              {"command line: --eye: '1,2,3' is the same point as the target 1,2,3"});
  expectError(run("render -q " + scene + " --target 4.5,3.5,4" + out),
              {"command line: --target: '4.5,3.5,4' is the same point as the eye 4.5,3.5,4"});
  expectError(run("render -q " + scene + " --eye 0,0,5 --target 0,0,0 --up 0,0,-2" + out),
              {"command line: --up: '0,0,-2' is parallel to the view direction 0,0,-1"});
  expectError(
      run("render -q " + scene + " --eye 1,1,5 --target 1,1,0" + out),
      {"command line: --eye: '1,1,5' makes the view direction 0,0,-1 parallel to up 0,0,1"});
  const std::string at = editedRing("eye_at_target.json", "\"target\": [1.0, 1.0, 1.0]",
                                    "\"target\": [5.0, -2.0, 1.0]");
  expectError(run("info -q " + at),
              {"error: " + at + ": views.side.eye: eye 5,-2,1 is the target"});
  const std::string up =
      editedRing("up_parallel.json", "\"eye\": [5.0, -2.0, 1.0]", "\"eye\": [1.0, 1.0, 5.0]");
  expectError(
      run("info -q " + up),
      {"error: " + up + ": views.side.up: up 0,0,1 is parallel to the view direction 0,0,-1"});
}

// Buffers that would not fit in memory are refused before anything is allocated, naming
// the option, its value and the estimate (ulimit -v makes the memory small here).
TEST(Cli, FrameOrGridThatDoesNotFitInMemoryIsRefused) {
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer reserves terabytes of address space for its shadow memory, so an
  // igacast built with it cannot start under `ulimit -v` (the asan preset; the release
  // pass runs this test).
  GTEST_SKIP() << "ulimit -v and AddressSanitizer's shadow memory do not mix";
#endif
  const std::string scene = test::sourcePath("scenes/ring.json"),
                    out = " -o " + test::tempPath("x.exr");
  expectError(runLimited(3000000, "render -q " + scene + " --size 8000x8000" + out),
              {"command line: --size: 8000x8000 needs about 5.5 GiB (93 bytes a pixel",
               "of memory available"});
  expectError(runLimited(3000000, "truth -q " + scene + " --size 8000x8000" + out),
              {"command line: --size: 8000x8000 needs about"});
  expectError(runLimited(3000000, "render -q " + scene + " --accel grid --grid-res 2000" + out),
              {"command line: --grid-res: 2000 makes a 2000x", "(20 bytes a grid cell)"});
  expectError(runLimited(3000000, "render -q " + scene + " --list-budget-mb 5000" + out),
              {"command line: --list-budget-mb: 5000 needs 4.9 GiB"});
  const std::string big =
      editedRing("big_size.json", "\"size\": [512, 512]", "\"size\": [9000, 9000]");
  expectError(runLimited(3000000, "render -q " + big + out),
              {"error: " + big + ": size: 9000x9000 needs about"});
  // The same frames fit without the limit's squeeze once small enough.
  EXPECT_EQ(
      runLimited(3000000, "render -q " + scene + " --size 64x48 --accel grid --grid-res 64" + out)
          .code,
      0);
}

TEST(Cli, RenderWritesTheDesignChannelsPngAndStats) {
  const std::string exr = test::tempPath("cli_render.exr"), png = test::tempPath("cli_render.png"),
                    stats = test::tempPath("cli_render.json");
  const CliResult r =
      run("render -q " + test::sourcePath("scenes/bridge.json") + " --view pier --size 64x48 -o " +
          exr + " --png " + png + " --stats " + stats);
  ASSERT_EQ(r.code, 0) << r.out;
  const ExrImage img = readExr(exr);
  EXPECT_EQ(img.width, 64);
  EXPECT_EQ(img.height, 48);
  for (const char* c : {"R", "G", "B", "A", "Z", "kind", "N.X", "N.Y", "N.Z", "cell", "u", "v", "w",
                        "evals", "Ziso"})
    EXPECT_TRUE(img.channel(c)) << "channel " << c;
  // The camera in the file is the scene's view 'pier' as the scene reader reads it, at
  // the size asked for.
  const Scene scene = loadScene(test::sourcePath("scenes/bridge.json"));
  const Camera* pier = scene.view("pier");
  ASSERT_TRUE(pier);
  ASSERT_NE(scene.defaultView, "pier");  // else ignoring --view would go unnoticed
  ASSERT_TRUE(img.camera.has_value());
  expectSameCamera(*img.camera, *pier, 64, 48);
  EXPECT_EQ(img.info.at("view"), "pier");
  EXPECT_GT(std::filesystem::file_size(png), 100u);
  const nlohmann::json j = nlohmann::json::parse(readTextFile(stats));
  for (const char* k : {"preprocess", "build", "generate", "sort", "cast", "total"})
    EXPECT_TRUE(j["timings_ms"].contains(k)) << k;
  EXPECT_EQ(j["front_end"], "lists");
  EXPECT_EQ(j["image"]["width"], 64);
  EXPECT_GT(j["counters"]["fragments"].get<double>(), 0.0);
  EXPECT_GT(j["counters"]["point_evaluations"].get<double>(), 0.0);
  EXPECT_TRUE(j["memory_bytes"].contains("list_extent"));
  EXPECT_TRUE(j["memory_bytes"].contains("kernel_arrays"));
  // Every pixel is of one kind, and every evaluation spent on one pixel (the evals
  // channel): the sums are the image's pixels and the counter; the pier view shows the
  // boundary and misses, each with evaluations.
  double pixels = 0, evals = 0;
  for (const char* k : {"miss", "boundary", "iso"}) {
    pixels += j["pixels_by_kind"][k]["pixels"].get<double>();
    evals += j["pixels_by_kind"][k]["point_evaluations"].get<double>();
  }
  EXPECT_EQ(pixels, 64 * 48);
  EXPECT_EQ(evals, j["counters"]["point_evaluations"].get<double>());
  EXPECT_GT(j["pixels_by_kind"]["boundary"]["pixels"].get<double>(), 0.0);
  EXPECT_GT(j["pixels_by_kind"]["boundary"]["point_evaluations"].get<double>(), 0.0);
  EXPECT_GT(j["pixels_by_kind"]["miss"]["pixels"].get<double>(), 0.0);
}

TEST(Cli, ThreadCountDoesNotChangeTheFile) {
  const std::string a = test::tempPath("cli_t1.exr"), b = test::tempPath("cli_t2.exr");
  const std::string common =
      "render -q " + test::sourcePath("scenes/degenerate.json") + " --size 80x80 -o ";
  ASSERT_EQ(run(common + a + " --threads 1").code, 0);
  ASSERT_EQ(run(common + b + " --threads 2").code, 0);
  EXPECT_EQ(readTextFile(a), readTextFile(b));
}

TEST(Cli, TruthDiffAndTrace) {
  const std::string scene = test::sourcePath("scenes/ring.json");
  const std::string r = test::tempPath("cli_ring.exr"), t = test::tempPath("cli_ring_truth.exr");
  ASSERT_EQ(run("render -q " + scene + " --size 40x40 -o " + r).code, 0);
  ASSERT_EQ(run("truth -q " + scene + " --size 40x40 -o " + t).code, 0);
  const CliResult ok = run("diff " + r + " " + t +
                           " --max-kind-mismatch 0.001 --max-interior-mismatch 0 --max-depth-px 1 "
                           "--max-depth-p99-px 0.1 --fail-on-nan");
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_NE(ok.out.find("kind mismatch"), std::string::npos);
  // The header strings where the two files differ, in the order of their keys.
  EXPECT_NE(ok.out.find("header          a | b differ in accel (lists | truth), kernel ("),
            std::string::npos)
      << ok.out;
  EXPECT_NE(ok.out.find("producer (render | truth)"), std::string::npos) << ok.out;
  // Past a tolerance: exit 1 (the boundary left out changes the kind of most pixels).
  const std::string off = test::tempPath("cli_ring_off.exr");
  ASSERT_EQ(run("render -q " + scene + " --size 40x40 --boundary off -o " + off).code, 0);
  const CliResult bad = run("diff " + off + " " + t + " --max-kind-mismatch 0.001");
  EXPECT_EQ(bad.code, 1) << bad.out;
  EXPECT_NE(bad.out.find("FAIL"), std::string::npos);
  // A trace names every kind of step and ends with the pixel's result.
  const CliResult tr = run("trace " + scene + " --size 40x40 --pixel 20,20 --boundary off");
  ASSERT_EQ(tr.code, 0) << tr.out;
  for (const char* step : {"interval", "newton", "face-root", "classify", "segment", "iso-sample",
                           "bisection", "iso-hit", "result: kind 2"})
    EXPECT_NE(tr.out.find(step), std::string::npos) << step;
  const CliResult tb = run("trace " + scene + " --size 256x256 --pixel 128,128");
  ASSERT_EQ(tb.code, 0) << tb.out;
  for (const char* step : {"root-sample", "boundary-hit", "result: kind 1"})
    EXPECT_NE(tb.out.find(step), std::string::npos) << step;
  // A ray past the wavy tricubic cell, through its top face's box: the first sample that
  // fails to invert asks the face's net, which shows the miss (kernel/face_miss.h).
  const CliResult tm = run("trace " + test::sourcePath("scenes/tricubic.json") +
                           " --view grazing --size 512x512 --pixel 100,100");
  ASSERT_EQ(tm.code, 0) << tm.out;
  for (const char* step : {"(inversion failed)", "face-miss", "result: kind 0"})
    EXPECT_NE(tm.out.find(step), std::string::npos) << step << "\n" << tm.out;
  // A ray into the top face of the same cell: the opaque boundary's first hit ends the
  // ray, and the root isolation of that face stops there (kernel/face_hits.h).
  const CliResult ts = run("trace " + test::sourcePath("scenes/tricubic.json") +
                           " --view grazing --size 512x512 --pixel 256,180");
  ASSERT_EQ(ts.code, 0) << ts.out;
  for (const char* step : {"face-root", "face-stop", "boundary-hit", "result: kind 1"})
    EXPECT_NE(ts.out.find(step), std::string::npos) << step << "\n" << ts.out;
  EXPECT_LT(ts.out.find("face-stop"), ts.out.find("boundary-hit")) << ts.out;
}

// A header attribute that declares more bytes than the file holds is refused before
// OpenEXR allocates them (Debian's OpenEXR 3.1.5 zero-fills what a string declares: this
// 1 kB file made `diff` take 1.9 GB). The message names the file and the attribute; exit 2.
TEST(Cli, DiffRefusesAnExrHeaderThatDeclaresMoreThanTheFile) {
  const std::string bad = test::sourcePath("fuzz/regression/exr/string_attribute_1.9GB.exr");
  const std::string t = test::tempPath("cli_hdr_truth.exr");
  ASSERT_EQ(run("truth -q " + test::sourcePath("scenes/ring.json") + " --size 8x8 -o " + t).code,
            0);
  expectError(run("diff " + bad + " " + t),
              {bad + ": cannot read EXR: header attribute '", "declares 1",
               "bytes, but the file "
               "has"});
  // A file igacast wrote walks clean, and its cut-short copy is named as such.
  std::ifstream in(t, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto* d = reinterpret_cast<const uint8_t*>(bytes.data());
  const ExrHeaderWalk whole = walkExrHeader(d, bytes.size(), bytes.size());
  EXPECT_EQ(whole.problem, "");
  EXPECT_EQ(whole.pixels, 64.0);
  EXPECT_EQ(whole.channels, kChannelCount);
  const ExrHeaderWalk cut = walkExrHeader(d, 60, 60);
  EXPECT_NE(cut.problem, "");
  EXPECT_FALSE(cut.truncated);
  // The first 60 bytes of the whole file: the walk asks for more (readExr reads more).
  EXPECT_TRUE(walkExrHeader(d, 60, bytes.size()).truncated);
  EXPECT_FALSE(whole.truncated);
  // OpenEXR reads a v2d's 16 bytes whatever its size says, then takes the next attribute
  // from there: the fuzz target's file declares igacast.eye 24 bytes long, and OpenEXR read
  // "doub" of the next attribute as a size of 1.65 GB. The walk names the attribute.
  const std::string v2d = test::sourcePath("fuzz/regression/exr/v2d_declared_24_bytes.exr");
  expectError(run("diff " + v2d + " " + t),
              {v2d + ": cannot read EXR: header attribute 'igacast.eye' (v2d) declares 24 bytes; "
                     "a v2d has 16"});
  // A like change to the clean file: igacast writes the eye as a v3d, declared 24 bytes.
  std::string eye = bytes;
  const size_t at = eye.find(std::string("igacast.eye\0v3d\0", 16));
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(eye[at + 16], char(24));
  eye[at + 16] = char(25);
  const ExrHeaderWalk bent =
      walkExrHeader(reinterpret_cast<const uint8_t*>(eye.data()), eye.size(), eye.size());
  EXPECT_EQ(bent.problem, "header attribute 'igacast.eye' (v3d) declares 25 bytes; a v3d has 24");
  // Headers made here: a floatvector of 5 bytes (OpenEXR reads one float and takes the
  // fifth byte for the next attribute's), an idmanifest (OpenEXR 3.1 reads 4 bytes more
  // than it declares), and a tile description, whose y size the walk reports (the fuzz
  // target bounds a row of tiles by it).
  const auto header = [](const std::string& name, const std::string& type,
                         const std::string& value) {
    std::string h("\x76\x2f\x31\x01\x02\x00\x00\x00", 8);
    h += name + '\0' + type + '\0';
    const uint32_t n = static_cast<uint32_t>(value.size());
    h += std::string(reinterpret_cast<const char*>(&n), 4) + value + '\0';
    return h;
  };
  const auto walkOf = [](const std::string& h) {
    return walkExrHeader(reinterpret_cast<const uint8_t*>(h.data()), h.size(), h.size() + 100);
  };
  EXPECT_EQ(walkOf(header("fv", "floatvector", std::string(5, '\0'))).problem,
            "header attribute 'fv' (floatvector) declares 5 bytes, not a whole number of floats");
  EXPECT_EQ(walkOf(header("fv", "floatvector", std::string(8, '\0'))).problem, "");
  EXPECT_EQ(walkOf(header("m", "idmanifest", std::string(12, '\0'))).problem,
            "header attribute 'm' (idmanifest): OpenEXR 3.1 reads 4 bytes more than such an "
            "attribute declares");
  const uint32_t tile[2] = {1, 131072};
  const ExrHeaderWalk tiled = walkOf(
      header("tiles", "tiledesc", std::string(reinterpret_cast<const char*>(tile), 8) + '\0'));
  EXPECT_EQ(tiled.problem, "");
  EXPECT_EQ(tiled.tileHeight, 131072.0);
  EXPECT_EQ(tiled.tilePixels, 131072.0);
}

TEST(Cli, UnknownFrontEndListsTheValidOnes) {
  const CliResult r = run("render -q " + test::sourcePath("scenes/ring.json") +
                          " --accel nope -o " + test::tempPath("x.exr"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("unknown front end 'nope' (valid: lists"), std::string::npos) << r.out;
  for (const std::string& name : frontEndNames())  // every registered one
    EXPECT_NE(r.out.find(name), std::string::npos) << name << " in " << r.out;
  const CliResult v = run("render -q " + test::sourcePath("scenes/ring.json") + " --view nope -o " +
                          test::tempPath("x.exr"));
  EXPECT_EQ(v.code, 2);
  EXPECT_NE(v.out.find("no view 'nope' (views: default, side)"), std::string::npos) << v.out;
}

// Views come from the scene file: an unknown view's error lists the scene's views (in
// the scene reader's order), and without --view the render has the scene's default view (tricubic's
// is not its first). Names and cameras are read with the scene reader, not copied here.
TEST(Cli, ViewsAreTheSceneFilesViews) {
  const std::string bridge = test::sourcePath("scenes/bridge.json");
  const Scene b = loadScene(bridge);
  ASSERT_GE(b.views.size(), 3u);
  std::string names;
  for (const auto& [name, camera] : b.views) names += (names.empty() ? "" : ", ") + name;
  const CliResult v = run("render -q " + bridge + " --view nope -o " + test::tempPath("x.exr"));
  EXPECT_EQ(v.code, 2);
  EXPECT_NE(v.out.find("no view 'nope' (views: " + names + ")"), std::string::npos) << v.out;
  const std::string tricubic = test::sourcePath("scenes/tricubic.json");
  const Scene t = loadScene(tricubic);
  ASSERT_NE(t.defaultView, t.views.front().first);
  const Camera* def = t.view(t.defaultView);
  ASSERT_TRUE(def);
  const std::string exr = test::tempPath("cli_default_view.exr");
  const CliResult r = run("render -q " + tricubic + " --size 8x6 -o " + exr);
  ASSERT_EQ(r.code, 0) << r.out;
  const ExrImage img = readExr(exr);
  ASSERT_TRUE(img.camera.has_value());
  expectSameCamera(*img.camera, *def, 8, 6);
  EXPECT_EQ(img.info.at("view"), t.defaultView);
}

// igacast bench: the numbers in results.json are those of single renders made by hand
// (counters of `render --stats`, errors of `diff` against `truth`), the truth is cached
// (the second run does not redo it and gives the same errors), and the CSV has a row
// per job.
TEST(Bench, ResultsAgreeWithSingleRendersAndTheTruthIsCached) {
  const std::string dir = test::tempPath("bench");
  std::filesystem::create_directories(dir);
  const std::string matrix = dir + "/m.json";
  {
    std::ofstream f(matrix);
    f << R"({"size": "48x48", "error_size": "24x24", "warmup": 0, "repeat": 2, "groups": [
          {"name": "g", "views": {"scenes/ring.json": ["default"]},
           "configs": {"lists": "--accel lists", "grid-float": "--accel grid --precision float"}},
          {"name": "t", "threads": "scaling", "error_size": "",
           "views": {"scenes/ring.json": ["side"]}, "configs": {"lists": ""}}]})";
  }
  const std::string root = test::sourcePath("");
  const std::string args = "bench -q " + matrix + " --root " + root + " --cache " + dir + "/cache";
  const CliResult a = run(args + " --out " + dir + "/a");
  ASSERT_EQ(a.code, 0) << a.out;
  const CliResult b = run(args + " --out " + dir + "/b");
  ASSERT_EQ(b.code, 0) << b.out;
  const auto ra = nlohmann::json::parse(readTextFile(dir + "/a/results.json"));
  const auto rb = nlohmann::json::parse(readTextFile(dir + "/b/results.json"));
  const size_t threadJobs = std::thread::hardware_concurrency() <= 1   ? 1
                            : std::thread::hardware_concurrency() == 2 ? 2
                                                                       : 3;
  ASSERT_GE(ra["results"].size(), 2 + std::min<size_t>(threadJobs, 2));
  ASSERT_EQ(ra["results"].size(), rb["results"].size());
  const auto& j0 = ra["results"][0];
  EXPECT_EQ(j0["label"], "lists");  // configurations in file order
  EXPECT_FALSE(j0["error"]["truth_cached"].get<bool>());
  EXPECT_TRUE(rb["results"][0]["error"]["truth_cached"].get<bool>());
  for (int k = 0; k < 2; ++k) {
    const auto& x = ra["results"][k];
    const auto& y = rb["results"][k];
    EXPECT_EQ(x["error"]["kind_mismatch"], y["error"]["kind_mismatch"]);
    EXPECT_EQ(x["error"]["depth_p99_px"], y["error"]["depth_p99_px"]);
    // In double, from the cached .f64 depths on the second run: the same, and below
    // the tolerance of the render-vs-truth tests (0.1 footprint p99).
    EXPECT_EQ(x["error"]["depth_p99_px_f64"], y["error"]["depth_p99_px_f64"]);
    EXPECT_EQ(x["error"]["iso_p99_px_f64"], y["error"]["iso_p99_px_f64"]);
    EXPECT_LE(x["error"]["depth_p99_px_f64"].get<double>(), 0.1);
    EXPECT_LE(x["error"]["iso_p99_px_f64"].get<double>(), 0.1);
    EXPECT_EQ(x["timings_ms_reps"]["total"].size(), 2u);
    EXPECT_GT(x["timings_ms"]["total"].get<double>(), 0.0);
  }
  // By hand: the same configurations as renders with --stats, and diff against truth.
  const std::string scene = test::sourcePath("scenes/ring.json");
  const char* configs[] = {"--accel lists", "--accel grid --precision float"};
  const std::string t = dir + "/truth.exr";
  ASSERT_EQ(run("truth -q " + scene + " --view default --size 24x24 -o " + t).code, 0);
  for (int k = 0; k < 2; ++k) {
    const auto& job = ra["results"][k];
    const std::string st = dir + "/s.json", img = dir + "/r.exr", small = dir + "/small.exr";
    ASSERT_EQ(run("render -q " + scene + " --view default --size 48x48 " + configs[k] + " -o " +
                  img + " --stats " + st)
                  .code,
              0);
    const auto stats = nlohmann::json::parse(readTextFile(st));
    for (const char* c : {"point_evaluations", "intervals", "newton_iterations", "rays"})
      EXPECT_EQ(job["stats"]["counters"][c], stats["counters"][c]) << c;
    EXPECT_EQ(job["stats"]["options"], stats["options"]);
    ASSERT_EQ(
        run("render -q " + scene + " --view default --size 24x24 " + configs[k] + " -o " + small)
            .code,
        0);
    const std::string dj = dir + "/d.json";
    run("diff " + small + " " + t + " --json " + dj);
    const auto d = nlohmann::json::parse(readTextFile(dj));
    EXPECT_EQ(job["error"]["kind_mismatch"], d["kind_mismatch"]["total"]);
    EXPECT_DOUBLE_EQ(job["error"]["depth_p99_px"].get<double>(),
                     d["depth_px"]["p99"].get<double>());
  }
  // Thread scaling jobs: one per thread count, labelled and run with it.
  const auto& tj = ra["results"][2];
  EXPECT_EQ(tj["label"], "lists-t1");
  EXPECT_EQ(tj["stats"]["threads"], 1);
  EXPECT_FALSE(tj.contains("error"));
  // CSV: a header and one row per job.
  std::ifstream csv(dir + "/a/results.csv");
  size_t lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 1 + ra["results"].size());
}

// igacast bench --group: only that group runs again; its results take the place of the
// group's in results.json (same ids: the index in the whole matrix), the other group's
// are kept as they were, and the rerun is recorded. An unknown group, or a results.json
// from another machine, is refused (exit 2).
TEST(Bench, GroupRerunReplacesOnlyThatGroup) {
  const std::string dir = test::tempPath("bench_group");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string matrix = dir + "/m.json";
  {
    std::ofstream f(matrix);
    f << R"({"size": "16x16", "warmup": 0, "repeat": 1, "groups": [
          {"name": "g", "views": {"scenes/ring.json": ["default"]}, "configs": {"lists": ""}},
          {"name": "h", "views": {"scenes/ring.json": ["side"]},
           "configs": {"lists": "", "grid": "--accel grid"}}]})";
  }
  const std::string args =
      "bench -q " + matrix + " --root " + test::sourcePath("") + " --out " + dir + "/o";
  ASSERT_EQ(run(args).code, 0);
  const auto before = nlohmann::json::parse(readTextFile(dir + "/o/results.json"));
  const CliResult r = run(args + " --group g --commit abc");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto after = nlohmann::json::parse(readTextFile(dir + "/o/results.json"));
  ASSERT_EQ(after["results"].size(), before["results"].size());
  std::map<std::string, nlohmann::json> old;
  for (const auto& x : before["results"]) old[x["id"]] = x;
  size_t rerun = 0;
  for (const auto& x : after["results"]) {
    ASSERT_TRUE(old.count(x["id"])) << x["id"];
    if (x["group"] == "h") {
      EXPECT_EQ(x, old[x["id"]]);  // kept, timings and all
    } else {
      ++rerun;  // measured again: its own repetition times
      EXPECT_NE(x["timings_ms_reps"], old[x["id"]]["timings_ms_reps"]);
    }
  }
  EXPECT_EQ(rerun, 1u);
  ASSERT_EQ(after["reruns"].size(), 1u);
  EXPECT_EQ(after["reruns"][0]["groups"], nlohmann::json::array({"g"}));
  EXPECT_EQ(after["reruns"][0]["commit"], "abc");
  EXPECT_EQ(after["date"], before["date"]);

  const CliResult u = run(args + " --group nope");
  EXPECT_EQ(u.code, 2);
  EXPECT_NE(u.out.find("--group: 'nope': the matrix"), std::string::npos) << u.out;
  auto other = after;
  other["machine"]["cpu"] = "another CPU";
  {
    std::ofstream f(dir + "/o/results.json");
    f << other.dump();
  }
  const CliResult m = run(args + " --group g");
  EXPECT_EQ(m.code, 2);
  EXPECT_NE(m.out.find("results.json: machine"), std::string::npos) << m.out;
  // The same model name on another CPU ("AMD EPYC" named a Zen 3 and a Zen 4): refused
  // by its family, model and stepping, and by the vector target.
  ASSERT_TRUE(after["machine"].contains("cpu_id"));
  ASSERT_TRUE(after["machine"].contains("simd"));
  for (const char* key : {"cpu_id", "simd"}) {
    auto same = after;
    same["machine"][key] = "another";
    {
      std::ofstream f(dir + "/o/results.json");
      f << same.dump();
    }
    const CliResult k = run(args + " --group g");
    EXPECT_EQ(k.code, 2) << key;
    EXPECT_NE(k.out.find("results.json: machine"), std::string::npos) << k.out;
  }
}

TEST(Bench, BadMatrixNamesTheFileAndTheField) {
  const std::string m = test::tempPath("bad_matrix.json");
  {
    std::ofstream f(m);
    f << R"({"groups": [{"name": "g", "views": {"scenes/ring.json": ["default"]},
                         "configs": {"x": "--accel nope"}}]})";
  }
  const CliResult r = run("bench -q " + m + " --root " + test::sourcePath("") + " --out " +
                          test::tempPath("bad_out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("unknown front end 'nope'"), std::string::npos) << r.out;
  {
    std::ofstream f(m);
    f << R"({"groups": [{"name": "g", "views": {"scenes/ring.json": ["default"]},
                         "configs": {"x": 3}}]})";
  }
  const CliResult s = run("bench -q " + m + " --root " + test::sourcePath("") + " --out " +
                          test::tempPath("bad_out"));
  EXPECT_EQ(s.code, 2);
  EXPECT_NE(s.out.find(m), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("groups[0].configs.x"), std::string::npos) << s.out;
}

}  // namespace
}  // namespace igacast
