#version 460
// The bit-level check of evaluateFace (evaluate.glsl) and face.glsl (tests/gpu_test.cpp
// Gpu.EvaluateFace*): per case i, face caseFace[i] of cell caseCell[i] at (s, t) =
// caseSt[2i .. 2i+1]. outValues[kOut i ..]:
//   0..2 x, 3..5 Cs, 6..8 Ct, 9 w (evaluateFace), 10..12 faceToCell(f, st),
//   13..14 cellToFace(f, faceToCell(f, st))
// outInts[kInts i ..]: faceDirection, faceSide, faceAxisS, faceAxisT, and
// faceControlPoint(degree, f, 1, degree[faceAxisT(f)]) (3).
// Bindings 0..5: the scene (cell.glsl, scene.glsl); 6..10: cases and results.

#include "evaluate.glsl"
#include "scene.glsl"

layout(local_size_x = 64) in;

layout(std430, set = 0, binding = 6) readonly buffer CaseCell { uint caseCell[]; };
layout(std430, set = 0, binding = 7) readonly buffer CaseFace { int caseFace[]; };
layout(std430, set = 0, binding = 8) readonly buffer CaseSt { SCALAR caseSt[]; };
layout(std430, set = 0, binding = 9) writeonly buffer Out { SCALAR outValues[]; };
layout(std430, set = 0, binding = 10) writeonly buffer OutInts { int outInts[]; };

layout(push_constant) uniform Push {
  uint count;
};

const uint kOut = 15u;
const uint kInts = 7u;

void main() {
  const uint i = gl_GlobalInvocationID.x;
  if (i >= count) return;
  const CellView cell = sceneCell(caseCell[i], false);
  const int f = caseFace[i];
  const SCALAR2 st = SCALAR2(caseSt[2u * i], caseSt[2u * i + 1u]);
  const uint o = kOut * i;
  const FacePoint p = evaluateFace(cell, f, st);
  for (int r = 0; r < 3; ++r) {
    outValues[o + uint(r)] = p.x[r];
    outValues[o + 3u + uint(r)] = p.Cs[r];
    outValues[o + 6u + uint(r)] = p.Ct[r];
  }
  outValues[o + 9u] = p.w;
  const SCALAR3 uvw = faceToCell(f, st);
  for (int r = 0; r < 3; ++r) outValues[o + 10u + uint(r)] = uvw[r];
  const SCALAR2 back = cellToFace(f, uvw);
  outValues[o + 13u] = back.x;
  outValues[o + 14u] = back.y;
  const uint oi = kInts * i;
  outInts[oi] = faceDirection(f);
  outInts[oi + 1u] = faceSide(f);
  outInts[oi + 2u] = faceAxisS(f);
  outInts[oi + 3u] = faceAxisT(f);
  int ijk[3];
  faceControlPoint(cell.degree, f, 1, cell.degree[faceAxisT(f)], ijk);
  for (int r = 0; r < 3; ++r) outInts[oi + 4u + uint(r)] = ijk[r];
}
