#include "accel/common/box_front_end.h"

#include <chrono>

#include "accel/common/surfaces.h"
#include "accel/common/timing.h"

namespace igacast {

void BoxFrontEnd::build(Model& model, const FrameSetup& setup, FrontEndReport& report) {
  const auto t0 = std::chrono::steady_clock::now();
  buildBoxProxies(model, setup, proxies_);
  const double eps = 1e-9 * model.size;
  glm::dvec3 lo, hi;
  allBoxBounds(model.boxes, eps, lo, hi);
  buildStructure(model, lo, hi, eps, setup.options);
  rendered_ = renderedSurfaceMask(model, setup);
  report.buildMs += msSince(t0);
  size_t kept = 0;
  for (uint8_t m : rendered_) kept += m;
  reportSurfaces(kept, model, report);
  reportStructure(report);
  report.memory["box_proxies"] =
      static_cast<double>(proxies_.bytes() + model.boxes.size() * sizeof(Parallelepiped));
}

}  // namespace igacast
