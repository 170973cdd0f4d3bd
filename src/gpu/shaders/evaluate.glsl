// GLSL twin of src/kernel/evaluate.h: point evaluation of a rational Bezier cell,
// position, Jacobian, and optionally one attribute with its parameter gradient.
//
// The same names and the same operations in the same order as the C++, for the
// generic loop paths (contractCellN with N0..N2 = -1, contractFace with NA, NB = -1):
// the C++'s unrolled tri-quadratic and tri-cubic contractions do the same operations
// in the same order, so the one generic loop here gives their bits too. withAttr is a
// run-time bool here (a template parameter there).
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

// Homogeneous sums H = sum B w P (4 comps) and A = sum B w a with their three
// parameter derivatives (detail::contractCellN<T, withAttr, -1, -1, -1>).
void contractCell(CellView cell, SCALAR3 uvw, bool withAttr, out SCALAR4 H[4], out SCALAR A[4]) {
  const int n0 = cell.degree[0];
  const int n1 = cell.degree[1];
  const int n2 = cell.degree[2];
  SCALAR bu[kMaxOrder], du[kMaxOrder], bv[kMaxOrder], dv[kMaxOrder], bw[kMaxOrder], dw[kMaxOrder];
  bernsteinBasis(n0, uvw.x, bu, du);
  bernsteinBasis(n1, uvw.y, bv, dv);
  bernsteinBasis(n2, uvw.z, bw, dw);
  for (int q = 0; q < 4; ++q) {
    H[q] = SCALAR4(SCALAR(0));
    A[q] = SCALAR(0);
  }
  const uint P = cell.ctrl;
  const uint a = cell.attr;
  for (int k = 0; k <= n2; ++k) {
    SCALAR4 hk = SCALAR4(SCALAR(0)), huk = SCALAR4(SCALAR(0)), hvk = SCALAR4(SCALAR(0));
    SCALAR ak = SCALAR(0), auk = SCALAR(0), avk = SCALAR(0);
    for (int j = 0; j <= n1; ++j) {
      SCALAR4 hj = SCALAR4(SCALAR(0)), huj = SCALAR4(SCALAR(0));
      SCALAR aj = SCALAR(0), auj = SCALAR(0);
      const int row = j * cell.stride[0] + k * cell.stride[1];
      for (int i = 0; i <= n0; ++i) {
        const int idx = row + i;
        const uint q = P + 4u * uint(idx);
        const SCALAR4 p = SCALAR4(sceneCtrl[q], sceneCtrl[q + 1u], sceneCtrl[q + 2u], sceneCtrl[q + 3u]);
        hj += bu[i] * p;
        huj += du[i] * p;
        if (withAttr) {
          const SCALAR wa = p.w * sceneAttr[a + uint(idx)];
          aj += bu[i] * wa;
          auj += du[i] * wa;
        }
      }
      hk += bv[j] * hj;
      huk += bv[j] * huj;
      hvk += dv[j] * hj;
      if (withAttr) {
        ak += bv[j] * aj;
        auk += bv[j] * auj;
        avk += dv[j] * aj;
      }
    }
    H[0] += bw[k] * hk;
    H[1] += bw[k] * huk;
    H[2] += bw[k] * hvk;
    H[3] += dw[k] * hk;
    if (withAttr) {
      A[0] += bw[k] * ak;
      A[1] += bw[k] * auk;
      A[2] += bw[k] * avk;
      A[3] += dw[k] * ak;
    }
  }
}

// The face's net contracted in s, then t (detail::contractFace<T, -1, -1>).
void contractFace(CellView cell, int f, SCALAR2 st, out SCALAR4 h, out SCALAR4 hs, out SCALAR4 ht) {
  const int a = faceAxisS(f), b = faceAxisT(f), d = faceDirection(f);
  const int na = cell.degree[a];
  const int nb = cell.degree[b];
  SCALAR bs[kMaxOrder], ds[kMaxOrder], bt[kMaxOrder], dt[kMaxOrder];
  bernsteinBasis(na, st.x, bs, ds);
  bernsteinBasis(nb, st.y, bt, dt);
  // Index strides of the net along the cell's three local directions.
  const int strides[3] = {1, cell.stride[0], cell.stride[1]};
  const int sa = strides[a], sb = strides[b];
  const uint P = cell.ctrl + 4u * uint(faceSide(f) * cell.degree[d] * strides[d]);
  h = hs = ht = SCALAR4(SCALAR(0));
  for (int j = 0; j <= nb; ++j) {
    SCALAR4 hj = SCALAR4(SCALAR(0)), hsj = SCALAR4(SCALAR(0));
    for (int i = 0; i <= na; ++i) {
      const uint q = P + 4u * uint(i * sa + j * sb);
      const SCALAR4 p = SCALAR4(sceneCtrl[q], sceneCtrl[q + 1u], sceneCtrl[q + 2u], sceneCtrl[q + 3u]);
      hj += bs[i] * p;
      hsj += ds[i] * p;
    }
    h += bt[j] * hj;
    hs += bt[j] * hsj;
    ht += dt[j] * hj;
  }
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
