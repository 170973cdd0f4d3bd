// Rational Bezier cells: the model after Bezier extraction (paper section 4).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "kernel/cell.h"
#include "model/big_array.h"
#include "model/nurbs.h"

namespace igacast {

// All cells of a model, structure of arrays. Cell c of patch p with span (si, sj, sk)
// is patches[p].firstCell + si + nu (sj + nv sk). Control points are stored once per
// patch, in its Bezier net (every interior knot raised to multiplicity p by knot
// insertion); neighbouring cells share their boundary points (kernel/cell.h). That
// is (2n+1)^3 instead of 27 n^3 points for n^3 quadratic cells.
struct CellSet {
  std::vector<uint32_t> patch;
  std::vector<std::array<int32_t, 3>> span;           // span index per direction in its patch
  std::vector<std::array<glm::dvec2, 3>> spanBounds;  // the knot span [lo, hi] per direction
  std::vector<std::array<uint8_t, 3>> degree;
  std::vector<uint64_t> offset;                 // index of the cell's first control point
  std::vector<std::array<int32_t, 2>> stride;   // index steps along local v and w
  BigVector<double> ctrl;                       // homogeneous (w x, w y, w z, w) per point
  std::vector<BigVector<double>> attr;          // per attribute: plain control value per point
  std::vector<std::vector<glm::dvec2>> bounds;  // per attribute, per cell: (min, max)
  std::vector<double> size;                     // S: diagonal of the control-net bounding box
  std::vector<int8_t> orientation;              // sign of det J at the cell's centre
  std::vector<glm::dvec3> lo, hi;               // control-net bounding box

  size_t count() const { return patch.size(); }
  size_t pointCount() const { return ctrl.size() / 4; }
  int controlCount(size_t c) const {
    return (degree[c][0] + 1) * (degree[c][1] + 1) * (degree[c][2] + 1);
  }
  // Cell c's view into `points`, a copy of ctrl in T (the kernel's float copies), without
  // an attribute or orientation.
  template <class T>
  CellView<T> viewIn(const T* points, size_t c) const {
    CellView<T> v{};
    for (int d = 0; d < 3; ++d) v.degree[d] = degree[c][d];
    v.stride[0] = stride[c][0];
    v.stride[1] = stride[c][1];
    v.ctrl = points + 4 * offset[c];
    v.attr = nullptr;
    return v;
  }
  CellView<double> view(size_t c, int attribute = -1) const {
    CellView<double> v = viewIn(ctrl.data(), c);
    v.attr = attribute >= 0 ? attr[attribute].data() + offset[c] : nullptr;
    v.orientation = c < orientation.size() ? orientation[c] : 0;  // 0 while being computed
    return v;
  }
  // Global point index of the cell's control point (i, j, k), or of local index
  // q = i + (p0+1) (j + (p1+1) k).
  uint64_t pointIndex(size_t c, int i, int j, int k) const {
    return offset[c] + i + static_cast<int64_t>(j) * stride[c][0] +
           static_cast<int64_t>(k) * stride[c][1];
  }
  uint64_t pointIndex(size_t c, int q) const {
    const int n0 = degree[c][0] + 1, n1 = degree[c][1] + 1;
    return pointIndex(c, q % n0, (q / n0) % n1, q / (n0 * n1));
  }
  glm::dvec3 point(size_t c, int q) const {  // cartesian control point
    const double* h = ctrl.data() + 4 * pointIndex(c, q);
    return glm::dvec3(h[0], h[1], h[2]) / h[3];
  }
  double weight(size_t c, int q) const { return ctrl[4 * pointIndex(c, q) + 3]; }
  double attribute(int a, size_t c, int q) const { return attr[a][pointIndex(c, q)]; }
};

// Where a patch's cells are and how its parameters map to them.
struct PatchCells {
  uint32_t firstCell = 0;
  std::array<int, 3> spans{};                 // non-empty spans per direction
  std::array<std::vector<double>, 3> breaks;  // span boundaries (spans + 1 values)
  std::array<std::vector<int>, 3> knotMult;   // multiplicity of each interior break
  uint64_t firstPoint = 0;                    // the patch's Bezier net in CellSet::ctrl
  std::array<int, 3> netSize{};

  uint32_t cell(int si, int sj, int sk) const {
    return firstCell + static_cast<uint32_t>(si + spans[0] * (sj + spans[1] * sk));
  }
};

// Bezier extraction of every patch (TBB over patches and cells).
void extractCells(const NurbsModel& model, CellSet& cells, std::vector<PatchCells>& patches);

// The cell holding patch parameter uvw (right-hand span at an interior knot, last span
// at the end of the range) and the local parameters there.
struct CellLocation {
  uint32_t cell;
  glm::dvec3 local;
};
CellLocation locateCell(const PatchCells& patch, const glm::dvec3& uvw);

}  // namespace igacast
