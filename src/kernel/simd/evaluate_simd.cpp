// The vectorised twin of the cell point evaluation (--kernel simd; paper section 4,
// eq. 12-13): the contraction of evaluate.h, u then v then w, with the homogeneous
// point (w x, w y, w z, w) as one 4-lane vector and every multiply-add fused.
//
// Compiled by Highway once per x86 target (AVX-512, AVX2, SSE4, SSSE3, the baseline)
// and chosen at run time for the CPU (HWY_DYNAMIC_DISPATCH), so the binary stays
// portable. Four lanes of T need 4 sizeof(T) bytes of vector: double needs AVX2,
// float SSE4. A target without them runs the scalar contraction (the reference's
// steps), so `simd` is defined on every CPU and differs from `scalar` only where it
// fuses. The results differ from the scalar reference's by the rounding of the fused
// multiply-adds: within 1e-9 x the cell size in double (tests/simd_test.cpp).
//
// Where the target has 8 lanes of T (double on AVX-512, float on AVX2), the value and
// the u-derivative of a row share one vector (contractCell8): tri-quadratic double
// evaluation 26 ns against 33 ns with 4 lanes, one AMD EPYC core (BM_EvaluateCell).
// The attribute is contracted by rows of w a (CellView::attrW), v and w first, u last.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernel/simd/evaluate_simd.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <cmath>

#include "kernel/evaluate.h"
#include "kernel/simd/simd.h"

HWY_BEFORE_NAMESPACE();
namespace igacast::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// a b + c, fused where the target has the instruction.
template <class T>
HWY_INLINE T madd(T a, T b, T c) {
#if HWY_NATIVE_FMA
  return std::fma(a, b, c);
#else
  return a * b + c;
#endif
}

// The attribute's sums, shared by contractCell4 and contractCell8 and called at the
// same steps of their loops. Where attrW is set and a row has at most 4 points, by
// rows of w a as vectors over i, contracted in v and w first and in u last by four
// dot products: Ubb(i) = sum_jk Bv_j Bw_k wa_ijk, Udb with dBv, Ubd with dBw. Else per
// point, in the scalar reference's order (u, v, w).
template <class T, bool withAttr>
struct AttributeSums {
  using D = hn::FixedTag<T, 4>;
  using V = hn::Vec<D>;
  D d;
  const T* a;
  const T* attrW;
  bool rows;
  hn::Mask<D> inRow;
  V Ubb, Udb, Ubd;  // by rows: over the slabs
  V Sb, Sd;         // by rows: over the rows of one slab
  T A0 = T(0), A1 = T(0), A2 = T(0), A3 = T(0);
  T ak = T(0), auk = T(0), avk = T(0);  // per point: over the rows of one slab
  T aj = T(0), auj = T(0);              // per point: over the points of one row

  HWY_INLINE AttributeSums(const CellView<T>& cell, int n0)
      : a(cell.attr),
        attrW(cell.attrW),
        rows(withAttr && cell.attrW != nullptr && n0 < 4),
        inRow(hn::FirstN(d, static_cast<size_t>(n0 + 1))),
        Ubb(hn::Zero(d)),
        Udb(hn::Zero(d)),
        Ubd(hn::Zero(d)),
        Sb(hn::Zero(d)),
        Sd(hn::Zero(d)) {}
  HWY_INLINE void beginSlab() {
    Sb = Sd = hn::Zero(d);
    ak = auk = avk = T(0);
  }
  HWY_INLINE void beginRow() { aj = auj = T(0); }
  // Control point idx, the i-th of its row, with homogeneous weight w.
  HWY_INLINE void point(int idx, T w, T bu, T du) {
    if (withAttr && !rows) {
      const T wa = w * a[idx];
      aj = madd(bu, wa, aj);
      auj = madd(du, wa, auj);
    }
  }
  HWY_INLINE void endRow(int row, T bv, T dv) {
    if (rows) {
      // attrW has kAttrWPadding values past its last row: 4 lanes are readable.
      const V wa = hn::IfThenElseZero(inRow, hn::LoadU(d, attrW + row));
      Sb = hn::MulAdd(hn::Set(d, bv), wa, Sb);
      Sd = hn::MulAdd(hn::Set(d, dv), wa, Sd);
    } else if constexpr (withAttr) {
      ak = madd(bv, aj, ak);
      auk = madd(bv, auj, auk);
      avk = madd(dv, aj, avk);
    }
  }
  HWY_INLINE void endSlab(T bw, T dw) {
    if (rows) {
      Ubb = hn::MulAdd(hn::Set(d, bw), Sb, Ubb);
      Udb = hn::MulAdd(hn::Set(d, bw), Sd, Udb);
      Ubd = hn::MulAdd(hn::Set(d, dw), Sb, Ubd);
    } else if constexpr (withAttr) {
      A0 = madd(bw, ak, A0);
      A1 = madd(bw, auk, A1);
      A2 = madd(bw, avk, A2);
      A3 = madd(dw, ak, A3);
    }
  }
  // bu, du: the u basis, zeroed past n0 (4 lanes are read).
  HWY_INLINE void finish(const T* bu, const T* du, T A[4]) {
    if (rows) {
      const V vb = hn::LoadU(d, bu), vd = hn::LoadU(d, du);
      A0 = hn::GetLane(hn::SumOfLanes(d, hn::Mul(vb, Ubb)));
      A1 = hn::GetLane(hn::SumOfLanes(d, hn::Mul(vd, Ubb)));
      A2 = hn::GetLane(hn::SumOfLanes(d, hn::Mul(vb, Udb)));
      A3 = hn::GetLane(hn::SumOfLanes(d, hn::Mul(vb, Ubd)));
    }
    A[0] = A0;
    A[1] = A1;
    A[2] = A2;
    A[3] = A3;
  }
};

// evaluate.h's contractCellN with 4-lane vectors: the same loops, the same order of
// the sums, each accumulation one fused multiply-add of the whole homogeneous point.
template <class T, bool withAttr, int N0, int N1, int N2>
HWY_INLINE void contractCell4(const CellView<T>& cell, const Vec3<T>& uvw, Vec4<T> H[4], T A[4]) {
  const hn::FixedTag<T, 4> d;
  using V = hn::Vec<decltype(d)>;
  const int n0 = N0 >= 0 ? N0 : cell.degree[0];
  const int n1 = N1 >= 0 ? N1 : cell.degree[1];
  const int n2 = N2 >= 0 ? N2 : cell.degree[2];
  // bu, du zeroed past n0: the attribute's dot products read 4 lanes of them.
  T bu[kMaxOrder] = {}, du[kMaxOrder] = {};
  T bv[kMaxOrder], dv[kMaxOrder], bw[kMaxOrder], dw[kMaxOrder];
  bernsteinBasis(n0, uvw.x, bu, du);
  bernsteinBasis(n1, uvw.y, bv, dv);
  bernsteinBasis(n2, uvw.z, bw, dw);
  // The u basis broadcast once: it multiplies every row.
  V vbu[kMaxOrder], vdu[kMaxOrder];
  for (int i = 0; i <= n0; ++i) {
    vbu[i] = hn::Set(d, bu[i]);
    vdu[i] = hn::Set(d, du[i]);
  }
  V H0 = hn::Zero(d), H1 = hn::Zero(d), H2 = hn::Zero(d), H3 = hn::Zero(d);
  AttributeSums<T, withAttr> attr(cell, n0);
  const T* P = cell.ctrl;
  for (int k = 0; k <= n2; ++k) {
    V hk = hn::Zero(d), huk = hn::Zero(d), hvk = hn::Zero(d);
    attr.beginSlab();
    for (int j = 0; j <= n1; ++j) {
      V hj = hn::Zero(d), huj = hn::Zero(d);
      attr.beginRow();
      const int row = j * cell.stride[0] + k * cell.stride[1];
      for (int i = 0; i <= n0; ++i) {
        const int idx = row + i;
        const V p = hn::LoadU(d, P + 4 * idx);
        hj = hn::MulAdd(vbu[i], p, hj);
        huj = hn::MulAdd(vdu[i], p, huj);
        attr.point(idx, P[4 * idx + 3], bu[i], du[i]);
      }
      const V bvj = hn::Set(d, bv[j]), dvj = hn::Set(d, dv[j]);
      hk = hn::MulAdd(bvj, hj, hk);
      huk = hn::MulAdd(bvj, huj, huk);
      hvk = hn::MulAdd(dvj, hj, hvk);
      attr.endRow(row, bv[j], dv[j]);
    }
    const V bwk = hn::Set(d, bw[k]), dwk = hn::Set(d, dw[k]);
    H0 = hn::MulAdd(bwk, hk, H0);
    H1 = hn::MulAdd(bwk, huk, H1);
    H2 = hn::MulAdd(bwk, hvk, H2);
    H3 = hn::MulAdd(dwk, hk, H3);
    attr.endSlab(bw[k], dw[k]);
  }
  hn::StoreU(H0, d, &H[0][0]);
  hn::StoreU(H1, d, &H[1][0]);
  hn::StoreU(H2, d, &H[2][0]);
  hn::StoreU(H3, d, &H[3][0]);
  attr.finish(bu, du, A);
}

#undef IGACAST_SIMD_HAS8  // (this file is compiled once per target)
#if HWY_TARGET != HWY_SCALAR && HWY_TARGET != HWY_EMU128
#define IGACAST_SIMD_HAS8 1
// contractCell4 with the value and the u-derivative of a row side by side in one
// 8-lane vector (double on AVX-512, float on AVX2): [p | p] times [B_i | dB_i] is one
// multiply-add per control point instead of two; rows and slabs likewise pair what
// shares a factor. The attribute as in contractCell4.
template <class T, bool withAttr, int N0, int N1, int N2>
HWY_INLINE void contractCell8(const CellView<T>& cell, const Vec3<T>& uvw, Vec4<T> H[4], T A[4]) {
  const hn::FixedTag<T, 4> d;
  const hn::FixedTag<T, 8> d8;
  using V = hn::Vec<decltype(d)>;
  using V8 = hn::Vec<decltype(d8)>;
  const int n0 = N0 >= 0 ? N0 : cell.degree[0];
  const int n1 = N1 >= 0 ? N1 : cell.degree[1];
  const int n2 = N2 >= 0 ? N2 : cell.degree[2];
  T bu[kMaxOrder] = {}, du[kMaxOrder] = {};
  T bv[kMaxOrder], dv[kMaxOrder], bw[kMaxOrder], dw[kMaxOrder];
  bernsteinBasis(n0, uvw.x, bu, du);
  bernsteinBasis(n1, uvw.y, bv, dv);
  bernsteinBasis(n2, uvw.z, bw, dw);
  V8 c[kMaxOrder];  // [B_i | dB_i] of u
  for (int i = 0; i <= n0; ++i) c[i] = hn::Combine(d8, hn::Set(d, du[i]), hn::Set(d, bu[i]));
  V8 H01 = hn::Zero(d8);  // [H0 | H1]
  V H2 = hn::Zero(d), H3 = hn::Zero(d);
  AttributeSums<T, withAttr> attr(cell, n0);
  const T* P = cell.ctrl;
  for (int k = 0; k <= n2; ++k) {
    V8 K = hn::Zero(d8);  // [hk | huk]
    V hvk = hn::Zero(d);
    attr.beginSlab();
    for (int j = 0; j <= n1; ++j) {
      V8 R = hn::Zero(d8);  // [hj | huj]
      attr.beginRow();
      const int row = j * cell.stride[0] + k * cell.stride[1];
      for (int i = 0; i <= n0; ++i) {
        const int idx = row + i;
        const V p = hn::LoadU(d, P + 4 * idx);
        R = hn::MulAdd(c[i], hn::Combine(d8, p, p), R);
        attr.point(idx, P[4 * idx + 3], bu[i], du[i]);
      }
      K = hn::MulAdd(hn::Set(d8, bv[j]), R, K);
      hvk = hn::MulAdd(hn::Set(d, dv[j]), hn::LowerHalf(d, R), hvk);
      attr.endRow(row, bv[j], dv[j]);
    }
    H01 = hn::MulAdd(hn::Set(d8, bw[k]), K, H01);
    H2 = hn::MulAdd(hn::Set(d, bw[k]), hvk, H2);
    H3 = hn::MulAdd(hn::Set(d, dw[k]), hn::LowerHalf(d, K), H3);
    attr.endSlab(bw[k], dw[k]);
  }
  hn::StoreU(H01, d8, &H[0][0]);  // H[0] and H[1] are adjacent
  hn::StoreU(H2, d, &H[2][0]);
  hn::StoreU(H3, d, &H[3][0]);
  attr.finish(bu, du, A);
}
#else
#define IGACAST_SIMD_HAS8 0
#endif

// Bytes of this target's vectors; 0 for the emulated ones (no vector instructions).
constexpr int kVectorBytes =
    (HWY_TARGET == HWY_EMU128 || HWY_TARGET == HWY_SCALAR) ? 0 : HWY_MAX_BYTES;

// The widest contraction this target has for T: 8 lanes, else 4.
template <class T, bool withAttr, int N0, int N1, int N2>
HWY_INLINE void contractVec(const CellView<T>& cell, const Vec3<T>& uvw, Vec4<T> H[4], T A[4]) {
#if IGACAST_SIMD_HAS8
  if constexpr (8 * sizeof(T) <= kVectorBytes) {
    contractCell8<T, withAttr, N0, N1, N2>(cell, uvw, H, A);
    return;
  }
#endif
  contractCell4<T, withAttr, N0, N1, N2>(cell, uvw, H, A);
}

// The degrees fixed at compile time for the common tri-linear to tri-quartic cells; a target
// without 4 lanes of T runs the scalar reference's steps.
template <class T, bool withAttr>
HWY_INLINE void contract(const CellView<T>& cell, const Vec3<T>& uvw, Vec4<T> H[4], T A[4]) {
  if constexpr (4 * sizeof(T) > kVectorBytes) {
    igacast::detail::contractCell<T, withAttr>(cell, uvw, H, A);
  } else {
    const int* n = cell.degree;
    if (n[0] == 1 && n[1] == 1 && n[2] == 1)
      contractVec<T, withAttr, 1, 1, 1>(cell, uvw, H, A);
    else if (n[0] == 2 && n[1] == 2 && n[2] == 2)
      contractVec<T, withAttr, 2, 2, 2>(cell, uvw, H, A);
    else if (n[0] == 3 && n[1] == 3 && n[2] == 3)
      contractVec<T, withAttr, 3, 3, 3>(cell, uvw, H, A);
    else if (n[0] == 4 && n[1] == 4 && n[2] == 4)
      contractVec<T, withAttr, 4, 4, 4>(cell, uvw, H, A);
    else
      contractVec<T, withAttr, -1, -1, -1>(cell, uvw, H, A);
  }
}

// evaluate.h's contractFace with 4-lane vectors (the face's net contracted in s, then t).
template <class T, int NA, int NB>
HWY_INLINE void contractFace4(const CellView<T>& cell, int f, const Vec2<T>& st, Vec4<T>& h,
                              Vec4<T>& hs, Vec4<T>& ht) {
  const hn::FixedTag<T, 4> d;
  using V = hn::Vec<decltype(d)>;
  const int a = faceAxisS(f), b = faceAxisT(f), dir = faceDirection(f);
  const int na = NA >= 0 ? NA : cell.degree[a];
  const int nb = NB >= 0 ? NB : cell.degree[b];
  T bs[kMaxOrder], ds[kMaxOrder], bt[kMaxOrder], dt[kMaxOrder];
  bernsteinBasis(na, st.x, bs, ds);
  bernsteinBasis(nb, st.y, bt, dt);
  const int strides[3] = {1, cell.stride[0], cell.stride[1]};
  const int sa = strides[a], sb = strides[b];
  const T* P = cell.ctrl + 4 * (faceSide(f) * cell.degree[dir] * strides[dir]);
  V vh = hn::Zero(d), vhs = hn::Zero(d), vht = hn::Zero(d);
  for (int j = 0; j <= nb; ++j) {
    V hj = hn::Zero(d), hsj = hn::Zero(d);
    for (int i = 0; i <= na; ++i) {
      const V p = hn::LoadU(d, P + 4 * (i * sa + j * sb));
      hj = hn::MulAdd(hn::Set(d, bs[i]), p, hj);
      hsj = hn::MulAdd(hn::Set(d, ds[i]), p, hsj);
    }
    const V btj = hn::Set(d, bt[j]);
    vh = hn::MulAdd(btj, hj, vh);
    vhs = hn::MulAdd(btj, hsj, vhs);
    vht = hn::MulAdd(hn::Set(d, dt[j]), hj, vht);
  }
  hn::StoreU(vh, d, &h[0]);
  hn::StoreU(vhs, d, &hs[0]);
  hn::StoreU(vht, d, &ht[0]);
}

// A target without 4 lanes of T runs the scalar reference (evaluate.h).
template <class T>
HWY_INLINE FacePoint<T> facePoint(const CellView<T>& cell, int f, const Vec2<T>& st) {
  if constexpr (4 * sizeof(T) > kVectorBytes) {
    CellView<T> scalar = cell;
    scalar.simd = false;
    return igacast::evaluateFace(scalar, f, st);
  } else {
    Vec4<T> h, hs, ht;
    const int na = cell.degree[faceAxisS(f)], nb = cell.degree[faceAxisT(f)];
    if (na == 2 && nb == 2)
      contractFace4<T, 2, 2>(cell, f, st, h, hs, ht);
    else if (na == 3 && nb == 3)
      contractFace4<T, 3, 3>(cell, f, st, h, hs, ht);
    else if (na == 4 && nb == 4)
      contractFace4<T, 4, 4>(cell, f, st, h, hs, ht);
    else
      contractFace4<T, -1, -1>(cell, f, st, h, hs, ht);
    return igacast::detail::facePointFrom(h, hs, ht);
  }
}

template <class T>
HWY_INLINE CellPoint<T> point(const CellView<T>& cell, const Vec3<T>& uvw) {
  Vec4<T> H[4];
  T A[4];
  contract<T, false>(cell, uvw, H, A);
  return igacast::detail::cellPointFrom(H);
}

template <class T>
HWY_INLINE CellSample<T> sample(const CellView<T>& cell, const Vec3<T>& uvw) {
  Vec4<T> H[4];
  T A[4];
  contract<T, true>(cell, uvw, H, A);
  return igacast::detail::cellSampleFrom(H, A);
}

// The exported per-target entry points (one name per signature, as HWY_EXPORT wants).
CellPoint<float> PointF(const CellView<float>& c, const Vec3<float>& u) {
  return point(c, u);
}
CellPoint<double> PointD(const CellView<double>& c, const Vec3<double>& u) {
  return point(c, u);
}
CellSample<float> SampleF(const CellView<float>& c, const Vec3<float>& u) {
  return sample(c, u);
}
CellSample<double> SampleD(const CellView<double>& c, const Vec3<double>& u) {
  return sample(c, u);
}
FacePoint<float> FaceF(const CellView<float>& c, int f, const Vec2<float>& st) {
  return facePoint(c, f, st);
}
FacePoint<double> FaceD(const CellView<double>& c, int f, const Vec2<double>& st) {
  return facePoint(c, f, st);
}
int64_t Target() {
  return HWY_TARGET;
}
int VectorBytes() {
  return kVectorBytes;
}

}  // namespace igacast::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace igacast::simd {

HWY_EXPORT(PointF);
HWY_EXPORT(PointD);
HWY_EXPORT(SampleF);
HWY_EXPORT(SampleD);
HWY_EXPORT(FaceF);
HWY_EXPORT(FaceD);
HWY_EXPORT(Target);
HWY_EXPORT(VectorBytes);

CellPoint<float> evaluateCell(const CellView<float>& cell, const Vec3<float>& uvw) {
  return HWY_DYNAMIC_DISPATCH(PointF)(cell, uvw);
}
CellPoint<double> evaluateCell(const CellView<double>& cell, const Vec3<double>& uvw) {
  return HWY_DYNAMIC_DISPATCH(PointD)(cell, uvw);
}
CellSample<float> evaluateCellWithAttribute(const CellView<float>& cell, const Vec3<float>& uvw) {
  return HWY_DYNAMIC_DISPATCH(SampleF)(cell, uvw);
}
CellSample<double> evaluateCellWithAttribute(const CellView<double>& cell,
                                             const Vec3<double>& uvw) {
  return HWY_DYNAMIC_DISPATCH(SampleD)(cell, uvw);
}

FacePoint<float> evaluateFace(const CellView<float>& cell, int f, const Vec2<float>& st) {
  return HWY_DYNAMIC_DISPATCH(FaceF)(cell, f, st);
}
FacePoint<double> evaluateFace(const CellView<double>& cell, int f, const Vec2<double>& st) {
  return HWY_DYNAMIC_DISPATCH(FaceD)(cell, f, st);
}

const char* targetName() {
  return hwy::TargetName(HWY_DYNAMIC_DISPATCH(Target)());
}

bool vectorised(bool doublePrecision) {
  return HWY_DYNAMIC_DISPATCH(VectorBytes)() >= (doublePrecision ? 32 : 16);
}

}  // namespace igacast::simd
#endif
