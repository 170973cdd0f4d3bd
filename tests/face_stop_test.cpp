// findFaceHits' stop where the ray ends (kernel/face_hits.h, rayEndSoFar): a query
// that stops finds the whole query's hits, in the same order and to the bit, up to where
// it stops, and loses none before the ray's end; and it stops early often enough to
// matter. Over every model of the suite.
#include <cstdio>
#include <limits>
#include <random>

#include "kernel/evaluate.h"
#include "kernel/face_hits.h"
#include "model/model.h"
#include "test_util.h"

namespace igacast {
namespace {

struct StopQuery {
  FaceHits<double> hits;
  RayCounters n;
};

StopQuery query(const CellView<double>& v, int f, const Ray<double>& ray, double tIn, double tOut,
                glm::dvec2 stIn, glm::dvec2 stOut, double tStop, bool hitsEndRay) {
  StopQuery q;
  NoTrace trace;
  findFaceHits(v, f, ray, tIn, tOut, stIn, stOut, KernelOptions<double>(), tStop, hitsEndRay, q.n,
               trace, 0, q.hits);
  return q;
}

class FaceStopModels : public ::testing::TestWithParam<test::NamedModel> {};

// Random faces of the model, rays from random directions through a point of the face
// (parameters in [-0.05, 1.05]^2; some of them meet a curved face twice), the interval
// the face's control-point box, the guesses the point's parameters. Each case queried
// whole (no stop) and with stops: at the face's first hit (hitsEndRay), at a pending
// hit at a random depth of the interval (tStop), both, and a pending hit exactly at
// each hit of the whole query (tStop: the sharpest case for the margin, that hit must
// still be found). The stopped query's hits must be the first ones of the whole query,
// equal in every bit (the sampling is the same up to the stop), and every hit of the
// whole query at or before the ray's end (the nearer of tStop and, with hitsEndRay,
// the nearest hit) must be among them: the pixel cannot change. At least half of the
// stopped queries of the first three kinds that sample (not the flat-hull shortcut,
// which axis-aligned planar faces take: the block, thin, fichera, cube and beam models
// have none) and find a hit or stop at tStop must spend fewer evaluations than the
// whole (measured: 73 % in gismo/cube.xml to 95 % in mfem/ball-nurbs.mesh).
TEST_P(FaceStopModels, StoppedQueriesLoseNoHitBeforeTheRaysEnd) {
  const Model m = preprocess(GetParam().load());
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
  std::uniform_int_distribution<size_t> pickCell(0, m.cells.count() - 1);
  std::uniform_int_distribution<int> pickFace(0, kFacesPerCell - 1);
  const double inf = std::numeric_limits<double>::infinity();
  int stops = 0, cut = 0, dropped = 0;
  for (int k = 0; k < 150; ++k) {
    const CellView<double> v = m.cells.view(pickCell(rng));
    const int f = pickFace(rng);
    glm::dvec3 d(sym(rng), sym(rng), sym(rng));
    if (glm::length(d) < 1e-3) continue;
    d = glm::normalize(d);
    const glm::dvec2 st(-0.05 + 1.1 * unit(rng), -0.05 + 1.1 * unit(rng));
    const glm::dvec3 p = evaluateFace(v, f, st).x;
    const Ray<double> ray = makeRay(p - 2.0 * m.size * d, d, 1e-3, 1e-6);
    double t0, t1;
    rayFaceBounds(v, f, ray, 0.0, t0, t1);
    if (!(t0 < t1)) continue;
    const StopQuery whole = query(v, f, ray, t0, t1, st, st, inf, false);
    double nearest = inf;
    for (int h = 0; h < whole.hits.count; ++h) nearest = std::min(nearest, whole.hits.hit[h].t);
    const double pendingAt = t0 + unit(rng) * (t1 - t0);
    for (int mode = 0; mode < 3 + whole.hits.count; ++mode) {
      const bool hitsEndRay = mode == 0 || mode == 2;
      const double tStop = mode == 0 ? inf : (mode < 3 ? pendingAt : whole.hits.hit[mode - 3].t);
      const StopQuery q = query(v, f, ray, t0, t1, st, st, tStop, hitsEndRay);
      const double end = std::min(tStop, hitsEndRay ? nearest : inf);
      const auto where = [&] {
        return "face " + std::to_string(f) + " case " + std::to_string(k) + " mode " +
               std::to_string(mode);
      };
      ASSERT_LE(q.hits.count, whole.hits.count) << where();
      for (int h = 0; h < q.hits.count; ++h) {
        EXPECT_EQ(q.hits.hit[h].t, whole.hits.hit[h].t) << where();
        EXPECT_EQ(q.hits.hit[h].st, whole.hits.hit[h].st) << where();
        EXPECT_EQ(q.hits.hit[h].tangents, whole.hits.hit[h].tangents) << where();
      }
      for (int h = q.hits.count; h < whole.hits.count; ++h)
        EXPECT_GT(whole.hits.hit[h].t, end) << "a hit before the ray's end was lost, " << where();
      EXPECT_LE(q.n.pointEvaluations, whole.n.pointEvaluations) << where();
      if (mode < 3 && whole.n.samples > 1 && (whole.hits.count > 0 || mode == 1)) {
        ++stops;
        cut += q.n.pointEvaluations < whole.n.pointEvaluations;
      }
      dropped += whole.hits.count - q.hits.count;
    }
  }
  std::printf("  %s: %d of %d stopped queries cut short, %d hits behind the ray's end dropped\n",
              GetParam().name.c_str(), cut, stops, dropped);
  EXPECT_GE(cut, stops / 2);
}

INSTANTIATE_TEST_SUITE_P(Models, FaceStopModels, ::testing::ValuesIn(test::allModels()),
                         test::ModelTestName());

}  // namespace
}  // namespace igacast
