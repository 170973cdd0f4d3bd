// VTK's higher-order hexahedra (docs/toolchain.md "VTK's higher-order cells"): the
// point order of VTK_BEZIER_HEXAHEDRON (79) and VTK_LAGRANGE_HEXAHEDRON (72), the k-edge
// order of files before version 2.2, and the exact conversion of a Lagrange cell's
// equispaced nodes to Bezier control points.
#pragma once

#include <array>
#include <vector>

namespace igacast::vtkhex {

inline constexpr int kLagrangeHexahedron = 72;
inline constexpr int kBezierHexahedron = 79;

// VTK's point index of grid point (i, j, k) of a hexahedron of degrees (p, q, r)
// (vtkHigherOrderHexahedron::PointIndexFromIJK of VTK 9.1 and later, file version
// 2.2). With oldKEdges the last two k-edges are swapped, as files before 2.2 store them.
int pointIndex(int i, int j, int k, const std::array<int, 3>& degree, bool oldKEdges = false);

// For every VTK point index of the cell, the lexicographic index i + (p+1) (j + (q+1) k).
std::vector<int> lexicographicOfVtk(const std::array<int, 3>& degree, bool oldKEdges = false);

// Bezier coefficients of the polynomial of degree `degree` (per direction) that takes
// the values `nodes` (lexicographic, `stride` doubles per point) at the equispaced
// parameters (a/p, b/q, c/r): per direction, the Bernstein collocation system solved
// by Gaussian elimination with partial pivoting. In place.
void lagrangeToBezier(const std::array<int, 3>& degree, int stride, std::vector<double>& values);

}  // namespace igacast::vtkhex
