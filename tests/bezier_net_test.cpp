// Bezier-form nets (model/bezier_net.h) against de Boor evaluation of the B-spline
// patches they come from: extraction, elevation and products leave the functions as they
// were, to rounding.
#include <array>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "model/bezier_net.h"
#include "model/deboor.h"

namespace igacast {
namespace {

// A non-rational patch with the net's first three components as coordinates.
NurbsPatch patchOf(const BezierNet& n) {
  NurbsPatch p;
  p.degree = n.degree;
  for (int d = 0; d < 3; ++d) p.knots[d] = n.knots(d), p.size[d] = n.dim(d);
  for (size_t i = 0; i < n.data.size(); i += n.comps)
    p.control.emplace_back(n.data[i], n.comps > 1 ? n.data[i + 1] : 0.0,
                           n.comps > 2 ? n.data[i + 2] : 0.0, 1.0);
  return p;
}

struct Spline {
  std::array<int, 3> degree;
  std::array<std::vector<double>, 3> knots;
  std::array<int, 3> size;
};

// Interior knots of every multiplicity from 1 to the degree, the same breaks on both.
const Spline kA = {{2, 3, 1},
                   {{{0, 0, 0, 0.3, 0.3, 0.7, 1, 1, 1},
                     {0, 0, 0, 0, 0.3, 0.7, 0.7, 0.7, 1, 1, 1, 1},
                     {0, 0, 0.5, 1, 1}}},
                   {6, 8, 3}};
const Spline kB = {
    {3, 1, 2},
    {{{0, 0, 0, 0, 0.3, 0.7, 1, 1, 1, 1}, {0, 0, 0.3, 0.7, 1, 1}, {0, 0, 0, 0.5, 0.5, 1, 1, 1}}},
    {6, 4, 5}};

std::vector<double> randomValues(int n, int comps, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(static_cast<size_t>(n) * comps);
  for (double& x : v) x = u(rng);
  return v;
}

NurbsPatch bsplinePatch(const Spline& s, const std::vector<double>& v, int comps) {
  NurbsPatch p;
  p.degree = s.degree, p.knots = s.knots, p.size = s.size;
  for (size_t i = 0; i < v.size(); i += comps)
    p.control.emplace_back(v[i], comps > 1 ? v[i + 1] : 0.0, comps > 2 ? v[i + 2] : 0.0, 1.0);
  return p;
}

TEST(BezierNet, ExtractionElevationAndProductsKeepTheFunctions) {
  std::mt19937 rng(5);
  const int na = kA.size[0] * kA.size[1] * kA.size[2], nb = kB.size[0] * kB.size[1] * kB.size[2];
  const std::vector<double> va = randomValues(na, 3, rng), vb = randomValues(nb, 1, rng);
  const NurbsPatch A = bsplinePatch(kA, va, 3), B = bsplinePatch(kB, vb, 1);
  const BezierNet a = toBezierNet(kA.degree, kA.knots, kA.size, 3, va);
  const BezierNet b = toBezierNet(kB.degree, kB.knots, kB.size, 1, vb);
  EXPECT_EQ(a.dims(), (std::array<int, 3>{7, 10, 3}));  // 3 x 3 x 2 spans
  const BezierNet ae = elevateNet(a, {4, 5, 3});
  const BezierNet ab = multiplyNets(a, b);
  EXPECT_EQ(ab.degree, (std::array<int, 3>{5, 4, 3}));
  const NurbsPatch pa = patchOf(a), pae = patchOf(ae), pab = patchOf(ab);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  double worst = 0.0;
  for (int s = 0; s < 300; ++s) {
    glm::dvec3 uvw(u01(rng), u01(rng), u01(rng));
    if (s < 8) uvw = glm::dvec3(s & 1 ? 0.3 : 1.0, s & 2 ? 0.7 : 0.0, s & 4 ? 0.5 : 1.0);
    const glm::dvec3 x = evaluatePatch(A, uvw).x;
    const double y = evaluatePatch(B, uvw).x.x;
    worst = std::max(worst, glm::length(evaluatePatch(pa, uvw).x - x));
    worst = std::max(worst, glm::length(evaluatePatch(pae, uvw).x - x));
    worst = std::max(worst, glm::length(evaluatePatch(pab, uvw).x - x * y));
  }
  std::printf("largest difference to de Boor %.2e\n", worst);
  EXPECT_LT(worst, 1e-14);  // values of size 1
  double lambda = 0.0;
  BezierNet twice = netComponent(a, 1);
  for (double& x : twice.data) x *= -2.5;
  EXPECT_TRUE(proportionalNets(netComponent(a, 1), twice, 1e-13, lambda));
  EXPECT_NEAR(lambda, -2.5, 1e-14);
  EXPECT_FALSE(proportionalNets(netComponent(a, 1), netComponent(a, 2), 1e-13, lambda));
}

}  // namespace
}  // namespace igacast
