// The octree front end: the grid's parallelepipeds in an octree (--octree-depth,
// --octree-leaf), traversed front to back and interleaved with the kernel as the
// same single-pass caster as the grid's; culling by isovalue at traversal.
#pragma once

#include <cstdint>
#include <vector>

#include "accel/accel.h"
#include "accel/common/box_proxies.h"
#include "accel/octree/octree_build.h"

namespace igacast {

class OctreeFrontEnd : public FrontEnd {
 public:
  const char* name() const override { return "octree"; }
  void build(Model& model, const FrameSetup& setup, FrontEndReport& report) override;
  void render(const FrameSetup& setup, const PixelCaster& caster, FrontEndReport& report) override;

 private:
  BoxProxies proxies_;
  Octree tree_;
  std::vector<uint8_t> needed_;
};

}  // namespace igacast
