#include "accel/embree/embree.h"

#include <algorithm>
#include <atomic>
#include <chrono>

#include <tbb/parallel_for.h>

#include "accel/common/crossing_tiles.h"
#include "accel/common/surfaces.h"
#include "accel/common/timing.h"
#include "accel/embree/embree_trace.h"
#include "kernel/camera.h"

namespace igacast {

void EmbreeFrontEnd::build(Model& model, const FrameSetup& setup, FrontEndReport& report) {
  const auto t0 = std::chrono::steady_clock::now();
  // The same surfaces and hulls as the lists front end.
  surfaces_ = renderedSurfaces(model, setup);
  const double hullMs = ensureHulls(model, surfaces_);
  scene_ = std::make_unique<EmbreeScene>();
  scene_->build(model, surfaces_, &embreeCollectFilter);
  report.buildMs += msSince(t0);
  reportSurfaces(surfaces_.size(), model, report);
  report.counters["hull_ms"] = hullMs;
  report.counters["embree_triangles"] = static_cast<double>(scene_->triangles().size());
  report.memory["embree_bvh"] = static_cast<double>(scene_->bytes());
  report.memory["embree_triangles"] =
      static_cast<double>(scene_->triangles().size() * sizeof(EmbreeTriangle));
}

void EmbreeFrontEnd::render(const FrameSetup& setup, const PixelCaster& caster,
                            FrontEndReport& report) {
  const Model& m = *setup.model;
  const CameraFrame<double>& cam = setup.camera;
  std::vector<CrossingTile> tiles = crossingTiles(setup);

  // Generate: every pixel's hull crossings, from the near plane (camera depth tNear,
  // as a depth along each ray) on.
  const auto t0 = std::chrono::steady_clock::now();
  tbb::parallel_for(size_t(0), tiles.size(), [&](size_t k) {
    CrossingTile& t = tiles[k];
    t.begin.assign(1, 0);
    for (int r = t.row0; r < t.row1; ++r)
      for (int c = t.col0; c < t.col1; ++c) {
        const glm::dvec3 d = rayDirection(cam, r, c);
        traceHullCrossings(*scene_, m, cam.eye, d, setup.tNear / glm::dot(d, cam.f), t.fragments);
        t.begin.push_back(static_cast<uint32_t>(t.fragments.size()));
      }
  });
  report.generateMs += msSince(t0);
  sortAndCastCrossings(tiles, setup, caster, "embree_fragments_and_intervals", report);
}

}  // namespace igacast
