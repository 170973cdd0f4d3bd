// degenerate: a solid cylinder of four quadrant wedges whose inner faces collapse to
// the axis (edges), capped by a cone whose cells at the apex collapse to a point
// (paper section 8: excluded degenerate faces, singular Jacobians nearby).
#include <cmath>

#include "generators/builder.h"
#include "generators/generators.h"

namespace igacast::gen {

NurbsModel degenerate(const nlohmann::json& p) {
  const double R = realParam(p, "radius", 1.0, 1e-3, 1e4);
  const double H = realParam(p, "height", 2.0, 1e-3, 1e4);
  const double Hc = realParam(p, "cone_height", 1.0, 1e-3, 1e4);
  const int nr = intParam(p, "spans_r", 3, 1, 128);
  const int nt = intParam(p, "spans_theta", 3, 1, 128);
  const int nz = intParam(p, "spans_z", 4, 1, 128);
  const int nc = intParam(p, "spans_cone", 3, 1, 128);
  NurbsModel m;
  m.name = "degenerate";
  for (int part = 0; part < 2; ++part) {
    for (int q = 0; q < 4; ++q) {
      const auto arc = unitArc(q * M_PI / 2, (q + 1) * M_PI / 2);
      // Degree 2: radial (r = 0, R/2, R) and axial (linear), angular an exact arc.
      NurbsPatch wedge = patchFromFunction({2, 2, 2}, [&](int i, int j, int k) {
        const double t = k / 2.0;
        double r = R * i / 2.0;
        double z = H * t;
        if (part == 1) {  // cone: radius shrinks linearly to the apex
          z = H + Hc * t;
          r *= (1.0 - t);
        }
        return glm::dvec4(r * arc[j].x, r * arc[j].y, z, arc[j].w);
      });
      m.patches.push_back(refine(wedge, {nr, nt, part == 0 ? nz : nc}));
    }
  }
  // Pressure-like field: smallest on the axis, so its isosurfaces pass close to the
  // collapsed edges where the Jacobian is singular.
  addSampledAttribute(m, "p", [&](const glm::dvec3& x) {
    return (x.x * x.x + x.y * x.y) / (R * R) + 0.15 * x.z / H;
  });
  return m;
}

}  // namespace igacast::gen
