// ring (the quarter thick-walled ring of the shared example, exact arcs) and block
// (a box of k x l x m cells, optionally split into conforming patches: adjacency
// counts known in closed form).
#include <cmath>

#include "generators/builder.h"
#include "generators/generators.h"

namespace igacast::gen {

NurbsModel ring(const nlohmann::json& p) {
  const int nr = intParam(p, "spans_r", 3, 1, 256);
  const int nt = intParam(p, "spans_theta", 4, 1, 256);
  const int nz = intParam(p, "spans_z", 2, 1, 256);
  const double r0 = realParam(p, "r_inner", 1.0, 1e-6, 1e6);
  const double r1 = realParam(p, "r_outer", 2.0, r0 * (1 + 1e-9), 1e6);
  const double h = realParam(p, "height", 2.0, 1e-6, 1e6);
  // Degree 2 everywhere: linear in r and z (control points at the Greville points of a
  // single span), an exact rational quarter circle in theta.
  const auto arc = unitArc(0.0, M_PI / 2);
  NurbsPatch coarse = patchFromFunction({2, 2, 2}, [&](int i, int j, int k) {
    const double r = r0 + (r1 - r0) * i / 2.0;
    return glm::dvec4(r * arc[j].x, r * arc[j].y, h * k / 2.0, arc[j].w);
  });
  NurbsModel m;
  m.name = "ring";
  m.patches.push_back(refine(coarse, {nr, nt, nz}));
  // The continuum solution of the example's Laplace problem: u = ln(r1/r) / ln(r1/r0).
  addSampledAttribute(m, "u", [&](const glm::dvec3& x) {
    return std::log(r1 / std::hypot(x.x, x.y)) / std::log(r1 / r0);
  });
  return m;
}

NurbsModel block(const nlohmann::json& p) {
  const int k = intParam(p, "cells_x", 3, 1, 512);
  const int l = intParam(p, "cells_y", 2, 1, 512);
  const int mz = intParam(p, "cells_z", 2, 1, 512);
  const int deg = intParam(p, "degree", 2, 1, kMaxSupportedDegree);
  const int parts = intParam(p, "patches_x", 1, 1, k);
  if (k % parts != 0) throw std::invalid_argument("parameter 'patches_x' must divide 'cells_x'");
  const double sx = realParam(p, "size_x", 3.0, 1e-6, 1e6);
  const double sy = realParam(p, "size_y", 2.0, 1e-6, 1e6);
  const double sz = realParam(p, "size_z", 1.0, 1e-6, 1e6);
  // Test case: the last patch gets one more span in y, a non-conforming interface.
  const bool nonConforming = boolParam(p, "nonconforming", false);
  NurbsModel m;
  m.name = "block";
  for (int q = 0; q < parts; ++q) {
    const double x0 = sx * q / parts, x1 = sx * (q + 1) / parts;
    const int ly = (nonConforming && q == parts - 1) ? l + 1 : l;
    m.patches.push_back(
        patchFromMap({deg, deg, deg}, {k / parts, ly, mz}, [&](double u, double v, double w) {
          return glm::dvec3(x0 + (x1 - x0) * u, sy * v, sz * w);
        }));
  }
  addSampledAttribute(m, "f", [](const glm::dvec3& x) { return x.x + 2.0 * x.y + 3.0 * x.z; });
  return m;
}

}  // namespace igacast::gen
