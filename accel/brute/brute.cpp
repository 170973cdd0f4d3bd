#include "accel/brute/brute.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>

#include <tbb/parallel_for.h>

#include "accel/common/crossing_tiles.h"
#include "accel/common/surfaces.h"
#include "accel/common/timing.h"
#include "kernel/camera.h"

namespace igacast {

namespace {

// Moeller-Trumbore with the ray origin every ray of the frame shares (the eye) hoisted
// out: with s = o - a, q = s x e1, the test's p = d x e2 gives
//   det = e1 . (d x e2) = d . (e2 x e1),  u = s . (d x e2) / det = d . (e2 x s) / det,
//   v = d . q / det,  t = e2 . q / det,
// so per triangle three vectors and t's numerator, per ray three dot products.
struct Hoisted {
  glm::dvec3 detN;  // e2 x e1
  glm::dvec3 uN;    // e2 x s
  glm::dvec3 q;     // s x e1
  double tN;        // e2 . q
};

Hoisted hoist(const BruteTriangle& tri, const glm::dvec3& o) {
  const glm::dvec3 s = o - tri.a, q = glm::cross(s, tri.e1);
  return {glm::cross(tri.e2, tri.e1), glm::cross(tri.e2, s), q, glm::dot(tri.e2, q)};
}

// The crossing of o + t d (t >= tNear) with the triangle, as a fragment appended to
// `out`. Edges and vertices count as inside (a ray through a shared edge crosses both
// triangles; the pairing keeps the nearest entry and the farthest exit, so a doubled
// crossing changes nothing).
void crossTriangle(const BruteTriangle& tri, const Hoisted& h, const glm::dvec3& d, double tNear,
                   std::vector<Fragment>& out) {
  const double det = glm::dot(d, h.detN);  // = -(n . d), n = e1 x e2 the outward normal
  if (det == 0.0) return;                  // the ray is parallel to the triangle's plane
  const double inv = 1.0 / det;
  const double u = glm::dot(d, h.uN) * inv;
  if (u < 0.0 || u > 1.0) return;
  const double v = glm::dot(d, h.q) * inv;
  if (v < 0.0 || u + v > 1.0) return;
  const double t = h.tN * inv;
  if (!(t >= tNear)) return;
  const double w = 1.0 - u - v;
  const glm::dvec2 st = w * tri.uv[0] + u * tri.uv[1] + v * tri.uv[2];
  // Leaving the hull where the outward normal faces along the ray (embree's rule).
  out.push_back(crossingFragment(t, det < 0.0, tri.flat, tri.surface, st.x, st.y));
}

}  // namespace

void BruteFrontEnd::build(Model& model, const FrameSetup& setup, FrontEndReport& report) {
  const auto t0 = std::chrono::steady_clock::now();
  // The same surfaces and hulls as lists and embree.
  const std::vector<uint32_t> surfaces = renderedSurfaces(model, setup);
  const double hullMs = ensureHulls(model, surfaces);
  const HullSet& hs = model.hulls;
  triangles_.clear();
  for (uint32_t s : surfaces) {
    const int32_t h = hs.of[s];
    if (h < 0) continue;
    const uint32_t v0 = hs.vertexBegin[h];
    for (uint32_t k = hs.triangleBegin[h]; k < hs.triangleBegin[h + 1]; ++k) {
      const auto& t = hs.triangles[k];
      const glm::dvec3 &a = hs.position[v0 + t[0]], &b = hs.position[v0 + t[1]],
                       &c = hs.position[v0 + t[2]];
      triangles_.push_back({a,
                            b - a,
                            c - a,
                            {hs.uv[v0 + t[0]], hs.uv[v0 + t[1]], hs.uv[v0 + t[2]]},
                            s,
                            hs.flat[h] != 0});
    }
  }
  report.buildMs += msSince(t0);
  reportSurfaces(surfaces.size(), model, report);
  report.counters["hull_ms"] = hullMs;
  report.counters["brute_triangles"] = static_cast<double>(triangles_.size());
  report.memory["brute_triangles"] =
      static_cast<double>(triangles_.capacity() * sizeof(BruteTriangle));
}

void BruteFrontEnd::render(const FrameSetup& setup, const PixelCaster& caster,
                           FrontEndReport& report) {
  const CameraFrame<double>& cam = setup.camera;
  // The lists front end's near plane (camera depth tNear), as a depth along each ray.
  const double zNear = setup.tNear;
  std::vector<CrossingTile> tiles = crossingTiles(setup);

  // Generate: every pixel's ray against every triangle. Triangle by triangle over a
  // tile's rays (the tile's rays stay in cache, each triangle is read once per tile);
  // a pixel's crossings come in triangle order either way.
  auto t0 = std::chrono::steady_clock::now();
  std::vector<Hoisted> hoisted(triangles_.size());
  tbb::parallel_for(size_t(0), triangles_.size(),
                    [&](size_t i) { hoisted[i] = hoist(triangles_[i], cam.eye); });
  tbb::parallel_for(size_t(0), tiles.size(), [&](size_t k) {
    CrossingTile& t = tiles[k];
    std::vector<glm::dvec3> dir;
    std::vector<double> tNear;
    for (int r = t.row0; r < t.row1; ++r)
      for (int c = t.col0; c < t.col1; ++c) {
        dir.push_back(rayDirection(cam, r, c));
        tNear.push_back(zNear / glm::dot(dir.back(), cam.f));
      }
    std::vector<std::vector<Fragment>> perPixel(dir.size());
    for (size_t i = 0; i < triangles_.size(); ++i)
      for (size_t p = 0; p < dir.size(); ++p)
        crossTriangle(triangles_[i], hoisted[i], dir[p], tNear[p], perPixel[p]);
    t.begin.assign(1, 0);
    for (const auto& f : perPixel) {
      t.fragments.insert(t.fragments.end(), f.begin(), f.end());
      t.begin.push_back(static_cast<uint32_t>(t.fragments.size()));
    }
  });
  report.generateMs += msSince(t0);

  double pixels = 0;
  for (const CrossingTile& t : tiles) pixels += static_cast<double>(t.begin.size() - 1);
  sortAndCastCrossings(tiles, setup, caster, "brute_fragments_and_intervals", report);
  report.counters["triangle_tests"] = pixels * static_cast<double>(triangles_.size());
}

}  // namespace igacast
