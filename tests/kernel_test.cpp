// Per-function tests of the cell kernel: inversion round trip, face hits on planar
// faces against the analytic answer, adaptive vs equidistant isosurface sampling.
#include <random>

#include "generators/generators.h"
#include "kernel/face_hits.h"
#include "kernel/iso.h"
#include "model/model.h"
#include "test_util.h"

namespace igacast {
namespace {

class InversionRoundTrip : public ::testing::TestWithParam<test::NamedModel> {};

// F^{-1}(F(u)) = u: from the cell's centre as the only guess, Newton must return to
// the parameters of the point (or to another preimage of it: never a point elsewhere).
// Residual below 1e-10 x model size for every point; the parameters themselves within
// 1e-7 for all points whose Jacobian is not near singular (condition number < 1e6;
// collapsed edges make u ill-defined there, which is what section 8 warns about).
TEST_P(InversionRoundTrip, NewtonReturnsToTheParameters) {
  const Model m = preprocess(GetParam().load());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0.02, 0.98);
  const size_t step = std::max<size_t>(1, m.cells.count() / 300);
  int checked = 0, converged = 0;
  for (size_t c = 0; c < m.cells.count(); c += step) {
    const CellView<double> v = m.cells.view(c);
    for (int k = 0; k < 4; ++k) {
      const glm::dvec3 u(U(rng), U(rng), U(rng));
      const CellPoint<double> p = evaluateCell(v, u);
      RayCounters n;
      const InvertResult<double> r = invertPoint(v, p.x, glm::dvec3(0.5), 1e-12 * m.size, 50, n);
      ++checked;
      if (r.status != InvertStatus::Converged) continue;
      ++converged;
      EXPECT_LE(r.residual, 1e-10 * m.size);
      const glm::dmat3 J = p.J;
      const double cond = glm::length(J[0]) * glm::length(J[1]) * glm::length(J[2]) /
                          std::max(std::abs(glm::determinant(J)), 1e-300);
      if (cond < 1e6) {
        EXPECT_LT(glm::length(r.u - u), 1e-7) << "cell " << c;
      }
    }
  }
  // From the centre of a cell Newton converges for (nearly) every point of it.
  EXPECT_GE(converged, checked * 98 / 100) << converged << " of " << checked;
}

INSTANTIATE_TEST_SUITE_P(Models, InversionRoundTrip, ::testing::ValuesIn(test::allModels()),
                         test::ModelTestName());

// evaluateFace contracts only the face's control points; the fixed parameter's
// Bernstein values are exact unit vectors, so it must agree with the trivariate
// evaluation bit for bit (the face Newton relies on it: hits do not change).
TEST_P(InversionRoundTrip, FaceEvaluationEqualsCellEvaluationOnTheFace) {
  const Model m = preprocess(GetParam().load());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-0.2, 1.2);
  const size_t step = std::max<size_t>(1, m.cells.count() / 200);
  for (size_t c = 0; c < m.cells.count(); c += step) {
    const CellView<double> v = m.cells.view(c);
    for (int f = 0; f < kFacesPerCell; ++f) {
      const glm::dvec2 st(U(rng), U(rng));
      const CellPoint<double> p = evaluateCell(v, faceToCell(f, st));
      const FacePoint<double> q = evaluateFace(v, f, st);
      ASSERT_EQ(p.x, q.x) << "cell " << c << " face " << f;
      ASSERT_EQ(p.J[faceAxisS(f)], q.Cs) << "cell " << c << " face " << f;
      ASSERT_EQ(p.J[faceAxisT(f)], q.Ct) << "cell " << c << " face " << f;
      ASSERT_EQ(p.w, q.w);
    }
  }
}

// A block's faces are planes with affine parameters: the ray's hit has a closed form.
TEST(FaceHits, PlanarFacesMatchTheAnalyticIntersection) {
  NurbsModel nm = generateModel("block", {{"cells_x", 1},
                                          {"cells_y", 1},
                                          {"cells_z", 1},
                                          {"size_x", 3.0},
                                          {"size_y", 2.0},
                                          {"size_z", 1.0}});
  validateModel(nm);
  const Model m = preprocess(std::move(nm));
  const CellView<double> v = m.cells.view(0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0.05, 0.95);
  KernelOptions<double> opt;
  int hits = 0;
  for (FaceMethod method : {FaceMethod::RootIso, FaceMethod::Heuristic}) {
    opt.faces = method;
    for (int k = 0; k < 200; ++k) {
      // A target point on face w = 1 (z = 1) and a ray towards it from above.
      const glm::dvec2 st(U(rng), U(rng));
      const glm::dvec3 target(3.0 * st.x, 2.0 * st.y, 1.0);
      const glm::dvec3 eye = target + glm::dvec3(U(rng) - 0.5, U(rng) - 0.5, 1.0) * 4.0;
      const glm::dvec3 dir = glm::normalize(target - eye);
      const Ray<double> ray = makeRay(eye, dir, 1e-3, 1e-6);
      const double t = glm::length(target - eye);
      RayCounters n;
      NoTrace trace;
      FaceHits<double> h;
      // Hull interval: the face is planar, so entry and exit are the same point.
      findFaceHits(v, 5, ray, t - 1e-9, t + 1e-9, st + 0.01, st - 0.01, opt, n, trace, 0, h);
      ASSERT_EQ(h.count, 1);
      EXPECT_NEAR(h.hit[0].t, t, 1e-10);
      EXPECT_NEAR(h.hit[0].st.x, st.x, 1e-10);
      EXPECT_NEAR(h.hit[0].st.y, st.y, 1e-10);
      ++hits;
    }
  }
  EXPECT_EQ(hits, 400);
}

// Isosurface search: adaptive sampling (eq. 7-13) and fine equidistant sampling find
// the same crossings of a smooth attribute, and adaptive needs fewer evaluations.
TEST(IsoSearch, AdaptiveAndEquidistantFindTheSameRoots) {
  NurbsModel nm = generateModel("ring", nlohmann::json::object());
  validateModel(nm);
  addCoordinateAttributes(nm);
  const Model m = preprocess(std::move(nm));
  const int a = m.nurbs.attributeIndex("u");
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  KernelOptions<double> adaptive, fine;
  for (KernelOptions<double>* o : {&adaptive, &fine}) {
    o->isoCount = 3;
    o->iso[0].value = 0.3;
    o->iso[1].value = 0.5;
    o->iso[2].value = 0.8;
  }
  fine.sampling = SamplingMethod::Equidistant;
  fine.stepPx = 1.0;  // one footprint: 1e-3 t here, about 1/600 of a cell
  uint64_t evalsAdaptive = 0, evalsFine = 0;
  int roots = 0;
  for (int k = 0; k < 300; ++k) {
    // Rays through random cells along random directions; the segment is where the
    // ray is inside the cell's parameter cube (found by sampling in the test).
    const uint32_t c = static_cast<uint32_t>(U(rng) * m.cells.count()) % m.cells.count();
    const CellView<double> v = m.cells.view(c, a);
    const glm::dvec3 u0(U(rng), U(rng), U(rng));
    const glm::dvec3 x0 = evaluateCell(v, u0).x;
    const glm::dvec3 dir = glm::normalize(glm::dvec3(U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5));
    const Ray<double> ray = makeRay(x0 - 0.5 * dir, dir, 1e-3, 1e-6);
    std::vector<double> ta, tf;
    RayCounters na, nf;
    NoTrace trace;
    RayCounters scratch;
    const InvertResult<double> start = invertPoint(v, rayPoint(ray, 0.5), u0, 1e-12, 50, scratch);
    ASSERT_EQ(start.status, InvertStatus::Converged);
    auto collect = [](std::vector<double>& out) {
      return [&out](double t, int, const IsoSample<double>&) {
        out.push_back(t);
        return true;
      };
    };
    // Search from the sample point to where the ray leaves the cell (the kernel stops
    // there by itself).
    searchIsosurface(v, ray, 0.5, 1.0, start.u, m.cells.size[c], adaptive, na, trace, 0,
                     collect(ta));
    searchIsosurface(v, ray, 0.5, 1.0, start.u, m.cells.size[c], fine, nf, trace, 0, collect(tf));
    ASSERT_EQ(ta.size(), tf.size()) << "ray " << k;
    // Both place a root to the Newton tolerance of 1e-3 footprints (the bisection goes
    // further): agreement within 1e-2 footprints.
    for (size_t i = 0; i < ta.size(); ++i)
      EXPECT_NEAR(ta[i], tf[i], 1e-2 * 1e-3 * ta[i]) << "ray " << k;
    roots += static_cast<int>(ta.size());
    evalsAdaptive += na.pointEvaluations;
    evalsFine += nf.pointEvaluations;
  }
  EXPECT_GT(roots, 50);
  EXPECT_LT(evalsAdaptive, evalsFine);
}

}  // namespace
}  // namespace igacast
