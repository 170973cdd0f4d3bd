// The one source of evaluate.glsl's contractions, included once per degree variant
// (no include guard): detail::contractCellN<T, withAttr, N0, N1, N2> and
// detail::contractFace<T, NA, NB> of src/kernel/evaluate.h. The includer defines
// IGACAST_CONTRACT_NAME and either IGACAST_CONTRACT_N0..N2 (a cell contraction) or
// IGACAST_CONTRACT_NA, NB (a face contraction): degrees >= 0 are fixed (every loop over
// them has a constant trip count, as the C++ templates' unrolled loops), -1 reads them
// from the cell. The operations and their order do not depend on the variant, so every
// variant gives the generic one's bits (as in C++). withAttr is a run-time bool here (a
// template parameter there).

#if defined(IGACAST_CONTRACT_N0)
// Homogeneous sums H = sum B w P (4 comps) and A = sum B w a with their three
// parameter derivatives.
void IGACAST_CONTRACT_NAME(CellView cell, SCALAR3 uvw, bool withAttr, out SCALAR4 H[4], out SCALAR A[4]) {
  const int n0 = IGACAST_CONTRACT_N0 >= 0 ? IGACAST_CONTRACT_N0 : cell.degree[0];
  const int n1 = IGACAST_CONTRACT_N1 >= 0 ? IGACAST_CONTRACT_N1 : cell.degree[1];
  const int n2 = IGACAST_CONTRACT_N2 >= 0 ? IGACAST_CONTRACT_N2 : cell.degree[2];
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
#elif defined(IGACAST_CONTRACT_NA)
// The face's net contracted in s, then t (see evaluateFace).
void IGACAST_CONTRACT_NAME(CellView cell, int f, SCALAR2 st, out SCALAR4 h, out SCALAR4 hs, out SCALAR4 ht) {
  const int a = faceAxisS(f), b = faceAxisT(f), d = faceDirection(f);
  const int na = IGACAST_CONTRACT_NA >= 0 ? IGACAST_CONTRACT_NA : cell.degree[a];
  const int nb = IGACAST_CONTRACT_NB >= 0 ? IGACAST_CONTRACT_NB : cell.degree[b];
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
#else
#error "contract.glsl: define IGACAST_CONTRACT_N0..N2 or IGACAST_CONTRACT_NA, NB"
#endif
