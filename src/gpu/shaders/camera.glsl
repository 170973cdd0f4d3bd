// GLSL twin of src/kernel/camera.h: the pinhole camera's rays and pixel footprint.
//
// The C++ is a template, but the renderer instantiates it with double only
// (render/camera.h cameraFrame builds a CameraFrame<double>; render/caster.h computes
// each pixel's direction in double and converts it to the kernel's scalar in makeRay).
// The twin is that double instance, in the float module too: CameraFrame holds
// doubles and these functions compute in double whatever SCALAR is (shaderFloat64).
// f = normalize(target - eye), r = normalize(f x up), u = r x f; pixel (row, col),
// row 0 at the top, ray through the pixel centre (camera.h).
#ifndef IGACAST_CAMERA_GLSL
#define IGACAST_CAMERA_GLSL

#include "glm.glsl"

struct CameraFrame {
  dvec3 eye, f, r, u;
  double tanHalf;  // tan(fov / 2)
  double aspect;   // width / height
  int width, height;
};

// The unit direction of the ray through the centre of pixel (row, col).
dvec3 rayDirection(CameraFrame k, int row, int col) {
  const double sx = (2.0LF * (double(col) + 0.5LF) / double(k.width) - 1.0LF) * k.tanHalf * k.aspect;
  const double sy = (1.0LF - 2.0LF * (double(row) + 0.5LF) / double(k.height)) * k.tanHalf;
  return glmNormalize(k.f + sx * k.r + sy * k.u);
}

// World size of one pixel per unit of depth.
double pixelPerT(CameraFrame k) {
  return 2.0LF * k.tanHalf / double(k.height);
}

// World size of one pixel at depth t (the pixel footprint).
double pixelFootprint(CameraFrame k, double t) {
  return pixelPerT(k) * t;
}

// Depth of the near plane: 1e-6 of the larger of the model size and the eye's distance
// to the model's centre (std::max(a, b) is a < b ? b : a).
double nearPlaneDepth(CameraFrame k, double modelSize, dvec3 modelCentre) {
  const double d = glmLength(k.eye - modelCentre);
  return 1e-6LF * (modelSize < d ? d : modelSize);
}

#endif  // IGACAST_CAMERA_GLSL
