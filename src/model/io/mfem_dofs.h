// MFEM 4.10's dof layout of a NURBS patch-topology mesh (mesh/nurbs.cpp,
// mesh/nurbs.hpp): vertex dofs, then edge interiors in file order, then face
// interiors (faces numbered by first use, keeping that element's vertex order), then
// patch interiors; NURBSPatchMap maps a patch's (i, j, k) to a dof with the edge and
// face orientations.
#pragma once

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "model/io/mfem_text.h"

namespace igacast::mfem {

constexpr int kHexEdges[12][2] = {{0, 1}, {1, 2}, {3, 2}, {0, 3}, {4, 5}, {5, 6},
                                  {7, 6}, {4, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
constexpr int kHexFaces[6][4] = {{3, 2, 1, 0}, {0, 1, 5, 4}, {1, 2, 6, 5},
                                 {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}};

// Whitespace tokens with '#' comments removed, remembering each token's line.
struct Mesh {
  bool nc = false;
  std::vector<std::array<int, 8>> elems;
  std::vector<std::array<int, 3>> edges;  // kv, a, b (file order)
  std::map<std::pair<int, int>, int> edgeOf;
  int nv = 0;
  std::vector<KnotVec> kvs;
  // Where the knot vectors are named (the mesh's knotvectors count; a space's order).
  int kvLine = 0;
  std::string kvField = "knotvectors";
  // Faces numbered by first use, in the vertex order of that element.
  std::vector<std::array<int, 4>> faces;
  std::vector<std::array<int, 6>> elemFaces;
  std::vector<int> eoff, foff, poff;
  std::set<int> masterEdges, masterFaces;
  int ndof = 0;
  // NC-patch: hanging vertices of each master face, by (k1, k2).
  struct Grid {
    std::array<int, 4> pv;
    int n1 = 0, n2 = 0;
    std::map<std::pair<int, int>, int> at;
    std::map<int, std::pair<int, int>> pos;
  };
  std::map<std::array<int, 4>, Grid> grids;  // key: sorted parent vertices

  int edge(int a, int b, const Tokens& tk) const {
    const auto it = edgeOf.find({std::min(a, b), std::max(a, b)});
    if (it == edgeOf.end())
      tk.fail("edges", fmt::format("the elements use edge {}-{}, which is not listed", a, b));
    return it->second;
  }
  int ncpOfEdge(int e) const { return kvs[edges[e][0]].ncp(); }
};

inline std::array<int, 4> sortedKey(std::array<int, 4> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// Numbers the edge, face and patch dofs (GenerateOffsets).
void numberDofs(Mesh& m, const Tokens& tk);

// NURBSPatchMap::operator()(i, j, k) for element ei; sets the patch's net size.
std::vector<int> patchDofs(const Mesh& m, int ei, std::array<int, 3>& size, const Tokens& tk);

// NC-patch (degree 1): control points on a master edge or face are hanging vertices,
// found through the parent face's (k1, k2) grid.
void applyHangingVertices(const Mesh& m, int ei, const std::array<int, 3>& n,
                          std::vector<int>& dofs);

}  // namespace igacast::mfem
