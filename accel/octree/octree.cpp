#include "accel/octree/octree.h"

#include <chrono>

#include <fmt/format.h>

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
  report.buildMs +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  size_t kept = 0;
  for (uint8_t m : needed_) kept += m;
  report.counters["surfaces_rendered"] = static_cast<double>(kept);
  report.counters["surfaces_culled"] = static_cast<double>(needed_.size() - kept);
  const OctreeOccupancy occ = octreeOccupancy(tree_);
  report.counters["octree_nodes"] = static_cast<double>(tree_.nodes.size());
  report.counters["octree_leaves"] = static_cast<double>(occ.leaves);
  report.counters["octree_depth"] = tree_.depth;
  report.counters["octree_entries"] = static_cast<double>(tree_.items.size());
  report.counters["octree_faces_per_leaf_max"] = static_cast<double>(occ.max);
  report.counters["octree_faces_per_leaf_mean"] = occ.mean;
  for (size_t k = 0; k < occ.histogram.size(); ++k) {
    const std::string key = k == 0 ? std::string("octree_leaves_with_0_faces")
                                   : fmt::format("octree_leaves_with_{}_to_{}_faces",
                                                 uint64_t(1) << (k - 1), (uint64_t(1) << k) - 1);
    report.counters[key] = static_cast<double>(occ.histogram[k]);
  }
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
