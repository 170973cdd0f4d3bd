// GLSL twin of src/kernel/cell.h: a rational Bezier cell as the kernel sees it.
//
// The C++ CellView holds pointers into the KernelScene's flat arrays; here it holds
// indices into the same arrays, held in two storage buffers declared below:
//   sceneCtrl[]  SCALAR, homogeneous control points (w x, w y, w z, w), 4 per point,
//                the patch's Bezier net (KernelScene::ctrl, float or double as SCALAR)
//   sceneAttr[]  SCALAR, the shown attribute's control values, plain (not times w),
//                one per point (KernelScene::attr; bind a 4-byte dummy when none)
// Point (i, j, k) of a cell, i along its local u, is index i + j stride[0] + k stride[1]
// from its first point; its 4 values start at sceneCtrl[cell.ctrl + 4 index], its
// attribute value is sceneAttr[cell.attr + index].
//
// Bindings: set IGACAST_SCENE_SET (default 0), bindings IGACAST_BINDING_CTRL (0) and
// IGACAST_BINDING_ATTR (1); define them before including to move the buffers.
#ifndef IGACAST_CELL_GLSL
#define IGACAST_CELL_GLSL

#include "scalar.glsl"
#include "types.glsl"

#ifndef IGACAST_SCENE_SET
#define IGACAST_SCENE_SET 0
#endif
#ifndef IGACAST_BINDING_CTRL
#define IGACAST_BINDING_CTRL 0
#endif
#ifndef IGACAST_BINDING_ATTR
#define IGACAST_BINDING_ATTR 1
#endif

#ifdef IGACAST_SCENE_BY_ADDRESS
// The two arrays by device address instead (the cast pass: a large model's control
// points exceed one binding, 128 MiB on lavapipe): the shader sets gSceneCtrl and
// gSceneAttr from its addresses before the first evaluation.
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#if SCALAR_IS_DOUBLE
layout(buffer_reference, std430, buffer_reference_align = 8) readonly buffer SceneScalars {
  SCALAR v[];
};
#else
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer SceneScalars {
  SCALAR v[];
};
#endif
SceneScalars gSceneCtrl, gSceneAttr;
#define sceneCtrl gSceneCtrl.v
#define sceneAttr gSceneAttr.v
#else
layout(std430, set = IGACAST_SCENE_SET, binding = IGACAST_BINDING_CTRL) readonly buffer SceneCtrl {
  SCALAR sceneCtrl[];
};
layout(std430, set = IGACAST_SCENE_SET, binding = IGACAST_BINDING_ATTR) readonly buffer SceneAttr {
  SCALAR sceneAttr[];
};
#endif

struct CellView {
  int degree[3];
  int stride[2];
  uint ctrl;     // the cell's first control point: index of its first value in sceneCtrl
  uint attr;     // the cell's first attribute value in sceneAttr (valid if hasAttr)
  bool hasAttr;  // the C++ attr != nullptr
  int orientation;  // sign of det J inside the cell (+1, -1), 0 if not known
};

int controlIndex(CellView c, int i, int j, int k) {
  return i + j * c.stride[0] + k * c.stride[1];
}

#endif  // IGACAST_CELL_GLSL
