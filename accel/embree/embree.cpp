#include "accel/embree/embree.h"

#include <algorithm>
#include <atomic>
#include <chrono>

#include <tbb/parallel_for.h>

#include "accel/common/intervals.h"
#include "accel/common/surfaces.h"
#include "accel/common/tiles.h"
#include "accel/common/timing.h"
#include "accel/embree/embree_trace.h"
#include "kernel/camera.h"

namespace igacast {

namespace {

struct Tile {
  int row0, row1, col0, col1;
  std::vector<Fragment> fragments;  // generate: every pixel's crossings, row-major
  std::vector<uint32_t> begin;      // per pixel plus one, into fragments, then intervals
  std::vector<Interval> intervals;  // sort: per pixel, in depth order
};

}  // namespace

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
  const PixelWindow& win = setup.window;
  const SortMethod sort = sortMethod(setup.options.sort);
  // The lists front end's near plane (camera depth zNear), as a depth along each ray.
  const double zNear = setup.tNear;
  const ScreenTiles grid(win, setup.options.tileSize);
  std::vector<Tile> tiles(grid.count());
  for (size_t i = 0; i < tiles.size(); ++i) {
    const PixelWindow w = grid.tile(i);
    tiles[i].row0 = w.row0, tiles[i].row1 = w.row1, tiles[i].col0 = w.col0, tiles[i].col1 = w.col1;
  }

  // Generate: every pixel's hull crossings.
  auto t0 = std::chrono::steady_clock::now();
  tbb::parallel_for(size_t(0), tiles.size(), [&](size_t k) {
    Tile& t = tiles[k];
    t.begin.assign(1, 0);
    for (int r = t.row0; r < t.row1; ++r)
      for (int c = t.col0; c < t.col1; ++c) {
        const glm::dvec3 d = rayDirection(cam, r, c);
        traceHullCrossings(*scene_, m, cam.eye, d, zNear / glm::dot(d, cam.f), t.fragments);
        t.begin.push_back(static_cast<uint32_t>(t.fragments.size()));
      }
  });
  report.generateMs += msSince(t0);

  // Sort: crossings to intervals in depth order (the lists' pairing).
  t0 = std::chrono::steady_clock::now();
  std::vector<double> tileMax(tiles.size(), 0.0);
  tbb::parallel_for(size_t(0), tiles.size(), [&](size_t k) {
    Tile& t = tiles[k];
    const std::vector<uint32_t> crossings = std::move(t.begin);  // into t.fragments
    const auto gather = [&](size_t p, std::vector<Fragment>& out) {
      out.insert(out.end(), t.fragments.begin() + crossings[p],
                 t.fragments.begin() + crossings[p + 1]);
    };
    tileMax[k] = static_cast<double>(sortTile(
        crossings.size() - 1, gather, static_cast<float>(zNear), sort, t.intervals, t.begin));
  });
  double fragments = 0, intervals = 0, maxPerPixel = 0, peakBytes = 0;
  for (size_t k = 0; k < tiles.size(); ++k) {
    fragments += static_cast<double>(tiles[k].fragments.size());
    intervals += static_cast<double>(tiles[k].intervals.size());
    maxPerPixel = std::max(maxPerPixel, tileMax[k]);
    peakBytes += static_cast<double>(tiles[k].fragments.capacity() * sizeof(Fragment) +
                                     tiles[k].intervals.capacity() * sizeof(Interval));
    std::vector<Fragment>().swap(tiles[k].fragments);
  }
  report.sortMs += msSince(t0);

  // Cast: the kernel walks every pixel's intervals front to back.
  t0 = std::chrono::steady_clock::now();
  std::atomic<size_t> done{0};
  tbb::parallel_for(size_t(0), tiles.size(), [&](size_t k) {
    Tile& t = tiles[k];
    castTile(*caster.walker(), t.row0, t.row1, t.col0, t.col1, t.begin, t.intervals);
    std::vector<Interval>().swap(t.intervals);
    if (setup.progress) setup.progress(double(++done) / double(tiles.size()));
  });
  report.castMs += msSince(t0);
  report.counters["fragments"] = fragments;
  report.counters["intervals"] = intervals;
  report.counters["max_fragments_per_pixel"] = maxPerPixel;
  report.memory["embree_fragments_and_intervals"] = peakBytes;
}

}  // namespace igacast
