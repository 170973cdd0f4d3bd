// findFaceHits (kernel/face_hits.h) on rays through a point of a face, and the faces'
// quarter boxes (faceQuarterBoxes) it clips by: the point is found, with and without
// the clip; each box holds its quarter of the face and lies in the face's box; the clip
// finds the hits found without it, and spends no more evaluations, fewer on curved
// faces. Over every model of the suite.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "kernel/evaluate.h"
#include "kernel/face_hits.h"
#include "model/model.h"
#include "test_util.h"

namespace igacast {
namespace {

class QuarterBoxModels : public ::testing::TestWithParam<test::NamedModel> {};

// Random faces, 40 random points of each quarter k (s in [0, 1/2] or [1/2, 1] by bit 0
// of k, t by bit 1): every point inside box k, without tolerance (the boxes are grown by
// 64 ulp of their coordinates, the evaluation is good to a few), and box k inside the
// face's control-point box grown by 1e-12 of the model's size plus its coordinates'
// magnitude (the quarter's net is a convex combination of the face's: its points lie in
// the face's hull up to rounding, and the boxes' growth is 64 ulp, 1.4e-14 of the
// coordinates). A box of the wrong quarter, or of the homogeneous points undivided,
// fails the first.
TEST_P(QuarterBoxModels, EachBoxHoldsItsQuarterOfTheFace) {
  const Model m = preprocess(GetParam().load());
  std::mt19937_64 rng(20261225);
  std::uniform_real_distribution<double> half(0, 0.5);
  std::uniform_int_distribution<size_t> pickCell(0, m.cells.count() - 1);
  for (int c = 0; c < 30; ++c) {
    const CellView<double> v = m.cells.view(pickCell(rng));
    for (int f = 0; f < kFacesPerCell; ++f) {
      double boxes[24];
      faceQuarterBoxes(v, f, boxes);
      glm::dvec3 flo, fhi;
      faceControlBox(v, f, flo, fhi);
      const double grow = 1e-12 * (m.size + glm::length(glm::abs(flo) + glm::abs(fhi)));
      for (int k = 0; k < 4; ++k) {
        const double* b = boxes + 6 * k;
        for (int d = 0; d < 3; ++d) {
          ASSERT_LE(b[d], b[3 + d]) << "face " << f << " quarter " << k;
          EXPECT_GE(b[d], flo[d] - grow) << "face " << f << " quarter " << k;
          EXPECT_LE(b[3 + d], fhi[d] + grow) << "face " << f << " quarter " << k;
        }
        for (int i = 0; i < 40; ++i) {
          const glm::dvec2 st(0.5 * (k & 1) + half(rng), 0.5 * (k >> 1) + half(rng));
          const glm::dvec3 x = evaluateFace(v, f, st).x;
          for (int d = 0; d < 3; ++d) {
            EXPECT_GE(x[d], b[d]) << "face " << f << " quarter " << k << " at " << st.x << ","
                                  << st.y;
            EXPECT_LE(x[d], b[3 + d]) << "face " << f << " quarter " << k;
          }
        }
      }
    }
  }
}

// rayQuarterBounds against rayBoxInterval, box by box: four boxes, one of them behind
// the origin and one holding it, rays along each axis (a zero direction component:
// the slab test's other branch), along a diagonal and random ones: the union of
// rayBoxInterval's non-empty intervals, each box grown by the pad, to 1e-14 (products by
// the inverse against its quotients); empty where every box is missed.
TEST(QuarterBoxes, RayBoundsAreTheUnionOfTheBoxIntervals) {
  const double boxes[24] = {0,  0,  0,  1,  1,  1,  2,   0,   0,   3,   1,   1,
                            -5, -5, -5, -4, -4, -4, 0.4, 0.4, 0.4, 0.6, 0.6, 0.6};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> sym(-1, 1);
  std::vector<std::pair<glm::dvec3, glm::dvec3>> rays = {
      {{-1, 0.5, 0.5}, {1, 0, 0}},  {{0.5, -1, 0.5}, {0, 1, 0}}, {{0.5, 0.5, -1}, {0, 0, 1}},
      {{0.5, 0.5, 0.5}, {1, 0, 0}}, {{-1, 2, 0.5}, {1, 0, 0}},   {{-1, -1, -1}, {1, 1, 1}},
      {{3.5, 0.5, 0.5}, {-1, 0, 0}}};
  for (int k = 0; k < 200; ++k)
    rays.push_back({{sym(rng), sym(rng), sym(rng)}, {sym(rng), sym(rng), sym(rng)}});
  const double pad = 0.01;
  int empty = 0, nonEmpty = 0;
  for (const auto& [o, dir] : rays) {
    if (glm::length(dir) < 1e-3) continue;
    const Ray<double> ray = makeRay(o, glm::normalize(dir), 1e-3, 0.0);
    double w0 = std::numeric_limits<double>::infinity(), w1 = -w0;
    for (int b = 0; b < 4; ++b) {
      double lo[3], hi[3], t0, t1;
      for (int d = 0; d < 3; ++d)
        lo[d] = boxes[6 * b + d] - pad, hi[d] = boxes[6 * b + 3 + d] + pad;
      rayBoxInterval(ray.o, ray.d, lo, hi, t0, t1);
      if (t0 <= t1) w0 = std::min(w0, t0), w1 = std::max(w1, t1);
    }
    double q0, q1;
    rayQuarterBounds(boxes, ray, pad, q0, q1);
    if (!(w0 <= w1)) {
      ++empty;
      EXPECT_GT(q0, q1) << "origin " << o.x << "," << o.y << "," << o.z;
      continue;
    }
    ++nonEmpty;
    EXPECT_NEAR(q0, w0, 1e-14 * (1 + std::abs(w0))) << "origin " << o.x << "," << o.y << "," << o.z;
    EXPECT_NEAR(q1, w1, 1e-14 * (1 + std::abs(w1))) << "origin " << o.x << "," << o.y << "," << o.z;
  }
  EXPECT_GT(empty, 10);
  EXPECT_GT(nonEmpty, 10);
}

struct Query {
  FaceHits<double> hits;
  RayCounters n;
};

Query query(const CellView<double>& v, int f, const Ray<double>& ray, double t0, double t1,
            glm::dvec2 st) {
  Query q;
  NoTrace trace;
  findFaceHits(v, f, ray, t0, t1, st, st, KernelOptions<double>(),
               std::numeric_limits<double>::infinity(), false, q.n, trace, 0, q.hits);
  return q;
}

// Random faces, rays from random directions through a point of the face (parameters
// in [-0.05, 1.05]^2) and, for each, a parallel ray offset by up to 0.3 of the face's
// box diagonal (beside a curved face, inside its box), the interval the face's box: the
// query with the cell's quarter boxes finds the hits of the query without, in the same
// order, depths within 1e-9 model sizes and parameters within 1e-6 (both polish each
// root to the scalar's resolution from different starts: measured, the same bits in
// every case). Over the model the clipped queries spend no more evaluations than the
// others, and on the tricubic generator's cell (faces bulging by 0.2 to 0.5 of their
// diagonal) at most 80% of them (measured: 57%); a clip never applied fails that.
TEST_P(QuarterBoxModels, TheClipFindsTheSameHitsForFewerEvaluations) {
  const Model m = preprocess(GetParam().load());
  std::mt19937_64 rng(20261226);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  std::uniform_int_distribution<size_t> pickCell(0, m.cells.count() - 1);
  std::uniform_int_distribution<int> pickFace(0, kFacesPerCell - 1);
  uint64_t with = 0, without = 0;
  int cases = 0;
  for (int k = 0; k < 300; ++k) {
    const size_t c = pickCell(rng);
    const CellView<double> plain = m.cells.view(c);
    std::vector<double> boxes(kFacesPerCell * kFaceQuarterBoxValues);
    for (int g = 0; g < kFacesPerCell; ++g)
      faceQuarterBoxes(plain, g, boxes.data() + kFaceQuarterBoxValues * g);
    const int32_t everyFace[kFacesPerCell] = {0, 1, 2, 3, 4, 5};
    CellView<double> clipped = plain;
    clipped.faceQuarterIndex = everyFace;
    clipped.faceQuarterBoxes = boxes.data();
    const int f = pickFace(rng);
    glm::dvec3 d(sym(rng), sym(rng), sym(rng));
    if (glm::length(d) < 1e-3) continue;
    d = glm::normalize(d);
    const glm::dvec2 st(-0.05 + 1.1 * unit(rng), -0.05 + 1.1 * unit(rng));
    const Ray<double> through =
        makeRay(evaluateFace(plain, f, st).x - 2.0 * m.size * d, d, 1e-3, 1e-6);
    glm::dvec3 lo, hi;
    faceControlBox(plain, f, lo, hi);
    const double angle = 2 * M_PI * unit(rng), offset = 0.3 * unit(rng) * glm::length(hi - lo);
    const Ray<double> beside =
        makeRay(through.o + offset * (std::cos(angle) * through.n1 + std::sin(angle) * through.n2),
                d, 1e-3, 1e-6);
    for (const Ray<double>* ray : {&through, &beside}) {
      double t0, t1;
      rayFaceBounds(plain, f, *ray, 0.0, t0, t1);
      if (!(t0 < t1)) continue;
      ++cases;
      const Query a = query(plain, f, *ray, t0, t1, st);
      const Query b = query(clipped, f, *ray, t0, t1, st);
      const std::string where = "case " + std::to_string(k) + " face " + std::to_string(f);
      ASSERT_EQ(b.hits.count, a.hits.count) << where;
      for (int h = 0; h < a.hits.count; ++h) {
        EXPECT_NEAR(b.hits.hit[h].t, a.hits.hit[h].t, 1e-9 * m.size) << where;
        EXPECT_NEAR(b.hits.hit[h].st.x, a.hits.hit[h].st.x, 1e-6) << where;
        EXPECT_NEAR(b.hits.hit[h].st.y, a.hits.hit[h].st.y, 1e-6) << where;
      }
      with += b.n.pointEvaluations;
      without += a.n.pointEvaluations;
    }
  }
  std::printf("  %s: %d queries, %llu evaluations with the quarter boxes, %llu without\n",
              GetParam().name.c_str(), cases, static_cast<unsigned long long>(with),
              static_cast<unsigned long long>(without));
  EXPECT_GT(cases, 100);
  EXPECT_LE(with, without);
  if (GetParam().name == "generator tricubic") {
    EXPECT_LE(with, 0.8 * without);
  }
}

// Random faces, rays from random directions through a point of the face with
// parameters in [0.01, 0.99]^2 (away from its edges, where a hit may fall to the
// neighbour's face by the domain's slack): among the hits, with and without the quarter
// boxes, one at the point's depth, within 1e-9 model sizes (Newton polishes to the
// scalar's resolution), and at its parameters within 1e-6. refineBracket gave up a
// bracket at a split whose face parameters lay outside the face; MFEM's pipe lost its
// only hit so (s = 0.72 behind a split at s = -0.35: the clip test's case 2), the
// generator disc_ball its case 189 here (s = 0.50 behind a split at 1.32).
// Known and counted, not failed: a second crossing right behind a first, where the
// samples past the first fail to invert (the ray leaves the cell, or passes a singular
// edge) and the transition Newton from the last good sample finds the first again
// (the sampler steps S / n and only a sign change between good samples shows a root):
// at most 2% of the cases (measured: 1 case in 400 of disc_torus and of tricubic, none
// elsewhere).
TEST_P(QuarterBoxModels, ARayThroughAFacePointFindsIt) {
  const Model m = preprocess(GetParam().load());
  std::mt19937_64 rng(20261227);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  std::uniform_int_distribution<size_t> pickCell(0, m.cells.count() - 1);
  std::uniform_int_distribution<int> pickFace(0, kFacesPerCell - 1);
  int cases = 0, behind = 0;
  for (int k = 0; k < 400; ++k) {
    const CellView<double> plain = m.cells.view(pickCell(rng));
    std::vector<double> boxes(kFacesPerCell * kFaceQuarterBoxValues);
    for (int g = 0; g < kFacesPerCell; ++g)
      faceQuarterBoxes(plain, g, boxes.data() + kFaceQuarterBoxValues * g);
    const int32_t everyFace[kFacesPerCell] = {0, 1, 2, 3, 4, 5};
    CellView<double> clipped = plain;
    clipped.faceQuarterIndex = everyFace;
    clipped.faceQuarterBoxes = boxes.data();
    const int f = pickFace(rng);
    glm::dvec3 d(sym(rng), sym(rng), sym(rng));
    if (glm::length(d) < 1e-3) continue;
    d = glm::normalize(d);
    const glm::dvec2 st(0.01 + 0.98 * unit(rng), 0.01 + 0.98 * unit(rng));
    const FacePoint<double> p = evaluateFace(plain, f, st);
    // Faces collapsed to a point or an edge there: the point has other parameters too.
    if (glm::length(glm::cross(p.Cs, p.Ct)) < 1e-6 * m.size * m.size) continue;
    const Ray<double> ray = makeRay(p.x - 2.0 * m.size * d, d, 1e-3, 1e-6);
    const double depth = glm::dot(p.x - ray.o, ray.d);
    double t0, t1;
    rayFaceBounds(plain, f, ray, 0.0, t0, t1);
    ++cases;
    for (const CellView<double>* v : {&plain, static_cast<const CellView<double>*>(&clipped)}) {
      const Query q = query(*v, f, ray, t0, t1, st);
      bool found = false, before = false;
      for (int h = 0; h < q.hits.count; ++h) {
        found = found || (std::abs(q.hits.hit[h].t - depth) <= 1e-9 * m.size &&
                          glm::length(q.hits.hit[h].st - st) <= 1e-6);
        before = before || q.hits.hit[h].t < depth - 1e-9 * m.size;
      }
      if (!found && before) {
        ++behind;
        std::printf("  case %d face %d at %.6f,%.6f%s: a second crossing lost\n", k, f, st.x, st.y,
                    v == &plain ? "" : " (quarter boxes)");
        continue;
      }
      EXPECT_TRUE(found) << "case " << k << " face " << f << " at " << st.x << "," << st.y
                         << (v == &plain ? "" : " (quarter boxes)");
    }
  }
  EXPECT_GT(cases, 200);
  EXPECT_LE(behind, 0.02 * 2 * cases);
}

INSTANTIATE_TEST_SUITE_P(Models, QuarterBoxModels, ::testing::ValuesIn(test::allModels()),
                         test::ModelTestName());

}  // namespace
}  // namespace igacast
