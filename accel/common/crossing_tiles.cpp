#include "accel/common/crossing_tiles.h"

#include <algorithm>
#include <atomic>
#include <chrono>

#include <tbb/parallel_for.h>

#include "accel/common/intervals.h"
#include "accel/common/tiles.h"
#include "accel/common/timing.h"

namespace igacast {

std::vector<CrossingTile> crossingTiles(const FrameSetup& setup) {
  const ScreenTiles grid(setup.window, setup.options.tileSize);
  std::vector<CrossingTile> tiles(grid.count());
  for (size_t i = 0; i < tiles.size(); ++i) {
    const PixelWindow w = grid.tile(i);
    tiles[i].row0 = w.row0, tiles[i].row1 = w.row1, tiles[i].col0 = w.col0, tiles[i].col1 = w.col1;
  }
  return tiles;
}

void sortAndCastCrossings(std::vector<CrossingTile>& tiles, const FrameSetup& setup,
                          const PixelCaster& caster, const std::string& memoryKey,
                          FrontEndReport& report) {
  const SortMethod sort = sortMethod(setup.options.sort);
  // Sort: crossings to intervals in depth order (the lists' pairing).
  auto t0 = std::chrono::steady_clock::now();
  std::vector<double> tileMax(tiles.size(), 0.0);
  tbb::parallel_for(size_t(0), tiles.size(), [&](size_t k) {
    CrossingTile& t = tiles[k];
    const std::vector<uint32_t> crossings = std::move(t.begin);  // into t.fragments
    const auto gather = [&](size_t p, std::vector<Fragment>& out) {
      out.insert(out.end(), t.fragments.begin() + crossings[p],
                 t.fragments.begin() + crossings[p + 1]);
    };
    tileMax[k] = static_cast<double>(sortTile(
        crossings.size() - 1, gather, static_cast<float>(setup.tNear), sort, t.intervals, t.begin));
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
    CrossingTile& t = tiles[k];
    castTile(*caster.walker(), t.row0, t.row1, t.col0, t.col1, t.begin, t.intervals);
    std::vector<Interval>().swap(t.intervals);
    if (setup.progress) setup.progress(double(++done) / double(tiles.size()));
  });
  report.castMs += msSince(t0);
  report.counters["fragments"] = fragments;
  report.counters["intervals"] = intervals;
  report.counters["max_fragments_per_pixel"] = maxPerPixel;
  report.memory[memoryKey] = peakBytes;
}

}  // namespace igacast
