// Bezier extraction against direct NURBS evaluation, and derivatives against central
// differences, for every generator and every shared data file.
#include <random>

#include "kernel/evaluate.h"
#include "model/deboor.h"
#include "model/knot_insertion.h"
#include "model/model.h"
#include "test_util.h"

namespace igacast {
namespace {

// A random parameter point of patch p (uniform in its knot range) and the cell there.
glm::dvec3 randomParam(const NurbsPatch& p, std::mt19937& rng) {
  glm::dvec3 u;
  for (int d = 0; d < 3; ++d) {
    const auto r = knotRange(p, d);
    u[d] = std::uniform_real_distribution<double>(r[0], r[1])(rng);
  }
  return u;
}

class EveryModel : public ::testing::TestWithParam<test::NamedModel> {};

// Both evaluate one rational polynomial; de Boor on the NURBS and de Casteljau on the
// extracted cell round differently. 1e-11 x model size for points and Jacobians (in
// patch units), 1e-11 x attribute range for attributes; derivatives of cells with tiny
// knot spans are scaled up by 1/span, hence the span factor.
TEST_P(EveryModel, CellEvaluationEqualsDeBoor) {
  const Model m = preprocess(GetParam().load());
  std::mt19937 rng(42);
  for (size_t pi = 0; pi < m.nurbs.patches.size(); ++pi) {
    const NurbsPatch& P = m.nurbs.patches[pi];
    const int samples = m.nurbs.patches.size() > 20 ? 3 : 40;
    for (int s = 0; s < samples; ++s) {
      const glm::dvec3 u = randomParam(P, rng);
      const PatchSample ref = evaluatePatch(P, u);
      const CellLocation loc = locateCell(m.patches[pi], u);
      const auto& span = m.cells.spanBounds[loc.cell];
      double spanScale = 1.0;
      for (int d = 0; d < 3; ++d) spanScale = std::max(spanScale, 1.0 / (span[d].y - span[d].x));
      const double tol = 1e-11 * m.size;
      for (size_t a = 0; a < m.nurbs.attributeNames.size(); ++a) {
        const CellSample<double> c =
            evaluateCellWithAttribute(m.cells.view(loc.cell, static_cast<int>(a)), loc.local);
        const double range = std::max(1.0, m.attributeRange[a].y - m.attributeRange[a].x);
        EXPECT_NEAR(c.a, ref.a[a], 1e-11 * range)
            << "patch " << pi << " " << m.nurbs.attributeNames[a];
        for (int col = 0; col < 3; ++col)
          EXPECT_NEAR(c.da[col] / (span[col].y - span[col].x), ref.da[a][col],
                      1e-11 * range * spanScale);
        if (a > 0) continue;
        for (int r = 0; r < 3; ++r) {
          EXPECT_NEAR(c.x[r], ref.x[r], tol) << "patch " << pi;
          for (int col = 0; col < 3; ++col)
            EXPECT_NEAR(c.J[col][r] / (span[col].y - span[col].x), ref.J[col][r], tol * spanScale);
        }
      }
    }
  }
}

// Central differences with h = 1e-5 in local parameters: truncation h^2 |x'''| / 6 and
// rounding eps |x| / h are both below 1e-7 x model size for these cells.
TEST_P(EveryModel, CellDerivativesMatchCentralDifferences) {
  const Model m = preprocess(GetParam().load());
  std::mt19937 rng(7);
  const double h = 1e-5;
  const size_t step = std::max<size_t>(1, m.cells.count() / 200);
  const int a = static_cast<int>(m.nurbs.attributeNames.size()) - 1;  // "z"
  for (size_t c = 0; c < m.cells.count(); c += step) {
    glm::dvec3 u;
    for (int d = 0; d < 3; ++d) u[d] = std::uniform_real_distribution<double>(0.05, 0.95)(rng);
    const CellView<double> v = m.cells.view(c, a);
    const CellSample<double> s = evaluateCellWithAttribute(v, u);
    for (int d = 0; d < 3; ++d) {
      glm::dvec3 e(0.0);
      e[d] = h;
      const CellSample<double> p = evaluateCellWithAttribute(v, u + e);
      const CellSample<double> q = evaluateCellWithAttribute(v, u - e);
      const glm::dvec3 fd = (p.x - q.x) / (2 * h);
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(s.J[d][r], fd[r], 1e-7 * m.size) << "cell " << c;
      EXPECT_NEAR(s.da[d], (p.a - q.a) / (2 * h), 1e-7 * m.size) << "cell " << c;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, EveryModel, ::testing::ValuesIn(test::allModels()),
                         test::ModelTestName());

// Knot insertion leaves the curve unchanged: refining a random patch by random knots.
TEST(KnotInsertion, RefinementPreservesThePatch) {
  std::mt19937 rng(3);
  NurbsPatch p;
  p.degree = {3, 2, 1};
  for (int d = 0; d < 3; ++d) {
    p.knots[d].assign(p.degree[d] + 1, 0.0);
    p.knots[d].push_back(0.3);
    p.knots[d].push_back(0.3);
    p.knots[d].push_back(0.7);
    p.knots[d].insert(p.knots[d].end(), p.degree[d] + 1, 1.0);
    p.size[d] = static_cast<int>(p.knots[d].size()) - p.degree[d] - 1;
  }
  std::uniform_real_distribution<double> U(-1, 1), W(0.5, 2.0);
  for (int i = 0; i < p.controlCount(); ++i) p.control.emplace_back(U(rng), U(rng), U(rng), W(rng));
  std::vector<double> attr(p.controlCount());
  for (double& a : attr) a = U(rng);
  p.attributes.push_back(attr);
  const NurbsPatch r = refinePatch(p, {{{0.1, 0.3, 0.5, 0.5}, {0.9}, {0.2, 0.7, 0.7}}});
  EXPECT_GT(r.controlCount(), p.controlCount());
  for (int s = 0; s < 200; ++s) {
    const glm::dvec3 u(std::uniform_real_distribution<double>(0, 1)(rng),
                       std::uniform_real_distribution<double>(0, 1)(rng),
                       std::uniform_real_distribution<double>(0, 1)(rng));
    const PatchSample a = evaluatePatch(p, u), b = evaluatePatch(r, u);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a.x[c], b.x[c], 1e-13);
    EXPECT_NEAR(a.a[0], b.a[0], 1e-13);
  }
}

}  // namespace
}  // namespace igacast
