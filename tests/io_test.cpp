// The project's JSON format round trip, and the G+Smo reader.
#include <fstream>

#include "generators/generators.h"
#include "model/io/model_io.h"
#include "test_util.h"

namespace igacast {
namespace {

void expectSameModel(const NurbsModel& a, const NurbsModel& b) {
  ASSERT_EQ(a.patches.size(), b.patches.size());
  ASSERT_EQ(a.attributeNames, b.attributeNames);
  for (size_t p = 0; p < a.patches.size(); ++p) {
    EXPECT_EQ(a.patches[p].degree, b.patches[p].degree);
    EXPECT_EQ(a.patches[p].size, b.patches[p].size);
    EXPECT_EQ(a.patches[p].knots, b.patches[p].knots);  // exact: shortest round-trip text
    ASSERT_EQ(a.patches[p].control.size(), b.patches[p].control.size());
    for (size_t i = 0; i < a.patches[p].control.size(); ++i)
      EXPECT_EQ(a.patches[p].control[i], b.patches[p].control[i]);
    EXPECT_EQ(a.patches[p].attributes, b.patches[p].attributes);
  }
}

TEST(JsonModel, WriteReadRoundTripIsExact) {
  for (const std::string g : {"bridge", "degenerate", "tricubic"}) {
    SCOPED_TRACE(g);
    NurbsModel m = generateModel(g, nlohmann::json::object());
    addCoordinateAttributes(m);
    const std::string path = test::tempPath("roundtrip_") + g + ".json";
    std::ofstream(path) << writeJsonModel(m);
    expectSameModel(m, loadModel(path));
  }
  const NurbsModel q = loadModel(test::dataPath("examples/quarter_ring.json"));
  const std::string path = test::tempPath("roundtrip_quarter_ring.json");
  std::ofstream(path) << writeJsonModel(q);
  expectSameModel(q, loadModel(path));
}

TEST(Gismo, ReadsEveryShippedFile) {
  struct Expect {
    const char* file;
    size_t patches;
    std::array<int, 3> degree0;
  };
  for (const Expect& e :
       {Expect{"gismo/cylinder.xml", 1, {2, 1, 1}}, Expect{"gismo/GshapedVolume.xml", 1, {2, 2, 2}},
        Expect{"gismo/cube.xml", 7, {1, 1, 1}}, Expect{"gismo/fichera.xml", 7, {1, 1, 1}},
        Expect{"gismo/twisted_fichera.xml", 7, {1, 3, 1}},
        Expect{"gismo/linear_elasticity_example.xml", 8, {1, 1, 1}}}) {
    SCOPED_TRACE(e.file);
    const NurbsModel m = loadModel(test::dataPath(e.file));
    EXPECT_EQ(m.patches.size(), e.patches);
    EXPECT_EQ(m.patches[0].degree, e.degree0);
  }
  // TensorNurbs3: cartesian coefficients with weights (an exact circle of radius 0.5).
  const NurbsModel c = loadModel(test::dataPath("gismo/cylinder.xml"));
  EXPECT_NEAR(c.patches[0].control[1].w, 0.707106781187, 1e-15);
  EXPECT_EQ(c.patches[0].control[1].x, 0.5);
  EXPECT_EQ(c.patches[0].control[1].y, 0.5);
  // A MultiPatch with an id_range picks geometries 100..107 in order.
  const NurbsModel le = loadModel(test::dataPath("gismo/linear_elasticity_example.xml"));
  EXPECT_EQ(le.patches[1].control[0], glm::dvec4(1.5, 0.0, 0.0, 1.0));
}

}  // namespace
}  // namespace igacast
