#include "accel/grid/grid.h"

#include "accel/common/occupancy.h"
#include "accel/common/single_pass.h"
#include "accel/grid/grid_traverse.h"

namespace igacast {

void GridFrontEnd::buildStructure(const Model& model, const glm::dvec3& lo, const glm::dvec3& hi,
                                  double eps, const FrontEndOptions& options) {
  const int res = options.gridRes > 0 ? options.gridRes
                                      : autoGridResolution(lo, hi, model.parallelepipeds.size());
  buildGrid(model.parallelepipeds, lo, hi, res, eps, grid_);
}

void GridFrontEnd::reportStructure(FrontEndReport& report) const {
  report.counters["grid_res_x"] = grid_.res.x;
  report.counters["grid_res_y"] = grid_.res.y;
  report.counters["grid_res_z"] = grid_.res.z;
  report.counters["grid_cells"] = static_cast<double>(grid_.cellCount());
  report.counters["grid_entries"] = static_cast<double>(grid_.items.size());
  reportOccupancy(gridOccupancy(grid_), "grid_faces_per_cell", "grid_cells_with", report);
  report.memory["grid"] = static_cast<double>(grid_.bytes());
}

void GridFrontEnd::render(const FrameSetup& setup, const PixelCaster& caster,
                          FrontEndReport& report) {
  GridTraverser tr{&grid_};
  renderSinglePass(setup, caster, tr, proxies_, rendered_, "grid_cells", report);
}

}  // namespace igacast
