// The host side of the camera (DESIGN.md; the frame, the rays and the footprint are
// kernel code, kernel/camera.h): building a frame from a camera with every check a
// bad scene file or command line needs, and a camera's one-line description.
#pragma once

#include <string>

#include "kernel/camera.h"

namespace igacast {

// Throws std::invalid_argument naming the problem for an impossible camera (eye at
// the target, up parallel to the view direction, fov outside (0, 180), empty image).
CameraFrame<double> cameraFrame(const Camera& c);

std::string describeCamera(const Camera& c);

}  // namespace igacast
