#include "accel/octree/octree.h"

#include "accel/common/occupancy.h"
#include "accel/common/single_pass.h"
#include "accel/octree/octree_traverse.h"

namespace igacast {

void OctreeFrontEnd::buildStructure(const Model& model, const glm::dvec3& lo, const glm::dvec3& hi,
                                    double eps, const FrontEndOptions& options) {
  buildOctree(model.parallelepipeds, lo, hi, options.octreeDepth, options.octreeLeaf, eps, tree_);
}

void OctreeFrontEnd::reportStructure(FrontEndReport& report) const {
  const Occupancy occ = octreeOccupancy(tree_);
  report.counters["octree_nodes"] = static_cast<double>(tree_.nodes.size());
  report.counters["octree_leaves"] = static_cast<double>(occ.buckets);
  report.counters["octree_depth"] = tree_.depth;
  report.counters["octree_entries"] = static_cast<double>(tree_.items.size());
  reportOccupancy(occ, "octree_faces_per_leaf", "octree_leaves_with", report);
  report.memory["octree"] = static_cast<double>(tree_.bytes());
}

void OctreeFrontEnd::render(const FrameSetup& setup, const PixelCaster& caster,
                            FrontEndReport& report) {
  OctreeTraverser tr{&tree_};
  renderSinglePass(setup, caster, tr, proxies_, rendered_, "octree_nodes", report);
}

}  // namespace igacast
