// tricubic: one tricubic rational Bezier volume, a wavy slab whose upper and lower
// faces are so curved that a ray meets one face up to three times (paper Fig. 13).
#include <cmath>

#include "generators/builder.h"
#include "generators/generators.h"

namespace igacast::gen {

NurbsModel tricubic(const nlohmann::json& p) {
  const double a = realParam(p, "amplitude", 0.9, 0.0, 5.0);
  const double thickness = realParam(p, "thickness", 0.6, 1e-3, 10.0);
  // Face heights along x follow the control values (0, +2a, -2a, 0): a cubic with two
  // extrema; along y the wave is damped towards the sides so the faces are doubly curved.
  const double wave[4] = {0.0, 2.0 * a, -2.0 * a, 0.0};
  const double damp[4] = {0.55, 1.0, 1.0, 0.55};
  NurbsPatch cell = patchFromFunction({3, 3, 3}, [&](int i, int j, int k) {
    const double x = -1.5 + i;  // control points at the Greville points of [-1.5, 1.5]
    const double y = -1.5 + j;
    const double z = wave[i] * damp[j] + thickness * k / 3.0;
    // Inner control points are heavier: a genuinely rational cell.
    const bool inner = (i == 1 || i == 2) && (j == 1 || j == 2);
    return glm::dvec4(x, y, z, inner ? 1.35 : 1.0);
  });
  NurbsModel m;
  m.name = "tricubic";
  m.patches.push_back(cell);
  addSampledAttribute(m, "f",
                      [](const glm::dvec3& x) { return x.x * x.x + 0.5 * x.y * x.y + x.z; });
  return m;
}

}  // namespace igacast::gen
