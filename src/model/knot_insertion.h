// Knot insertion (Boehm 1980) as a linear map on the control points of one direction.
//
// Refining a knot vector replaces the n control points of a direction by m >= n new
// ones, each a convex combination of at most degree+1 consecutive old ones. We compute
// that map once per direction (Boehm's algorithm run on the identity) and apply it to
// every line of the tensor net and to every component at once (homogeneous
// coordinates and attributes), which is what both Bezier extraction and the
// generators' h-refinement need.
#pragma once

#include <array>
#include <vector>

#include "model/nurbs.h"

namespace igacast {

struct KnotRefinement {
  int degree = 0;
  std::vector<double> knots;  // the refined knot vector
  int inCount = 0, outCount = 0;
  std::vector<int> first;    // per new point: index of its first old point
  std::vector<double> coef;  // per new point: degree + 1 weights of old points first..
};

// Inserts the knots X (any order, each a value strictly inside the knot range or equal
// to an existing interior knot) into U.
KnotRefinement insertKnots(int degree, const std::vector<double>& U, std::vector<double> X);

// The knots to insert so that every interior knot has multiplicity >= degree: the
// control points of span s are then the Bezier control points of that span.
std::vector<double> bezierExtractionKnots(int degree, const std::vector<double>& U);

// Applies r along direction d of a tensor grid of `dims` points with `comps` values
// each (point index i + dims[0] (j + dims[1] k), component fastest).
std::vector<double> applyRefinement(const KnotRefinement& r, int d, const std::array<int, 3>& dims,
                                    int comps, const std::vector<double>& in);

// h-refinement of a whole patch (geometry and attributes, in homogeneous form), used
// by the generators: inserts X[d] into direction d.
NurbsPatch refinePatch(const NurbsPatch& patch, const std::array<std::vector<double>, 3>& X);

// Inserts `spans`-1 uniformly spaced knots into every non-empty span of direction d
// so that each original span is split into `split[d]` equal spans.
NurbsPatch subdividePatch(const NurbsPatch& patch, const std::array<int, 3>& split);

// Homogeneous packing used by refinement: (w x, w y, w z, w, w a_0, w a_1, ...).
std::vector<double> packHomogeneous(const NurbsPatch& patch);

}  // namespace igacast
