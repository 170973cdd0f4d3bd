#version 460
// The bit-level check of invert.glsl, linalg.glsl and glm.glsl (tests/gpu_test.cpp
// Gpu.InvertPoint*): per case i, the cell caseCell[i], the world point p =
// caseIn[7i .. 7i+2], the guess caseIn[7i+3 .. 7i+5] and the tolerance eps =
// caseIn[7i+6], inverted by invertPoint and by invertPointWithAttribute with at most
// maxIterations Newton steps. outValues[kOut i ..], per inversion (the second at +21):
//   0..2 u, 3 residual, 4..6 point.x, 7..15 point.J (column c at 7 + 3c), 16 point.w,
//   17 point.a, 18..20 point.da
// outInts[kInts i ..], per inversion (the second at +5): status, iterations, the
// counters' pointEvaluations and newtonIterations, insideUnitCube(u, 1e-6).
// Bindings 0..5: the scene (cell.glsl, scene.glsl); 6..9: cases and results.

#include "invert.glsl"
#include "scene.glsl"

layout(local_size_x = 64) in;

layout(std430, set = 0, binding = 6) readonly buffer CaseCell { uint caseCell[]; };
layout(std430, set = 0, binding = 7) readonly buffer CaseIn { SCALAR caseIn[]; };
layout(std430, set = 0, binding = 8) writeonly buffer Out { SCALAR outValues[]; };
layout(std430, set = 0, binding = 9) writeonly buffer OutInts { int outInts[]; };

layout(push_constant) uniform Push {
  uint count;
  int maxIterations;
};

const uint kOut = 42u;
const uint kInts = 10u;

void store(uint o, uint oi, InvertResult r, RayCounters c) {
  for (int k = 0; k < 3; ++k) outValues[o + uint(k)] = r.u[k];
  outValues[o + 3u] = r.residual;
  for (int k = 0; k < 3; ++k) outValues[o + 4u + uint(k)] = r.point.x[k];
  for (int col = 0; col < 3; ++col)
    for (int k = 0; k < 3; ++k) outValues[o + 7u + uint(3 * col + k)] = r.point.J[col][k];
  outValues[o + 16u] = r.point.w;
  outValues[o + 17u] = r.point.a;
  for (int k = 0; k < 3; ++k) outValues[o + 18u + uint(k)] = r.point.da[k];
  outInts[oi] = r.status;
  outInts[oi + 1u] = r.iterations;
  outInts[oi + 2u] = int(c.pointEvaluations);
  outInts[oi + 3u] = int(c.newtonIterations);
  outInts[oi + 4u] = insideUnitCube(r.u, SCALAR(1e-6LF)) ? 1 : 0;
}

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= count) return;
  const uint b = 7u * i;
  const SCALAR3 p = SCALAR3(caseIn[b], caseIn[b + 1u], caseIn[b + 2u]);
  const SCALAR3 guess = SCALAR3(caseIn[b + 3u], caseIn[b + 4u], caseIn[b + 5u]);
  const SCALAR eps = caseIn[b + 6u];
  {
    RayCounters c = RayCounters(0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
    const InvertResult r = invertPoint(sceneCell(caseCell[i], false), p, guess, eps, maxIterations, c);
    store(kOut * i, kInts * i, r, c);
  }
  {
    RayCounters c = RayCounters(0u, 0u, 0u, 0u, 0u, 0u, 0u, 0u);
    const InvertResult r =
        invertPointWithAttribute(sceneCell(caseCell[i], true), p, guess, eps, maxIterations, c);
    store(kOut * i + 21u, kInts * i + 5u, r, c);
  }
}
