// thin: a slab whose attribute g = ((x - x0) / s)^2 is an exact quadratic spline (its
// control values are the blossom (U_{i+1} - u0)(U_{i+2} - u0) of the quadratic), so
// the isosurface g = (gap / 2s)^2 is two planes `gap` apart: less than a pixel in the
// scene's default view (paper 6.5: thin features missed by sampling).
#include <cmath>

#include "generators/builder.h"
#include "generators/generators.h"

namespace igacast::gen {

NurbsModel thin(const nlohmann::json& p) {
  const double sx = realParam(p, "size_x", 4.0, 1e-3, 1e4);
  const double sy = realParam(p, "size_y", 3.0, 1e-3, 1e4);
  const double sz = realParam(p, "size_z", 1.0, 1e-3, 1e4);
  const double x0 = realParam(p, "x0", 1.9, 0.0, sx);
  const int spans = intParam(p, "spans", 8, 1, 512);
  NurbsPatch slab = patchFromMap({2, 2, 2}, {spans, 4, 2}, [&](double u, double v, double w) {
    return glm::dvec3(sx * u, sy * v, sz * w);
  });
  const std::vector<double>& U = slab.knots[0];
  std::vector<double> g(slab.controlCount());
  for (int k = 0; k < slab.size[2]; ++k)
    for (int j = 0; j < slab.size[1]; ++j)
      for (int i = 0; i < slab.size[0]; ++i)
        g[slab.index(i, j, k)] = (sx * U[i + 1] - x0) * (sx * U[i + 2] - x0);
  slab.attributes.push_back(std::move(g));
  NurbsModel m;
  m.name = "thin";
  m.attributeNames.push_back("g");
  m.patches.push_back(std::move(slab));
  return m;
}

}  // namespace igacast::gen
