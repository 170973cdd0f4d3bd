// The grid front end (after Uffinger et al. 2010, the paper's Fig. 14a): one regular
// grid over the parallelepipeds of every surface, built once per model; per pixel a
// 3D-DDA walk interleaved with the kernel (single pass). Culling by isovalue happens
// at traversal, as the paper argues a grid cannot focus on the cells of one isovalue.
#pragma once

#include "accel/common/parallelepiped_front_end.h"
#include "accel/grid/grid_build.h"

namespace igacast {

class GridFrontEnd : public ParallelepipedFrontEnd {
 public:
  const char* name() const override { return "grid"; }
  void render(const FrameSetup& setup, const PixelCaster& caster, FrontEndReport& report) override;

 protected:
  void buildStructure(const Model& model, const glm::dvec3& lo, const glm::dvec3& hi, double eps,
                      const FrontEndOptions& options) override;
  void reportStructure(FrontEndReport& report) const override;

 private:
  Grid grid_;
};

}  // namespace igacast
