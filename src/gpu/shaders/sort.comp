#version 460
// Pass 2 (sort) of the lists front end's GPU twin (accel/common/intervals.cpp
// fragmentsToIntervals + sortIntervals), one pixel per invocation, in three steps
// (SORT_STEP, one module each; prefix.comp runs between them):
//   0 count:     the length of the pixel's list -> count[p]; the most per pixel
//   1 fragments: the list copied to the scratch region at fragBegin[p] (an exclusive
//                prefix sum of count), each fragment with the triangle that wrote it,
//                and sorted there by a total order: fragmentLess (surface, t), ties by
//                the position the fragment has in the CPU's list walk. The order of GPU
//                appends is not deterministic, but the CPU's is: a pixel's fragments are
//                appended in triangle order (the order of the triangle table), and
//                FragmentLists::forEach walks them newest page first, each page in
//                order; the CPU's stable insertion sort keeps ties in that order. So the
//                fragments are first sorted by triangle (rank i), given the CPU's walk
//                position of rank i, then sorted by (surface, t, position). The
//                pixel's distinct surfaces -> intervalCount[p]
//   2 intervals: fragments paired into intervals as fragmentsToIntervals does, written
//                at intervalBegin[p] (the prefix sum of intervalCount) and sorted by
//                intervalBefore (tIn, then surface: a total order, one interval per
//                surface).
// Nothing is held in a fixed local array: a pixel's fragments are sorted in place in
// global memory, however many there are.
#include "lists.glsl"

#ifndef SORT_STEP
#error "compile with -DSORT_STEP=0|1|2"
#endif

layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer Heads { uint64_t head[]; };
layout(set = 0, binding = 1, std430) buffer Count { uint count[]; };
layout(set = 0, binding = 2, std430) buffer FragBegin { uint fragBegin[]; };
layout(set = 0, binding = 3, std430) buffer IntervalCount { uint intervalCount[]; };
layout(set = 0, binding = 4, std430) buffer IntervalBegin { uint intervalBegin[]; };
layout(set = 0, binding = 5, std430) buffer Intervals { uint intervalWords[]; };  // GpuInterval, 8 words
// [1]: the most fragments of a pixel.
layout(set = 0, binding = 6, std430) buffer Status { uint status[]; };

layout(push_constant) uniform Push {
  uint64_t pool;     // FragmentPool
  uint64_t next;     // UintArray
  uint64_t scratch;  // FragmentPool: per fragment (fragment, (triangle, position, 0, 0))
  uint64_t order;    // UintArray: per pool slot, the triangle that wrote it
  uint pixels;
  uint pageSize;
  uint tNearBits;  // float(tNear)
}
pc;

// A fragment in the scratch region: its bits, and (triangle, CPU walk position).
struct Rec {
  uvec4 f;
  uvec4 k;
};

// The total order: fragmentLess (surface, then t), ties by the CPU's walk position
// (distinct within a pixel).
bool fragmentBefore(Rec a, Rec b) {
  const uint sa = fragmentSurface(a.f), sb = fragmentSurface(b.f);
  if (sa != sb) return sa < sb;
  const float ta = uintBitsToFloat(a.f.x), tb = uintBitsToFloat(b.f.x);
  if (ta < tb) return true;
  if (tb < ta) return false;
  return a.k.y < b.k.y;
}

// By the triangle that wrote it (one fragment per triangle and pixel: distinct).
bool triangleBefore(Rec a, Rec b) { return a.k.x < b.k.x; }

// One interval as 8 words: surface, tIn, tOut, stIn, stOut, pad (all bits).
struct Iv {
  uint surface;
  uint tIn, tOut;
  uint stIn0, stIn1, stOut0, stOut1;
};

bool intervalBeforeIv(Iv a, Iv b) {
  const float ta = uintBitsToFloat(a.tIn), tb = uintBitsToFloat(b.tIn);
  return ta < tb || (ta == tb && a.surface < b.surface);
}

Iv loadIv(uint i) {
  const uint o = 8u * i;
  return Iv(intervalWords[o], intervalWords[o + 1u], intervalWords[o + 2u], intervalWords[o + 3u],
            intervalWords[o + 4u], intervalWords[o + 5u], intervalWords[o + 6u]);
}
void storeIv(uint i, Iv v) {
  const uint o = 8u * i;
  intervalWords[o] = v.surface;
  intervalWords[o + 1u] = v.tIn;
  intervalWords[o + 2u] = v.tOut;
  intervalWords[o + 3u] = v.stIn0;
  intervalWords[o + 4u] = v.stIn1;
  intervalWords[o + 5u] = v.stOut0;
  intervalWords[o + 6u] = v.stOut1;
  intervalWords[o + 7u] = 0u;
}

// In-place sorts of [b, b + n): insertion sort for short lists, heapsort past 32
// (any correct sort gives the same result under a total order).
#define IGACAST_SORT(NAME, T, LOAD, STORE, LESS)                     \
  void NAME(uint b, uint n) {                                        \
    if (n <= 32u) {                                                  \
      for (uint i = 1u; i < n; ++i) {                                \
        const T x = LOAD(b + i);                                     \
        uint j = i;                                                  \
        for (; j > 0u; --j) {                                        \
          const T y = LOAD(b + j - 1u);                              \
          if (!LESS(x, y)) break;                                    \
          STORE(b + j, y);                                           \
        }                                                            \
        STORE(b + j, x);                                             \
      }                                                              \
      return;                                                        \
    }                                                                \
    /* heapsort: build a max-heap, then move the top to the end */   \
    for (uint m = 0u; m < n / 2u; ++m) {                             \
      uint root = n / 2u - 1u - m;                                   \
      for (;;) {                                                     \
        uint child = 2u * root + 1u;                                 \
        if (child >= n) break;                                       \
        if (child + 1u < n && LESS(LOAD(b + child), LOAD(b + child + 1u))) ++child; \
        const T r = LOAD(b + root), c = LOAD(b + child);             \
        if (!LESS(r, c)) break;                                      \
        STORE(b + root, c);                                          \
        STORE(b + child, r);                                         \
        root = child;                                                \
      }                                                              \
    }                                                                \
    for (uint m = 1u; m < n; ++m) {                                  \
      const uint end = n - m;                                        \
      const T top = LOAD(b), last = LOAD(b + end);                   \
      STORE(b, last);                                                \
      STORE(b + end, top);                                           \
      uint root = 0u;                                                \
      for (;;) {                                                     \
        uint child = 2u * root + 1u;                                 \
        if (child >= end) break;                                     \
        if (child + 1u < end && LESS(LOAD(b + child), LOAD(b + child + 1u))) ++child; \
        const T r = LOAD(b + root), c = LOAD(b + child);             \
        if (!LESS(r, c)) break;                                      \
        STORE(b + root, c);                                          \
        STORE(b + child, r);                                         \
        root = child;                                                \
      }                                                              \
    }                                                                \
  }

Rec loadRec(uint i) {
  FragmentPool s = FragmentPool(pc.scratch);
  return Rec(s.fragment[2u * i], s.fragment[2u * i + 1u]);
}
void storeRec(uint i, Rec r) {
  FragmentPool s = FragmentPool(pc.scratch);
  s.fragment[2u * i] = r.f;
  s.fragment[2u * i + 1u] = r.k;
}
uvec4 loadFrag(uint i) { return FragmentPool(pc.scratch).fragment[2u * i]; }

IGACAST_SORT(sortFragments, Rec, loadRec, storeRec, fragmentBefore)
IGACAST_SORT(sortByTriangle, Rec, loadRec, storeRec, triangleBefore)
IGACAST_SORT(sortIntervalsIv, Iv, loadIv, storeIv, intervalBeforeIv)

void main() {
  const uint p = gl_GlobalInvocationID.x;
  if (p >= pc.pixels) return;
#if SORT_STEP == 0
  UintArray next = UintArray(pc.next);
  const uint64_t h = head[p];
  uint n = 0u;
  uint page1 = headPage(h);
  if (page1 != 0u) {
    n = headCount(h);
    page1 = next.value[page1 - 1u];
    while (page1 != 0u) {
      n += pc.pageSize;
      page1 = next.value[page1 - 1u];
    }
  }
  count[p] = n;
  atomicMax(status[1], n);
#elif SORT_STEP == 1
  UintArray next = UintArray(pc.next);
  FragmentPool pool = FragmentPool(pc.pool);
  UintArray order = UintArray(pc.order);
  const uint b = fragBegin[p], n = count[p];
  const uint64_t h = head[p];
  uint page1 = headPage(h), inPage = headCount(h), k = 0u;
  while (page1 != 0u) {
    for (uint i = 0u; i < inPage; ++i) {
      const uint slot = (page1 - 1u) * pc.pageSize + i;
      storeRec(b + k++, Rec(pool.fragment[slot], uvec4(order.value[slot], 0u, 0u, 0u)));
    }
    page1 = next.value[page1 - 1u];
    inPage = pc.pageSize;
  }
  // The CPU's append order is the triangle order; rank i sits in page i / P, and
  // forEach walks the newest page (n - (pages - 1) P fragments) first, then the older
  // full pages: position max(0, n - (i / P + 1) P) + i mod P.
  sortByTriangle(b, n);
  for (uint i = 0u; i < n; ++i) {
    Rec r = loadRec(b + i);
    const uint newer = (i / pc.pageSize + 1u) * pc.pageSize;
    r.k.y = (n > newer ? n - newer : 0u) + i % pc.pageSize;
    storeRec(b + i, r);
  }
  sortFragments(b, n);
  uint surfaces = 0u;
  for (uint i = 0u; i < n; ++i)
    if (i == 0u || fragmentSurface(loadFrag(b + i)) != fragmentSurface(loadFrag(b + i - 1u)))
      ++surfaces;
  intervalCount[p] = surfaces;
#else
  const uint b = fragBegin[p], n = count[p];
  const uint out0 = intervalBegin[p];
  const uint inf = 0x7f800000u, minusInf = 0xff800000u;
  uint w = out0;
  for (uint i = 0u; i < n;) {
    const uint s = fragmentSurface(loadFrag(b + i));
    Iv iv = Iv(s, inf, minusInf, 0u, 0u, 0u, 0u);
    uint j = i;
    for (; j < n; ++j) {
      const uvec4 g = loadFrag(b + j);
      if (fragmentSurface(g) != s) break;
      const bool isFlat = (g.y & kFragmentFlat) != 0u, isBackFace = (g.y & kFragmentBack) != 0u;
      const bool isFront = isFlat || !isBackFace;
      const bool isBack = isFlat || isBackFace;
      const float t = uintBitsToFloat(g.x);
      if (isFront && t < uintBitsToFloat(iv.tIn)) iv.tIn = g.x, iv.stIn0 = g.z, iv.stIn1 = g.w;
      if (isBack && t > uintBitsToFloat(iv.tOut)) iv.tOut = g.x, iv.stOut0 = g.z, iv.stOut1 = g.w;
    }
    if (iv.tOut == minusInf) {  // front only: seen edge-on at the silhouette
      iv.tOut = iv.tIn;
      iv.stOut0 = iv.stIn0, iv.stOut1 = iv.stIn1;
    }
    if (iv.tIn == inf) {  // back only: the front is behind the near plane
      iv.tIn = pc.tNearBits;
      iv.stIn0 = iv.stOut0, iv.stIn1 = iv.stOut1;
    }
    storeIv(w++, iv);
    i = j;
  }
  sortIntervalsIv(out0, w - out0);
#endif
}
