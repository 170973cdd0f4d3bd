// Bad input: one test per rule, each asserting that the message names the file, the
// patch and the field; and truncated files never crash a reader.
#include <fstream>

#include <nlohmann/json.hpp>

#include "model/error.h"
#include "model/io/model_io.h"
#include "test_util.h"

namespace igacast {
namespace {

using nlohmann::json;

json validModel() {
  json p;
  p["degrees"] = {1, 1, 1};
  p["knots"] = {{0, 0, 1, 1}, {0, 0, 1, 1}, {0, 0, 1, 1}};
  p["size"] = {2, 2, 2};
  json cp = json::array();
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) cp.push_back({i, j, k, 1.0});
  p["control_points"] = cp;
  p["attributes"] = {{"t", {0, 1, 2, 3, 4, 5, 6, 7}}};
  return {{"format", "nurbs-volume-model"},
          {"version", 1},
          {"attribute_names", {"t"}},
          {"patches", {p, p}}};
}

std::string writeTemp(const std::string& name, const std::string& content) {
  const std::string path = test::tempPath("") + name;
  std::ofstream(path) << content;
  return path;
}

// Loads `content` and expects a ModelError whose message holds every fragment.
void expectError(const std::string& name, const std::string& content,
                 const std::vector<std::string>& fragments) {
  const std::string path = writeTemp(name, content);
  try {
    loadModel(path);
    ADD_FAILURE() << name << ": no error";
  } catch (const ModelError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << "message lacks the file: " << msg;
    for (const auto& f : fragments)
      EXPECT_NE(msg.find(f), std::string::npos) << "'" << f << "' not in: " << msg;
  }
}

TEST(Validation, TheValidModelLoads) {
  const std::string path = writeTemp("valid.json", validModel().dump());
  const NurbsModel m = loadModel(path);
  EXPECT_EQ(m.patches.size(), 2u);
  EXPECT_EQ(m.attributeNames, (std::vector<std::string>{"t", "x", "y", "z"}));
}

TEST(Validation, KnotsMustNotDecrease) {
  json m = validModel();
  m["patches"][1]["degrees"] = {1, 1, 2};
  m["patches"][1]["knots"][2] = {0, 0, 0, 0.6, 0.4, 1, 1, 1};
  m["patches"][1]["size"] = {2, 2, 5};
  json cp = json::array(), t = json::array();
  for (int i = 0; i < 20; ++i) cp.push_back({i % 2, (i / 2) % 2, i / 4, 1.0}), t.push_back(i);
  m["patches"][1]["control_points"] = cp;
  m["patches"][1]["attributes"]["t"] = t;
  expectError("decreasing.json", m.dump(), {"patch 1", "knots[2]", "decrease at index 4"});
}

TEST(Validation, KnotVectorsMustBeOpen) {
  json m = validModel();
  m["patches"][0]["knots"][1] = {0, 0.25, 1, 1};
  expectError("open.json", m.dump(), {"patch 0", "knots[1]", "not open"});
}

TEST(Validation, SizeMustEqualKnotsMinusDegreeMinusOne) {
  json m = validModel();
  m["patches"][0]["knots"][0] = {0, 0, 0.5, 1, 1};
  expectError("size.json", m.dump(),
              {"patch 0", "knots[0]", "5 knots", "size 2 + degree 1 + 1 = 4"});
}

TEST(Validation, ControlPointCountMustMatchTheSize) {
  json m = validModel();
  m["patches"][1]["control_points"].erase(3);
  expectError("count.json", m.dump(), {"patch 1", "control_points", "7 points"});
}

TEST(Validation, WeightsMustBePositive) {
  json m = validModel();
  m["patches"][0]["control_points"][5][3] = -0.5;
  expectError("weight.json", m.dump(), {"patch 0", "weights", "point 5", "> 0"});
  m["patches"][0]["control_points"][5][3] = 0.0;
  expectError("weight0.json", m.dump(), {"patch 0", "weights", "point 5"});
}

TEST(Validation, WeightsAndCoordinatesMustBeFinite) {
  // JSON has no inf or NaN; G+Smo's and MFEM's text formats do.
  const std::string base = R"(<xml><Geometry type="TensorNurbs3"><Basis type="TensorNurbsBasis3">
<Basis type="TensorBSplineBasis3">
<Basis type="BSplineBasis" index="0"><KnotVector degree="1">0 0 1 1</KnotVector></Basis>
<Basis type="BSplineBasis" index="1"><KnotVector degree="1">0 0 1 1</KnotVector></Basis>
<Basis type="BSplineBasis" index="2"><KnotVector degree="1">0 0 1 1</KnotVector></Basis>
</Basis><weights>W</weights></Basis>
<coefs geoDim="3">0 0 0 1 0 0 0 1 0 1 1 0 0 0 1 1 0 1 0 1 1 C 1 1</coefs></Geometry></xml>)";
  auto with = [&](const std::string& w, const std::string& c) {
    std::string s = base;
    s.replace(s.find("W"), 1, w);
    s.replace(s.find(" C "), 3, " " + c + " ");
    return s;
  };
  expectError("weight_nan.xml", with("1 1 1 nan 1 1 1 1", "1"), {"patch 0", "weights", "point 3"});
  expectError("weight_inf.xml", with("1 1 1 1 1 inf 1 1", "1"), {"patch 0", "weights", "point 5"});
  expectError("coord_inf.xml", with("1 1 1 1 1 1 1 1", "inf"),
              {"patch 0", "control_points", "point 7", "not finite"});
}

TEST(Validation, AttributeValuesMustBeFinite) {
  const std::string gf = writeTemp("nan.gf", [] {
    std::string s = "FiniteElementSpace\nFiniteElementCollection: NURBS2\nVDim: 1\nOrdering: 0\n\n";
    for (int i = 0; i < 120; ++i) s += (i == 17 ? "nan" : "0.5") + std::string("\n");
    return s;
  }());
  try {
    loadModel(test::dataPath("examples/quarter_ring_mfem.mesh"), {{"u", gf}});
    ADD_FAILURE() << "no error";
  } catch (const ModelError& e) {
    // The GridFunction's file and line (5 header lines, then value 17), not the mesh's.
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(gf + ":23: ", 0), 0u) << msg;
    EXPECT_NE(msg.find("'nan' is not a finite number"), std::string::npos) << msg;
  }
}

TEST(Validation, AttributeArraysMustHaveOneValuePerControlPoint) {
  json m = validModel();
  m["patches"][1]["attributes"]["t"] = {1, 2, 3};
  expectError("attr_len.json", m.dump(),
              {"patch 1", "attributes.t", "3 values", "8 control points"});
  json n = validModel();
  n["patches"][0]["attributes"].erase("t");
  expectError("attr_missing.json", n.dump(), {"patch 0", "attributes.t", "missing"});
}

TEST(Validation, DegreesMustBeAtLeastOne) {
  json m = validModel();
  m["patches"][0]["degrees"] = {1, 0, 1};
  m["patches"][0]["knots"][1] = {0, 1};
  m["patches"][0]["size"] = {2, 1, 2};
  expectError("degree.json", m.dump(), {"patch 0", "degrees[1]", "below 1"});
}

TEST(Validation, ReservedAttributeNamesAreRejected) {
  json m = validModel();
  m["attribute_names"] = {"x"};
  for (auto& p : m["patches"]) p["attributes"] = {{"x", {0, 1, 2, 3, 4, 5, 6, 7}}};
  expectError("reserved.json", m.dump(), {"attribute_names", "'x' is reserved"});
}

TEST(Validation, MalformedFilesNameTheFileAndTheProblem) {
  expectError("notjson.json", "{\"format\": \"nurbs-volume-model\", ", {"json"});
  expectError("unknown.txt", "hello", {"not a recognised model file"});
  json m = validModel();
  m["patches"][0]["knots"][0][2] = "one";
  expectError("type.json", m.dump(), {"patch 0", "knots[0][2]", "expected a number"});
  expectError("xml.xml", "<xml><Geometry type=\"TensorBSpline3\"><coefs>", {"xml", "never closed"});
}

// Every prefix of every reference file either loads or throws ModelError: no crash,
// no other exception.
TEST(Validation, TruncatedFilesNeverCrash) {
  for (const char* f : {"examples/quarter_ring.json", "examples/quarter_ring_mfem.mesh",
                        "gismo/cylinder.xml", "gismo/fichera.xml", "mfem/ball-nurbs.mesh",
                        "mfem/nc-nurbs3d.mesh", "mfem/pipe-nurbs.mesh"}) {
    const std::string full = readTextFile(test::dataPath(f));
    int errors = 0;
    for (int k = 1; k <= 40; ++k) {
      const std::string path = writeTemp("truncated", full.substr(0, full.size() * k / 41));
      try {
        loadModel(path);
      } catch (const ModelError&) {
        ++errors;
      }
    }
    EXPECT_EQ(errors, 40) << f;
  }
}

}  // namespace
}  // namespace igacast
