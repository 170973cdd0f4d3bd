// Per-surface proxies: the convex hull of the face's control points (for the lists
// and embree front ends, with face parameters per hull vertex for initial guesses,
// paper 6.1.2 and [23]) and an oriented box (a parallelepiped, for grid and octree,
// after Uffinger et al.). Both contain every control point, hence the face.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "model/faces.h"

namespace igacast {

// Box with orthonormal axes: {center + sum_k c_k axis[k] : |c_k| <= half[k]}.
struct Parallelepiped {
  glm::dvec3 center{0.0};
  glm::dmat3 axis{1.0};  // axis[k] is column k
  glm::dvec3 half{0.0};

  bool contains(const glm::dvec3& p, double eps = 0.0) const {
    const glm::dvec3 d = p - center;
    for (int k = 0; k < 3; ++k)
      if (std::abs(glm::dot(d, axis[k])) > half[k] + eps) return false;
    return true;
  }
};

// One parallelepiped per surface (FaceSet::surfaces).
void computeParallelepipeds(const CellSet& cells, const FaceSet& faces,
                            std::vector<Parallelepiped>& parallelepipeds);

// Hulls are computed on demand: a render needs those of the outer surfaces and of the
// surfaces of cells whose attribute bounds hold an isovalue.
struct HullSet {
  std::vector<int32_t> of;                 // per surface: hull index, -1 if not computed
  std::vector<uint32_t> surface;           // per hull
  std::vector<uint32_t> vertexBegin{0};    // per hull, plus one
  std::vector<uint32_t> triangleBegin{0};  // per hull, plus one
  std::vector<glm::dvec3> position;
  std::vector<glm::dvec2> uv;                      // face parameters (s, t) of the primary face
  std::vector<std::array<uint32_t, 3>> triangles;  // hull-local vertex indices, outward
  std::vector<uint8_t> flat;                       // per hull: coplanar control points (a polygon)

  size_t count() const { return surface.size(); }
};

// Adds the hulls of the given surfaces that are missing (TBB over surfaces); returns
// how many were added. Faces flat within flatTolerance get a polygon (flat = 1).
size_t computeHulls(const CellSet& cells, const FaceSet& faces,
                    const std::vector<uint32_t>& surfaces, double flatTolerance, HullSet& hulls);

}  // namespace igacast
