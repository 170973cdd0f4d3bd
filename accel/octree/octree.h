// The octree front end: the grid's parallelepipeds in an octree (--octree-depth,
// --octree-leaf), traversed front to back and interleaved with the kernel as the
// same single-pass caster as the grid's; culling by isovalue at traversal.
#pragma once

#include "accel/common/parallelepiped_front_end.h"
#include "accel/octree/octree_build.h"

namespace igacast {

class OctreeFrontEnd : public ParallelepipedFrontEnd {
 public:
  const char* name() const override { return "octree"; }
  void render(const FrameSetup& setup, const PixelCaster& caster, FrontEndReport& report) override;

 protected:
  void buildStructure(const Model& model, const glm::dvec3& lo, const glm::dvec3& hi, double eps,
                      const FrontEndOptions& options) override;
  void reportStructure(FrontEndReport& report) const override;

 private:
  Octree tree_;
};

}  // namespace igacast
