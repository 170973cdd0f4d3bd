// Convex hull of a face's control points (paper section 4, QuickHull [1]), computed
// by CGAL in its own translation unit (hull_cgal.cpp) so that CGAL's flags and
// libraries stay out of everything else.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace igacast {

struct HullResult {
  std::vector<int> vertices;  // indices of the input points on the hull
  std::vector<std::array<uint32_t, 3>>
      triangles;       // into `vertices`, outward (CCW seen from outside)
  bool flat = false;   // coplanar within the tolerance: a fan of the polygon, CCW seen
                       // from the plane normal, one side only
  bool valid = false;  // false for collinear (or fewer than 3 distinct) points
};

// flatTolerance: points within this distance of one plane make a polygon.
HullResult convexHull(const glm::dvec3* points, int count, double flatTolerance);

}  // namespace igacast
