#include "generators/builder.h"

#include <cmath>

#include <tbb/parallel_for.h>

#include "model/deboor.h"
#include "model/knot_insertion.h"

namespace igacast::gen {

std::vector<double> uniformKnots(int p, int spans, double a, double b) {
  std::vector<double> U;
  for (int i = 0; i < p; ++i) U.push_back(a);
  for (int s = 0; s <= spans; ++s) U.push_back(s == spans ? b : a + (b - a) * s / spans);
  for (int i = 0; i < p; ++i) U.push_back(b);
  return U;
}

std::vector<double> greville(int p, const std::vector<double>& U) {
  const int n = static_cast<int>(U.size()) - p - 1;
  std::vector<double> g(n);
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    for (int k = 1; k <= p; ++k) s += U[i + k];
    g[i] = s / p;
  }
  return g;
}

NurbsPatch patchFromFunction(const std::array<int, 3>& degree,
                             const std::function<glm::dvec4(int, int, int)>& f) {
  NurbsPatch p;
  p.degree = degree;
  for (int d = 0; d < 3; ++d) {
    p.knots[d] = uniformKnots(degree[d], 1);
    p.size[d] = degree[d] + 1;
  }
  p.control.resize(p.controlCount());
  for (int k = 0; k < p.size[2]; ++k)
    for (int j = 0; j < p.size[1]; ++j)
      for (int i = 0; i < p.size[0]; ++i) p.control[p.index(i, j, k)] = f(i, j, k);
  return p;
}

NurbsPatch patchFromMap(const std::array<int, 3>& degree, const std::array<int, 3>& spans,
                        const std::function<glm::dvec3(double, double, double)>& map) {
  NurbsPatch p;
  p.degree = degree;
  std::array<std::vector<double>, 3> g;
  for (int d = 0; d < 3; ++d) {
    p.knots[d] = uniformKnots(degree[d], spans[d]);
    p.size[d] = static_cast<int>(p.knots[d].size()) - degree[d] - 1;
    g[d] = greville(degree[d], p.knots[d]);
  }
  p.control.resize(p.controlCount());
  for (int k = 0; k < p.size[2]; ++k)
    for (int j = 0; j < p.size[1]; ++j)
      for (int i = 0; i < p.size[0]; ++i)
        p.control[p.index(i, j, k)] = glm::dvec4(map(g[0][i], g[1][j], g[2][k]), 1.0);
  return p;
}

NurbsPatch refine(const NurbsPatch& p, const std::array<int, 3>& split) {
  return subdividePatch(p, split);
}

std::array<glm::dvec4, 3> unitArc(double a0, double a1) {
  const double h = 0.5 * (a1 - a0);
  const double w = std::cos(h);
  const double m = 0.5 * (a0 + a1);
  return {glm::dvec4(std::cos(a0), std::sin(a0), 0.0, 1.0),
          glm::dvec4(std::cos(m) / w, std::sin(m) / w, 0.0, w),
          glm::dvec4(std::cos(a1), std::sin(a1), 0.0, 1.0)};
}

void addSampledAttribute(NurbsModel& m, const std::string& name, const Field& field) {
  addSampledAttributes(m, {{name, field}});
}

void addSampledAttributes(NurbsModel& m, const std::vector<std::pair<std::string, Field>>& fields) {
  for (const auto& f : fields) m.attributeNames.push_back(f.first);
  tbb::parallel_for(size_t(0), m.patches.size(), [&](size_t pi) {
    NurbsPatch& p = m.patches[pi];
    std::array<std::vector<double>, 3> g;
    for (int d = 0; d < 3; ++d) g[d] = greville(p.degree[d], p.knots[d]);
    NurbsPatch geo = p;
    geo.attributes.clear();
    std::vector<std::vector<double>> v(fields.size(), std::vector<double>(p.controlCount()));
    for (int k = 0; k < p.size[2]; ++k)
      for (int j = 0; j < p.size[1]; ++j)
        for (int i = 0; i < p.size[0]; ++i) {
          const glm::dvec3 x = evaluatePatch(geo, glm::dvec3(g[0][i], g[1][j], g[2][k])).x;
          for (size_t f = 0; f < fields.size(); ++f) v[f][p.index(i, j, k)] = fields[f].second(x);
        }
    for (auto& a : v) p.attributes.push_back(std::move(a));
  });
}

}  // namespace igacast::gen
