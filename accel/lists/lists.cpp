#include "accel/lists/lists.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "accel/common/intervals.h"
#include "accel/common/surfaces.h"
#include "accel/common/tiles.h"
#include "accel/common/timing.h"
#include "accel/lists/fragment_lists.h"
#include "accel/lists/raster.h"

namespace igacast {

namespace {

struct Tile {
  int row0, row1, col0, col1;
  std::vector<uint32_t> hulls;  // indices into HullProjection::hulls()
  // After the sort pass: the intervals of each pixel (row-major inside the tile).
  std::vector<Interval> intervals;
  std::vector<uint32_t> begin;
};

}  // namespace

void ListsFrontEnd::build(Model& model, const FrameSetup& setup, FrontEndReport& report) {
  const auto t0 = std::chrono::steady_clock::now();
  surfaces_ = renderedSurfaces(model, setup);  // 6.1.1
  const double hullMs = ensureHulls(model, surfaces_);
  report.buildMs += msSince(t0);
  reportSurfaces(surfaces_.size(), model, report);
  report.counters["hull_ms"] = hullMs;
}

void ListsFrontEnd::render(const FrameSetup& setup, const PixelCaster& caster,
                           FrontEndReport& report) {
  const Model& m = *setup.model;
  const CameraFrame<double>& cam = setup.camera;
  const FrontEndOptions& opt = setup.options;
  const SortMethod sort = sortMethod(opt.sort);
  const PixelWindow& win = setup.window;
  const double zNear = setup.tNear;

  // Generate, part 1: the hulls in screen space, binned to tiles.
  auto t0 = std::chrono::steady_clock::now();
  HullProjection proj;
  proj.project(m, cam, surfaces_, zNear);
  const ScreenTiles grid(win, opt.tileSize);
  std::vector<Tile> tiles(grid.count());
  for (size_t i = 0; i < tiles.size(); ++i) {
    const PixelWindow w = grid.tile(i);
    tiles[i].row0 = w.row0, tiles[i].row1 = w.row1, tiles[i].col0 = w.col0, tiles[i].col1 = w.col1;
  }
  const auto& hulls = proj.hulls();
  for (size_t h = 0; h < hulls.size(); ++h) {
    const ScreenHull& sh = hulls[h];
    if (!(sh.x1 >= sh.x0)) continue;
    // Pixel centres c + 0.5 in [x0, x1].
    const int c0 = std::max(win.col0, static_cast<int>(std::ceil(sh.x0 - 0.5)));
    const int c1 = std::min(win.col1 - 1, static_cast<int>(std::floor(sh.x1 - 0.5)));
    const int r0 = std::max(win.row0, static_cast<int>(std::ceil(sh.y0 - 0.5)));
    const int r1 = std::min(win.row1 - 1, static_cast<int>(std::floor(sh.y1 - 0.5)));
    if (c0 > c1 || r0 > r1) continue;
    for (int ty = grid.tileRow(r0); ty <= grid.tileRow(r1); ++ty)
      for (int tx = grid.tileCol(c0); tx <= grid.tileCol(c1); ++tx)
        tiles[grid.index(ty, tx)].hulls.push_back(static_cast<uint32_t>(h));
  }
  FragmentLists lists(cam.width, cam.height, opt.pageSize, opt.allocGrid, opt.allocGrid,
                      static_cast<size_t>(opt.listBudgetMb * 1024.0 * 1024.0));
  report.generateMs += msSince(t0);

  std::vector<size_t> pending;
  for (size_t i = 0; i < tiles.size(); ++i)
    if (!tiles[i].hulls.empty()) pending.push_back(i);
  double fragments = 0, intervals = 0, overflowTiles = 0, waves = 0, maxExtent = 0, maxPerPixel = 0,
         ownBytes = 0;
  std::atomic<size_t> tilesCast{0};
  const size_t tilesToCast = pending.size();
  // One wave: generate, sort and cast the given tiles with `lists`; returns the tiles
  // whose fragments did not fit (nothing of them is kept).
  auto wave = [&](const std::vector<size_t>& which, FragmentLists& fl) {
    ++waves;
    // Generate, part 2: rasterize. A tile that runs out of pages is redone later.
    auto w0 = std::chrono::steady_clock::now();
    fl.reset();
    std::vector<uint8_t> failed(which.size(), 0);
    std::vector<uint64_t> tileFragments(which.size(), 0);
    tbb::parallel_for(size_t(0), which.size(), [&](size_t k) {
      Tile& t = tiles[which[k]];
      for (uint32_t h : t.hulls)
        if (!rasterizeHull(m, proj, hulls[h], t.row0, t.row1, t.col0, t.col1, fl,
                           tileFragments[k])) {
          failed[k] = 1;
          break;
        }
    });
    std::vector<size_t> ok, again;
    for (size_t k = 0; k < which.size(); ++k) {
      (failed[k] ? again : ok).push_back(which[k]);
      if (!failed[k]) fragments += static_cast<double>(tileFragments[k]);
    }
    maxExtent = std::max(maxExtent, static_cast<double>(fl.memoryExtent()));
    report.generateMs += msSince(w0);

    // Sort: per pixel, fragments to intervals in depth order.
    w0 = std::chrono::steady_clock::now();
    std::vector<double> tileMax(ok.size(), 0.0);
    tbb::parallel_for(size_t(0), ok.size(), [&](size_t k) {
      Tile& t = tiles[ok[k]];
      const int w = t.col1 - t.col0;
      const auto gather = [&](size_t p, std::vector<Fragment>& out) {
        fl.forEach(t.row0 + static_cast<int>(p) / w, t.col0 + static_cast<int>(p) % w,
                   [&](const Fragment& f) { out.push_back(f); });
      };
      t.intervals.clear();
      tileMax[k] =
          static_cast<double>(sortTile(static_cast<size_t>(t.row1 - t.row0) * w, gather,
                                       static_cast<float>(zNear), sort, t.intervals, t.begin));
    });
    for (size_t k = 0; k < ok.size(); ++k) {
      intervals += static_cast<double>(tiles[ok[k]].intervals.size());
      maxPerPixel = std::max(maxPerPixel, tileMax[k]);
    }
    report.sortMs += msSince(w0);

    // Cast: the kernel walks every pixel's intervals front to back.
    w0 = std::chrono::steady_clock::now();
    tbb::parallel_for(size_t(0), ok.size(), [&](size_t k) {
      Tile& t = tiles[ok[k]];
      castTile(*caster.walker(), t.row0, t.row1, t.col0, t.col1, t.begin, t.intervals);
      std::vector<Interval>().swap(t.intervals);
      if (setup.progress) setup.progress(double(++tilesCast) / double(tilesToCast));
    });
    report.castMs += msSince(w0);
    return again;
  };
  const size_t budget = static_cast<size_t>(opt.listBudgetMb * 1024.0 * 1024.0);
  while (!pending.empty()) {
    std::vector<size_t> again = wave(pending, lists);
    overflowTiles += static_cast<double>(again.size());
    if (!again.empty() && again.size() == pending.size()) {
      // Not one tile fits the shared budget: each gets lists of its own, with more
      // room each time it does not fit (counted as memory beyond the budget).
      for (size_t i : again) {
        const Tile& t = tiles[i];
        for (size_t room = 2 * budget;; room *= 2) {
          if (room > 64 * budget)
            throw std::runtime_error(fmt::format(
                "lists: the fragments of tile at row {} col {} need more than 64 times the list "
                "budget ({} MB)",
                t.row0, t.col0, opt.listBudgetMb));
          FragmentLists own(t.col1 - t.col0, t.row1 - t.row0, opt.pageSize, opt.allocGrid,
                            opt.allocGrid, room, t.row0, t.col0);
          if (wave({i}, own).empty()) {
            ownBytes = std::max(ownBytes, static_cast<double>(room));
            break;
          }
        }
      }
      again.clear();
    }
    pending = std::move(again);
  }
  report.counters["fragments"] = fragments;
  report.counters["intervals"] = intervals;
  report.counters["max_fragments_per_pixel"] = maxPerPixel;
  report.counters["list_waves"] = waves;
  report.counters["list_overflow_tiles"] = overflowTiles;
  report.counters["hulls_projected"] = static_cast<double>(hulls.size());
  report.memory["list_budget"] = static_cast<double>(lists.capacityBytes());
  report.memory["list_extent"] = maxExtent;
  report.memory["list_beyond_budget"] = ownBytes;
  // Fig. 8: unused entries of the buffer extent relative to the fragments stored.
  if (waves == 1 && fragments > 0)
    report.counters["list_memory_overhead"] = maxExtent / (fragments * sizeof(Fragment)) - 1.0;
}

}  // namespace igacast
