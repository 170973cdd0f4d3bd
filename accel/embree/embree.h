// The embree front end, the modern CPU baseline: an Embree BVH over the same convex
// hulls that the lists front end rasterizes, so that its intervals are the lists'
// and only "ray tracing the hulls" differs from "rasterizing them". Multi-pass per
// screen tile like lists: generate (trace every pixel's ray, collecting every hull
// crossing), sort (crossings to intervals, as lists pairs fragments), cast.
#pragma once

#include <memory>
#include <vector>

#include "accel/accel.h"
#include "accel/embree/embree_scene.h"

namespace igacast {

class EmbreeFrontEnd : public FrontEnd {
 public:
  const char* name() const override { return "embree"; }
  void build(Model& model, const FrameSetup& setup, FrontEndReport& report) override;
  void render(const FrameSetup& setup, const PixelCaster& caster, FrontEndReport& report) override;

 private:
  std::vector<uint32_t> surfaces_;
  std::unique_ptr<EmbreeScene> scene_;
};

}  // namespace igacast
