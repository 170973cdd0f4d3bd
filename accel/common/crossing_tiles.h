// The multi-pass frame of the front ends that find each pixel's hull crossings by
// ray (embree with its BVH, brute without any structure): the window in screen tiles,
// the front end's own generate pass filling each tile's per-pixel crossings, then the
// shared sort pass (crossings to intervals, as lists pairs its fragments) and cast
// pass, with their timings and counters.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "accel/accel.h"
#include "accel/common/fragment.h"

namespace igacast {

struct CrossingTile {
  int row0, row1, col0, col1;
  std::vector<Fragment> fragments;  // generate: every pixel's crossings, row-major
  std::vector<uint32_t> begin;      // per pixel plus one, into fragments, then intervals
  std::vector<Interval> intervals;  // sort: per pixel, in depth order
};

// The tiles of setup.window (ScreenTiles), empty.
std::vector<CrossingTile> crossingTiles(const FrameSetup& setup);

// Sort and cast of generated tiles: adds sortMs and castMs, the counters fragments,
// intervals and max_fragments_per_pixel, and memory[memoryKey] (the tiles' peak
// bytes of crossings and intervals).
void sortAndCastCrossings(std::vector<CrossingTile>& tiles, const FrameSetup& setup,
                          const PixelCaster& caster, const std::string& memoryKey,
                          FrontEndReport& report);

}  // namespace igacast
