// How the command line, scene files, the stats JSON and EXR headers spell the
// kernel's and the renderer's enumerations: one table each, indexed by the value.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "kernel/options.h"
#include "render/renderer.h"

namespace igacast {

inline constexpr const char* kFaceMethodNames[] = {"rootiso", "heuristic"};
inline constexpr const char* kSamplingMethodNames[] = {"adaptive", "equidistant"};
inline constexpr const char* kBoundaryModeNames[] = {"opaque", "transparent", "off"};
inline constexpr const char* kPrecisionNames[] = {"float", "double"};
inline constexpr const char* kDeviceNames[] = {"cpu", "vulkan"};
inline constexpr const char* kCpuKernelNames[] = {"scalar", "simd"};

template <size_t N>
inline const char* nameOf(const char* const (&names)[N], int value) {
  return value >= 0 && static_cast<size_t>(value) < N ? names[value] : "?";
}

// The value whose name is s, or -1.
template <size_t N>
inline int valueOf(const char* const (&names)[N], std::string_view s) {
  for (size_t i = 0; i < N; ++i)
    if (s == names[i]) return static_cast<int>(i);
  return -1;
}

// "a, b or c" for messages, "a | b | c" for help.
template <size_t N>
inline std::string nameList(const char* const (&names)[N], const char* sep = ", ",
                            const char* last = " or ") {
  std::string r;
  for (size_t i = 0; i < N; ++i) r += std::string(i == 0 ? "" : i + 1 == N ? last : sep) + names[i];
  return r;
}

inline const char* boundaryName(BoundaryMode b) {
  return nameOf(kBoundaryModeNames, static_cast<int>(b));
}
inline const char* precisionName(Precision p) {
  return nameOf(kPrecisionNames, static_cast<int>(p));
}
inline const char* deviceName(Device d) {
  return nameOf(kDeviceNames, static_cast<int>(d));
}
inline const char* cpuKernelName(CpuKernel k) {
  return nameOf(kCpuKernelNames, static_cast<int>(k));
}

}  // namespace igacast
