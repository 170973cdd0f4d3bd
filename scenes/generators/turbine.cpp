// turbine: an analogue of the paper's wind-turbine flow domain (Fig. 11): 120 NURBS
// solids forming tubular sections around the rotor axis (z): 15 axial segments x 4
// quadrants x 2 radial layers. The inner layer's wedges meet at the axis, so their
// faces there collapse to edges (degenerate, excluded). Size: `cells` (total, from a
// few thousand up to about 705,600, the paper's 705,550).
#include <cmath>

#include "generators/builder.h"
#include "generators/generators.h"

namespace igacast::gen {

namespace {

constexpr int kSegments = 15;
constexpr double kLength = 60.0;
constexpr double kRotorZ = 18.0;
constexpr double kRotorRadius = 10.0;

double outerRadius(double z) {
  return 14.0 + 3.0 * std::sin(M_PI * z / kLength);
}

}  // namespace

NurbsModel turbine(const nlohmann::json& p) {
  const int cells = intParam(p, "cells", 20000, 960, 4000000);
  // Spans per patch (radial, angular, axial) scaled from the full size 14 x 20 x 21.
  const double s = std::cbrt(cells / 705600.0);
  const int nr = std::max(1, static_cast<int>(std::lround(14 * s)));
  const int nt = std::max(1, static_cast<int>(std::lround(20 * s)));
  const int nz = std::max(1, static_cast<int>(std::lround(21 * s)));
  NurbsModel m;
  m.name = "turbine";
  for (int seg = 0; seg < kSegments; ++seg) {
    const double z0 = kLength * seg / kSegments, z1 = kLength * (seg + 1) / kSegments;
    for (int layer = 0; layer < 2; ++layer)
      for (int q = 0; q < 4; ++q) {
        const auto arc = unitArc(q * M_PI / 2, (q + 1) * M_PI / 2);
        // Radial degree 2 at fractions of the local outer radius: inner layer 0..0.45,
        // outer layer 0.45..1; axial degree 2 with the radius sampled at z0, mid, z1.
        NurbsPatch tube = patchFromFunction({2, 2, 2}, [&](int i, int j, int k) {
          const double z = z0 + (z1 - z0) * k / 2.0;
          const double f = layer == 0 ? 0.45 * i / 2.0 : 0.45 + 0.55 * i / 2.0;
          const double r = f * outerRadius(z);
          return glm::dvec4(r * arc[j].x, r * arc[j].y, z, arc[j].w);
        });
        m.patches.push_back(refine(tube, {nr, nt, nz}));
      }
  }
  // A three-bladed rotor at z = kRotorZ: slowed axial flow in the rotor disc, a helical
  // swirl in its wake; displacement, velocity and acceleration of the air.
  const auto velocity = [](const glm::dvec3& x) {
    const double r = std::hypot(x.x, x.y);
    const double th = std::atan2(x.y, x.x);
    const double dz = x.z - kRotorZ;
    const double wake = dz > 0 ? std::exp(-dz / 30.0) : std::exp(dz / 4.0);
    const double disc = std::exp(-(r * r) / (kRotorRadius * kRotorRadius));
    const double blades = 0.5 + 0.5 * std::cos(3.0 * th - 0.35 * dz);
    return 12.0 * (1.0 - 0.45 * disc * wake) + 4.0 * wake * disc * blades * r / kRotorRadius;
  };
  addSampledAttributes(m,
                       {{"displacement",
                         [&](const glm::dvec3& x) {
                           return 0.1 * velocity(x) * (1.0 + 0.2 * std::sin(M_PI * x.z / kLength));
                         }},
                        {"velocity", velocity},
                        {"acceleration", [&](const glm::dvec3& x) {
                           // Convective acceleration along the axis, v dv/dz.
                           const double h = 0.25;
                           const glm::dvec3 dz(0.0, 0.0, h);
                           return velocity(x) * (velocity(x + dz) - velocity(x - dz)) / (2.0 * h);
                         }}});
  return m;
}

}  // namespace igacast::gen
