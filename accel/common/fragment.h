// A hull crossing of one pixel's ray, as the lists front end rasterizes it and the
// embree front end traces it (paper section 7).
#pragma once

#include <cstdint>

namespace igacast {

// 16 bytes, as in the paper: depth, surface with front/back/flat flags, face
// parameters of the hull point.
struct Fragment {
  float t;
  uint32_t surfaceAndFlags;
  float s, u;

  static constexpr uint32_t kBack = 1u << 31;
  static constexpr uint32_t kFlat = 1u << 30;
  uint32_t surface() const { return surfaceAndFlags & ~(kBack | kFlat); }
  bool back() const { return (surfaceAndFlags & kBack) != 0; }
  bool flat() const { return (surfaceAndFlags & kFlat) != 0; }
};
static_assert(sizeof(Fragment) == 16);

}  // namespace igacast
