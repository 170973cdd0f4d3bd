#version 460
// The bit-level check of evaluate.glsl (tests/gpu_test.cpp Gpu.EvaluateCell*): per case i, the
// cell caseCell[i] at (u, v, w) = caseUvw[3i .. 3i+2], evaluated by evaluateCell and by
// evaluateCellWithAttribute. out[kOut i ..] holds, in this order:
//   0..2 x, 3..11 J (column c at 3 + 3c), 12 w          (evaluateCell)
//   13..15 x, 16..24 J, 25 w, 26 a, 27..29 da            (evaluateCellWithAttribute)
// Bindings 0..5: the scene (cell.glsl, scene.glsl); 6..8: cases and results.

#include "evaluate.glsl"
#include "scene.glsl"

layout(local_size_x = 64) in;

layout(std430, set = 0, binding = 6) readonly buffer CaseCell { uint caseCell[]; };
layout(std430, set = 0, binding = 7) readonly buffer CaseUvw { SCALAR caseUvw[]; };
layout(std430, set = 0, binding = 8) writeonly buffer Out { SCALAR outValues[]; };

layout(push_constant) uniform Push {
  uint count;
};

const uint kOut = 30u;

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= count) return;
  const CellView cell = sceneCell(caseCell[i], true);
  const SCALAR3 uvw = SCALAR3(caseUvw[3u * i], caseUvw[3u * i + 1u], caseUvw[3u * i + 2u]);
  const uint o = kOut * i;
  const CellPoint p = evaluateCell(cell, uvw);
  for (int r = 0; r < 3; ++r) outValues[o + uint(r)] = p.x[r];
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) outValues[o + 3u + uint(3 * c + r)] = p.J[c][r];
  outValues[o + 12u] = p.w;
  const CellSample s = evaluateCellWithAttribute(cell, uvw);
  for (int r = 0; r < 3; ++r) outValues[o + 13u + uint(r)] = s.x[r];
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) outValues[o + 16u + uint(3 * c + r)] = s.J[c][r];
  outValues[o + 25u] = s.w;
  outValues[o + 26u] = s.a;
  for (int r = 0; r < 3; ++r) outValues[o + 27u + uint(r)] = s.da[r];
}
