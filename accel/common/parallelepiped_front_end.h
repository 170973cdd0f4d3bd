// What the two box front ends (grid and octree) share: the parallelepipeds of every
// surface and their parameter maps, the bounds of all of them, the mask of the
// surfaces the frame renders (culling at traversal), the build timing and the
// counters; each adds only its spatial structure (buildStructure, reportStructure)
// and the traverser it renders with (single_pass.h).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "accel/accel.h"
#include "accel/common/parallelepipeds.h"

namespace igacast {

class ParallelepipedFrontEnd : public FrontEnd {
 public:
  void build(Model& model, const FrameSetup& setup, FrontEndReport& report) final;

 protected:
  // The structure over model.parallelepipeds inside [lo, hi] (every box's bounds grown by eps).
  virtual void buildStructure(const Model& model, const glm::dvec3& lo, const glm::dvec3& hi,
                              double eps, const FrontEndOptions& options) = 0;
  // Its counters and memory.
  virtual void reportStructure(FrontEndReport& report) const = 0;

  ParallelepipedProxies proxies_;
  std::vector<uint8_t> rendered_;  // per surface: renderedSurfaceMask
};

}  // namespace igacast
