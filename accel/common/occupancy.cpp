#include "accel/common/occupancy.h"

#include <fmt/format.h>

namespace igacast {

void reportOccupancy(const Occupancy& o, const std::string& per, const std::string& with,
                     FrontEndReport& report) {
  report.counters[per + "_max"] = static_cast<double>(o.max);
  report.counters[per + "_mean"] = o.mean;
  for (size_t k = 0; k < o.histogram.size(); ++k) {
    const std::string key = k == 0 ? with + "_0_faces"
                                   : fmt::format("{}_{}_to_{}_faces", with, uint64_t(1) << (k - 1),
                                                 (uint64_t(1) << k) - 1);
    report.counters[key] = static_cast<double>(o.histogram[k]);
  }
}

}  // namespace igacast
