// The lists front end: the paper's method (sections 6.1-6.2 and 7). Multi-pass as in
// Fig. 3: generate (rasterize the hulls of the surfaces that survive culling into
// per-pixel fragment lists), sort (fragments to intervals in depth order), cast (the
// kernel walks each pixel's intervals). Screen tiles run in parallel (TBB). Tiles
// whose fragments do not fit the budget are rendered again in a later wave, so no
// fragment is ever lost.
#pragma once

#include <vector>

#include "accel/accel.h"

namespace igacast {

class ListsFrontEnd : public FrontEnd {
 public:
  const char* name() const override { return "lists"; }
  void build(Model& model, const FrameSetup& setup, FrontEndReport& report) override;
  void render(const FrameSetup& setup, const PixelCaster& caster, FrontEndReport& report) override;

 private:
  std::vector<uint32_t> surfaces_;  // the surfaces to rasterize
};

}  // namespace igacast
