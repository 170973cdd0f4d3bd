#include "accel/octree/octree.h"

#include <chrono>

#include "accel/common/report.h"
#include "accel/common/single_pass.h"
#include "accel/octree/octree_traverse.h"

namespace igacast {

void OctreeFrontEnd::build(Model& model, const FrameSetup& setup, FrontEndReport& report) {
  const auto t0 = std::chrono::steady_clock::now();
  buildBoxProxies(model, setup, proxies_);
  const double eps = 1e-9 * model.size;
  glm::dvec3 lo, hi;
  allBoxBounds(model.boxes, eps, lo, hi);
  buildOctree(model.boxes, lo, hi, setup.options.octreeDepth, setup.options.octreeLeaf, eps, tree_);
  needed_ = neededSurfaceMask(model, setup);
  report.buildMs += msSince(t0);
  size_t kept = 0;
  for (uint8_t m : needed_) kept += m;
  reportSurfaces(kept, model, report);
  const Occupancy occ = octreeOccupancy(tree_);
  report.counters["octree_nodes"] = static_cast<double>(tree_.nodes.size());
  report.counters["octree_leaves"] = static_cast<double>(occ.buckets);
  report.counters["octree_depth"] = tree_.depth;
  report.counters["octree_entries"] = static_cast<double>(tree_.items.size());
  reportOccupancy(occ, "octree_faces_per_leaf", "octree_leaves_with", report);
  report.memory["octree"] = static_cast<double>(tree_.bytes());
  report.memory["box_proxies"] =
      static_cast<double>(proxies_.bytes() + model.boxes.size() * sizeof(Parallelepiped));
}

void OctreeFrontEnd::render(const FrameSetup& setup, const PixelCaster& caster,
                            FrontEndReport& report) {
  OctreeTraverser tr{&tree_};
  renderSinglePass(setup, caster, tr, proxies_, needed_, "octree_nodes", report);
}

}  // namespace igacast
