// The truth's bounding volumes: every knot span of every patch, cut into equal
// parameter boxes where the model has few spans, each bounded by the world box and the
// convex hull of its own control points. A rational B-spline with positive weights lies
// in the convex hull of the control points a piece of it depends on; a piece's own
// Bezier control points (the blossoms of the span's B-spline at the piece's ends) bound
// it tighter, and tighter the smaller the piece. A point outside a piece's bound is not
// in that piece, and a ray's range in the bound holds every point of the piece on it.
#pragma once

#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "model/nurbs.h"

namespace igacast {

struct TruthSpan {
  int patch = 0;
  glm::dvec3 plo, phi;  // parameter range of the piece
  glm::dvec3 lo, hi;    // world box of its control points, padded
  // Half-spaces n . x <= w holding its control points (unit n: the facets' normals of
  // their convex hull, each offset by the points' own support plus the pad, so that a
  // wrong facet can only loosen the bound); both sides of the plane where the points are
  // coplanar, none where they are collinear (the box alone bounds the piece then).
  std::vector<glm::dvec4> planes;
};

// The knot index s (U[s] < U[s+1]) of each non-empty span of the patch, per direction.
std::array<std::vector<int>, 3> nonEmptySpans(const NurbsPatch& patch);

// A patch's knot spans cut into pieces per direction (pieces^3 each) such that the
// model has about targetPieces of them (1 per span where it has as many spans).
struct TruthSpans {
  std::vector<TruthSpan> spans;
  double size = 1.0;  // the diagonal of the box of the patches' control points
};
TruthSpans buildTruthSpans(const NurbsModel& model, int targetPieces);

// A lower bound of the distance from p to the piece (0: p may be in it).
double spanGap(const TruthSpan& span, const glm::dvec3& p);

// The ray's parameter range [t0, t1] (t >= 0) in the piece's bound, or false.
bool clipRayToSpan(const TruthSpan& span, const glm::dvec3& o, const glm::dvec3& d, double& t0,
                   double& t1);

// The Bezier control points' weights in the B-spline's: row i of the (p+1)x(p+1)
// matrix gives the blossom b(a, .., a, b, .., b) (p - i times a) of the span s's
// local basis (control points s - p .. s), so that the piece [a, b] of the span is the
// Bezier curve of degree p with control points M d. Row-major, out[i * (p + 1) + j].
void blossomMatrix(const std::vector<double>& U, int p, int s, double a, double b, double* out);

}  // namespace igacast
