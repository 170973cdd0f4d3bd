#include <stdexcept>

#include <fmt/format.h>

#include "accel/accel.h"
#include "accel/embree/embree.h"
#include "accel/grid/grid.h"
#include "accel/lists/lists.h"
#include "accel/octree/octree.h"

namespace igacast {

std::vector<std::string> frontEndNames() {
  return {"lists", "grid", "octree", "embree"};
}

std::unique_ptr<FrontEnd> makeFrontEnd(const std::string& name) {
  if (name == "lists") return std::make_unique<ListsFrontEnd>();
  if (name == "grid") return std::make_unique<GridFrontEnd>();
  if (name == "octree") return std::make_unique<OctreeFrontEnd>();
  if (name == "embree") return std::make_unique<EmbreeFrontEnd>();
  std::string valid;
  for (const auto& n : frontEndNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument(fmt::format("unknown front end '{}' (valid: {})", name, valid));
}

}  // namespace igacast
