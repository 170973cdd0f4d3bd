// Singular parametrizations as IGA codes build them (issue 11): the square mapped onto
// a disc by one quadratic 3x3 NURBS patch whose corners lie on the circle, so that
// the Jacobian vanishes at the four corners while no face is collapsed; swept along a
// line (disc_pipe) or revolved (disc_torus). And a ball of revolved half-discs whose
// faces collapse at the poles and the centre (polar singular points): disc_ball.
#include <cmath>

#include "generators/builder.h"
#include "generators/generators.h"

namespace igacast::gen {

namespace {

// The square-to-disc net of radius 1: corners at 45 + 90 k degrees on the circle (weight
// 1), the edge control points where the corners' tangents meet (distance sqrt(2), weight
// cos 45), the centre (0, 0) with weight 1. Cartesian (a, b) and weight.
glm::dvec3 discNet(int i, int j) {
  const double c = std::sqrt(0.5), e = std::sqrt(2.0);
  const double x[3] = {-c, 0.0, c}, y[3] = {-c, 0.0, c};
  if (i == 1 && j == 1) return {0.0, 0.0, 1.0};
  if (i == 1) return {0.0, j == 0 ? -e : e, c};
  if (j == 1) return {i == 0 ? -e : e, 0.0, c};
  return {x[i], y[j], 1.0};
}

}  // namespace

NurbsModel discPipe(const nlohmann::json& p) {
  const double R = realParam(p, "radius", 1.0, 1e-3, 1e4);
  const double L = realParam(p, "length", 3.0, 1e-3, 1e4);
  const int n = intParam(p, "spans", 2, 1, 64);
  const int nz = intParam(p, "spans_z", 3, 1, 64);
  NurbsPatch coarse = patchFromFunction({2, 2, 2}, [&](int i, int j, int k) {
    const glm::dvec3 q = discNet(i, j);
    return glm::dvec4(R * q.x, R * q.y, L * k / 2.0, q.z);
  });
  NurbsModel m;
  m.name = "disc_pipe";
  m.patches.push_back(refine(coarse, {n, n, nz}));
  // A tube around the axis that wanders with z: its isosurface lies inside, and
  // its level sets pass near the singular corner lines for values near 1.
  addSampledAttribute(m, "r", [&](const glm::dvec3& x) {
    return std::hypot(x.x - 0.15 * R * std::sin(2.0 * x.z / L), x.y) / R;
  });
  return m;
}

NurbsModel discTorus(const nlohmann::json& p) {
  const double R = realParam(p, "radius", 1.0, 1e-3, 1e4);  // of the cross-section
  const double R0 = realParam(p, "axis_radius", 3.0, R * (1 + 1e-9), 1e5);
  const int n = intParam(p, "spans", 2, 1, 64);
  const int nt = intParam(p, "spans_theta", 3, 1, 64);
  // The disc in the (radial, z) half-plane revolved a quarter turn: control point
  // (radial R0 + a) * arc, height b, weight w_disc w_arc (a surface of revolution).
  const auto arc = unitArc(0.0, M_PI / 2);
  NurbsPatch coarse = patchFromFunction({2, 2, 2}, [&](int i, int j, int k) {
    const glm::dvec3 q = discNet(i, j);
    const double r = R0 + R * q.x;
    return glm::dvec4(r * arc[k].x, r * arc[k].y, R * q.y, q.z * arc[k].w);
  });
  NurbsModel m;
  m.name = "disc_torus";
  m.patches.push_back(refine(coarse, {n, n, nt}));
  addSampledAttribute(m, "r", [&](const glm::dvec3& x) {
    const double radial = std::hypot(x.x, x.y) - R0;
    return std::hypot(radial, x.z) / R;
  });
  return m;
}

NurbsModel discBall(const nlohmann::json& p) {
  const double R = realParam(p, "radius", 1.0, 1e-3, 1e4);
  const int nr = intParam(p, "spans_r", 2, 1, 64);
  const int nphi = intParam(p, "spans_phi", 2, 1, 64);
  const int nt = intParam(p, "spans_theta", 2, 1, 64);
  NurbsModel m;
  m.name = "disc_ball";
  // Per quarter turn of azimuth and per half of the meridian: radial linear from the
  // centre (a face collapsed to a point), the meridian a quarter arc from the equator to
  // a pole (where the azimuth's faces collapse to the axis), the azimuth a quarter arc.
  for (int q = 0; q < 4; ++q) {
    const auto az = unitArc(q * M_PI / 2, (q + 1) * M_PI / 2);
    for (int half = 0; half < 2; ++half) {
      const auto mer = unitArc(half == 0 ? -M_PI / 2 : 0.0, half == 0 ? 0.0 : M_PI / 2);
      NurbsPatch coarse = patchFromFunction({2, 2, 2}, [&](int i, int j, int k) {
        const double r = R * i / 2.0;
        // meridian control point: (horizontal distance, height) = (mer.x, mer.y)
        const double h = r * mer[j].x, z = r * mer[j].y;
        return glm::dvec4(h * az[k].x, h * az[k].y, z, mer[j].w * az[k].w);
      });
      m.patches.push_back(refine(coarse, {nr, nphi, nt}));
    }
  }
  addSampledAttribute(m, "f", [&](const glm::dvec3& x) {
    return (x.x * x.x + 0.6 * x.y * x.y + x.z * x.z + 0.3 * x.z) / (R * R);
  });
  return m;
}

}  // namespace igacast::gen
