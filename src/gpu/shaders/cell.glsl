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

layout(std430, set = IGACAST_SCENE_SET, binding = IGACAST_BINDING_CTRL) readonly buffer SceneCtrl {
  SCALAR sceneCtrl[];
};
layout(std430, set = IGACAST_SCENE_SET, binding = IGACAST_BINDING_ATTR) readonly buffer SceneAttr {
  SCALAR sceneAttr[];
};

struct CellView {
  int degree[3];
  int stride[2];
  uint ctrl;     // the cell's first control point: index of its first value in sceneCtrl
  uint attr;     // the cell's first attribute value in sceneAttr (valid if hasAttr)
  bool hasAttr;  // the C++ attr != nullptr
};

int controlIndex(CellView c, int i, int j, int k) {
  return i + j * c.stride[0] + k * c.stride[1];
}

#endif  // IGACAST_CELL_GLSL
