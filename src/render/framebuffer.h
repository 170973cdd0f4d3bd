// The per-pixel outputs of a render, one float32 plane per EXR channel (DESIGN.md):
// R G B A (premultiplied), Z (first hit), kind (0 miss, 1 boundary, 2 isosurface),
// N.X N.Y N.Z, cell, u v w, evals, Ziso (first isosurface hit).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace igacast {

enum Channel : int {
  kR,
  kG,
  kB,
  kA,
  kZ,
  kKind,
  kNX,
  kNY,
  kNZ,
  kCell,
  kU,
  kV,
  kW,
  kEvals,
  kZiso,
  kChannelCount
};

inline constexpr std::array<const char*, kChannelCount> kChannelNames = {
    "R", "G", "B", "A", "Z", "kind", "N.X", "N.Y", "N.Z", "cell", "u", "v", "w", "evals", "Ziso"};

struct Framebuffer {
  int width = 0, height = 0;
  std::array<std::vector<float>, kChannelCount> plane;
  // Z and Ziso at the kernel's precision, or in double from the truth (not written to
  // EXR: float32 cannot hold the agreement between front ends that the tests check).
  std::vector<double> depth, depthIso;

  void resize(int w, int h);  // misses everywhere: Z and Ziso +inf, cell -1
  float& at(Channel c, int row, int col) {
    return plane[c][static_cast<size_t>(row) * width + col];
  }
  float at(Channel c, int row, int col) const {
    return plane[c][static_cast<size_t>(row) * width + col];
  }
};

// Bytes of one pixel in a Framebuffer: every channel plane and the two double depths.
inline constexpr size_t kFramebufferBytesPerPixel =
    kChannelCount * sizeof(float) + 2 * sizeof(double);

// Channel index by EXR name, -1 if unknown.
int channelIndex(const std::string& name);

}  // namespace igacast
