// VTK .vtu export and import (model/io/vtu.h, vtu_read.cpp): VTK's point order of a
// hexahedron, the Lagrange-to-Bezier conversion, the round trip export -> import of
// every model the project knows, every encoding, and the errors of malformed files.
#include <algorithm>
#include <fstream>
#include <random>
#include <regex>

#include <fmt/format.h>

#include "generators/generators.h"
#include "kernel/evaluate.h"
#include "model/error.h"
#include "model/io/model_io.h"
#include "model/io/vtk_hex.h"
#include "model/io/vtu.h"
#include "model/io/vtu_codec.h"
#include "model/model.h"
#include "render/camera.h"
#include "render/image_io.h"
#include "test_util.h"
#include "vtu_test_util.h"

namespace igacast {
namespace {

using test::expectSameCells;
using test::exportVtu;
using test::readBack;

// The igacast executable's exit code and output (stdout and stderr).
struct CliResult {
  int code;
  std::string out;
};

CliResult run(const std::string& args) {
  const std::string outFile = test::tempPath("vtu_cli_out.txt");
  const std::string cmd = std::string(IGACAST_BINARY) + " " + args + " > " + outFile + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(outFile);
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, s};
}

std::string facesLine(const std::string& info) {
  std::smatch m;
  std::regex_search(info, m, std::regex("faces +outer[^\n]*"));
  return m.str();
}

// The order as docs/toolchain.md words it, spelled out list by list (independently of
// vtkhex::pointIndex's arithmetic): vertices, the 12 edges, the 6 faces, the interior.
std::vector<std::array<int, 3>> documentedOrder(int p, int q, int r, bool oldKEdges) {
  std::vector<std::array<int, 3>> o;
  for (int k : {0, r}) {
    o.push_back({0, 0, k});
    o.push_back({p, 0, k});
    o.push_back({p, q, k});
    o.push_back({0, q, k});
  }
  for (int k : {0, r}) {
    for (int i = 1; i < p; ++i) o.push_back({i, 0, k});
    for (int j = 1; j < q; ++j) o.push_back({p, j, k});
    for (int i = 1; i < p; ++i) o.push_back({i, q, k});
    for (int j = 1; j < q; ++j) o.push_back({0, j, k});
  }
  std::vector<std::array<int, 2>> kEdges = {{0, 0}, {p, 0}, {p, q}, {0, q}};
  if (oldKEdges) std::swap(kEdges[2], kEdges[3]);
  for (const auto& e : kEdges)
    for (int k = 1; k < r; ++k) o.push_back({e[0], e[1], k});
  for (int i : {0, p})
    for (int k = 1; k < r; ++k)
      for (int j = 1; j < q; ++j) o.push_back({i, j, k});
  for (int j : {0, q})
    for (int k = 1; k < r; ++k)
      for (int i = 1; i < p; ++i) o.push_back({i, j, k});
  for (int k : {0, r})
    for (int j = 1; j < q; ++j)
      for (int i = 1; i < p; ++i) o.push_back({i, j, k});
  for (int k = 1; k < r; ++k)
    for (int j = 1; j < q; ++j)
      for (int i = 1; i < p; ++i) o.push_back({i, j, k});
  return o;
}

TEST(VtkHex, PointOrderOfADegree234CellIsTheDocumentedOne) {
  for (const bool old : {false, true}) {
    SCOPED_TRACE(old ? "version < 2.2" : "version 2.2");
    const auto expected = documentedOrder(2, 3, 4, old);
    const std::vector<int> lex = vtkhex::lexicographicOfVtk({2, 3, 4}, old);
    ASSERT_EQ(lex.size(), 60u);
    ASSERT_EQ(expected.size(), 60u);
    for (size_t v = 0; v < lex.size(); ++v) {
      const int l = lex[v];
      const std::array<int, 3> ijk = {l % 3, (l / 3) % 4, l / 12};
      EXPECT_EQ(ijk, expected[v]) << "VTK point " << v;
    }
  }
  // The k-edges of the new order: (0,0), (p,0), (p,q), (0,q), each r-1 = 3 points
  // from index 8 + 4 (p-1) + 4 (q-1) = 20 on.
  EXPECT_EQ(vtkhex::pointIndex(2, 3, 1, {2, 3, 4}), 26);
  EXPECT_EQ(vtkhex::pointIndex(0, 3, 1, {2, 3, 4}), 29);
  EXPECT_EQ(vtkhex::pointIndex(2, 3, 1, {2, 3, 4}, true), 29);
}

double bernstein(int n, int i, double t) {
  double c = 1;
  for (int m = 1; m <= i; ++m) c = c * (n - i + m) / m;
  return c * std::pow(t, i) * std::pow(1 - t, n - i);
}

TEST(VtkHex, LagrangeToBezierIsExactOnAPolynomial) {
  const std::array<int, 3> deg = {2, 3, 4};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  // f = sum c_abc u^a v^b w^c of exactly these degrees.
  std::vector<double> c(3 * 4 * 5);
  for (double& x : c) x = U(rng);
  const auto f = [&](double u, double v, double w) {
    double s = 0;
    for (int a = 0; a <= 2; ++a)
      for (int b = 0; b <= 3; ++b)
        for (int k = 0; k <= 4; ++k)
          s += c[a + 3 * (b + 4 * k)] * std::pow(u, a) * std::pow(v, b) * std::pow(w, k);
    return s;
  };
  std::vector<double> vals(60);
  for (int k = 0; k <= 4; ++k)
    for (int j = 0; j <= 3; ++j)
      for (int i = 0; i <= 2; ++i) vals[i + 3 * (j + 4 * k)] = f(i / 2.0, j / 3.0, k / 4.0);
  vtkhex::lagrangeToBezier(deg, 1, vals);
  double worst = 0;
  for (int t = 0; t < 200; ++t) {
    const double u = (U(rng) + 1) / 2, v = (U(rng) + 1) / 2, w = (U(rng) + 1) / 2;
    double s = 0;
    for (int k = 0; k <= 4; ++k)
      for (int j = 0; j <= 3; ++j)
        for (int i = 0; i <= 2; ++i)
          s += vals[i + 3 * (j + 4 * k)] * bernstein(2, i, u) * bernstein(3, j, v) *
               bernstein(4, k, w);
    worst = std::max(worst, std::abs(s - f(u, v, w)));
  }
  EXPECT_LT(worst, 1e-13) << "max |Bezier - polynomial| over 200 points";
}

TEST(Vtu, ExportImportRoundTripOfEveryModel) {
  double worst = 0;
  for (const test::NamedModel& nm : test::allModels()) {
    SCOPED_TRACE(nm.name);
    const NurbsModel m = nm.load();
    const std::string vtu = exportVtu(m);
    EXPECT_EQ(detectFormat(vtu), ModelFormat::Vtu);
    worst = std::max(worst, expectSameCells(m, readBack(vtu)));
  }
  std::printf("round trip: largest position error %.3g x model size\n", worst);
}

TEST(Vtu, EveryEncodingReadsBackTheSameBits) {
  const NurbsModel m = loadModel(test::dataPath("examples/quarter_ring.json"));
  const NurbsModel ref = readBack(exportVtu(m));
  for (const VtuEncoding enc : {VtuEncoding::Compressed, VtuEncoding::Binary, VtuEncoding::Ascii})
    for (const int appended : {0, 1, 2})
      for (const int hb : {4, 8}) {
        if (enc == VtuEncoding::Ascii && (appended || hb == 4)) continue;
        SCOPED_TRACE(fmt::format("encoding {} appended {} header {}", int(enc), appended, hb));
        VtuWriteOptions o;
        o.encoding = enc;
        o.appended = appended > 0;
        o.rawAppended = appended == 1;
        o.headerBytes = hb;
        const NurbsModel b = readBack(exportVtu(m, o));
        ASSERT_EQ(b.patches.size(), ref.patches.size());
        EXPECT_EQ(b.name, m.name);
        for (size_t p = 0; p < b.patches.size(); ++p) {
          EXPECT_EQ(b.patches[p].control, ref.patches[p].control);
          EXPECT_EQ(b.patches[p].attributes, ref.patches[p].attributes);
        }
      }
}

// The faces of a model and of its export read back: the cells of the export are
// separate patches, joined again by the face matcher.
TEST(Vtu, ReimportedModelHasTheSameFaces) {
  for (const char* f : {"examples/quarter_ring.json", "gismo/fichera.xml", "mfem/pipe-nurbs.mesh",
                        "mfem/beam-hex-nurbs.mesh"}) {
    SCOPED_TRACE(f);
    const NurbsModel m = loadModel(test::dataPath(f));
    const Model a = preprocess(m);
    const Model b = preprocess(readBack(exportVtu(m)));
    EXPECT_EQ(b.faces.outer, a.faces.outer);
    EXPECT_EQ(b.faces.inner, a.faces.inner);
    EXPECT_EQ(b.faces.degenerate, a.faces.degenerate);
    EXPECT_EQ(b.faces.nonConforming, a.faces.nonConforming);
  }
}

// The shipped data/examples/quarter_ring.vtu (version 2.3, UInt32 headers, Float64
// degrees) is the quarter ring's cells in the same order.
TEST(Vtu, ReadsTheShippedQuarterRing) {
  const NurbsModel q = loadModel(test::dataPath("examples/quarter_ring.json"));
  const NurbsModel v = loadModel(test::dataPath("examples/quarter_ring.vtu"));
  EXPECT_LT(expectSameCells(q, v, 10), 1e-12);
}

// Several pieces (their point ids each their own) and a big-endian file.
TEST(Vtu, ReadsSeveralPiecesAndBigEndian) {
  const NurbsModel m = loadModel(test::dataPath("gismo/fichera.xml"));
  const std::string a = exportVtu(m, {VtuEncoding::Ascii, false, true, 8});
  const size_t b = a.find("    <Piece"), e = a.find("</Piece>") + 9;
  const std::string two = a.substr(0, e) + a.substr(b, e - b) + a.substr(e);
  const NurbsModel t = readBack(two);
  ASSERT_EQ(t.patches.size(), 14u);
  for (size_t p = 0; p < 7; ++p) {
    EXPECT_EQ(t.patches[p].control, t.patches[p + 7].control);
  }

  // One linear cell, the unit cube, in big-endian uncompressed binary with UInt32
  // headers; its attribute s (Float32) is 1..8 at the corners.
  const auto be = [](const std::vector<uint8_t>& little, int bytes) {
    std::vector<uint8_t> o(little.size());
    for (size_t i = 0; i < little.size(); i += bytes)
      for (int k = 0; k < bytes; ++k) o[i + k] = little[i + bytes - 1 - k];
    return o;
  };
  const auto array = [&](const void* p, size_t n, int bytes) {
    std::vector<uint8_t> d(static_cast<const uint8_t*>(p), static_cast<const uint8_t*>(p) + n);
    d = be(d, bytes);
    const uint32_t len = static_cast<uint32_t>(n);
    std::vector<uint8_t> h = {uint8_t(len >> 24), uint8_t(len >> 16), uint8_t(len >> 8),
                              uint8_t(len)};
    h.insert(h.end(), d.begin(), d.end());
    return vtu::base64Encode(h.data(), h.size());
  };
  const double x[24] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  const float s[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  const int64_t conn[8] = {0, 1, 2, 3, 4, 5, 6, 7}, off[1] = {8};
  const uint8_t type[1] = {79};
  const std::string f = fmt::format(
      "<VTKFile type=\"UnstructuredGrid\" version=\"2.2\" byte_order=\"BigEndian\" "
      "header_type=\"UInt32\"><UnstructuredGrid><Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">"
      "<PointData><DataArray type=\"Float32\" Name=\"s\" format=\"binary\">{}</DataArray>"
      "</PointData><Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" "
      "format=\"binary\">{}</DataArray></Points><Cells><DataArray type=\"Int64\" "
      "Name=\"connectivity\" format=\"binary\">{}</DataArray><DataArray type=\"Int64\" "
      "Name=\"offsets\" format=\"binary\">{}</DataArray><DataArray type=\"UInt8\" "
      "Name=\"types\" format=\"binary\">{}</DataArray></Cells></Piece></UnstructuredGrid>"
      "</VTKFile>",
      array(s, sizeof s, 4), array(x, sizeof x, 8), array(conn, sizeof conn, 8),
      array(off, sizeof off, 8), array(type, 1, 1));
  const NurbsModel c = readBack(f);
  ASSERT_EQ(c.patches.size(), 1u);
  const NurbsPatch& p = c.patches[0];
  EXPECT_EQ(p.degree, (std::array<int, 3>{1, 1, 1}));
  // VTK's corners (0,0,0) (1,0,0) (1,1,0) (0,1,0) ... in lexicographic order.
  const int vtkOf[8] = {0, 1, 3, 2, 4, 5, 7, 6};
  for (int q = 0; q < 8; ++q) {
    EXPECT_EQ(p.control[q],
              glm::dvec4(x[3 * vtkOf[q]], x[3 * vtkOf[q] + 1], x[3 * vtkOf[q] + 2], 1.0))
        << q;
    EXPECT_EQ(p.attributes[c.attributeIndex("s")][q], s[vtkOf[q]]) << q;
  }
}

// The EXR's cell channel names the export's cell: the pixel's first hit, the exported
// cell `cell` (patch `cell` read back) at the pixel's (u, v, w), is the point at depth Z
// on the pixel's ray (to float32 precision of u, v, w and Z: 1e-5 of the model size).
TEST(Vtu, TheCellChannelNamesTheExportedCell) {
  const std::string exr = test::tempPath("cells.exr"), vtu = test::tempPath("cells.vtu");
  ASSERT_EQ(run("render -q scenes/ring.json --size 48x48 -o " + exr).code, 0);
  ASSERT_EQ(run("export -q scenes/ring.json -o " + vtu).code, 0);
  const ExrImage img = readExr(exr);
  ASSERT_TRUE(img.camera);
  const CameraFrame<double> k = cameraFrame(*img.camera);
  const NurbsModel m = loadModel(vtu);
  CellSet cells;
  std::vector<PatchCells> patches;
  extractCells(m, cells, patches);
  const auto& cell = *img.channel("cell");
  const auto &kind = *img.channel("kind"), &Z = *img.channel("Z");
  const auto &U = *img.channel("u"), &V = *img.channel("v"), &W = *img.channel("w");
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const auto& p : m.patches)
    for (const auto& q : p.control) {
      lo = glm::min(lo, glm::dvec3(q));
      hi = glm::max(hi, glm::dvec3(q));
    }
  const double size = glm::length(hi - lo);
  int hits = 0;
  double worst = 0;
  for (int row = 0; row < img.height; ++row)
    for (int col = 0; col < img.width; ++col) {
      const size_t i = static_cast<size_t>(row) * img.width + col;
      if (kind[i] == 0) continue;
      ++hits;
      ASSERT_GE(cell[i], 0);
      ASSERT_LT(cell[i], cells.count());
      // The imported model has one patch, and one cell, per exported cell.
      const glm::dvec3 x =
          evaluateCell(cells.view(static_cast<size_t>(cell[i])), glm::dvec3(U[i], V[i], W[i])).x;
      const glm::dvec3 onRay = k.eye + double(Z[i]) * rayDirection(k, row, col);
      worst = std::max(worst, glm::length(x - onRay) / size);
    }
  std::printf("cell channel: %d hits, the exported cells %.3g x model size from them\n", hits,
              worst);
  EXPECT_GT(hits, 200);
  EXPECT_LT(worst, 1e-5) << "the exported cell at the pixel's (u, v, w) is off the ray's hit";
}

// Files VTK 9.1 wrote of igacast's exports (scripts/make_vtu_testdata.sh): appended raw
// and inline compressed Bezier hexahedra of the ball (rational, degree 4), Lagrange
// hexahedra of the G-shaped volume (VTK's values at the nodes), read as the source model.
TEST(Vtu, ReadsFilesVtkWrote) {
  for (const auto& [file, source] :
       {std::pair<const char*, const char*>{"ball_vtk_appended_raw.vtu", "mfem/ball-nurbs.mesh"},
        {"ball_vtk_binary.vtu", "mfem/ball-nurbs.mesh"},
        {"gshaped_vtk_lagrange.vtu", "gismo/GshapedVolume.xml"}}) {
    SCOPED_TRACE(file);
    const std::string path = test::sourcePath(std::string("tests/data/vtu/") + file);
    EXPECT_EQ(detectFormat(readTextFile(path)), ModelFormat::Vtu);
    EXPECT_LT(expectSameCells(loadModel(test::dataPath(source)), loadModel(path)), 1e-12);
  }
}

// A Lagrange file made from a model's cells: the nodes at equispaced parameters,
// evaluated from the Bezier cells, in VTK's order, ascii.
std::string lagrangeVtu(const NurbsModel& m, bool old) {
  CellSet cells;
  std::vector<PatchCells> patches;
  extractCells(m, cells, patches);
  std::string pts, conn, offs, types, degs, weights;
  std::vector<std::string> attrs(m.attributeNames.size());
  size_t n = 0;
  for (size_t c = 0; c < cells.count(); ++c) {
    const std::array<int, 3> d = {cells.degree[c][0], cells.degree[c][1], cells.degree[c][2]};
    for (const int l : vtkhex::lexicographicOfVtk(d, old)) {
      const int i = l % (d[0] + 1), j = (l / (d[0] + 1)) % (d[1] + 1),
                k = l / ((d[0] + 1) * (d[1] + 1));
      const glm::dvec3 u(double(i) / d[0], double(j) / d[1], double(k) / d[2]);
      const glm::dvec3 x = evaluateCell(cells.view(c), u).x;
      pts += fmt::format(" {} {} {}", x.x, x.y, x.z);
      weights += " 1";
      for (size_t a = 0; a < attrs.size(); ++a)
        attrs[a] += fmt::format(" {}", evaluateCellWithAttribute(cells.view(c, int(a)), u).a);
      conn += fmt::format(" {}", n++);
    }
    offs += fmt::format(" {}", n);
    types += " 72";
    degs += fmt::format(" {} {} {}", d[0], d[1], d[2]);
  }
  std::string s = fmt::format(
      "<VTKFile type=\"UnstructuredGrid\" version=\"{}\"><UnstructuredGrid><Piece "
      "NumberOfPoints=\"{}\" NumberOfCells=\"{}\"><PointData>",
      old ? "1.0" : "2.2", n, cells.count());
  for (size_t a = 0; a < attrs.size(); ++a)
    if (m.attributeNames[a] != "x" && m.attributeNames[a] != "y" && m.attributeNames[a] != "z")
      s += fmt::format("<DataArray type=\"Float64\" Name=\"{}\" format=\"ascii\">{}</DataArray>",
                       m.attributeNames[a], attrs[a]);
  s += fmt::format(
      "</PointData><CellData HigherOrderDegrees=\"D\"><DataArray type=\"Int32\" Name=\"D\" "
      "NumberOfComponents=\"3\" format=\"ascii\">{}</DataArray></CellData>"
      "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">{}"
      "</DataArray></Points><Cells><DataArray type=\"Int64\" Name=\"connectivity\" "
      "format=\"ascii\">{}</DataArray><DataArray type=\"Int64\" Name=\"offsets\" "
      "format=\"ascii\">{}</DataArray><DataArray type=\"UInt8\" Name=\"types\" "
      "format=\"ascii\">{}</DataArray></Cells></Piece></UnstructuredGrid></VTKFile>\n",
      degs, pts, conn, offs, types);
  return s;
}

TEST(Vtu, LagrangeCellsOfAPolynomialModelReadBackExactly) {
  // Lagrange cells are polynomial: every generator whose weights are all 1.
  int polynomial = 0;
  for (const std::string& g : generatorNames()) {
    NurbsModel m = generateModel(g, nlohmann::json::object());
    bool unit = true;
    for (const auto& p : m.patches)
      for (const auto& c : p.control) unit = unit && c.w == 1.0;
    if (!unit) continue;
    ++polynomial;
    validateModel(m);
    addCoordinateAttributes(m);
    for (const bool old : {false, true}) {
      SCOPED_TRACE(fmt::format("{} {}", g, old ? "version 1.0" : "version 2.2"));
      const NurbsModel b = readBack(lagrangeVtu(m, old));
      EXPECT_LT(expectSameCells(m, b), 1e-12);
    }
  }
  EXPECT_GE(polynomial, 2) << "generators with weights 1";
}

// ---- Malformed files: one ModelError naming the file and the element or array.

std::string replaceOnce(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << "test set-up: '" << from << "' not in the file";
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

// The text of the DataArray named `name` (inline formats).
std::pair<size_t, size_t> arrayText(const std::string& s, const std::string& name) {
  const size_t a = s.find(">", s.find("Name=\"" + name + "\"")) + 1;
  return {a, s.find("</DataArray>", a) - a};
}

// The file with the first value of the inline DataArray `name` replaced by `value`.
std::string withFirstValue(const std::string& s, const std::string& name,
                           const std::string& value) {
  const auto [at, len] = arrayText(s, name);
  const size_t b = s.find_first_not_of(" \n", at);
  const size_t e = s.find_first_of(" \n", b);
  return s.substr(0, b) + value + s.substr(e);
}

void expectError(const std::string& content, const std::string& fragment) {
  const std::string path = "bad.vtu";
  try {
    NurbsModel m = readVtuModel(content, path);
    validateModel(m);
    ADD_FAILURE() << "no error; expected one with '" << fragment << "'";
  } catch (const ModelError& e) {
    const std::string w = e.what();
    EXPECT_EQ(w.rfind(path + ": ", 0), 0u) << w;
    EXPECT_NE(w.find(fragment), std::string::npos)
        << "message: " << w << "\nexpected: " << fragment;
  }
}

struct Files {
  NurbsModel model = loadModel(test::dataPath("gismo/fichera.xml"));  // 7 cells of degree 1
  std::string compressed = exportVtu(model);
  std::string ascii = exportVtu(model, {VtuEncoding::Ascii, false, true, 8});
  std::string raw = exportVtu(model, {VtuEncoding::Binary, true, true, 4});
  std::string b64 = exportVtu(model, {VtuEncoding::Compressed, true, false, 8});
};

TEST(Vtu, MalformedFilesNameTheFileAndTheArray) {
  const Files f;
  // Truncated base64, a character that is not base64, a corrupt zlib stream.
  {
    auto [at, len] = arrayText(f.compressed, "Points");
    std::string s = f.compressed;
    s.erase(at + len / 2, len / 2 - 10);
    expectError(s, "Piece 0: Points: ");
    s = f.compressed;
    s[at + len / 2] = '*';
    expectError(s, "Piece 0: Points: binary data: '*' at character");
    s = f.compressed;
    s[at + len - 20] = s[at + len - 20] == 'A' ? 'B' : 'A';
    expectError(s, "Piece 0: Points: zlib block 0 of 1 does not inflate");
  }
  // Sizes that do not agree with the data.
  expectError(replaceOnce(f.compressed, "NumberOfPoints=\"56\"", "NumberOfPoints=\"57\""),
              "Piece 0: Points: the compression header (1 blocks of 32768 bytes, last 1344) does "
              "not hold the 1368 bytes expected");
  expectError(replaceOnce(f.raw, "NumberOfCells=\"7\"", "NumberOfCells=\"8\""),
              "Piece 0: Cells types: the header gives 7 bytes, 8 expected");
  expectError(replaceOnce(f.ascii, "NumberOfPoints=\"56\"", "NumberOfPoints=\"55\""),
              "Piece 0: Points: 168 values where 55 x 3 are expected");
  expectError(replaceOnce(f.ascii, "NumberOfPoints=\"56\"", "NumberOfPoints=\"-3\""),
              "Piece 0: NumberOfPoints '-3' is not a count");
  // Offsets into the appended data.
  expectError(replaceOnce(f.raw, "offset=\"0\"", "offset=\"999999\""), "offset 999999 is past the");
  expectError(replaceOnce(f.b64, "offset=\"0\"", "offset=\"7\""), "FieldData model_name: ");
  {
    std::string s = f.raw;  // the last array (types: 4 + 7 bytes) loses 5 bytes
    s.erase(s.find("</AppendedData>") - 3 - 5, 5);
    expectError(s, "Piece 0: Cells types: the appended data ends after 9 of 11 bytes");
  }
  // Cells: type, offsets, connectivity, degrees.
  {
    auto [at, len] = arrayText(f.ascii, "types");
    std::string s = f.ascii;
    s.replace(at, len, " 12 79 79 79 79 79 79");
    expectError(s,
                "Piece 0: cell 0: cell type 12 is not a Bezier (79) or Lagrange (72) hexahedron");
  }
  expectError(withFirstValue(f.ascii, "connectivity", "56"),
              "Piece 0: cell 0: point 0 is 56, not in [0, 56)");
  {
    auto [at, len] = arrayText(f.ascii, "offsets");
    std::string s = f.ascii;
    s.replace(at, len, " 8 16 12 32 40 48 56");
    expectError(s, "Piece 0: cell 2: offset 12 is not in [16, 56]");
  }
  expectError(withFirstValue(f.ascii, "HigherOrderDegrees", "2"),
              "Piece 0: cell 0: 8 points, but degrees 2x1x1 need 12");
  expectError(withFirstValue(f.ascii, "HigherOrderDegrees", "0"),
              "Piece 0: cell 0: HigherOrderDegrees[0] = 0 is not a degree in 1..7");
  // Values and markers.
  expectError(withFirstValue(f.ascii, "Points", "nan"), "Piece 0: Points: value 0 is not finite");
  expectError(withFirstValue(f.ascii, "Points", "foo"), "Piece 0: Points: 'foo' is not a number");
  expectError(replaceOnce(f.ascii, "RationalWeights=\"RationalWeights\"", "RationalWeights=\"W\""),
              "RationalWeights names 'W', which is not there");
  expectError(replaceOnce(f.compressed, "header_type=\"UInt64\"", "header_type=\"UInt16\""),
              "VTKFile: header_type 'UInt16' is neither UInt32 nor UInt64");
  expectError(replaceOnce(f.compressed, "vtkZLibDataCompressor", "vtkLZ4DataCompressor"),
              "compressor 'vtkLZ4DataCompressor' is not supported");
  expectError(replaceOnce(f.ascii, "type=\"UnstructuredGrid\"", "type=\"PolyData\""),
              "VTKFile: type 'PolyData' is not UnstructuredGrid");
  expectError(
      replaceOnce(f.ascii, "type=\"Float64\" Name=\"Points\"", "type=\"Float128\" Name=\"Points\""),
      "Piece 0: Points: type 'Float128' is not a numeric VTK type");
  expectError(f.ascii.substr(0, f.ascii.size() / 2), "XML: line");
}

// Any truncation or corrupted byte of a file gives a ModelError or a valid model, never
// a crash or another exception (a small fuzz, as a test).
TEST(Vtu, TruncatedAndCorruptedFilesNeverCrash) {
  const Files f;
  std::mt19937 rng(11);
  for (const std::string* s : {&f.compressed, &f.ascii, &f.raw, &f.b64}) {
    for (int t = 0; t < 150; ++t) {
      std::string c = *s;
      if (t % 3 == 0)
        c.resize(rng() % c.size());
      else
        for (int k = 0; k < 1 + t % 4; ++k) c[rng() % c.size()] = static_cast<char>(rng());
      try {
        NurbsModel m = readVtuModel(c, "fuzz.vtu");
        validateModel(m);
      } catch (const ModelError&) {
      }
    }
  }
}

// ---- The command line.

TEST(Vtu, ExportCommand) {
  const std::string vtu = test::tempPath("export_ring.vtu"),
                    json = test::tempPath("export_ring.json");
  const CliResult e = run("export scenes/ring.json -q -o " + vtu);
  ASSERT_EQ(e.code, 0) << e.out;
  EXPECT_EQ(detectFormat(readTextFile(vtu)), ModelFormat::Vtu);
  const CliResult a = run("info -q scenes/ring.json"), b = run("info -q " + vtu);
  ASSERT_EQ(a.code, 0) << a.out;
  ASSERT_EQ(b.code, 0) << b.out;
  EXPECT_FALSE(facesLine(a.out).empty()) << a.out;
  EXPECT_EQ(facesLine(b.out), facesLine(a.out));
  ASSERT_EQ(run("export scenes/ring.json -q -o " + json).code, 0);
  const NurbsModel j = loadModel(json);
  EXPECT_EQ(detectFormat(readTextFile(json)), ModelFormat::Json);
  EXPECT_EQ(j.patches.size(), 1u);

  const CliResult bad = run("export scenes/ring.json -o model.obj");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.out,
            "error: command line: -o: 'model.obj' ends in neither .vtu (VTK Bezier hexahedra) nor "
            ".json (nurbs-volume-model)\n");

  const std::string broken = test::tempPath("broken.vtu");
  std::ofstream(broken) << replaceOnce(readTextFile(vtu), "NumberOfCells=\"24\"",
                                       "NumberOfCells=\"25\"");
  const CliResult r = run("info -q " + broken);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_EQ(r.out.rfind("error: " + broken + ": Piece 0: Cells types: ", 0), 0u) << r.out;
}

}  // namespace
}  // namespace igacast
