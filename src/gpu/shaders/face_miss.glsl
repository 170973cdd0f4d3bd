// GLSL twin of src/kernel/face_miss.h: proving that a ray misses a face before any
// evaluation, from the face's control net projected on the ray's two planes, halved as
// in Bezier clipping until every piece lies wholly on one side of a line through the
// ray. The same steps in the same order as the C++: additions, halvings and products,
// no division or square root; where the C++ makes a piece's four quarters at once
// (quarterNets), the same values, this twin makes the one it looks at (quarterNet).
//
// The nets of each level's piece (c1, c2, w; the C++'s face net and quarters) are
// the module-scope array gFaceMissNets here, net l's k-th array (c1, c2, w) at
// faceMissBase(l, k): a GLSL function takes an array by copy, so the functions below
// work on that one array by offsets. Each halving is faceMissMid, `precise`
// (docs/gpu.md: NIR may otherwise rewrite the products' chains), and the downward
// loop counts up (i = n - k) as in the C++ (lavapipe's downward-loop miscompile).
#ifndef IGACAST_FACE_MISS_GLSL
#define IGACAST_FACE_MISS_GLSL

#include "cell.glsl"
#include "face.glsl"
#include "ray.glsl"
#include "types.glsl"

// kernel/face_miss.h's kFaceMissLevels, passed by the shader build (shaders.cmake).
#ifndef IGACAST_FACE_MISS_LEVELS
#error "IGACAST_FACE_MISS_LEVELS comes from src/kernel/face_miss.h through src/gpu/shaders.cmake"
#endif
const int kFaceMissLevels = IGACAST_FACE_MISS_LEVELS;
const int kFaceMissNetSize = kMaxOrder * kMaxOrder;

SCALAR gFaceMissNets[(kFaceMissLevels + 1) * 3 * kFaceMissNetSize];

int faceMissBase(int level, int k) {
  return (3 * level + k) * kFaceMissNetSize;
}

// (a + b) / 2 as IEEE rounds it.
SCALAR faceMissMid(SCALAR a, SCALAR b) {
  precise SCALAR r = (a + b) * SCALAR(0.5LF);
  return r;
}

// halveBernstein on gFaceMissNets[base], [base + stride], ...
void halveBernstein(int base, int n, int stride, int side) {
  if (side == 0) {
    for (int r = 1; r <= n; ++r)
      for (int k = 0; k <= n - r; ++k) {
        const int i = n - k;
        gFaceMissNets[base + i * stride] =
            faceMissMid(gFaceMissNets[base + (i - 1) * stride], gFaceMissNets[base + i * stride]);
      }
  } else {
    for (int r = 1; r <= n; ++r)
      for (int i = 0; i <= n - r; ++i)
        gFaceMissNets[base + i * stride] =
            faceMissMid(gFaceMissNets[base + i * stride], gFaceMissNets[base + (i + 1) * stride]);
  }
}

// quarterNet on the net at gFaceMissNets[base].
void quarterNet(int base, int ns, int nt, int child) {
  for (int b = 0; b <= nt; ++b) halveBernstein(base + b * (ns + 1), ns, 1, child & 1);
  for (int a = 0; a <= ns; ++a) halveBernstein(base + a, nt, ns + 1, child >> 1);
}

// netMissesRay on level `level`'s piece.
bool netMissesRay(int level, int count, SCALAR m) {
  const int c1 = faceMissBase(level, 0), c2 = faceMissBase(level, 1), w = faceMissBase(level, 2);
  SCALAR sum1 = gFaceMissNets[c1], sum2 = gFaceMissNets[c2];
  for (int i = 1; i < count; ++i) {
    sum1 += gFaceMissNets[c1 + i];
    sum2 += gFaceMissNets[c2 + i];
  }
  const SCALAR mMean = m * (abs(sum1) + abs(sum2));
  bool pos1 = true, neg1 = true, pos2 = true, neg2 = true, mean = true;
  for (int i = 0; i < count; ++i) {
    const SCALAR a = gFaceMissNets[c1 + i], b = gFaceMissNets[c2 + i], wi = gFaceMissNets[w + i];
    const SCALAR mw = m * wi;
    pos1 = pos1 && a > mw;
    neg1 = neg1 && a < -mw;
    pos2 = pos2 && b > mw;
    neg2 = neg2 && b < -mw;
    mean = mean && sum1 * a + sum2 * b > mMean * wi;
  }
  return pos1 || neg1 || pos2 || neg2 || mean;
}

bool rayMissesFace(CellView cell, int f, Ray ray, SCALAR m) {
  const int ns = cell.degree[faceAxisS(f)], nt = cell.degree[faceAxisT(f)];
  const int count = (ns + 1) * (nt + 1);
  int child[kFaceMissLevels];
  const SCALAR o1 = glmDot(ray.n1, ray.o), o2 = glmDot(ray.n2, ray.o);
  for (int b = 0; b <= nt; ++b)
    for (int a = 0; a <= ns; ++a) {
      int ijk[3];
      faceControlPoint(cell.degree, f, a, b, ijk);
      const uint q = cell.ctrl + 4u * uint(controlIndex(cell, ijk[0], ijk[1], ijk[2]));
      const SCALAR3 x = SCALAR3(sceneCtrl[q], sceneCtrl[q + 1u], sceneCtrl[q + 2u]);
      const SCALAR q3 = sceneCtrl[q + 3u];
      const int i = a + b * (ns + 1);
      gFaceMissNets[faceMissBase(0, 0) + i] = glmDot(ray.n1, x) - o1 * q3;
      gFaceMissNets[faceMissBase(0, 1) + i] = glmDot(ray.n2, x) - o2 * q3;
      gFaceMissNets[faceMissBase(0, 2) + i] = q3;
    }
  if (netMissesRay(0, count, m)) return true;
  // Depth-first over the quarters: level l's next quarter is child[l].
  int l = 0;
  child[0] = 0;
  for (;;) {
    if (child[l] == 4) {  // every quarter of level l's piece shown: up a level
      if (l == 0) return true;
      --l;
      ++child[l];
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const int from = faceMissBase(l, k), to = faceMissBase(l + 1, k);
      for (int i = 0; i < count; ++i) gFaceMissNets[to + i] = gFaceMissNets[from + i];
      quarterNet(to, ns, nt, child[l]);
    }
    if (netMissesRay(l + 1, count, m)) {
      ++child[l];
    } else {
      if (l + 1 == kFaceMissLevels) return false;  // not shown at the finest level
      ++l;
      child[l] = 0;
    }
  }
  return false;  // not reached
}

#endif  // IGACAST_FACE_MISS_GLSL
