// Render outputs: OpenEXR files with one float32 channel per quantity and the camera
// in the header (so that `diff` can turn depth errors into pixel footprints), and an
// 8-bit PNG preview.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "kernel/camera.h"
#include "render/framebuffer.h"

namespace igacast {

// Header attributes: igacast.eye/target/up (V3d), igacast.fov_y_deg (double) and the
// strings in `info` as igacast.<key>. Nothing that depends on threads or time goes
// into the file, so it is byte-identical for any thread count. Throws
// std::runtime_error naming the file.
void writeExr(const std::string& path, const Framebuffer& fb, const Camera& camera,
              const std::map<std::string, std::string>& info);

struct ExrImage {
  int width = 0, height = 0;
  std::map<std::string, std::vector<float>> channels;
  std::optional<Camera> camera;
  std::map<std::string, std::string> info;

  const std::vector<float>* channel(const std::string& name) const;
};

ExrImage readExr(const std::string& path);

// The shaded colour over a light grey background, 8-bit sRGB-ish (gamma 2.2).
void writePng(const std::string& path, const Framebuffer& fb);
// Bytes per pixel writePng holds at once: the RGB rows, their deflate buffer, the file.
inline constexpr size_t kPngBytesPerPixel = 9;

}  // namespace igacast
