#include <stdexcept>

#include <fmt/format.h>

#include "accel/accel.h"
#include "accel/lists/lists.h"

namespace igacast {

std::vector<std::string> frontEndNames() {
  return {"lists"};
}

std::unique_ptr<FrontEnd> makeFrontEnd(const std::string& name) {
  if (name == "lists") return std::make_unique<ListsFrontEnd>();
  std::string valid;
  for (const auto& n : frontEndNames()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument(fmt::format("unknown front end '{}' (valid: {})", name, valid));
}

}  // namespace igacast
