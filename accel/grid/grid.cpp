#include "accel/grid/grid.h"

#include <chrono>

#include "accel/common/report.h"
#include "accel/common/single_pass.h"
#include "accel/grid/grid_traverse.h"

namespace igacast {

void GridFrontEnd::build(Model& model, const FrameSetup& setup, FrontEndReport& report) {
  const auto t0 = std::chrono::steady_clock::now();
  buildBoxProxies(model, setup, proxies_);
  const double eps = 1e-9 * model.size;
  glm::dvec3 lo, hi;
  allBoxBounds(model.boxes, eps, lo, hi);
  const int res = setup.options.gridRes > 0 ? setup.options.gridRes
                                            : autoGridResolution(lo, hi, model.boxes.size());
  buildGrid(model.boxes, lo, hi, res, eps, grid_);
  needed_ = neededSurfaceMask(model, setup);
  report.buildMs += msSince(t0);
  size_t kept = 0;
  for (uint8_t m : needed_) kept += m;
  reportSurfaces(kept, model, report);
  report.counters["grid_res_x"] = grid_.res.x;
  report.counters["grid_res_y"] = grid_.res.y;
  report.counters["grid_res_z"] = grid_.res.z;
  report.counters["grid_cells"] = static_cast<double>(grid_.cellCount());
  report.counters["grid_entries"] = static_cast<double>(grid_.items.size());
  reportOccupancy(gridOccupancy(grid_), "grid_faces_per_cell", "grid_cells_with", report);
  report.memory["grid"] = static_cast<double>(grid_.bytes());
  report.memory["box_proxies"] =
      static_cast<double>(proxies_.bytes() + model.boxes.size() * sizeof(Parallelepiped));
}

void GridFrontEnd::render(const FrameSetup& setup, const PixelCaster& caster,
                          FrontEndReport& report) {
  GridTraverser tr{&grid_};
  renderSinglePass(setup, caster, tr, proxies_, needed_, "grid_cells", report);
}

}  // namespace igacast
