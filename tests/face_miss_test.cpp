// The miss test of kernel/face_miss.h: the halving gives the quarters' nets; no ray that
// meets a face, or passes within the margin of it, is called a miss; rays that pass a
// face at a distance are shown to miss it. Over every model of the suite.
#include <cmath>
#include <random>

#include "generators/generators.h"
#include "kernel/bernstein.h"
#include "kernel/evaluate.h"
#include "kernel/face_hits.h"
#include "kernel/face_miss.h"
#include "model/model.h"
#include "test_util.h"

namespace igacast {
namespace {

// The tensor-product Bernstein polynomial of net c ((ns+1) x (nt+1), index a + b (ns+1))
// at (s, t).
double bernstein2(const double* c, int ns, int nt, double s, double t) {
  double bs[kMaxOrder], bt[kMaxOrder];
  bernsteinValues(ns, s, bs);
  bernsteinValues(nt, t, bt);
  double sum = 0;
  for (int b = 0; b <= nt; ++b)
    for (int a = 0; a <= ns; ++a) sum += bs[a] * bt[b] * c[a + b * (ns + 1)];
  return sum;
}

// Quarter k of a net is the polynomial on that quarter of the square, reparametrized:
// q(s, t) = p((s + k&1) / 2, (t + k>>1) / 2). Tolerance 1e-14: the coefficients are
// O(1), each halving level adds half an ulp per step, the evaluations a few ulp.
TEST(FaceMiss, HalvingGivesTheNetsOfTheQuarters) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> sym(-1, 1), unit(0, 1);
  for (int ns = 0; ns <= kMaxDegree; ++ns)
    for (int nt : {0, 1, 2, 3, kMaxDegree}) {
      double net[kMaxOrder * kMaxOrder];
      for (int i = 0; i < (ns + 1) * (nt + 1); ++i) net[i] = sym(rng);
      for (int child = 0; child < 4; ++child) {
        double q[kMaxOrder * kMaxOrder];
        std::copy(net, net + (ns + 1) * (nt + 1), q);
        quarterNet(q, ns, nt, child);
        for (int k = 0; k < 20; ++k) {
          const double s = unit(rng), t = unit(rng);
          const double want =
              bernstein2(net, ns, nt, 0.5 * (s + (child & 1)), 0.5 * (t + (child >> 1)));
          EXPECT_NEAR(bernstein2(q, ns, nt, s, t), want, 1e-14)
              << "degrees " << ns << " x " << nt << " quarter " << child;
        }
      }
    }
}

// The kernel's nets interleave (c1, c2, w, 0) per control point (FaceMissNet): the
// quarter of the interleaved net is, lane for lane and bit for bit, the quarter of
// each lane's net on its own (the GLSL twin's three arrays).
TEST(FaceMiss, InterleavedLanesHalveAsSeparateNets) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> sym(-1, 1);
  constexpr int L = kFaceMissLanes;
  for (int ns = 0; ns <= kMaxDegree; ++ns)
    for (int nt = 0; nt <= kMaxDegree; ++nt)
      for (int child = 0; child < 4; ++child) {
        const int count = (ns + 1) * (nt + 1);
        double lanes[kMaxOrder * kMaxOrder * L], single[L][kMaxOrder * kMaxOrder];
        for (int i = 0; i < count; ++i)
          for (int j = 0; j < L; ++j) single[j][i] = lanes[L * i + j] = sym(rng);
        quarterNet<L>(lanes, ns, nt, child);
        for (int j = 0; j < L; ++j) {
          quarterNet(single[j], ns, nt, child);
          for (int i = 0; i < count; ++i)
            ASSERT_EQ(lanes[L * i + j], single[j][i])
                << "degrees " << ns << " x " << nt << " quarter " << child << " lane " << j;
        }
      }
}

// quarterNets gives the four quarters at once: each, lane for lane and bit for bit,
// what quarterNet gives of it alone (one de Casteljau triangle holds both halves).
TEST(FaceMiss, QuarteringAllFourIsQuarteringEach) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> sym(-1, 1);
  constexpr int L = kFaceMissLanes;
  for (int ns = 0; ns <= kMaxDegree; ++ns)
    for (int nt = 0; nt <= kMaxDegree; ++nt) {
      const int count = (ns + 1) * (nt + 1);
      double net[kMaxOrder * kMaxOrder * L], all[4 * kMaxOrder * kMaxOrder * L];
      for (int i = 0; i < L * count; ++i) net[i] = sym(rng);
      quarterNets<L>(net, ns, nt, all);
      for (int child = 0; child < 4; ++child) {
        double one[kMaxOrder * kMaxOrder * L];
        std::copy(net, net + L * count, one);
        quarterNet<L>(one, ns, nt, child);
        for (int i = 0; i < L * count; ++i)
          ASSERT_EQ(all[L * count * child + i], one[i])
              << "degrees " << ns << " x " << nt << " quarter " << child << " value " << i;
      }
    }
}

// The definition the depth-first walk of rayMissesFace implements, recursively: a
// piece is shown missed where its net shows it, or, above the finest level, where
// each of its quarters (quarterNet, one at a time: the GLSL twin's form) is.
bool missesByDefinition(const FaceMissNet<double>& piece, int ns, int nt, int level, double m) {
  const int count = (ns + 1) * (nt + 1);
  if (netMissesRay(piece, count, m)) return true;
  if (level == kFaceMissLevels) return false;
  for (int child = 0; child < 4; ++child) {
    FaceMissNet<double> q = piece;
    quarterNet<kFaceMissLanes>(q.v, ns, nt, child);
    if (!missesByDefinition(q, ns, nt, level + 1, m)) return false;
  }
  return true;
}

// Rays near the faces of the tricubic and ring cells, at margins from 1e-9 to 0.1 of
// the face's box: rayMissesFace answers as the definition does, every time, and both
// answers occur, "missed" also where only quartering shows it (a test where one
// answer never comes, or the walk is never taken, would show nothing).
TEST(FaceMiss, DepthFirstWalkAnswersAsTheDefinition) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1), out(-0.3, 1.3);
  int shown = 0, shownQuartered = 0, notShown = 0;
  std::uniform_int_distribution<int> pickFace(0, kFacesPerCell - 1);
  for (const char* name : {"tricubic", "ring"}) {
    NurbsModel nurbs = generateModel(name, nlohmann::json::object());
    validateModel(nurbs);
    const Model model = preprocess(nurbs);
    for (int k = 0; k < 400; ++k) {
      const CellView<double> v =
          model.cells.view(std::uniform_int_distribution<size_t>(0, model.cells.count() - 1)(rng));
      const int f = pickFace(rng);
      glm::dvec3 lo, hi;
      faceControlBox(v, f, lo, hi);
      const double diag = glm::length(hi - lo);
      if (diag < 1e-9) continue;
      glm::dvec3 d(sym(rng), sym(rng), sym(rng));
      if (glm::length(d) < 1e-3) continue;
      d = glm::normalize(d);
      // Through a point of the face's polynomial extension past its edges.
      const glm::dvec3 p = evaluateFace(v, f, glm::dvec2(out(rng), out(rng))).x;
      const Ray<double> ray = makeRay(p - 2.0 * model.size * d, d, 1e-3, 1e-6);
      const double m = diag * std::pow(10.0, -9.0 + 8.0 * unit(rng));
      const int ns = v.degree[faceAxisS(f)], nt = v.degree[faceAxisT(f)];
      FaceMissNet<double> face;
      faceMissNet(v, f, ray, ns, nt, face);
      const bool want = missesByDefinition(face, ns, nt, 0, m);
      ASSERT_EQ(rayMissesFace(v, f, ray, m), want) << name << " case " << k << " face " << f;
      (want ? shown : notShown)++;
      // Shown only by quartering: the walk was taken.
      if (want && !netMissesRay(face, (ns + 1) * (nt + 1), m)) ++shownQuartered;
    }
  }
  std::printf("  %d shown missed (%d of them by quartering), %d not\n", shown, shownQuartered,
              notShown);
  EXPECT_GT(shownQuartered, 50);
  EXPECT_GT(notShown, 50);
}

class FaceMissModels : public ::testing::TestWithParam<test::NamedModel> {};

// The face's net, projected on the ray's planes, of random faces of the model and rays
// from random directions:
// - through a point of the face (s, t in [0, 1]): never a miss, with a margin of 1e-9
//   model sizes;
// - through a point offset from the face by up to 0.4 of its control-point box's
//   diagonal (faces collapsed to a point left out), perpendicular to the ray: the ray's least
//   distance to 33 x 33 points of the face (at least the true distance) is `dmin`. With the margin
//   m = 0.05 diagonals, a miss must have dmin > m (the test claims every face point is further than
//   m); with the margin of 1e-9 sizes, rays with dmin over 0.2 diagonals are shown to miss in at
//   least 90% of the cases of each model (measured: all of them in every model, 11 to 26 rays each;
//   a ray nearly in the plane of a curved face can need finer pieces than 2^-3 of it).
TEST_P(FaceMissModels, NoHitIsCalledAMissAndDistantRaysAre) {
  const Model m = preprocess(GetParam().load());
  std::mt19937_64 rng(20261223);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  std::uniform_int_distribution<size_t> pickCell(0, m.cells.count() - 1);
  std::uniform_int_distribution<int> pickFace(0, kFacesPerCell - 1);
  const double tiny = 1e-9 * m.size;
  int far = 0, farShown = 0, near = 0;
  for (int k = 0; k < 120; ++k) {
    const CellView<double> v = m.cells.view(pickCell(rng));
    const int f = pickFace(rng);
    glm::dvec3 d(sym(rng), sym(rng), sym(rng));
    if (glm::length(d) < 1e-3) continue;
    d = glm::normalize(d);
    const glm::dvec3 p = evaluateFace(v, f, glm::dvec2(unit(rng), unit(rng))).x;
    const Ray<double> hit = makeRay(p - 2.0 * m.size * d, d, 1e-3, 1e-6);
    EXPECT_FALSE(rayMissesFace(v, f, hit, tiny)) << "a ray through a face point, face " << f;
    // The face's box diagonal, and a ray beside the point.
    glm::dvec3 lo, hi;
    faceControlBox(v, f, lo, hi);
    const double diag = glm::length(hi - lo);
    if (diag < 1e-6 * m.size) continue;  // a face collapsed to a point: no "beside"
    const double angle = 2 * M_PI * unit(rng), offset = 0.4 * unit(rng) * diag;
    const glm::dvec3 o = hit.o + offset * (std::cos(angle) * hit.n1 + std::sin(angle) * hit.n2);
    const Ray<double> beside = makeRay(o, d, 1e-3, 1e-6);
    double dmin = 1e300;
    for (int b = 0; b <= 32; ++b)
      for (int a = 0; a <= 32; ++a) {
        const glm::dvec3 x = evaluateFace(v, f, glm::dvec2(a / 32.0, b / 32.0)).x - beside.o;
        dmin = std::min(dmin, glm::length(x - glm::dot(x, beside.d) * beside.d));
      }
    const double margin = 0.05 * diag;
    if (rayMissesFace(v, f, beside, margin)) {
      EXPECT_GT(dmin, margin) << "called a miss at margin 0.05 diagonals, face " << f;
    } else if (dmin <= margin) {
      ++near;
    }
    if (dmin > 0.2 * diag) {
      ++far;
      farShown += rayMissesFace(v, f, beside, tiny);
    }
  }
  std::printf(
      "  %s: %d of %d rays passing over 0.2 diagonals from the face shown to miss; %d "
      "within 0.05 not\n",
      GetParam().name.c_str(), farShown, far, near);
  EXPECT_GE(farShown, 0.9 * far);
  EXPECT_GT(far, 10);
}

INSTANTIATE_TEST_SUITE_P(Models, FaceMissModels, ::testing::ValuesIn(test::allModels()),
                         test::ModelTestName());

}  // namespace
}  // namespace igacast
