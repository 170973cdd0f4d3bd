#include "accel/common/surfaces.h"

namespace igacast {

std::vector<uint32_t> renderedSurfaces(const Model& model, const FrameSetup& setup) {
  if (setup.options.cull)
    return renderedSurfaces(model, setup.attribute, setup.isovalues, setup.boundary);
  std::vector<uint32_t> all(model.faces.surfaces.size());
  for (size_t s = 0; s < all.size(); ++s) all[s] = static_cast<uint32_t>(s);
  return all;
}

std::vector<uint8_t> renderedSurfaceMask(const Model& model, const FrameSetup& setup) {
  std::vector<uint8_t> mask(model.faces.surfaces.size(), 0);
  for (uint32_t s : renderedSurfaces(model, setup)) mask[s] = 1;
  return mask;
}

void reportSurfaces(size_t rendered, const Model& model, FrontEndReport& report) {
  report.counters["surfaces_rendered"] = static_cast<double>(rendered);
  report.counters["surfaces_culled"] = static_cast<double>(model.faces.surfaces.size() - rendered);
}

}  // namespace igacast
