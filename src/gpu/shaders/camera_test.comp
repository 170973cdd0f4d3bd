#version 460
// The bit-level check of camera.glsl, ray.glsl and glm.glsl (tests/gpu_test.cpp
// Gpu.CameraRays*). cameras[kCam c ..]: CameraFrame<double> c as eye, f, r, u (3 each),
// tanHalf, aspect, width, height, then the model's size and centre (3) for
// nearPlaneDepth: 20 doubles. Per case i: casePixel[3i ..] = (camera, row, col),
// caseTd[i] a depth (double), caseTs[2i ..] = (t, epsPx) in SCALAR.
// outDouble[kOutD i ..] (in double, whatever SCALAR): rayDirection (3), pixelPerT,
//   pixelFootprint(k, caseTd), nearPlaneDepth.
// outValues[kOut i ..] (SCALAR): the ray makeRay(SCALAR3(eye), SCALAR3(direction),
//   SCALAR(pixelPerT), SCALAR(nearPlaneDepth)) as the renderer makes it (caster.h):
//   o (3), d (3), n1 (3), n2 (3), pixelPerT, tNear, then footprint(ray, t),
//   newtonTolerance(ray, t, epsPx), rayPoint(ray, t) (3).

#include "camera.glsl"
#include "ray.glsl"

layout(local_size_x = 64) in;

layout(std430, set = 0, binding = 0) readonly buffer Cameras { double cameras[]; };
layout(std430, set = 0, binding = 1) readonly buffer CasePixel { int casePixel[]; };
layout(std430, set = 0, binding = 2) readonly buffer CaseTd { double caseTd[]; };
layout(std430, set = 0, binding = 3) readonly buffer CaseTs { SCALAR caseTs[]; };
layout(std430, set = 0, binding = 4) writeonly buffer OutDouble { double outDouble[]; };
layout(std430, set = 0, binding = 5) writeonly buffer Out { SCALAR outValues[]; };

layout(push_constant) uniform Push {
  uint count;
};

const uint kCam = 20u;
const uint kOutD = 6u;
const uint kOut = 19u;

dvec3 cameraVec(uint at) {
  return dvec3(cameras[at], cameras[at + 1u], cameras[at + 2u]);
}

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= count) return;
  const uint c = kCam * uint(casePixel[3u * i]);
  CameraFrame k;
  k.eye = cameraVec(c);
  k.f = cameraVec(c + 3u);
  k.r = cameraVec(c + 6u);
  k.u = cameraVec(c + 9u);
  k.tanHalf = cameras[c + 12u];
  k.aspect = cameras[c + 13u];
  k.width = int(cameras[c + 14u]);
  k.height = int(cameras[c + 15u]);
  const double modelSize = cameras[c + 16u];
  const dvec3 modelCentre = cameraVec(c + 17u);
  const int row = casePixel[3u * i + 1u], col = casePixel[3u * i + 2u];

  const dvec3 d = rayDirection(k, row, col);
  const double ppt = pixelPerT(k);
  const double tNear = nearPlaneDepth(k, modelSize, modelCentre);
  const uint od = kOutD * i;
  for (int r = 0; r < 3; ++r) outDouble[od + uint(r)] = d[r];
  outDouble[od + 3u] = ppt;
  outDouble[od + 4u] = pixelFootprint(k, caseTd[i]);
  outDouble[od + 5u] = tNear;

  const Ray ray = makeRay(SCALAR3(k.eye), SCALAR3(d), SCALAR(ppt), SCALAR(tNear));
  const SCALAR t = caseTs[2u * i], epsPx = caseTs[2u * i + 1u];
  const uint o = kOut * i;
  for (int r = 0; r < 3; ++r) {
    outValues[o + uint(r)] = ray.o[r];
    outValues[o + 3u + uint(r)] = ray.d[r];
    outValues[o + 6u + uint(r)] = ray.n1[r];
    outValues[o + 9u + uint(r)] = ray.n2[r];
  }
  outValues[o + 12u] = ray.pixelPerT;
  outValues[o + 13u] = ray.tNear;
  outValues[o + 14u] = footprint(ray, t);
  outValues[o + 15u] = newtonTolerance(ray, t, epsPx);
  const SCALAR3 x = rayPoint(ray, t);
  for (int r = 0; r < 3; ++r) outValues[o + 16u + uint(r)] = x[r];
}
