// The software rasterizer of the lists front end (paper 6.1.2): the hull triangles
// of the needed surfaces, projected with the camera of DESIGN.md, near-clipped, and
// scan-converted at pixel centres with a watertight edge-function test (shared edges
// evaluated in one canonical direction, a top-left rule for ties). Each covered pixel
// gives a fragment: depth t along the pixel's unit ray, surface, front/back, and the
// perspective-correct interpolation of the hull vertices' face parameters.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "accel/lists/fragment_lists.h"
#include "model/model.h"
#include "kernel/camera.h"

namespace igacast {

struct ScreenVertex {
  glm::dvec3 world;
  glm::dvec2 uv;
  double x = 0, y = 0;  // screen: pixel (row, col) has its centre at (col + 0.5, row + 0.5)
  double z = 0;         // camera depth (along the view direction)
};

struct ScreenHull {
  uint32_t surface;
  int32_t hull;  // index into Model::hulls
  bool flat;
  bool clipped;           // some vertex is in front of the near plane
  double x0, y0, x1, y1;  // screen bounding box (of the near-clipped triangles)
};

// The hulls of one frame in screen space.
class HullProjection {
 public:
  void project(const Model& m, const CameraFrame<double>& cam, const std::vector<uint32_t>& surfaces,
               double zNear);

  const std::vector<ScreenHull>& hulls() const { return hulls_; }
  const ScreenVertex* vertices(const ScreenHull& h) const {
    return &verts_[vertexBegin_[&h - hulls_.data()]];
  }
  double zNear() const { return zNear_; }
  const CameraFrame<double>& camera() const { return cam_; }

 private:
  CameraFrame<double> cam_;
  double zNear_ = 0;
  std::vector<ScreenHull> hulls_;
  std::vector<size_t> vertexBegin_;
  std::vector<ScreenVertex> verts_;
};

ScreenVertex toScreen(const CameraFrame<double>& cam, const glm::dvec3& world, const glm::dvec2& uv);

// One hull triangle as rasterizeHull scan-converts it, for the GPU twin's generate pass
// (src/gpu/lists_passes.h), which re-does the per-pixel test and fragment in its
// fragment shader: the near-clipped vertices with their canonical ids (clipped ones get
// ids of their own), back-facing, the winding sign, the top-left flag of edge k
// (opposite vertex k: from vertex (k + 1) % 3 to (k + 2) % 3) and the pixel centres of
// its screen bounding box inside the given pixel range, all as rasterizeHull computes them.
struct RasterTriangle {
  ScreenVertex v[3];
  uint32_t id[3];
  bool back;
  double sign;
  bool topLeft[3];
  int c0, c1, r0, r1;  // inclusive pixel range; empty (c0 > c1 or r0 > r1) when nothing to scan
};

// Calls f for every triangle of hull h that rasterizeHull would scan in
// [row0, row1) x [col0, col1) (those of zero or non-finite area are skipped as there),
// in rasterizeHull's order. Changes nothing the CPU computes.
void forEachRasterTriangle(const Model& m, const HullProjection& proj, const ScreenHull& h, int row0,
                           int row1, int col0, int col1,
                           const std::function<void(const RasterTriangle&)>& f);

// Rasterizes one hull into the pixels of [row0, row1) x [col0, col1). Returns false
// as soon as a fragment does not fit (the caller re-renders the tile later).
bool rasterizeHull(const Model& m, const HullProjection& proj, const ScreenHull& h, int row0,
                   int row1, int col0, int col1, FragmentLists& lists, uint64_t& fragments);

}  // namespace igacast
