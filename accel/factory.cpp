#include <stdexcept>

#include <fmt/format.h>

#include "accel/accel.h"
#include "accel/brute/brute.h"
#include "accel/embree/embree.h"
#include "accel/grid/grid.h"
#include "accel/lists/lists.h"
#include "accel/octree/octree.h"
#include "accel/registry.h"

namespace igacast {

namespace {

template <class T>
std::unique_ptr<FrontEnd> make() {
  return std::make_unique<T>();
}

}  // namespace

const std::vector<FrontEndEntry>& frontEndRegistry() {
  static const std::vector<FrontEndEntry> table = {
      {"lists", &make<ListsFrontEnd>,
       "the paper's: rasterized hulls into per-pixel fragment lists (multi-pass)",
       "tileSize pageSize allocGrid listBudgetMb cull sort", false, "hulls"},
      {"grid", &make<GridFrontEnd>, "a regular grid of face parallelepipeds, 3D-DDA (single-pass)",
       "tileSize gridRes cull hullGuesses", true, "parallelepipeds"},
      {"octree", &make<OctreeFrontEnd>, "the face parallelepipeds in an octree (single-pass)",
       "tileSize octreeDepth octreeLeaf cull hullGuesses", true, "parallelepipeds"},
      {"embree", &make<EmbreeFrontEnd>, "an Embree BVH over the lists' hulls (multi-pass)",
       "tileSize cull sort", false, "hulls"},
      {"brute", &make<BruteFrontEnd>,
       "every hull triangle against every ray, no structure: the slow reference (multi-pass)",
       "tileSize cull sort", false, "hulls", true},
  };
  return table;
}

const FrontEndEntry* findFrontEnd(const std::string& name) {
  for (const FrontEndEntry& e : frontEndRegistry())
    if (name == e.name) return &e;
  return nullptr;
}

std::vector<std::string> frontEndNames() {
  std::vector<std::string> names;
  for (const FrontEndEntry& e : frontEndRegistry()) names.emplace_back(e.name);
  return names;
}

std::string defaultFrontEnd() {
  return frontEndRegistry().front().name;
}

std::string frontEndDescriptions() {
  std::string d;
  for (const FrontEndEntry& e : frontEndRegistry())
    d += fmt::format("{:<8} {} [reads: {}]\n", e.name, e.help, e.reads);
  return d;
}

std::unique_ptr<FrontEnd> makeFrontEnd(const std::string& name) {
  if (const FrontEndEntry* e = findFrontEnd(name)) return e->make();
  std::string valid;
  for (const auto& n : frontEndNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument(fmt::format("unknown front end '{}' (valid: {})", name, valid));
}

}  // namespace igacast
