#include "render/camera.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace igacast {

CameraFrame<double> cameraFrame(const Camera& c) {
  const auto finite = [](const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
  };
  if (!finite(c.eye) || !finite(c.target) || !finite(c.up))
    throw std::invalid_argument("camera: eye, target and up must be finite");
  if (c.width < 1 || c.height < 1)
    throw std::invalid_argument(
        fmt::format("camera: image size {}x{} is empty", c.width, c.height));
  if (!(c.fovYDeg > 0.0 && c.fovYDeg < 180.0))
    throw std::invalid_argument(
        fmt::format("camera: fov {} is not in (0, 180) degrees", c.fovYDeg));
  const glm::dvec3 d = c.target - c.eye;
  const double len = glm::length(d);
  if (!(len > 0.0)) throw std::invalid_argument("camera: eye and target coincide");
  CameraFrame<double> k;
  k.eye = c.eye;
  k.f = d / len;
  const glm::dvec3 r = glm::cross(k.f, c.up);
  if (!(glm::length(r) > 1e-12 * glm::length(c.up)))
    throw std::invalid_argument("camera: up is parallel to the view direction (or zero)");
  k.r = glm::normalize(r);
  k.u = glm::cross(k.r, k.f);
  k.tanHalf = std::tan(c.fovYDeg * M_PI / 360.0);
  k.aspect = double(c.width) / double(c.height);
  k.width = c.width;
  k.height = c.height;
  return k;
}

std::string describeCamera(const Camera& c) {
  return fmt::format("eye {},{},{} target {},{},{} up {},{},{} fov {} size {}x{}", c.eye.x, c.eye.y,
                     c.eye.z, c.target.x, c.target.y, c.target.z, c.up.x, c.up.y, c.up.z, c.fovYDeg,
                     c.width, c.height);
}

}  // namespace igacast
