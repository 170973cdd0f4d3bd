// GLSL twin of the cell tables of src/kernel/scene.h (KernelScene) and of
// KernelScene::cell. The host uploads the KernelScene arrays as they are
// (render/kernel_data.h makeKernelData), one storage buffer each, no conversion:
//   sceneCellOffset[]  uvec2, one per cell: the uint64 index of the cell's first control
//                      point, as (low word, high word) (little-endian uint64; the high
//                      word is 0, since one binding holds at most 128 MiB on lavapipe)
//   sceneCellStride[]  int, 2 per cell
//   sceneCellDegree[]  uint, the uint8 degrees, 3 per cell, packed 4 to a word (byte b
//                      of the array is bits 8 (b % 4).. of word b / 4; the buffer is
//                      padded to a whole word), so no 8-bit storage feature is needed
//   sceneCellOrientation[] the int8 signs of det J, 1 per cell, packed 4 to a word as
//                      the degrees (read by sceneCellOrientation(c))
// plus cell.glsl's sceneCtrl and sceneAttr. Bindings IGACAST_BINDING_CELL_OFFSET (2),
// IGACAST_BINDING_CELL_STRIDE (3), IGACAST_BINDING_CELL_DEGREE (4),
// IGACAST_BINDING_CELL_ORIENTATION (5) of set IGACAST_SCENE_SET.
//
// The walk's tables (defined only with IGACAST_WALK_TABLES), bindings 5..13 unless
// their macros say otherwise (a shader with them moves the orientation to 7, cast.comp),
// the uint8 arrays packed 4 to a word as above:
//   sceneCellSize[]         SCALAR, S per cell          (IGACAST_BINDING_CELL_SIZE, 5)
//   sceneAttrBounds[]       SCALAR, 2 per cell          (IGACAST_BINDING_ATTR_BOUNDS, 6)
//   (7: the orientation above)
//   sceneCellLo[]           SCALAR, 3 per cell          (IGACAST_BINDING_CELL_LO, 8)
//   sceneCellHi[]           SCALAR, 3 per cell          (IGACAST_BINDING_CELL_HI, 9)
//   sceneSurfaceFace[]      uint, 1 per surface         (IGACAST_BINDING_SURFACE_FACE, 10)
//   sceneFaceKind[]         uint8 packed, 1 per face    (IGACAST_BINDING_FACE_KIND, 11)
//   sceneFaceTwin[]         int, 1 per face             (IGACAST_BINDING_FACE_TWIN, 12)
//   sceneTwinOrientation[]  uint8 packed, 1 per face    (IGACAST_BINDING_TWIN_ORIENTATION, 13)
#ifndef IGACAST_SCENE_GLSL
#define IGACAST_SCENE_GLSL

#include "cell.glsl"

#ifndef IGACAST_BINDING_CELL_OFFSET
#define IGACAST_BINDING_CELL_OFFSET 2
#endif
#ifndef IGACAST_BINDING_CELL_STRIDE
#define IGACAST_BINDING_CELL_STRIDE 3
#endif
#ifndef IGACAST_BINDING_CELL_DEGREE
#define IGACAST_BINDING_CELL_DEGREE 4
#endif
#ifndef IGACAST_BINDING_CELL_ORIENTATION
#define IGACAST_BINDING_CELL_ORIENTATION 5
#endif

layout(std430, set = IGACAST_SCENE_SET,
       binding = IGACAST_BINDING_CELL_OFFSET) readonly buffer SceneCellOffset {
  uvec2 sceneCellOffset[];
};
layout(std430, set = IGACAST_SCENE_SET,
       binding = IGACAST_BINDING_CELL_STRIDE) readonly buffer SceneCellStride {
  int sceneCellStride[];
};
layout(std430, set = IGACAST_SCENE_SET,
       binding = IGACAST_BINDING_CELL_DEGREE) readonly buffer SceneCellDegree {
  uint sceneCellDegree[];
};

layout(std430, set = IGACAST_SCENE_SET,
       binding = IGACAST_BINDING_CELL_ORIENTATION) readonly buffer SceneCellOrientation {
  uint sceneCellOrientationWords[];
};

// Byte b of a packed uint8 array.
uint packedByte(uint word, uint b) { return (word >> (8u * (b & 3u))) & 0xffu; }

// Byte `b` of the packed uint8 degree array.
uint sceneCellDegreeByte(uint b) { return packedByte(sceneCellDegree[b >> 2], b); }

int sceneCellOrientation(uint c) {  // int8: sign-extended
  const uint u = packedByte(sceneCellOrientationWords[c >> 2], c);
  return u >= 128u ? int(u) - 256 : int(u);
}

// KernelScene::cell(c); `withAttr`: the scene has an attribute (the C++ attr != nullptr).
CellView sceneCell(uint c, bool withAttr) {
  CellView v;
  for (int d = 0; d < 3; ++d) v.degree[d] = int(sceneCellDegreeByte(3u * c + uint(d)));
  v.stride[0] = sceneCellStride[2u * c];
  v.stride[1] = sceneCellStride[2u * c + 1u];
  const uint offset = sceneCellOffset[c].x;  // the high word is 0 (see above)
  v.ctrl = 4u * offset;
  v.attr = offset;
  v.hasAttr = withAttr;
  v.orientation = sceneCellOrientation(c);
  return v;
}

// A candidate interval from a front end (struct Interval): the ray is inside the proxy
// of `surface` between tIn and tOut; stIn/stOut are face-parameter guesses at entry and
// exit (of the surface's primary face). Float, as in the C++.
struct Interval {
  uint surface;
  float tIn, tOut;
  vec2 stIn, stOut;
};

// intervalBefore: by entry depth, ties by surface.
bool intervalBefore(Interval a, Interval b) {
  return a.tIn < b.tIn || (a.tIn == b.tIn && a.surface < b.surface);
}

const uint kKindOuter = 0u, kKindInner = 1u, kKindDegenerate = 2u, kKindPartialContact = 3u;

// Where the ray is inside an axis-aligned box: [t0, t1], empty if t0 > t1. The C++
// takes pointers to the box's corners; here they are the vectors.
void rayBoxInterval(SCALAR3 o, SCALAR3 d, SCALAR3 lo, SCALAR3 hi, out SCALAR t0, out SCALAR t1) {
  t0 = SCALAR(0);
  t1 = SCALAR(1e30LF);
  for (int k = 0; k < 3; ++k) {
    if (d[k] == SCALAR(0)) {
      if (o[k] < lo[k] || o[k] > hi[k]) t0 = SCALAR(1e30LF);
      continue;
    }
    SCALAR a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    if (a > b) {
      const SCALAR x = a;
      a = b;
      b = x;
    }
    t0 = t0 < a ? a : t0;  // std::max(t0, a)
    t1 = b < t1 ? b : t1;  // std::min(t1, b)
  }
}

// Face parameters of the twin face for our parameters st (FaceSet::twinOrientation).
SCALAR2 toTwinFace(uint o, SCALAR2 st) {
  if ((o & 1u) != 0u) st = SCALAR2(st.y, st.x);
  if ((o & 2u) != 0u) st.x = SCALAR(1) - st.x;
  if ((o & 4u) != 0u) st.y = SCALAR(1) - st.y;
  return st;
}

#ifdef IGACAST_WALK_TABLES
#ifndef IGACAST_BINDING_CELL_SIZE
#define IGACAST_BINDING_CELL_SIZE 5
#endif
#ifndef IGACAST_BINDING_ATTR_BOUNDS
#define IGACAST_BINDING_ATTR_BOUNDS 6
#endif
#ifndef IGACAST_BINDING_CELL_LO
#define IGACAST_BINDING_CELL_LO 8
#endif
#ifndef IGACAST_BINDING_CELL_HI
#define IGACAST_BINDING_CELL_HI 9
#endif
#ifndef IGACAST_BINDING_SURFACE_FACE
#define IGACAST_BINDING_SURFACE_FACE 10
#endif
#ifndef IGACAST_BINDING_FACE_KIND
#define IGACAST_BINDING_FACE_KIND 11
#endif
#ifndef IGACAST_BINDING_FACE_TWIN
#define IGACAST_BINDING_FACE_TWIN 12
#endif
#ifndef IGACAST_BINDING_TWIN_ORIENTATION
#define IGACAST_BINDING_TWIN_ORIENTATION 13
#endif

layout(std430, set = IGACAST_SCENE_SET, binding = IGACAST_BINDING_CELL_SIZE) readonly buffer
    SceneCellSize { SCALAR sceneCellSize[]; };
layout(std430, set = IGACAST_SCENE_SET, binding = IGACAST_BINDING_ATTR_BOUNDS) readonly buffer
    SceneAttrBounds { SCALAR sceneAttrBounds[]; };
layout(std430, set = IGACAST_SCENE_SET, binding = IGACAST_BINDING_CELL_LO) readonly buffer
    SceneCellLo { SCALAR sceneCellLo[]; };
layout(std430, set = IGACAST_SCENE_SET, binding = IGACAST_BINDING_CELL_HI) readonly buffer
    SceneCellHi { SCALAR sceneCellHi[]; };
layout(std430, set = IGACAST_SCENE_SET, binding = IGACAST_BINDING_SURFACE_FACE) readonly buffer
    SceneSurfaceFace { uint sceneSurfaceFace[]; };
layout(std430, set = IGACAST_SCENE_SET, binding = IGACAST_BINDING_FACE_KIND) readonly buffer
    SceneFaceKind { uint sceneFaceKindWords[]; };
layout(std430, set = IGACAST_SCENE_SET, binding = IGACAST_BINDING_FACE_TWIN) readonly buffer
    SceneFaceTwin { int sceneFaceTwin[]; };
layout(std430, set = IGACAST_SCENE_SET, binding = IGACAST_BINDING_TWIN_ORIENTATION) readonly buffer
    SceneTwinOrientation { uint sceneTwinOrientationWords[]; };

uint sceneFaceKind(uint f) { return packedByte(sceneFaceKindWords[f >> 2], f); }
uint sceneTwinOrientation(uint f) { return packedByte(sceneTwinOrientationWords[f >> 2], f); }
SCALAR3 sceneCellLoOf(uint c) {
  return SCALAR3(sceneCellLo[3u * c], sceneCellLo[3u * c + 1u], sceneCellLo[3u * c + 2u]);
}
SCALAR3 sceneCellHiOf(uint c) {
  return SCALAR3(sceneCellHi[3u * c], sceneCellHi[3u * c + 1u], sceneCellHi[3u * c + 2u]);
}
#endif  // IGACAST_WALK_TABLES

#endif  // IGACAST_SCENE_GLSL
