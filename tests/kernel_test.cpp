// Per-function tests of the cell kernel: inversion round trip, face hits on planar
// and cylindrical faces against the analytic answer, adaptive vs equidistant isosurface sampling.
#include <cmath>
#include <random>
#include <vector>

#include "generators/builder.h"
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
  // Both CPU kernels (--kernel scalar, simd).
  for (size_t c = 0; c < 2 * m.cells.count(); c += step) {
    CellView<double> v = m.cells.view(c % m.cells.count());
    v.simd = c >= m.cells.count();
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
        EXPECT_LT(glm::length(r.u - u), 1e-7)
            << "cell " << c % m.cells.count() << " simd " << v.simd;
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
  // Both CPU kernels: the vectorised twin's fused multiply-adds by exact 0 and 1 are
  // exact too, and it contracts in the same order.
  for (size_t c = 0; c < 2 * m.cells.count(); c += step) {
    CellView<double> v = m.cells.view(c % m.cells.count());
    v.simd = c >= m.cells.count();
    for (int f = 0; f < kFacesPerCell; ++f) {
      const glm::dvec2 st(U(rng), U(rng));
      const CellPoint<double> p = evaluateCell(v, faceToCell(f, st));
      const FacePoint<double> q = evaluateFace(v, f, st);
      ASSERT_EQ(p.x, q.x) << "cell " << c % m.cells.count() << " face " << f << " simd " << v.simd;
      ASSERT_EQ(p.J[faceAxisS(f)], q.Cs)
          << "cell " << c % m.cells.count() << " face " << f << " simd " << v.simd;
      ASSERT_EQ(p.J[faceAxisT(f)], q.Ct)
          << "cell " << c % m.cells.count() << " face " << f << " simd " << v.simd;
      ASSERT_EQ(p.w, q.w);
    }
  }
}

// One face-hit query with fresh counters.
struct FaceQuery {
  FaceHits<double> hits;
  RayCounters n;
};
FaceQuery queryFace(const CellView<double>& v, int f, const Ray<double>& ray, double tIn,
                    double tOut, glm::dvec2 stIn, glm::dvec2 stOut,
                    const KernelOptions<double>& opt) {
  FaceQuery q;
  NoTrace trace;
  findFaceHits(v, f, ray, tIn, tOut, stIn, stOut, opt, std::numeric_limits<double>::infinity(),
               false, q.n, trace, 0, q.hits);
  return q;
}

// The rays of these tests: pixel footprint 1e-3 t, near plane 1e-6.
constexpr double kPixelPerT = 1e-3;

// The ray's interval in face f's control-point box (the box findFaceHits clips every
// interval to). Its length must be well above a footprint, or findFaceHits takes the
// flat-hull shortcut (one Newton from the mean guess, no root isolation).
void faceBoxInterval(const CellView<double>& v, int f, const Ray<double>& ray, double& t0,
                     double& t1) {
  rayFaceBounds(v, f, ray, 0.0, t0, t1);
  t0 = std::max(t0, ray.tNear);
  ASSERT_GT(t1 - t0, 10.0 * footprint(ray, t0)) << "face " << f;
}

// Tolerances of the face tests. Newton converges at 1e-3 footprints (1e-6 t here) and
// then polishes the root towards the double resolution, 16 eps |t| (about 4e-15 t), for
// up to kFacePolishSteps steps. Measured: depth errors below 1e-15 t (planar) and 5e-14 t
// (cylindrical), parameter errors below 1e-13. 1e-9 t in depth is three orders below
// the Newton tolerance (a hit that stopped anywhere inside the tolerance could fail it:
// the polish is checked too) and four orders above the measured errors (rounding in the
// analytic formulas cannot trip it). Face parameters: the faces' tangents have lengths between 1
// and 4, so the same world error gives at most about 1e-9 in (s, t).
constexpr double kDepthTol = 1e-9;
constexpr double kParamTol = 1e-9;

// Affine cells (a parallelepiped with sheared, tilted edges, degree 2, control points at
// the Greville points of the map): all six faces are planar with affine parameters, so
// a ray's hit with face f is the solution of one 3x3 linear system. The rays come from
// outside towards random points of every face at random obliquities; the candidate
// interval is the whole box crossing (a real length: the faces are tilted, their parallelepipeds
// are not flat), and the front end's guesses are unrelated to the answer, so root
// isolation must sample its way to the hit and the heuristic's Newton must walk to it.
TEST(FaceHits, PlanarFacesMatchTheAnalyticIntersection) {
  const glm::dvec3 c(0.3, -0.2, 0.1);
  const glm::dmat3 A(glm::dvec3(3.0, 0.4, 0.6), glm::dvec3(0.5, 2.0, -0.3),
                     glm::dvec3(0.7, 0.4, 1.2));  // columns: the images of u, v, w
  NurbsModel nm;
  nm.name = "parallelepiped";
  nm.source = "kernel_test";
  nm.patches.push_back(gen::patchFromMap({2, 2, 2}, {1, 1, 1}, [&](double u, double v, double w) {
    return c + A * glm::dvec3(u, v, w);
  }));
  validateModel(nm);
  const Model m = preprocess(std::move(nm));
  ASSERT_EQ(m.cells.count(), 1u);
  CellView<double> v = m.cells.view(0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0.05, 0.95);
  KernelOptions<double> opt;
  int hits = 0;
  // Both face methods, with both CPU kernels.
  for (int variant = 0; variant < 4; ++variant) {
    const FaceMethod method = variant % 2 ? FaceMethod::Heuristic : FaceMethod::RootIso;
    v.simd = variant >= 2;
    opt.faces = method;
    for (int k = 0; k < 240; ++k) {
      const int f = k % kFacesPerCell;
      const int d = faceDirection(f), a = faceAxisS(f), b = faceAxisT(f);
      const glm::dvec2 st(U(rng), U(rng));
      const glm::dvec3 target = c + A * faceToCell(f, st);
      // Outward normal of the face, and a ray from outside at up to about 60 degrees
      // from it.
      glm::dvec3 normal = glm::normalize(glm::cross(A[a], A[b]));
      if (glm::dot(normal, A[d]) * (faceSide(f) == 1 ? 1.0 : -1.0) < 0) normal = -normal;
      const glm::dvec3 side =
          glm::normalize(A[a] * (U(rng) - 0.5) + A[b] * (U(rng) - 0.5)) * (1.6 * U(rng));
      const glm::dvec3 eye = target + (normal + side) * 5.0;
      const Ray<double> ray = makeRay(eye, glm::normalize(target - eye), kPixelPerT, 1e-6);
      // Analytic hit: eye + t dir = c + A(face point) with (t, s, t') unknown.
      const glm::dvec3 base = c + A[d] * double(faceSide(f));
      const glm::dvec3 x = glm::inverse(glm::dmat3(ray.d, -A[a], -A[b])) * (base - ray.o);
      // The solve gives back the target's parameters (to rounding, about 1e-15): the
      // system is the one the target came from.
      ASSERT_NEAR(x.y, st.x, 1e-12);
      ASSERT_NEAR(x.z, st.y, 1e-12);
      const double t = x.x;
      double t0 = 0, t1 = 0;
      ASSERT_NO_FATAL_FAILURE(faceBoxInterval(v, f, ray, t0, t1));
      ASSERT_TRUE(t >= t0 && t <= t1);
      // Guesses far from the answer: the opposite corner region of the face.
      const glm::dvec2 gIn = glm::dvec2(1.0) - st, gOut = glm::dvec2(1.0 - st.x, st.y * 0.2);
      const FaceQuery q = queryFace(v, f, ray, t0, t1, gIn, gOut, opt);
      SCOPED_TRACE(::testing::Message()
                   << "method " << int(method) << " ray " << k << " face " << f);
      ASSERT_EQ(q.hits.count, 1);
      EXPECT_NEAR(q.hits.hit[0].t, t, kDepthTol * t);
      EXPECT_NEAR(q.hits.hit[0].st.x, st.x, kParamTol);
      EXPECT_NEAR(q.hits.hit[0].st.y, st.y, kParamTol);
      EXPECT_EQ(q.n.faceRoots, 1u);
      if (method == FaceMethod::RootIso) {
        // Root isolation ran: samples along the interval (at least its entry and one
        // more), each an inversion; from the entry guess (the wrong corner) inversion
        // needs Newton steps.
        EXPECT_GE(q.n.samples, 2u);
        EXPECT_GT(q.n.newtonIterations, 0u);
      } else {
        // The heuristic does not sample: two Newton starts, each at least one step
        // away from its guess.
        EXPECT_EQ(q.n.samples, 0u);
        EXPECT_GE(q.n.newtonIterations, 2u);
      }
      ++hits;
    }
  }
  EXPECT_EQ(hits, 960);  // 240 rays, 2 methods, 2 kernels
}

// The outer (r = 2) and inner (r = 1) faces of a one-cell quarter ring are exact
// quarter cylinders (rational quadratic arcs in theta, linear in z): ray-cylinder
// intersection is a quadratic in t. The face parameters are s = the arc parameter,
// t = z / h; for the standard arc of weights (1, cos(pi/4), 1) the arc parameter of the
// point at angle theta is s = (1 + tan((theta - pi/4) / 2) / tan(pi/8)) / 2
// (stereographic: tan of the half angle from the arc's middle is linear in s).
// Chords of a cylinder meet its face twice: root isolation must find both in one
// interval; rays aimed inwards meet it once (the cylinder's second root is outside the
// quarter and outside the face's box).
void checkCylindricalFaces(FaceMethod method) {
  const double h = 2.0;
  NurbsModel nm = generateModel("ring", {{"spans_r", 1},
                                         {"spans_theta", 1},
                                         {"spans_z", 1},
                                         {"r_inner", 1.0},
                                         {"r_outer", 2.0},
                                         {"height", h}});
  validateModel(nm);
  const Model m = preprocess(std::move(nm));
  ASSERT_EQ(m.cells.count(), 1u);
  const CellView<double> v = m.cells.view(0);
  auto arcParameter = [](double theta) {
    return 0.5 * (1.0 + std::tan(0.5 * (theta - M_PI / 4)) / std::tan(M_PI / 8));
  };
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  KernelOptions<double> opt;
  opt.faces = method;
  int chords = 0, single = 0;
  for (int k = 0; k < 200; ++k) {
    const int f = k % 2;  // face 0: u = 0 (r = 1), face 1: u = 1 (r = 2)
    const double r = f == 0 ? 1.0 : 2.0;
    const bool chord = k % 4 < 2;
    // First point on the face, away from its edges.
    const double th1 = 0.1 + U(rng) * (M_PI / 2 - 0.2), z1 = 0.1 + 1.8 * U(rng);
    const glm::dvec3 p1(r * std::cos(th1), r * std::sin(th1), z1);
    glm::dvec3 dir;
    if (chord) {
      // A second point at least 0.4 rad away: two well-separated roots.
      double th2 = 0.1 + U(rng) * (M_PI / 2 - 0.2);
      while (std::abs(th2 - th1) < 0.4) th2 = 0.1 + U(rng) * (M_PI / 2 - 0.2);
      const glm::dvec3 p2(r * std::cos(th2), r * std::sin(th2), 0.1 + 1.8 * U(rng));
      dir = glm::normalize(p2 - p1);
    } else {
      // Inwards, within about 30 degrees of the radial direction (outer face), or
      // outwards (inner face, met from the hole).
      const glm::dvec3 radial(std::cos(th1), std::sin(th1), 0.0);
      const glm::dvec3 tangent(-std::sin(th1), std::cos(th1), 0.0);
      dir = glm::normalize((f == 1 ? -radial : radial) + 0.5 * (U(rng) - 0.5) * tangent +
                           glm::dvec3(0, 0, 0.5 * (U(rng) - 0.5)));
    }
    const glm::dvec3 eye = p1 - 4.0 * dir;
    const Ray<double> ray = makeRay(eye, dir, kPixelPerT, 1e-6);
    // |o_xy + t d_xy|^2 = r^2.
    const double qa = ray.d.x * ray.d.x + ray.d.y * ray.d.y;
    const double qb = 2.0 * (ray.o.x * ray.d.x + ray.o.y * ray.d.y);
    const double qc = ray.o.x * ray.o.x + ray.o.y * ray.o.y - r * r;
    const double disc = qb * qb - 4.0 * qa * qc;
    ASSERT_GT(disc, 0.0);
    const double sq = std::sqrt(disc);
    // The numerically stable pair of roots.
    const double q0 = -0.5 * (qb + std::copysign(sq, qb));
    double roots[2] = {q0 / qa, qc / q0};
    if (roots[0] > roots[1]) std::swap(roots[0], roots[1]);
    // The expected hits: roots inside the quarter (both coordinates >= 0) and the
    // height range.
    std::vector<double> expect;
    for (double t : roots) {
      const glm::dvec3 x = rayPoint(ray, t);
      if (x.x >= 0 && x.y >= 0 && x.z >= 0 && x.z <= h) expect.push_back(t);
    }
    ASSERT_EQ(expect.size(), chord ? 2u : 1u) << "ray " << k;
    double t0 = 0, t1 = 0;
    ASSERT_NO_FATAL_FAILURE(faceBoxInterval(v, f, ray, t0, t1));
    auto faceParams = [&](double t) {
      const glm::dvec3 x = rayPoint(ray, t);
      return glm::dvec2(arcParameter(std::atan2(x.y, x.x)), x.z / h);
    };
    // Guesses: for root isolation the front end's (unrelated: the face's centre and a
    // corner); for the heuristic 0.1 in each parameter off the roots it should reach
    // (a start from the hull's entry and one from its exit).
    glm::dvec2 gIn(0.5), gOut(0.0, 1.0);
    if (method == FaceMethod::Heuristic) {
      auto off = [&] { return glm::dvec2(U(rng) < 0.5 ? -0.1 : 0.1, U(rng) < 0.5 ? -0.1 : 0.1); };
      gIn = faceParams(expect.front()) + off();
      gOut = faceParams(expect.back()) + off();
    }
    const FaceQuery q = queryFace(v, f, ray, t0, t1, gIn, gOut, opt);
    SCOPED_TRACE(::testing::Message()
                 << "ray " << k << " face " << f << (chord ? " chord" : " single"));
    ASSERT_EQ(q.hits.count, static_cast<int>(expect.size()));
    // Hits in order of depth.
    FaceHit<double> got[2] = {q.hits.hit[0], q.hits.hit[q.hits.count - 1]};
    if (got[0].t > got[1].t) std::swap(got[0], got[1]);
    for (size_t i = 0; i < expect.size(); ++i) {
      const glm::dvec2 st = faceParams(expect[i]);
      EXPECT_NEAR(got[i].t, expect[i], kDepthTol * expect[i]);
      EXPECT_NEAR(got[i].st.x, st.x, kParamTol);
      EXPECT_NEAR(got[i].st.y, st.y, kParamTol);
    }
    if (method == FaceMethod::RootIso) {
      // A sign change per root needs a sample on each side of it.
      EXPECT_GE(q.n.samples, expect.size() + 1);
      EXPECT_GT(q.n.newtonIterations, 0u);
    } else {
      EXPECT_EQ(q.n.samples, 0u);
      EXPECT_GE(q.n.newtonIterations, 2u);
    }
    (chord ? chords : single) += 1;
  }
  EXPECT_EQ(chords, 100);
  EXPECT_EQ(single, 100);
}

TEST(FaceHits, CylindricalFacesMatchTheAnalyticIntersectionHeuristic) {
  checkCylindricalFaces(FaceMethod::Heuristic);
}

// Root isolation on the same 200 rays. Ray 61 (outer face, chord) lost its second root
// until refineBracket counted a root already found as outside its bracket: the sample
// just past the first root lay within the bracket's pad of it (1e-3 of the next
// bracket's length), and Newton from the next bracket's interpolated guess fell back
// onto the first root. (Rays 74, 94 and 174, inner face met from the hole, near the
// cell's singular axis, which failed with it, have passed since the singular
// parametrizations' changes to the inversion and the extrapolation: invert.h.)
TEST(FaceHits, CylindricalFacesMatchTheAnalyticIntersectionRootIso) {
  checkCylindricalFaces(FaceMethod::RootIso);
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
  // The first 300 rays with the scalar kernel, the next 300 with simd.
  for (int k = 0; k < 600; ++k) {
    // Rays through random cells along random directions; the segment is where the
    // ray is inside the cell's parameter cube (found by sampling in the test).
    const uint32_t c = static_cast<uint32_t>(U(rng) * m.cells.count()) % m.cells.count();
    CellView<double> v = m.cells.view(c, a);
    v.simd = k >= 300;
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
    // Search from the sample point to where the ray leaves the cell (the kernel stops
    // there by itself), taking every batch of crossings.
    const auto search = [&](const KernelOptions<double>& o, RayCounters& n,
                            std::vector<double>& out) {
      IsoSearch<double> s =
          isoSearchBegin(v, ray, 0.5, 1.0, start.u, m.cells.size[c], o, n, trace, 0);
      IsoHits<double> hits;
      while (isoSearchNext(s, ray, o, n, trace, hits))
        for (int h = 0; h < hits.count; ++h) out.push_back(hits.hit[h].t);
    };
    search(adaptive, na, ta);
    search(fine, nf, tf);
    ASSERT_EQ(ta.size(), tf.size()) << "ray " << k;
    // Both place a root to the Newton tolerance of 1e-3 footprints (the bisection goes
    // further): agreement within 1e-2 footprints.
    for (size_t i = 0; i < ta.size(); ++i)
      EXPECT_NEAR(ta[i], tf[i], 1e-2 * 1e-3 * ta[i]) << "ray " << k;
    roots += static_cast<int>(ta.size());
    evalsAdaptive += na.pointEvaluations;
    evalsFine += nf.pointEvaluations;
  }
  EXPECT_GT(roots, 100);
  EXPECT_LT(evalsAdaptive, evalsFine);
}

// The bracketing of one crossing (kernel/iso.h bisectIsoCrossing, Illinois' false
// position) on the attributes of the tricubic (f), turbine (displacement), bridge
// (strain) and ring (u) models: two samples 0.05 to 0.5 cell sizes apart on a ray
// through a random point of a random cell, the isovalue at a random fraction between
// their values. The crossing found must be a root: |Psi(t) - rho| at most 1e-9 of
// |Psi(b) - Psi(a)| (the polish ends at the scalar's resolution, about 1e-13 here),
// inside the bracket to a footprint at its start (the polish may step beyond the final
// bracket by up to a footprint there; none did further); and the bracketing must take
// at most half the steps that bisection takes to the same bracket of bisectPx
// footprints in all, and fewer in every single crossing (counted by halving the width;
// measured: 5.6 to 7.0 steps a crossing against 21.7 to 21.8, at most 11, and at
// least 10 fewer than bisection in each; these brackets are wider than the renders'
// adaptive samples leave). Illinois has no fall-back to bisection: a crossing that
// needed one would fail here.
TEST(IsoSearch, BracketingFindsTheRootInFewSteps) {
  for (const auto& [name, attribute] : std::vector<std::pair<std::string, std::string>>{
           {"tricubic", "f"}, {"turbine", "displacement"}, {"bridge", "strain"}, {"ring", "u"}}) {
    const Model m = preprocess(generateModel(name, nlohmann::json::object()));
    const int attr = m.nurbs.attributeIndex(attribute);
    ASSERT_GE(attr, 0) << name;
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    KernelOptions<double> opt;
    opt.isoCount = 1;
    NoTrace trace;
    RayCounters n;
    int crossings = 0;
    uint64_t halvings = 0;                      // what bisection would take
    int worst = 0, worstOverBisection = -1000;  // per crossing: steps, and steps - halvings
    for (int k = 0; k < 400; ++k) {
      const uint32_t c = static_cast<uint32_t>(U(rng) * m.cells.count()) % m.cells.count();
      const CellView<double> v = m.cells.view(c, attr);
      const double size = m.cells.size[c];
      const glm::dvec3 u0(U(rng), U(rng), U(rng));
      const glm::dvec3 x0 = evaluateCell(v, u0).x;
      const glm::dvec3 dir = glm::normalize(glm::dvec3(U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5));
      const Ray<double> ray = makeRay(x0 - size * dir, dir, 1e-3, 1e-6);
      const double len = size * (0.05 + 0.45 * U(rng));
      RayCounters scratch;
      const IsoSample<double> a = isoSample(v, ray, size, u0, opt, scratch, trace, 0);
      if (!a.ok) continue;
      const IsoSample<double> b =
          isoSample(v, ray, size + len, detail::extrapolateParameters(a.u, a.du, len), opt, scratch,
                    trace, 0);
      if (!b.ok || a.s.a == b.s.a) continue;
      const double rho = a.s.a + (0.05 + 0.9 * U(rng)) * (b.s.a - a.s.a);
      opt.iso[0].value = rho;
      const uint64_t before = n.bisectionSteps;
      const IsoSample<double> r = detail::bisectIsoCrossing(v, ray, a, b, 0, opt, n, trace, 0);
      ++crossings;
      int halved = 0;
      for (double w = b.t - a.t; w > opt.bisectPx * footprint(ray, a.t); w *= 0.5) ++halved;
      halvings += halved;
      const int steps = static_cast<int>(n.bisectionSteps - before);
      worst = std::max(worst, steps);
      worstOverBisection = std::max(worstOverBisection, steps - halved);
      EXPECT_TRUE(r.ok) << name << " case " << k;
      EXPECT_LE(std::abs(r.s.a - rho), 1e-9 * std::abs(b.s.a - a.s.a)) << name << " case " << k;
      const double fp = footprint(ray, a.t);
      EXPECT_GE(r.t, a.t - fp) << name << " case " << k;
      EXPECT_LE(r.t, b.t + fp) << name << " case " << k;
    }
    const double perCrossing = double(n.bisectionSteps) / std::max(crossings, 1);
    std::printf(
        "  %s: %d crossings, %.2f bracketing steps each (bisection: %.2f), at most %d (%+d "
        "against bisection), %.2f point evaluations each\n",
        name.c_str(), crossings, perCrossing, double(halvings) / std::max(crossings, 1), worst,
        worstOverBisection, double(n.pointEvaluations) / std::max(crossings, 1));
    EXPECT_GT(crossings, 200) << name;
    EXPECT_LE(2 * n.bisectionSteps, halvings) << name;
    EXPECT_LT(worstOverBisection, 0) << name;
  }
}

// Singular parametrizations (issue 11 item 1): disc_pipe maps the square onto a disc
// with its corners on the circle, so det J = 0 on the cells' corner lines there. Near
// such a corner the polynomial map folds over itself: a point of the cell has a second
// preimage beyond the corner, on the folded sheet (det J of the other sign), and Newton
// from a guess there (as an extrapolated guess can be) converges to it. The inversion
// must see the sign and start again from its end reflected into the cell, which lands
// on the cell's own preimage.
TEST(Invert, FoldedSheetStartsAgainFromTheReflectedEnd) {
  const Model m = preprocess(generateModel("disc_pipe", nlohmann::json::object()));
  size_t c = 0;
  while (c < m.cells.count() && m.cells.span[c] != std::array<int, 3>{1, 1, 0}) ++c;
  ASSERT_LT(c, m.cells.count());
  const CellView<double> v = m.cells.view(c);
  const glm::dvec3 corner(1, 1, 0.5);  // on the circle: the patch's corner (1, 1)
  const double centre = glm::determinant(evaluateCell(v, glm::dvec3(0.5)).J);
  ASSERT_EQ(v.orientation, centre < 0 ? -1 : 1);
  ASSERT_LT(std::abs(glm::determinant(evaluateCell(v, corner).J)), 1e-9 * std::abs(centre));
  CellView<double> plain = v;
  plain.orientation = 0;  // no fold check
  const double eps = 1e-12 * m.size;
  int foldedPlain = 0;
  for (double a : {0.02, 0.05, 0.1}) {
    const glm::dvec3 inside = corner - glm::dvec3(a, a, 0);
    const glm::dvec3 p = evaluateCell(v, inside).x;
    for (double gu : {0.02, 0.05, 0.1, 0.2, 0.3})
      for (double gv : {0.0, 0.02, 0.05, 0.1, 0.2, 0.3}) {
        const glm::dvec3 guess = corner + glm::dvec3(gu, gv, 0);  // beyond the corner
        RayCounters n0, n1;
        const InvertResult<double> r0 = invertPoint(plain, p, guess, eps, 50, n0);
        if (r0.status != InvertStatus::Converged ||
            glm::determinant(r0.point.J) * v.orientation >= 0)
          continue;
        ++foldedPlain;  // plain Newton: a preimage on the folded sheet, outside the cell
        EXPECT_FALSE(insideUnitCube(r0.u, 1e-6));
        const InvertResult<double> r = invertPoint(v, p, guess, eps, 50, n1);
        SCOPED_TRACE(::testing::Message() << "a " << a << " guess " << guess.x << " " << guess.y);
        EXPECT_EQ(r.status, InvertStatus::Converged);
        EXPECT_TRUE(insideUnitCube(r.u, 1e-9));
        EXPECT_LE(glm::length(evaluateCell(v, r.u).x - p), eps);
        EXPECT_LT(glm::length(r.u - inside), 1e-6);
        EXPECT_GT(n1.pointEvaluations, n0.pointEvaluations);  // the second start's
      }
  }
  EXPECT_GE(foldedPlain, 40);  // of 90: the case arises
  // At the singular corner itself det J is zero but for rounding: no sign, no fold.
  RayCounters n;
  const InvertResult<double> atCorner =
      invertPoint(v, evaluateCell(v, corner).x, corner, eps, 50, n);
  EXPECT_EQ(atCorner.status, InvertStatus::Converged);
  EXPECT_EQ(atCorner.u, corner);
  // Both starts ending on the other sheet: Folded. (Here the cell is told the other
  // orientation, so that every preimage is "folded"; in the disc the second start
  // finds a preimage of the right sign for every point tried.)
  CellView<double> flipped = v;
  flipped.orientation = -v.orientation;
  const glm::dvec3 q = evaluateCell(v, glm::dvec3(0.3, 0.6, 0.5)).x;
  RayCounters nf, np;
  const InvertResult<double> f = invertPoint(flipped, q, glm::dvec3(0.35, 0.5, 0.4), eps, 50, nf);
  const InvertResult<double> once = invertPoint(plain, q, glm::dvec3(0.35, 0.5, 0.4), eps, 50, np);
  ASSERT_EQ(once.status, InvertStatus::Converged);
  EXPECT_EQ(f.status, InvertStatus::Folded);
  // The first start ended inside the cube, so the second starts where it ended: one
  // evaluation more, no iteration.
  EXPECT_EQ(f.u, once.u);
  EXPECT_LE(f.residual, eps);
  EXPECT_EQ(f.iterations, once.iterations);
  EXPECT_EQ(nf.pointEvaluations, np.pointEvaluations + 1);
}

// The extrapolated guess moves at most half the parameter cube (max norm), in the
// extrapolation's direction; a shorter move is the plain u + du dt.
TEST(Invert, ExtrapolatedGuessesMoveAtMostHalfTheCube) {
  const glm::dvec3 u(0.5, 0.25, 0.75), du(2.0, -1.0, 0.5);
  EXPECT_EQ(detail::extrapolateParameters(u, du, 0.1), u + du * 0.1);
  EXPECT_EQ(detail::extrapolateParameters(u, du, 2.0), u + glm::dvec3(0.5, -0.25, 0.125));
  EXPECT_EQ(detail::extrapolateParameters(u, -du * 1e6, 1.0), u - glm::dvec3(0.5, -0.25, 0.125));
  EXPECT_EQ(detail::reflectIntoUnit(1.25), 0.75);
  EXPECT_EQ(detail::reflectIntoUnit(-0.25), 0.25);
  EXPECT_EQ(detail::reflectIntoUnit(0.5), 0.5);
  EXPECT_EQ(detail::reflectIntoUnit(3.5), 1.0);
}

}  // namespace
}  // namespace igacast
