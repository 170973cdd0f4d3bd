// Pass timings of the front ends (FrontEndReport's *Ms), wall clock in milliseconds.
#pragma once

#include <chrono>

namespace igacast {

inline double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace igacast
