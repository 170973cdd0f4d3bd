// GLSL twin of src/kernel/evaluate.h: point evaluation of a rational Bezier cell,
// position, Jacobian, and optionally one attribute with its parameter gradient.
//
// The same names and the same operations in the same order as the C++, the degree
// variants of its contractions included: contract.glsl is their one source, included
// here once per variant with the degrees as macros (fixed degrees give loops of
// constant trip count, unrolled as the C++ templates' are).
//
// Reads the control points from cell.glsl's sceneCtrl / sceneAttr (layout there).
// Vector arithmetic is glm's component-wise arithmetic, which GLSL's is too; no dot,
// cross, length or inverse is involved.
#ifndef IGACAST_EVALUATE_GLSL
#define IGACAST_EVALUATE_GLSL

#include "bernstein.glsl"
#include "cell.glsl"
#include "face.glsl"

struct CellPoint {
  SCALAR3 x;     // world point C(u)
  SCALARMAT3 J;  // J[c] = d C / d u_c (column c), eq. (13)
  SCALAR w;      // rational weight sum at u (> 0 for valid cells)
};

struct CellSample {
  SCALAR3 x;
  SCALARMAT3 J;
  SCALAR w;
  SCALAR a;      // attribute value Psi(u)
  SCALAR3 da;    // d Psi / d u_c, eq. (12)
};

// The contractions (contract.glsl, one source), named as the C++ templates' instances:
// contractCellN is detail::contractCellN<T, withAttr, -1, -1, -1>, contractCellN_2_2_2
// the <.., 2, 2, 2> one; the same for contractFace. With IGACAST_DEGREE_VARIANTS (the
// *_variants shaders) contractCell and evaluateFace pick the tri-quadratic and
// tri-cubic variants as the C++ does; without, the generic loop serves every degree
// with the same bits (on lavapipe the variants made the cast pass 3.4x slower and its
// compile 3.5x longer: docs/gpu.md).
#ifndef IGACAST_DEGREE_VARIANTS
#define IGACAST_DEGREE_VARIANTS 0
#endif
#define IGACAST_CONTRACT_NAME contractCellN
#define IGACAST_CONTRACT_N0 -1
#define IGACAST_CONTRACT_N1 -1
#define IGACAST_CONTRACT_N2 -1
#include "contract.glsl"
#undef IGACAST_CONTRACT_NAME
#undef IGACAST_CONTRACT_N0
#undef IGACAST_CONTRACT_N1
#undef IGACAST_CONTRACT_N2
#define IGACAST_CONTRACT_NAME contractFace
#define IGACAST_CONTRACT_NA -1
#define IGACAST_CONTRACT_NB -1
#include "contract.glsl"
#undef IGACAST_CONTRACT_NAME
#undef IGACAST_CONTRACT_NA
#undef IGACAST_CONTRACT_NB
#if IGACAST_DEGREE_VARIANTS
#define IGACAST_CONTRACT_NAME contractCellN_2_2_2
#define IGACAST_CONTRACT_N0 2
#define IGACAST_CONTRACT_N1 2
#define IGACAST_CONTRACT_N2 2
#include "contract.glsl"
#undef IGACAST_CONTRACT_NAME
#undef IGACAST_CONTRACT_N0
#undef IGACAST_CONTRACT_N1
#undef IGACAST_CONTRACT_N2
#define IGACAST_CONTRACT_NAME contractCellN_3_3_3
#define IGACAST_CONTRACT_N0 3
#define IGACAST_CONTRACT_N1 3
#define IGACAST_CONTRACT_N2 3
#include "contract.glsl"
#undef IGACAST_CONTRACT_NAME
#undef IGACAST_CONTRACT_N0
#undef IGACAST_CONTRACT_N1
#undef IGACAST_CONTRACT_N2
#define IGACAST_CONTRACT_NAME contractFace_2_2
#define IGACAST_CONTRACT_NA 2
#define IGACAST_CONTRACT_NB 2
#include "contract.glsl"
#undef IGACAST_CONTRACT_NAME
#undef IGACAST_CONTRACT_NA
#undef IGACAST_CONTRACT_NB
#define IGACAST_CONTRACT_NAME contractFace_3_3
#define IGACAST_CONTRACT_NA 3
#define IGACAST_CONTRACT_NB 3
#include "contract.glsl"
#undef IGACAST_CONTRACT_NAME
#undef IGACAST_CONTRACT_NA
#undef IGACAST_CONTRACT_NB
#endif

// detail::contractCell: the variant for the cell's degrees.
void contractCell(CellView cell, SCALAR3 uvw, bool withAttr, out SCALAR4 H[4], out SCALAR A[4]) {
#if IGACAST_DEGREE_VARIANTS
  const int n0 = cell.degree[0], n1 = cell.degree[1], n2 = cell.degree[2];
  if (n0 == 2 && n1 == 2 && n2 == 2)
    contractCellN_2_2_2(cell, uvw, withAttr, H, A);
  else if (n0 == 3 && n1 == 3 && n2 == 3)
    contractCellN_3_3_3(cell, uvw, withAttr, H, A);
  else
#endif
    contractCellN(cell, uvw, withAttr, H, A);
}

// Position and Jacobian at local parameters uvw in [0,1]^3 (extrapolates outside).
CellPoint evaluateCell(CellView cell, SCALAR3 uvw) {
  SCALAR4 H[4];
  SCALAR A[4];
  contractCell(cell, uvw, false, H, A);
  CellPoint r;
  r.w = H[0].w;
  const SCALAR inv = SCALAR(1) / r.w;
  r.x = H[0].xyz * inv;
  // Quotient rule: d(h/w) = (dh - x dw) / w.
  for (int c = 0; c < 3; ++c) r.J[c] = (H[c + 1].xyz - r.x * H[c + 1].w) * inv;
  return r;
}

// Position, Jacobian, attribute value and its parameter gradient (cell.hasAttr).
CellSample evaluateCellWithAttribute(CellView cell, SCALAR3 uvw) {
  SCALAR4 H[4];
  SCALAR A[4];
  contractCell(cell, uvw, true, H, A);
  CellSample r;
  r.w = H[0].w;
  const SCALAR inv = SCALAR(1) / r.w;
  r.x = H[0].xyz * inv;
  r.a = A[0] * inv;
  for (int c = 0; c < 3; ++c) {
    r.J[c] = (H[c + 1].xyz - r.x * H[c + 1].w) * inv;
    r.da[c] = (A[c + 1] - r.a * H[c + 1].w) * inv;
  }
  return r;
}

// A point of face f (face.glsl) and its two tangents: the cell's net restricted to the
// face's control points and contracted in s, then t.
struct FacePoint {
  SCALAR3 x;   // C(s, t)
  SCALAR3 Cs;  // d C / d s
  SCALAR3 Ct;  // d C / d t
  SCALAR w;
};

FacePoint evaluateFace(CellView cell, int f, SCALAR2 st) {
  SCALAR4 h, hs, ht;
#if IGACAST_DEGREE_VARIANTS
  const int na = cell.degree[faceAxisS(f)], nb = cell.degree[faceAxisT(f)];
  if (na == 2 && nb == 2)
    contractFace_2_2(cell, f, st, h, hs, ht);
  else if (na == 3 && nb == 3)
    contractFace_3_3(cell, f, st, h, hs, ht);
  else
#endif
    contractFace(cell, f, st, h, hs, ht);
  FacePoint r;
  r.w = h.w;
  const SCALAR inv = SCALAR(1) / r.w;
  r.x = h.xyz * inv;
  r.Cs = (hs.xyz - r.x * hs.w) * inv;
  r.Ct = (ht.xyz - r.x * ht.w) * inv;
  return r;
}

#endif  // IGACAST_EVALUATE_GLSL
