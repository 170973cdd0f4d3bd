#version 460
// The bit-level check of linalg.glsl and glm.glsl (tests/gpu_test.cpp Gpu.Solve3*):
// per case i, J (columns caseIn[12i ..], 3 each) and b = caseIn[12i + 9 ..].
// outValues[kOut i ..]: 0..2 x of solve3(J, b, x) with x = b before the call (kept if it
// fails), 3 glmDeterminant(J), 4..12 glmInverse(J) (column c at 4 + 3c; zeros where
// the determinant is 0), 13..21 glmMul(glmTranspose(J), J), 22..24 glmNormalize(J[0]),
// 25..27 glmCross(J[0], J[1]), 28 glmLength(J[2]), 29 glmDot(J[0], b),
// 30..32 glmMul(J, b). outInts[i]: solve3's result (1 true, 0 false).

#include "linalg.glsl"

layout(local_size_x = 64) in;

layout(std430, set = 0, binding = 0) readonly buffer CaseIn { SCALAR caseIn[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Out { SCALAR outValues[]; };
layout(std430, set = 0, binding = 2) writeonly buffer OutInts { int outInts[]; };

layout(push_constant) uniform Push {
  uint count;
};

const uint kOut = 33u;

void storeMat(uint o, SCALARMAT3 m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) outValues[o + uint(3 * c + r)] = m[c][r];
}

void storeVec(uint o, SCALAR3 v) {
  for (int r = 0; r < 3; ++r) outValues[o + uint(r)] = v[r];
}

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= count) return;
  const uint b0 = 12u * i;
  SCALARMAT3 J;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) J[c][r] = caseIn[b0 + uint(3 * c + r)];
  const SCALAR3 b = SCALAR3(caseIn[b0 + 9u], caseIn[b0 + 10u], caseIn[b0 + 11u]);
  const uint o = kOut * i;
  SCALAR3 x = b;
  outInts[i] = solve3(J, b, x) ? 1 : 0;
  storeVec(o, x);
  const SCALAR det = glmDeterminant(J);
  outValues[o + 3u] = det;
  storeMat(o + 4u, det != SCALAR(0) ? glmInverse(J) : SCALARMAT3(SCALAR(0)));
  storeMat(o + 13u, glmMul(glmTranspose(J), J));
  storeVec(o + 22u, glmNormalize(J[0]));
  storeVec(o + 25u, glmCross(J[0], J[1]));
  outValues[o + 28u] = glmLength(J[2]);
  outValues[o + 29u] = glmDot(J[0], b);
  storeVec(o + 30u, glmMul(J, b));
}
