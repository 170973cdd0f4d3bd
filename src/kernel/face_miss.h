// Proving that a ray misses a face before any evaluation: the face's control net
// projected on the ray's two planes (paper eq. 2), halved as in Bezier clipping
// (Nishita, Sederberg and Kakimoto 1990) until every piece lies wholly on one side of a
// line through the ray.
//
// A point C(s, t) of the face is at signed distance n_k . (C - o) from plane k. With
// C = sum B_ij q_ij / sum B_ij w_ij (homogeneous control points q = (w x, w y, w z, w))
// that is D_k(s, t) / W(s, t), where D_k = sum B_ij c_kij, c_kij = n_k . q_ij.xyz -
// (n_k . o) w_ij, and W = sum B_ij w_ij > 0. For a line through the ray in the
// two planes' frame with normal (a, b), the face's distance to it on its positive side
// is at least m wherever a c_1ij + b c_2ij >= m (|a| + |b|) w_ij for every ij (the
// Bernstein polynomials are a partition of unity, the weights positive, and
// |(a, b)| <= |a| + |b|): then no point of that piece is within m of the ray. Halving
// a piece's nets (de Casteljau at 1/2 in s and in t) gives the nets of its quarters,
// which lie closer to the face, so a ray that passes the face at a distance is proven
// to miss after a few levels.
//
// The lines tried per piece: the two planes (a, b) = (+-1, 0), (0, +-1), and the one
// across the piece's mean projected direction, (a, b) = (sum c_1, sum c_2).
// Everything here is additions, halvings and products in a fixed order, no division
// or square root, so the GLSL twin (face_miss.glsl) makes the same decisions bit for
// bit.
#pragma once

#include "kernel/cell.h"
#include "kernel/face.h"
#include "kernel/ray.h"

namespace igacast {

// Levels of halving: a piece at level l is 2^-l of the face along s and along t.
inline constexpr int kFaceMissLevels = 3;

// The nets of one piece, interleaved: control point i holds (c1, c2, w, 0) at
// v[kFaceMissLanes i + 0..3], where c1 = n_1 . q.xyz - (n_1 . o) w, c2 the same for n_2,
// w the weight (index i = a + b (ns + 1)). Halving treats the four lanes alike, so
// the compiler does it in vector registers; each lane's arithmetic is that of a net of
// its own (the GLSL twin's three arrays), bit for bit.
inline constexpr int kFaceMissLanes = 4;

template <class T>
struct FaceMissNet {
  T v[kMaxOrder * kMaxOrder * kFaceMissLanes];
  T c1(int i) const { return v[kFaceMissLanes * i]; }
  T c2(int i) const { return v[kFaceMissLanes * i + 1]; }
  T w(int i) const { return v[kFaceMissLanes * i + 2]; }
};

// Halve the n+1 Bernstein coefficients c[0], c[stride], ... in place: the half on
// [0, 1/2] (side 0) or on [1/2, 1] (side 1), by de Casteljau at 1/2. A coefficient is
// L consecutive values (lanes), halved alike. (The downward loop counts up, i = n - k:
// the GLSL twin's form, docs/gpu.md.)
template <int L = 1, class T>
inline void halveBernstein(T* c, int n, int stride, int side) {
  if (side == 0) {
    for (int r = 1; r <= n; ++r)
      for (int k = 0; k <= n - r; ++k) {
        const int i = n - k;
        for (int j = 0; j < L; ++j)
          c[i * stride * L + j] = (c[(i - 1) * stride * L + j] + c[i * stride * L + j]) * T(0.5);
      }
  } else {
    for (int r = 1; r <= n; ++r)
      for (int i = 0; i <= n - r; ++i)
        for (int j = 0; j < L; ++j)
          c[i * stride * L + j] = (c[i * stride * L + j] + c[(i + 1) * stride * L + j]) * T(0.5);
  }
}

// The quarter `child` (bit 0: the half along s, bit 1: along t) of one net (of L lanes)
// in place.
template <int L = 1, class T>
inline void quarterNet(T* c, int ns, int nt, int child) {
  for (int b = 0; b <= nt; ++b) halveBernstein<L>(c + b * (ns + 1) * L, ns, 1, child & 1);
  for (int a = 0; a <= ns; ++a) halveBernstein<L>(c + a * L, nt, ns + 1, child >> 1);
}

// Split the n+1 Bernstein coefficients c[0], c[stride], ... at 1/2 by de Casteljau's
// triangle, which holds both halves: the half on [1/2, 1] replaces c, the half on
// [0, 1/2] goes to left (which must not overlap c). Each value is the same
// (left + right) / 2 of the same operands as halveBernstein's, so both halves are its
// sides 0 and 1 bit for bit (FaceMiss.QuarteringAllFourIsQuarteringEach).
template <int L = 1, class T>
inline void splitBernstein(T* __restrict c, T* __restrict left, int n, int stride) {
  for (int j = 0; j < L; ++j) left[j] = c[j];
  for (int r = 1; r <= n; ++r) {
    for (int i = 0; i <= n - r; ++i)
      for (int j = 0; j < L; ++j)
        c[i * stride * L + j] = (c[i * stride * L + j] + c[(i + 1) * stride * L + j]) * T(0.5);
    for (int j = 0; j < L; ++j) left[r * stride * L + j] = c[j];
  }
}

// All four quarters of a net (of L lanes, count = (ns + 1) (nt + 1) points): quarter
// `child` (numbered as in quarterNet) at out + child L count, the same bits as
// quarterNet's. One split of the rows and two of the columns make all four, where
// quartering each alone halves the rows four times and the columns four times; and
// a face shown missed has every quarter of every piece it looks at made (tricubic
// grazing at 512x512: cast 247 -> 224 ms, 2 cores). The CPU's form: the GLSL twin
// quarters one quarter at a time, to the same bits, in kFaceMissLevels + 1 nets of
// private memory instead of 4 kFaceMissLevels + 1.
template <int L = 1, class T>
inline void quarterNets(const T* c, int ns, int nt, T* out) {
  const int count = (ns + 1) * (nt + 1);
  T* q[4] = {out, out + L * count, out + 2 * L * count, out + 3 * L * count};
  // Along s: the half on [1/2, 1] (quarter 1's place), [0, 1/2] (quarter 0's).
  for (int i = 0; i < L * count; ++i) q[1][i] = c[i];
  for (int b = 0; b <= nt; ++b)
    splitBernstein<L>(q[1] + b * (ns + 1) * L, q[0] + b * (ns + 1) * L, ns, 1);
  // Along t, each s-half: its t-half on [1/2, 1] is quarter 2 or 3, on [0, 1/2] 0 or 1.
  for (int half = 0; half < 2; ++half) {
    for (int i = 0; i < L * count; ++i) q[2 + half][i] = q[half][i];
    for (int a = 0; a <= ns; ++a)
      splitBernstein<L>(q[2 + half] + a * L, q[half] + a * L, nt, ns + 1);
  }
}

// Whether the piece's nets (count points of FaceMissNet's layout at v) lie wholly
// beyond distance m of the ray on one side of one of the lines tried (above).
template <class T>
inline bool netMissesRay(const T* v, int count, T m) {
  constexpr int L = kFaceMissLanes;
  T sum1 = v[0], sum2 = v[1];
  for (int i = 1; i < count; ++i) {
    sum1 += v[L * i];
    sum2 += v[L * i + 1];
  }
  const T mMean = m * (std::abs(sum1) + std::abs(sum2));
  // Without short-circuits: the answer is the same, the loop has no branches.
  bool pos1 = true, neg1 = true, pos2 = true, neg2 = true, mean = true;
  for (int i = 0; i < count; ++i) {
    const T c1 = v[L * i], c2 = v[L * i + 1], w = v[L * i + 2];
    const T mw = m * w;
    pos1 &= c1 > mw;
    neg1 &= c1 < -mw;
    pos2 &= c2 > mw;
    neg2 &= c2 < -mw;
    mean &= sum1 * c1 + sum2 * c2 > mMean * w;
  }
  return pos1 | neg1 | pos2 | neg2 | mean;
}
template <class T>
inline bool netMissesRay(const FaceMissNet<T>& net, int count, T m) {
  return netMissesRay(net.v, count, m);
}

// The nets of face f (degrees ns, nt) projected on the ray's planes (FaceMissNet's
// layout): c_k = n_k . q.xyz - (n_k . o) w and the weight w of each control point. The
// GLSL twin does the same at the head of its rayMissesFace.
template <class T>
inline void faceMissNet(const CellView<T>& cell, int f, const Ray<T>& ray, int ns, int nt,
                        FaceMissNet<T>& net) {
  const T o1 = glm::dot(ray.n1, ray.o), o2 = glm::dot(ray.n2, ray.o);
  for (int b = 0; b <= nt; ++b)
    for (int a = 0; a <= ns; ++a) {
      int ijk[3];
      faceControlPoint(cell.degree, f, a, b, ijk);
      const T* q = cell.ctrl + 4 * controlIndex(cell, ijk[0], ijk[1], ijk[2]);
      T* v = net.v + kFaceMissLanes * (a + b * (ns + 1));
      const Vec3<T> x(q[0], q[1], q[2]);
      v[0] = glm::dot(ray.n1, x) - o1 * q[3];
      v[1] = glm::dot(ray.n2, x) - o2 * q[3];
      v[2] = q[3];
      v[3] = T(0);
    }
}

namespace detail {

// rayMissesFace with the face's degrees NS, NT fixed at compile time (>= 0), else (-1)
// read from the cell: the same steps in the same order, so the same bits, with loops
// the compiler unrolls (tricubic grazing at 512x512 spent 27% of its frame here, 18% with
// the lanes interleaved).
template <class T, int NS, int NT>
inline bool rayMissesFaceN(const CellView<T>& cell, int f, const Ray<T>& ray, T m) {
  const int ns = NS >= 0 ? NS : cell.degree[faceAxisS(f)];
  const int nt = NT >= 0 ? NT : cell.degree[faceAxisT(f)];
  const int count = (ns + 1) * (nt + 1);
  constexpr int L = kFaceMissLanes;
  // quarters[l]: the four quarters of the piece at level l being looked at (level 0:
  // the face), quarter k at L count k; child[l]: the one being looked at.
  FaceMissNet<T> face;
  T quarters[kFaceMissLevels][4 * kMaxOrder * kMaxOrder * L];
  int child[kFaceMissLevels];
  faceMissNet(cell, f, ray, ns, nt, face);
  if (netMissesRay(face, count, m)) return true;
  // Depth-first over the quarters: level l's next quarter is child[l]. The face is
  // shown missed where every quarter of every piece not shown is, so the order does
  // not change the answer: quarters are looked at in quarterNet's order, the twin's.
  quarterNets<L>(face.v, ns, nt, quarters[0]);
  int l = 0;
  child[0] = 0;
  for (;;) {
    if (child[l] == 4) {  // every quarter of level l's piece shown: up a level
      if (l == 0) return true;
      --l;
      ++child[l];
      continue;
    }
    const T* piece = quarters[l] + L * count * child[l];
    if (netMissesRay(piece, count, m)) {
      ++child[l];
    } else {
      if (l + 1 == kFaceMissLevels) return false;  // not shown at the finest level
      quarterNets<L>(piece, ns, nt, quarters[l + 1]);
      ++l;
      child[l] = 0;
    }
  }
}

}  // namespace detail

// Whether the ray provably passes face f of the cell at more than distance m (world
// units) from every point of it: every piece of the face's net, halved up to
// kFaceMissLevels times where it does not yet show it, lies beyond m on one side of a
// line through the ray. False where that is not shown (the ray may meet the face).
template <class T>
inline bool rayMissesFace(const CellView<T>& cell, int f, const Ray<T>& ray, T m) {
  const int ns = cell.degree[faceAxisS(f)], nt = cell.degree[faceAxisT(f)];
  if (ns == nt) switch (ns) {
      case 1:
        return detail::rayMissesFaceN<T, 1, 1>(cell, f, ray, m);
      case 2:
        return detail::rayMissesFaceN<T, 2, 2>(cell, f, ray, m);
      case 3:
        return detail::rayMissesFaceN<T, 3, 3>(cell, f, ray, m);
      case 4:
        return detail::rayMissesFaceN<T, 4, 4>(cell, f, ray, m);
      default:
        break;
    }
  return detail::rayMissesFaceN<T, -1, -1>(cell, f, ray, m);
}

}  // namespace igacast
