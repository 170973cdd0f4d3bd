// The host side of options.glsl's KernelOptions buffer: the one writer of its layout
// (optInt[16] then optScalar[9 + 5 kMaxIsovalues], std430), for float or double.
#pragma once

#include <cstdint>
#include <type_traits>

#include "kernel/options.h"

namespace igacast::gpu {

inline constexpr int kOptInts = 16;
inline constexpr int kOptScalars = 9 + 5 * kMaxIsovalues;

template <class T>
struct PackedKernelOptions {
  int32_t ints[kOptInts] = {};
  T scalars[kOptScalars] = {};
};
static_assert(std::is_standard_layout_v<PackedKernelOptions<double>>);
static_assert(sizeof(PackedKernelOptions<float>) == 4 * (kOptInts + kOptScalars));
static_assert(sizeof(PackedKernelOptions<double>) == 4 * kOptInts + 8 * kOptScalars);

template <class T>
PackedKernelOptions<T> packKernelOptions(const KernelOptions<T>& o) {
  PackedKernelOptions<T> p;
  p.ints[0] = static_cast<int32_t>(o.faces);
  p.ints[1] = o.cubicCheck ? 1 : 0;
  p.ints[2] = static_cast<int32_t>(o.sampling);
  p.ints[3] = o.maxNewton;
  p.ints[4] = o.maxBisection;
  p.ints[5] = o.maxSamples;
  p.ints[6] = static_cast<int32_t>(o.boundary);
  p.ints[7] = o.isoCount;
  p.ints[8] = o.haveAttribute ? 1 : 0;
  p.scalars[0] = o.tmaxScale;
  p.scalars[1] = o.stepPx;
  p.scalars[2] = o.epsPx;
  p.scalars[3] = o.bisectPx;
  p.scalars[4] = o.domainSlack;
  p.scalars[5] = o.boundaryOpacity;
  p.scalars[6] = o.opacityCutoff;
  p.scalars[7] = o.legendLo;
  p.scalars[8] = o.legendHi;
  for (int i = 0; i < kMaxIsovalues; ++i) {
    const int b = 9 + 5 * i;
    p.scalars[b] = o.iso[i].value;
    p.scalars[b + 1] = o.iso[i].color.x;
    p.scalars[b + 2] = o.iso[i].color.y;
    p.scalars[b + 3] = o.iso[i].color.z;
    p.scalars[b + 4] = o.iso[i].opacity;
  }
  return p;
}

}  // namespace igacast::gpu
