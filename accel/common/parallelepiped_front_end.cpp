#include "accel/common/parallelepiped_front_end.h"

#include <chrono>

#include "accel/common/surfaces.h"
#include "accel/common/timing.h"

namespace igacast {

void ParallelepipedFrontEnd::build(Model& model, const FrameSetup& setup, FrontEndReport& report) {
  const auto t0 = std::chrono::steady_clock::now();
  buildParallelepipedProxies(model, setup, proxies_);
  const double eps = 1e-9 * model.size;
  glm::dvec3 lo, hi;
  parallelepipedBounds(model.parallelepipeds, eps, lo, hi);
  buildStructure(model, lo, hi, eps, setup.options);
  rendered_ = renderedSurfaceMask(model, setup);
  report.buildMs += msSince(t0);
  size_t kept = 0;
  for (uint8_t m : rendered_) kept += m;
  reportSurfaces(kept, model, report);
  reportStructure(report);
  report.memory["box_proxies"] =
      static_cast<double>(proxies_.bytes() + model.parallelepipeds.size() * sizeof(Parallelepiped));
}

}  // namespace igacast
