#include "render/camera.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace igacast {

namespace {

std::string text(const glm::dvec3& v) {
  return fmt::format("{},{},{}", v.x, v.y, v.z);
}

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

CameraFrame<double> cameraFrame(const Camera& c) {
  if (!finite(c.eye))
    throw CameraError(CameraField::Eye, fmt::format("eye {} is not finite", text(c.eye)));
  if (!finite(c.target))
    throw CameraError(CameraField::Target, fmt::format("target {} is not finite", text(c.target)));
  if (!finite(c.up))
    throw CameraError(CameraField::Up, fmt::format("up {} is not finite", text(c.up)));
  if (c.width < 1 || c.height < 1)
    throw CameraError(CameraField::Size,
                      fmt::format("image size {}x{} is empty", c.width, c.height));
  if (!(c.fovYDeg > 0.0 && c.fovYDeg < 180.0))
    throw CameraError(CameraField::Fov,
                      fmt::format("fov {} is not in (0, 180) degrees", c.fovYDeg));
  const glm::dvec3 d = c.target - c.eye;
  const double len = glm::length(d);
  if (!(len > 0.0))
    throw CameraError(CameraField::Eye,
                      fmt::format("eye {} is the target: no view direction", text(c.eye)));
  CameraFrame<double> k;
  k.eye = c.eye;
  k.f = d / len;
  const glm::dvec3 r = glm::cross(k.f, c.up);
  if (!(glm::length(r) > 1e-12 * glm::length(c.up)))
    throw CameraError(
        CameraField::Up,
        glm::length(c.up) > 0.0
            ? fmt::format("up {} is parallel to the view direction {}", text(c.up), text(k.f))
            : std::string("up is zero"));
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
