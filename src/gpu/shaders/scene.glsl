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
// plus cell.glsl's sceneCtrl and sceneAttr. Bindings IGACAST_BINDING_CELL_OFFSET (2),
// IGACAST_BINDING_CELL_STRIDE (3), IGACAST_BINDING_CELL_DEGREE (4) of set
// IGACAST_SCENE_SET; the later passes add the remaining tables the same way.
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

// Byte `b` of the packed uint8 degree array.
uint sceneCellDegreeByte(uint b) {
  return (sceneCellDegree[b >> 2] >> (8u * (b & 3u))) & 0xffu;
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
  return v;
}

#endif  // IGACAST_SCENE_GLSL
