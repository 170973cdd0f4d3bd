// The pinhole camera of DESIGN.md, shared by every output, every front end, every
// test and the GPU twin (which builds its rays with these functions):
// f = normalize(target - eye), r = normalize(f x up), u = r x f; pixel (row, col),
// row 0 at the top, ray through the pixel centre
//   dir = normalize(f + sx r + sy u), sx = (2(col+0.5)/W - 1) tan(fov/2) W/H,
//                                     sy = (1 - 2(row+0.5)/H) tan(fov/2).
// Plain data and free functions, templated on the scalar; the host builds and
// validates a CameraFrame from a Camera (render/camera.h: cameraFrame).
#pragma once

#include <algorithm>

#include "kernel/types.h"

namespace igacast {

// The camera as a scene file or the command line gives it.
struct Camera {
  glm::dvec3 eye{0.0, 0.0, 5.0};
  glm::dvec3 target{0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double fovYDeg = 40.0;
  int width = 512;
  int height = 512;
};

// The orthonormal frame of a camera and what a pixel's ray needs of it.
template <class T>
struct CameraFrame {
  Vec3<T> eye, f, r, u;
  T tanHalf = T(0);  // tan(fov / 2)
  T aspect = T(1);   // width / height
  int width = 0, height = 0;
};

// A pixel rectangle [row0, row1) x [col0, col1).
struct PixelWindow {
  int row0 = 0, row1 = 0, col0 = 0, col1 = 0;
  bool contains(int r, int c) const { return r >= row0 && r < row1 && c >= col0 && c < col1; }
  static PixelWindow image(int width, int height) { return PixelWindow{0, height, 0, width}; }
  static PixelWindow pixel(int row, int col) { return PixelWindow{row, row + 1, col, col + 1}; }
};

// The unit direction of the ray through the centre of pixel (row, col).
template <class T>
inline Vec3<T> rayDirection(const CameraFrame<T>& k, int row, int col) {
  const T sx = (T(2) * (T(col) + T(0.5)) / T(k.width) - T(1)) * k.tanHalf * k.aspect;
  const T sy = (T(1) - T(2) * (T(row) + T(0.5)) / T(k.height)) * k.tanHalf;
  return glm::normalize(k.f + sx * k.r + sy * k.u);
}

// World size of one pixel per unit of depth: a pixel's footprint at depth t along its
// ray is pixelPerT * t (the kernel's tolerances are multiples of it, eq. 3-5).
template <class T>
inline T pixelPerT(const CameraFrame<T>& k) {
  return T(2) * k.tanHalf / T(k.height);
}

// World size of one pixel at depth t (the pixel footprint).
template <class T>
inline T pixelFootprint(const CameraFrame<T>& k, T t) {
  return pixelPerT(k) * t;
}

// Depth of the near plane: nothing before it is rendered. The hull front ends
// rasterize (lists) or start their rays (embree) at it and the kernel clamps its
// intervals to it. 1e-6 of the larger of the model size and the eye's distance to the
// model's centre: far below any depth a pixel resolves, far above zero.
template <class T>
inline T nearPlaneDepth(const CameraFrame<T>& k, T modelSize, const Vec3<T>& modelCentre) {
  return T(1e-6) * std::max(modelSize, glm::length(k.eye - modelCentre));
}

}  // namespace igacast
