// The parallelepiped proxies of the grid and octree front ends (after Uffinger et al.
// 2010): per surface the oriented box of its face's control points (model/proxies.h),
// the analytic ray test, and a face-parameter guess at the ray's entry and exit
// points, from an affine fit of the control points' parameters over the box's plane.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "accel/accel.h"
#include "kernel/scene.h"
#include "model/model.h"

namespace igacast {

// st ~ m * (c0, c1) + b, where (c0, c1) are the box coordinates along its first two
// axes (the face's chord directions).
struct StMap {
  glm::dmat2 m{1.0};
  glm::dvec2 b{0.0};
};

struct ParallelepipedProxies {
  const Model* model = nullptr;
  const std::vector<Parallelepiped>* parallelepipeds = nullptr;
  const HullSet* hulls = nullptr;  // guesses from the hulls (FrontEndOptions::hullGuesses)
  std::vector<StMap> st;           // per surface

  size_t size() const { return parallelepipeds->size(); }
  const Parallelepiped& parallelepiped(uint32_t s) const { return (*parallelepipeds)[s]; }
  size_t bytes() const { return st.size() * sizeof(StMap); }
};

// Fits the parameter maps of every surface (TBB over surfaces). With hull guesses,
// computes the hulls of the surfaces the setup renders.
void buildParallelepipedProxies(Model& model, const FrameSetup& setup,
                                ParallelepipedProxies& proxies);

// Where the ray o + t d is inside the box: [t0, t1], false if it misses (or the
// interval ends before 0). Slabs in the box's frame.
struct ParallelepipedHit {
  double t0, t1;
  bool hit;
};
inline ParallelepipedHit intersectRayParallelepiped(const Parallelepiped& b, const glm::dvec3& o,
                                                    const glm::dvec3& d) {
  const glm::dvec3 q = o - b.center;
  ParallelepipedHit r{0.0, 1e300, false};
  for (int k = 0; k < 3; ++k) {
    const double ok = glm::dot(q, b.axis[k]), dk = glm::dot(d, b.axis[k]);
    if (dk == 0.0) {
      if (ok < -b.half[k] || ok > b.half[k]) return r;
      continue;
    }
    const double inv = 1.0 / dk;
    double ta = (-b.half[k] - ok) * inv, tb = (b.half[k] - ok) * inv;
    if (ta > tb) std::swap(ta, tb);
    r.t0 = std::max(r.t0, ta);
    r.t1 = std::min(r.t1, tb);
    if (r.t0 > r.t1) return r;
  }
  r.hit = true;
  return r;
}

// The interval handed to the kernel: [t0, t1] widened to the enclosing floats, with
// the fitted face parameters of the entry and exit points (Uffinger et al.), or with
// hull guesses, those of the ray's first and last crossing of the surface's hull
// (the fit where the ray passes the hull, as it may on an edge).
Interval parallelepipedInterval(const ParallelepipedProxies& p, uint32_t surface,
                                const glm::dvec3& o, const glm::dvec3& d,
                                const ParallelepipedHit& h);

// Whether the box overlaps the axis-aligned box [lo, hi] (separating axes: the three
// world axes, the box's three, and their nine cross products), both grown by eps.
bool parallelepipedOverlapsBox(const Parallelepiped& b, const glm::dvec3& lo, const glm::dvec3& hi,
                               double eps);

// The axis-aligned bounding box of a parallelepiped.
void parallelepipedBounds(const Parallelepiped& b, glm::dvec3& lo, glm::dvec3& hi);

// The bounds of all the parallelepipeds, grown by eps: the domain of a grid or octree, so that
// every crossing of a box lies inside it (an oriented box sticks out of the model's
// bounding box at its corners).
void parallelepipedBounds(const std::vector<Parallelepiped>& parallelepipeds, double eps,
                          glm::dvec3& lo, glm::dvec3& hi);

}  // namespace igacast
