// The pinhole camera of DESIGN.md, shared by every output and every test:
// f = normalize(target - eye), r = normalize(f x up), u = r x f; pixel (row, col),
// row 0 at the top, ray through the pixel centre
//   dir = normalize(f + sx r + sy u), sx = (2(col+0.5)/W - 1) tan(fov/2) W/H,
//                                     sy = (1 - 2(row+0.5)/H) tan(fov/2).
#pragma once

#include <string>

#include <glm/glm.hpp>

namespace igacast {

struct Camera {
  glm::dvec3 eye{0.0, 0.0, 5.0};
  glm::dvec3 target{0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double fovYDeg = 40.0;
  int width = 512;
  int height = 512;
};

struct CameraFrame {
  glm::dvec3 eye, f, r, u;
  double tanHalf = 0.0;
  double aspect = 1.0;
  int width = 0, height = 0;
};

// Throws std::invalid_argument naming the problem for an impossible camera (eye at
// the target, up parallel to the view direction, fov outside (0, 180), empty image).
CameraFrame cameraFrame(const Camera& c);

inline glm::dvec3 rayDirection(const CameraFrame& k, int row, int col) {
  const double sx = (2.0 * (col + 0.5) / k.width - 1.0) * k.tanHalf * k.aspect;
  const double sy = (1.0 - 2.0 * (row + 0.5) / k.height) * k.tanHalf;
  return glm::normalize(k.f + sx * k.r + sy * k.u);
}

// World size of one pixel at distance t along the centre ray (the pixel footprint).
inline double pixelFootprint(const CameraFrame& k, double t) {
  return 2.0 * k.tanHalf * t / k.height;
}

std::string describeCamera(const Camera& c);

}  // namespace igacast
