// Patches in Bezier form (every interior knot of multiplicity = degree): the common ground
// on which two spline spaces of one patch meet exactly. Degree elevation, products of
// splines and the B-spline form of the result; used by the MFEM reader to put a
// GridFunction of another space (order-elevated, own weights) and the geometry on one
// basis per patch.
#pragma once

#include <array>
#include <vector>

namespace igacast {

// A tensor net of `comps` values per point, point (i + dims0 (j + dims1 k)), in Bezier form:
// span s of direction d has the points s degree .. (s + 1) degree (shared ends).
struct BezierNet {
  std::array<int, 3> degree{};
  std::array<std::vector<double>, 3> breaks;  // the distinct knots (span ends)
  int comps = 0;
  std::vector<double> data;

  int spans(int d) const { return static_cast<int>(breaks[d].size()) - 1; }
  int dim(int d) const { return spans(d) * degree[d] + 1; }
  std::array<int, 3> dims() const { return {dim(0), dim(1), dim(2)}; }
  // The open knot vector of the net: each interior break `degree` times.
  std::vector<double> knots(int d) const;
};

// Bezier extraction of a B-spline net (knot insertion; exact up to rounding).
BezierNet toBezierNet(const std::array<int, 3>& degree,
                      const std::array<std::vector<double>, 3>& knots,
                      const std::array<int, 3>& size, int comps, std::vector<double> data);

// Degree elevation of every span to `degree` (>= the net's in each direction).
BezierNet elevateNet(const BezierNet& net, const std::array<int, 3>& degree);

// The product of every component of `a` with the single component of `b` (same breaks):
// degree a.degree + b.degree, spanwise Bernstein products.
BezierNet multiplyNets(const BezierNet& a, const BezierNet& b);

// Component c of the net alone.
BezierNet netComponent(const BezierNet& net, int c);

// Whether the two scalar nets (same degree and breaks) are proportional, b = lambda a,
// to `rel` of their size; sets lambda.
bool proportionalNets(const BezierNet& a, const BezierNet& b, double rel, double& lambda);

}  // namespace igacast
