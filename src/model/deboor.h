// Direct evaluation of a NURBS patch from its knot vectors (de Boor / Cox recursion),
// independent of the Bezier extraction: the reference that cells are tested against
// and what the brute-force truth renderer evaluates.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "model/nurbs.h"

namespace igacast {

// Knot span s with U[s] <= u < U[s+1] (the right-hand span at an interior knot);
// u at the end of the range gives the last non-empty span. u outside is clamped.
int findSpan(const std::vector<double>& U, int degree, int size, double u);

// Non-zero basis functions N_{s-p..s}(u) and their first derivatives (NURBS Book A2.3).
void basisFunctionsWithDerivative(const std::vector<double>& U, int degree, int span, double u,
                                  double* N, double* dN);

// Point, Jacobian (J[c] = d x / d u_c, column c) and one attribute with its parameter
// gradient (attribute < 0: none). No allocation.
struct PatchPoint {
  glm::dvec3 x{0.0};
  glm::dmat3 J{0.0};
  double a = 0.0;
  glm::dvec3 da{0.0};
};
PatchPoint evaluatePatchPoint(const NurbsPatch& patch, const glm::dvec3& uvw, int attribute);

// Every attribute at once (tests, generators).
struct PatchSample {
  glm::dvec3 x{0.0};
  glm::dmat3 J{0.0};
  std::vector<double> a;
  std::vector<glm::dvec3> da;
};
PatchSample evaluatePatch(const NurbsPatch& patch, const glm::dvec3& uvw);

}  // namespace igacast
