#version 460
// The bit-level check of shade.glsl, hermite.glsl and linalg.glsl's solve2
// (tests/gpu_face_hits_twin_test.cpp Gpu.ShadeHermiteSolve2*): per case i,
// caseIn[kIn i ..] =
//   0      colormap's x
//   1..3   headlight's base, 4..6 its normal, 7..9 its dir
//   10..13 compositeFrontToBack's acc, 14..16 its color, 17 its alpha
//   18..22 cubicMissedCrossing's g0, m0, g1, m1, h
//   23..28 solve2's a, b, c, d, e, f, 29..30 its x before the call
// outValues[kOut i ..]: 0..2 colormap, 3..5 headlight, 6..8 the normal after it,
// 9..12 acc after compositeFrontToBack, 13 cubicMissedCrossing, 14..15 solve2's x;
// outInts[i]: solve2's result.
#include "hermite.glsl"
#include "linalg.glsl"
#include "shade.glsl"

layout(local_size_x = 64) in;

layout(std430, set = 0, binding = 0) readonly buffer CaseIn { SCALAR caseIn[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Out { SCALAR outValues[]; };
layout(std430, set = 0, binding = 2) writeonly buffer OutInts { int outInts[]; };

layout(push_constant) uniform Push { uint count; };

const uint kIn = 31u;
const uint kOut = 16u;

SCALAR3 in3(uint b) { return SCALAR3(caseIn[b], caseIn[b + 1u], caseIn[b + 2u]); }

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= count) return;
  const uint b = kIn * i, o = kOut * i;
  const SCALAR3 cm = colormap(caseIn[b]);
  SCALAR3 normal = in3(b + 4u);
  const SCALAR3 hl = headlight(in3(b + 1u), normal, in3(b + 7u));
  SCALAR4 acc = SCALAR4(in3(b + 10u), caseIn[b + 13u]);
  compositeFrontToBack(acc, in3(b + 14u), caseIn[b + 17u]);
  const SCALAR s = cubicMissedCrossing(caseIn[b + 18u], caseIn[b + 19u], caseIn[b + 20u],
                                       caseIn[b + 21u], caseIn[b + 22u]);
  SCALAR2 x = SCALAR2(caseIn[b + 29u], caseIn[b + 30u]);
  const bool solved = solve2(caseIn[b + 23u], caseIn[b + 24u], caseIn[b + 25u], caseIn[b + 26u],
                             caseIn[b + 27u], caseIn[b + 28u], x);
  for (int k = 0; k < 3; ++k) {
    outValues[o + uint(k)] = cm[k];
    outValues[o + 3u + uint(k)] = hl[k];
    outValues[o + 6u + uint(k)] = normal[k];
  }
  for (int k = 0; k < 4; ++k) outValues[o + 9u + uint(k)] = acc[k];
  outValues[o + 13u] = s;
  outValues[o + 14u] = x.x;
  outValues[o + 15u] = x.y;
  outInts[i] = solved ? 1 : 0;
}
