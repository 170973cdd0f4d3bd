// The quarter ring against the oracle of five independent NURBS evaluators.
#include <nlohmann/json.hpp>

#include "kernel/evaluate.h"
#include "model/io/model_io.h"
#include "model/model.h"
#include "test_util.h"

namespace igacast {
namespace {

using nlohmann::json;

class QuarterRingOracle : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new Model(preprocess(loadModel(test::dataPath("examples/quarter_ring.json"))));
    oracle_ =
        new json(json::parse(readTextFile(test::dataPath("examples/quarter_ring_oracle.json"))));
  }
  static void TearDownTestSuite() {
    delete model_;
    delete oracle_;
  }
  static Model* model_;
  static json* oracle_;
};
Model* QuarterRingOracle::model_ = nullptr;
json* QuarterRingOracle::oracle_ = nullptr;

// Tolerance: 1e-12 x model size. The five evaluators agree to 2e-14 (absolute, model
// size 3.46); Bezier extraction plus de Casteljau evaluation adds a few ulps per
// multiply-add, far below 1e-12.
TEST_F(QuarterRingOracle, PointsMatchEveryStoredQuantity) {
  const Model& m = *model_;
  const double tol = 1e-12 * m.size;
  const json& P = (*oracle_)["points"];
  const size_t n = P["uvw"].size();
  ASSERT_GT(n, 200u);
  std::vector<std::string> names;
  for (const auto& a : (*oracle_)["attribute_names"]) names.push_back(a.get<std::string>());
  for (size_t i = 0; i < n; ++i) {
    const int patch = P["patch"][i].get<int>();
    const glm::dvec3 uvw(P["uvw"][i][0].get<double>(), P["uvw"][i][1].get<double>(),
                         P["uvw"][i][2].get<double>());
    const CellLocation loc = locateCell(m.patches[patch], uvw);
    const glm::dvec2* span = m.cells.spanBounds[loc.cell].data();
    for (const std::string& name : names) {
      const int a = m.nurbs.attributeIndex(name);
      ASSERT_GE(a, 0) << name;
      const CellSample<double> s = evaluateCellWithAttribute(m.cells.view(loc.cell, a), loc.local);
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(s.x[r], P["xyz"][i][r].get<double>(), tol) << "point " << i;
        for (int c = 0; c < 3; ++c) {
          // Cell derivatives are per local parameter; the patch's are per knot unit.
          const double jpatch = s.J[c][r] / (span[c].y - span[c].x);
          EXPECT_NEAR(jpatch, P["jacobian"][i][r][c].get<double>(), tol)
              << "point " << i << " J[" << r << "][" << c << "]";
        }
      }
      EXPECT_NEAR(s.a, P["attributes"][name][i].get<double>(), tol) << name << " point " << i;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(s.da[c] / (span[c].y - span[c].x),
                    P["attribute_gradient_uvw"][name][i][c].get<double>(), tol)
            << name << " point " << i << " gradient " << c;
    }
  }
}

TEST_F(QuarterRingOracle, BezierElementsEqualTheOracles) {
  const Model& m = *model_;
  const double tol = 1e-12 * m.size;
  const json& E = (*oracle_)["bezier_elements"];
  ASSERT_EQ(E.size(), m.cells.count());
  for (const json& e : E) {
    const int patch = e["patch"].get<int>();
    const auto& sp = e["span_index"];
    const uint32_t c = m.patches[patch].cell(sp[0].get<int>(), sp[1].get<int>(), sp[2].get<int>());
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(m.cells.degree[c][d], e["degrees"][d].get<int>());
      EXPECT_NEAR(m.cells.spanBounds[c][d].x, e["box"][d][0].get<double>(), 1e-15);
      EXPECT_NEAR(m.cells.spanBounds[c][d].y, e["box"][d][1].get<double>(), 1e-15);
    }
    const json& cp = e["control_points"];
    ASSERT_EQ(static_cast<int>(cp.size()), m.cells.controlCount(c));
    for (size_t q = 0; q < cp.size(); ++q) {
      const glm::dvec3 x = m.cells.point(c, static_cast<int>(q));
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(x[r], cp[q][r].get<double>(), tol);
      EXPECT_NEAR(m.cells.weight(c, static_cast<int>(q)), cp[q][3].get<double>(), 1e-14);
      for (auto it = e["attributes"].begin(); it != e["attributes"].end(); ++it) {
        const int a = m.nurbs.attributeIndex(it.key());
        ASSERT_GE(a, 0);
        EXPECT_NEAR(m.cells.attribute(a, c, static_cast<int>(q)), it.value()[q].get<double>(), tol);
      }
    }
  }
}

}  // namespace
}  // namespace igacast
