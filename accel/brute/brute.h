// The brute front end, the slow reference the others are checked against: no
// acceleration structure at all. Every pixel's ray is tested against every triangle of
// every rendered surface's convex hull (the triangles lists rasterizes and embree
// traces), in double, by the plain Moeller-Trumbore test; the crossings are the lists'
// fragments, paired and sorted by the shared fragmentsToIntervals and cast by castTile.
// Multi-pass per screen tile like embree: generate, sort, cast. Cost: pixels x triangles.
#pragma once

#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "accel/accel.h"

namespace igacast {

// One hull triangle with what the test needs, in double.
struct BruteTriangle {
  glm::dvec3 a, e1, e2;          // vertex 0 and the edges to vertices 1 and 2
  std::array<glm::dvec2, 3> uv;  // face parameters of the three vertices
  uint32_t surface;
  bool flat;  // of a flat hull (a polygon): its crossings are front and back at once
};

class BruteFrontEnd : public FrontEnd {
 public:
  const char* name() const override { return "brute"; }
  void build(Model& model, const FrameSetup& setup, FrontEndReport& report) override;
  void render(const FrameSetup& setup, const PixelCaster& caster, FrontEndReport& report) override;

 private:
  std::vector<BruteTriangle> triangles_;
};

}  // namespace igacast
