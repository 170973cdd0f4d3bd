#include "accel/common/report.h"

#include <fmt/format.h>

namespace igacast {

std::vector<uint32_t> renderedSurfaces(const Model& model, const FrameSetup& setup) {
  if (setup.options.cull)
    return neededSurfaces(model, setup.attribute, setup.isovalues, setup.boundary);
  std::vector<uint32_t> all(model.faces.surfaces.size());
  for (size_t s = 0; s < all.size(); ++s) all[s] = static_cast<uint32_t>(s);
  return all;
}

void reportSurfaces(size_t rendered, const Model& model, FrontEndReport& report) {
  report.counters["surfaces_rendered"] = static_cast<double>(rendered);
  report.counters["surfaces_culled"] = static_cast<double>(model.faces.surfaces.size() - rendered);
}

void reportOccupancy(const Occupancy& o, const std::string& per, const std::string& with,
                     FrontEndReport& report) {
  report.counters[per + "_max"] = static_cast<double>(o.max);
  report.counters[per + "_mean"] = o.mean;
  for (size_t k = 0; k < o.histogram.size(); ++k) {
    const std::string key = k == 0 ? with + "_0_faces"
                                   : fmt::format("{}_{}_to_{}_faces", with, uint64_t(1) << (k - 1),
                                                 (uint64_t(1) << k) - 1);
    report.counters[key] = static_cast<double>(o.histogram[k]);
  }
}

}  // namespace igacast
