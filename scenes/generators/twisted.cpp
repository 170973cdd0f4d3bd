// twisted: a square bar twisted strongly about its axis (paper Fig. 12: high
// curvature, where a too large t_max misses isosurface crossings).
#include <cmath>

#include "generators/builder.h"
#include "generators/generators.h"

namespace igacast::gen {

NurbsModel twisted(const nlohmann::json& p) {
  const double length = realParam(p, "length", 8.0, 1e-3, 1e4);
  const double turns = realParam(p, "turns", 0.75, 0.0, 10.0);
  const int nz = intParam(p, "spans_z", 16, 1, 512);
  const int nxy = intParam(p, "spans_xy", 2, 1, 64);
  // Degree 2 across, 3 along the bar. Cross-section control points sit at the Greville
  // points of [-1, 1]; along z the sections are rotated by the twist angle at their
  // Greville abscissa (a variation-diminishing approximation of the exact twist).
  const std::vector<double> U = uniformKnots(3, nz, 0.0, 1.0);
  const std::vector<double> gz = greville(3, U);
  NurbsPatch bar;
  bar.degree = {2, 2, 3};
  bar.knots = {uniformKnots(2, 1), uniformKnots(2, 1), U};
  bar.size = {3, 3, static_cast<int>(gz.size())};
  bar.control.resize(bar.controlCount());
  for (int k = 0; k < bar.size[2]; ++k) {
    const double ang = 2.0 * M_PI * turns * gz[k];
    const double c = std::cos(ang), s = std::sin(ang);
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        const double x = -1.0 + i, y = -1.0 + j;
        bar.control[bar.index(i, j, k)] =
            glm::dvec4(c * x - s * y, s * x + c * y, length * gz[k], 1.0);
      }
  }
  NurbsModel m;
  m.name = "twisted";
  m.patches.push_back(refine(bar, {nxy, nxy, 1}));
  // Torsional shear stress grows with the distance from the axis; a mild variation
  // along the bar makes the isosurfaces twisted tubes.
  addSampledAttribute(m, "stress", [&](const glm::dvec3& x) {
    return std::hypot(x.x, x.y) * (1.0 + 0.25 * std::sin(2.0 * M_PI * x.z / length));
  });
  return m;
}

}  // namespace igacast::gen
