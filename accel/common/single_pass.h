// The single-pass caster shared by the grid and octree front ends (paper Fig. 14a):
// per pixel, a traversal visits the spatial cells (grid cells, octree leaves) along
// the ray front to back; the parallelepipeds listed in each are intersected with the
// ray (each surface once per ray: a mailbox), culled surfaces skipped, and the
// intervals handed to the kernel in order of entry as soon as no later cell can hold
// one that starts before them. The kernel stops the traversal when the pixel is
// opaque (early ray termination). Screen tiles in parallel (TBB), deterministic.
//
// A traverser provides
//   template <class Visit> void traverse(const glm::dvec3& o, const glm::dvec3& d,
//                                        double tStart, Visit&& visit, uint64_t& nodes) const;
// calling visit(const uint32_t* surfaces, uint32_t count, double tExit) -> bool for each
// spatial cell the ray crosses, in order, until visit returns false; `nodes` counts
// the nodes it touched (grid cells, or octree nodes of every level).
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "accel/accel.h"
#include "accel/common/parallelepipeds.h"
#include "accel/common/tiles.h"
#include "accel/common/timing.h"
#include "kernel/camera.h"

namespace igacast {

// Every interval of the ray with the parallelepipeds of the surfaces marked needed,
// in the order a single-pass front end hands them to the kernel (entry depth, then
// surface), found with the traverser. For the front ends and for the tests.
struct SinglePassRay {
  std::vector<uint32_t> mailbox;  // per surface: the last ray that tested it
  uint32_t rayId = 0;
  std::vector<Interval> queue;  // found, not yet handed over (sorted by entry)
  uint64_t nodes = 0, parallelepipedTests = 0;

  void reset(size_t surfaces) {
    if (mailbox.size() != surfaces) mailbox.assign(surfaces, 0u);
    if (++rayId == 0) {  // wrapped: no stale stamp may equal a new id
      std::fill(mailbox.begin(), mailbox.end(), 0u);
      rayId = 1;
    }
    queue.clear();
  }
};

// Walks one ray. `emit(const Interval&)` takes the next interval, `safe(double t)` says
// that no later interval starts before t; both return false to stop (the pixel is done).
template <class Traverser, class Emit, class Safe>
void walkSinglePass(const Traverser& tr, const ParallelepipedProxies& proxies,
                    const std::vector<uint8_t>& needed, const glm::dvec3& o, const glm::dvec3& d,
                    double tStart, SinglePassRay& ray, Emit&& emit, Safe&& safe) {
  ray.reset(proxies.size());
  bool go = true;
  // Hands over the queued intervals that start before t (all of them for t = inf).
  auto release = [&](double t) {
    size_t k = 0;
    for (; k < ray.queue.size() && go && double(ray.queue[k].tIn) < t; ++k) go = emit(ray.queue[k]);
    ray.queue.erase(ray.queue.begin(), ray.queue.begin() + static_cast<std::ptrdiff_t>(k));
  };
  auto visit = [&](const uint32_t* items, uint32_t n, double tExit) {
    const size_t before = ray.queue.size();
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t s = items[i];
      if (ray.mailbox[s] == ray.rayId) continue;
      ray.mailbox[s] = ray.rayId;
      if (!needed[s]) continue;  // culled at traversal (paper section 8 on grids)
      ++ray.parallelepipedTests;
      const ParallelepipedHit h = intersectRayParallelepiped(proxies.parallelepiped(s), o, d);
      if (h.hit && h.t1 >= tStart) ray.queue.push_back(parallelepipedInterval(proxies, s, o, d, h));
    }
    if (ray.queue.size() != before) {
      // Insert the new ones into the sorted queue (few per cell).
      for (size_t k = before; k < ray.queue.size(); ++k)
        for (size_t j = k; j > 0 && intervalBefore(ray.queue[j], ray.queue[j - 1]); --j)
          std::swap(ray.queue[j], ray.queue[j - 1]);
    }
    release(tExit);
    if (go) go = safe(tExit);
    return go;
  };
  tr.traverse(o, d, tStart, visit, ray.nodes);
  if (go) release(HUGE_VAL);
}

struct SinglePassTotals {
  uint64_t rays = 0, nodes = 0, maxNodes = 0, parallelepipedTests = 0, intervals = 0;
};

// Renders setup.window through the caster, traversing with `tr`. Adds the cast time
// and "<prefix>_visited..." counters to the report.
template <class Traverser>
void renderSinglePass(const FrameSetup& setup, const PixelCaster& caster, const Traverser& tr,
                      const ParallelepipedProxies& proxies, const std::vector<uint8_t>& needed,
                      const std::string& prefix, FrontEndReport& report) {
  const auto t0 = std::chrono::steady_clock::now();
  const CameraFrame<double>& cam = setup.camera;
  const PixelWindow& win = setup.window;
  const ScreenTiles grid(win, setup.options.tileSize);
  const size_t tiles = grid.count();
  tbb::enumerable_thread_specific<SinglePassRay> rays;
  tbb::enumerable_thread_specific<SinglePassTotals> totals;
  std::atomic<size_t> done{0};
  tbb::parallel_for(size_t(0), tiles, [&](size_t t) {
    SinglePassRay& ray = rays.local();
    SinglePassTotals& tot = totals.local();
    const PixelWindow tile = grid.tile(t);
    std::unique_ptr<PixelWalker> w = caster.walker();
    for (int r = tile.row0; r < tile.row1; ++r)
      for (int c = tile.col0; c < tile.col1; ++c) {
        const glm::dvec3 d = rayDirection(cam, r, c);
        w->begin(r, c);
        ray.nodes = 0;
        ray.parallelepipedTests = 0;
        walkSinglePass(
            tr, proxies, needed, cam.eye, d, 0.0, ray,
            [&](const Interval& iv) {
              w->flush(iv.tIn);
              w->add(iv);
              ++tot.intervals;
              return !w->done();
            },
            [&](double tSafe) {
              w->flush(tSafe);
              return !w->done();
            });
        w->end();
        ++tot.rays;
        tot.nodes += ray.nodes;
        tot.maxNodes = std::max(tot.maxNodes, ray.nodes);
        tot.parallelepipedTests += ray.parallelepipedTests;
      }
    if (setup.progress) setup.progress(double(++done) / double(tiles));
  });
  SinglePassTotals sum;
  for (const SinglePassTotals& x : totals) {
    sum.rays += x.rays;
    sum.nodes += x.nodes;
    sum.maxNodes = std::max(sum.maxNodes, x.maxNodes);
    sum.parallelepipedTests += x.parallelepipedTests;
    sum.intervals += x.intervals;
  }
  report.castMs += msSince(t0);
  report.counters["intervals"] = static_cast<double>(sum.intervals);
  report.counters["box_tests"] = static_cast<double>(sum.parallelepipedTests);
  report.counters[prefix + "_visited"] = static_cast<double>(sum.nodes);
  report.counters[prefix + "_visited_per_ray_mean"] =
      sum.rays ? static_cast<double>(sum.nodes) / static_cast<double>(sum.rays) : 0.0;
  report.counters[prefix + "_visited_per_ray_max"] = static_cast<double>(sum.maxNodes);
}

}  // namespace igacast
