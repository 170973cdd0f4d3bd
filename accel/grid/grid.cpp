#include "accel/grid/grid.h"

#include <chrono>

#include <fmt/format.h>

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
  report.buildMs +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  size_t kept = 0;
  for (uint8_t m : needed_) kept += m;
  report.counters["surfaces_rendered"] = static_cast<double>(kept);
  report.counters["surfaces_culled"] = static_cast<double>(needed_.size() - kept);
  report.counters["grid_res_x"] = grid_.res.x;
  report.counters["grid_res_y"] = grid_.res.y;
  report.counters["grid_res_z"] = grid_.res.z;
  report.counters["grid_cells"] = static_cast<double>(grid_.cellCount());
  report.counters["grid_entries"] = static_cast<double>(grid_.items.size());
  const GridOccupancy occ = gridOccupancy(grid_);
  report.counters["grid_faces_per_cell_max"] = static_cast<double>(occ.max);
  report.counters["grid_faces_per_cell_mean"] = occ.mean;
  for (size_t k = 0; k < occ.histogram.size(); ++k) {
    const std::string key = k == 0 ? std::string("grid_cells_with_0_faces")
                                   : fmt::format("grid_cells_with_{}_to_{}_faces",
                                                 uint64_t(1) << (k - 1), (uint64_t(1) << k) - 1);
    report.counters[key] = static_cast<double>(occ.histogram[k]);
  }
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
