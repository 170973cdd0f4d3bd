// The grid front end (after Uffinger et al. 2010, the paper's Fig. 14a): one regular
// grid over the parallelepipeds of every surface, built once per model; per pixel a
// 3D-DDA walk interleaved with the kernel (single pass). Culling by isovalue happens
// at traversal, as the paper argues a grid cannot focus on the cells of one isovalue.
#pragma once

#include <cstdint>
#include <vector>

#include "accel/accel.h"
#include "accel/common/box_proxies.h"
#include "accel/grid/grid_build.h"

namespace igacast {

class GridFrontEnd : public FrontEnd {
 public:
  const char* name() const override { return "grid"; }
  void build(Model& model, const FrameSetup& setup, FrontEndReport& report) override;
  void render(const FrameSetup& setup, const PixelCaster& caster, FrontEndReport& report) override;

 private:
  BoxProxies proxies_;
  Grid grid_;
  std::vector<uint8_t> needed_;  // per surface: survives culling
};

}  // namespace igacast
