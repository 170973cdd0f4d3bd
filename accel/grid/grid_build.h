// The regular grid of the grid front end (after Uffinger et al. 2010): the model's
// bounding box cut into res.x x res.y x res.z equal cells, each listing the parallelepipeds that
// overlap it (an exact separating-axis test, so a long thin box is not entered into
// every cell of its axis-aligned bounds). The builder sees only parallelepipeds.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "accel/common/occupancy.h"
#include "model/proxies.h"

namespace igacast {

struct Grid {
  glm::dvec3 lo{0.0}, hi{0.0};
  glm::ivec3 res{0};
  glm::dvec3 cell{0.0};         // size of one grid cell
  std::vector<uint64_t> begin;  // per grid cell, plus one: range in `items`
  std::vector<uint32_t> items;  // box indices, ascending within a grid cell

  size_t cellCount() const { return static_cast<size_t>(res.x) * res.y * res.z; }
  size_t index(int x, int y, int z) const {
    return (static_cast<size_t>(z) * res.y + y) * res.x + x;
  }
  size_t bytes() const { return begin.size() * sizeof(uint64_t) + items.size() * sizeof(uint32_t); }
};

// Cells along the longest side of [lo, hi] for `parallelepipeds` parallelepipeds when none is asked
// for: about `cellsPerBox` grid cells per box (documented in the README as the default).
inline constexpr double kGridCellsPerBox = 1.0;
int autoGridResolution(const glm::dvec3& lo, const glm::dvec3& hi, size_t parallelepipeds);

// Grid cells per axis of [lo, hi] with `longest` cells along its longest side (the
// others in proportion, at least one).
glm::ivec3 gridResolution(const glm::dvec3& lo, const glm::dvec3& hi, int longest);

// Bytes per grid cell while the grid is built (count, begin, cursor), besides the
// entries: what `--grid-res` is checked against before a build.
inline constexpr size_t kGridBuildBytesPerCell = sizeof(uint32_t) + 2 * sizeof(uint64_t);

// Builds the grid over [lo, hi] with `longest` cells along its longest side (the
// others in proportion, at least one); parallelepipeds are entered into every grid cell they
// overlap, grown by eps.
void buildGrid(const std::vector<Parallelepiped>& parallelepipeds, const glm::dvec3& lo,
               const glm::dvec3& hi, int longest, double eps, Grid& grid);

// Faces per grid cell (accel/common/occupancy.h).
Occupancy gridOccupancy(const Grid& grid);

}  // namespace igacast
