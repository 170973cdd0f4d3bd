// Building blocks of the procedural scenes: knot vectors, exact arcs, patches from
// per-direction control coordinates, refinement, and attributes sampled at the
// Greville points (a genuine spline attribute: values of an analytic field at the
// Greville abscissae become control values, the variation-diminishing spline).
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "model/nurbs.h"

namespace igacast::gen {

// Open uniform knot vector of degree p with `spans` spans over [a, b].
std::vector<double> uniformKnots(int p, int spans, double a = 0.0, double b = 1.0);

// Greville abscissae of a knot vector: xi_i = (U_{i+1} + ... + U_{i+p}) / p.
std::vector<double> greville(int p, const std::vector<double>& U);

// A single-span patch with degrees p and control points from f(i, j, k) (cartesian
// point and weight).
NurbsPatch patchFromFunction(const std::array<int, 3>& degree,
                             const std::function<glm::dvec4(int, int, int)>& f);

// Patch whose geometry is a tensor of 1D parameter maps: control point (i, j, k) is
// `map(g0[i], g1[j], g2[k])` at the Greville abscissae g of open uniform knots. Exact
// for maps linear in each parameter; used for parallelepipeds, slabs, bars.
NurbsPatch patchFromMap(const std::array<int, 3>& degree, const std::array<int, 3>& spans,
                        const std::function<glm::dvec3(double, double, double)>& map);

// Splits every span of every direction into `split[d]` equal spans (knot insertion).
NurbsPatch refine(const NurbsPatch& p, const std::array<int, 3>& split);

// Rational quadratic arc (exact circle) from angle a0 to a1 (|a1 - a0| <= pi/2) of
// radius 1 around the origin in the xy plane: 3 control points (x, y, 0, w).
std::array<glm::dvec4, 3> unitArc(double a0, double a1);

// Adds attribute `name` to every patch: control value I = field(x(greville_I)).
using Field = std::function<double(const glm::dvec3&)>;
void addSampledAttribute(NurbsModel& m, const std::string& name, const Field& field);
// Several at once (the geometry at the Greville points is evaluated once).
void addSampledAttributes(NurbsModel& m, const std::vector<std::pair<std::string, Field>>& fields);

}  // namespace igacast::gen
