// A hull crossing of one pixel's ray, as the lists front end rasterizes it and the
// embree front end traces it (paper section 7).
#pragma once

#include <cmath>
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

// The fragment of a ray's crossing at depth t (double) of a hull triangle of
// `surface` at face parameters st: the depth conservative in float as the rasterizer
// stores it (entries rounded down, exits up), a flat hull's crossing neither front nor
// back. For the front ends that find crossings by ray (embree, brute).
inline Fragment crossingFragment(double t, bool back, bool flat, uint32_t surface, double s,
                                 double u) {
  back = back && !flat;
  float tf = static_cast<float>(t);
  if (!back && static_cast<double>(tf) > t) tf = std::nextafter(tf, -INFINITY);
  if (back && static_cast<double>(tf) < t) tf = std::nextafter(tf, INFINITY);
  const uint32_t flags = surface | (flat ? Fragment::kFlat : back ? Fragment::kBack : 0u);
  return {tf, flags, static_cast<float>(s), static_cast<float>(u)};
}

}  // namespace igacast
