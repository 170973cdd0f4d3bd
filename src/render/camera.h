// The host side of the camera (DESIGN.md; the frame, the rays and the footprint are
// kernel code, kernel/camera.h): building a frame from a camera with every check a
// bad scene file or command line needs, and a camera's one-line description.
#pragma once

#include <stdexcept>
#include <string>

#include "kernel/camera.h"

namespace igacast {

// What an impossible camera gets wrong, so that a caller can name its own key or
// option: Eye (not finite, or at the target), Target (not finite), Up (not finite,
// zero or parallel to the view direction), Fov (outside (0, 180)), Size (empty).
enum class CameraField { Eye, Target, Up, Fov, Size };

class CameraError : public std::invalid_argument {
 public:
  CameraError(CameraField field, const std::string& message)
      : std::invalid_argument(message), field_(field) {}
  CameraField field() const { return field_; }

 private:
  CameraField field_;
};

// Throws CameraError naming the problem and the values for an impossible camera.
CameraFrame<double> cameraFrame(const Camera& c);

std::string describeCamera(const Camera& c);

}  // namespace igacast
