#include "render/framebuffer.h"

#include <limits>

namespace igacast {

void Framebuffer::resize(int w, int h) {
  width = w;
  height = h;
  const size_t n = static_cast<size_t>(w) * h;
  for (int c = 0; c < kChannelCount; ++c) {
    float fill = 0.0f;
    if (c == kZ || c == kZiso) fill = std::numeric_limits<float>::infinity();
    if (c == kCell) fill = -1.0f;
    plane[c].assign(n, fill);
  }
  depth.assign(n, std::numeric_limits<double>::infinity());
  depthIso.assign(n, std::numeric_limits<double>::infinity());
}

int channelIndex(const std::string& name) {
  for (int c = 0; c < kChannelCount; ++c)
    if (name == kChannelNames[c]) return c;
  return -1;
}

}  // namespace igacast
