// bridge: an analogue of the paper's arch bridge (Fig. 1): 16 NURBS solids, refined
// to about 6,300 cells: a deck of four patches, two parabolic arch ribs of two halves
// each, four abutment piers and four spandrel columns standing on the ribs. The
// columns' bottoms follow the ribs' top surface and the piers' tops touch the deck:
// contacts without matching control points (non-conforming interfaces, reported by
// the preprocessing as such). Attributes are analytic fields sampled at the Greville
// points: displacement (sag), strain (bending plus compression), stress (von Mises-
// like, with concentrations at the column bases).
#include <cmath>

#include "generators/builder.h"
#include "generators/generators.h"

namespace igacast::gen {

namespace {

constexpr double kSpan = 50.0;     // arch springs at x = +-kSpan
constexpr double kCrown = 15.0;    // rise of the rib centre line
constexpr double kRibDepth = 2.5;  // vertical depth of a rib
constexpr double kDeckBottom = 20.0;
constexpr double kDeckTop = 22.0;

// Rib centre line z = kCrown (1 - (x / kSpan)^2) + kRibDepth / 2 (bottom touches z=0
// at the springings).
double ribCentre(double x) {
  return kCrown * (1.0 - (x / kSpan) * (x / kSpan)) + 0.5 * kRibDepth;
}

// Quadratic Bezier control heights of the parabola z(x) over [xa, xb]: the ends and
// the intersection of the end tangents (x linear in the parameter).
std::array<double, 3> parabolaControls(double xa, double xb,
                                       const std::function<double(double)>& z) {
  const double xm = 0.5 * (xa + xb);
  const double slopeA = -2.0 * kCrown * xa / (kSpan * kSpan);
  return {z(xa), z(xa) + slopeA * (xm - xa), z(xb)};
}

NurbsPatch box(double x0, double x1, double y0, double y1, double z0, double z1,
               const std::array<int, 3>& spans) {
  return patchFromMap({2, 2, 2}, spans, [=](double u, double v, double w) {
    return glm::dvec3(x0 + (x1 - x0) * u, y0 + (y1 - y0) * v, z0 + (z1 - z0) * w);
  });
}

}  // namespace

NurbsModel bridge(const nlohmann::json& p) {
  const int r = intParam(p, "refine", 1, 1, 8);  // multiplies every span count
  NurbsModel m;
  m.name = "bridge";
  m.contactsByDesign = true;
  // Deck: x in [-60, 60] in four patches, y in [-6, 6], z in [20, 22].
  for (int q = 0; q < 4; ++q)
    m.patches.push_back(box(-60.0 + 30.0 * q, -30.0 + 30.0 * q, -6.0, 6.0, kDeckBottom, kDeckTop,
                            {18 * r, 10 * r, 3 * r}));
  // Ribs at y in [-5, -3] and [3, 5]; each half is one quadratic Bezier in x.
  for (int side = 0; side < 2; ++side) {
    const double y0 = side == 0 ? -5.0 : 3.0;
    for (int half = 0; half < 2; ++half) {
      const double xa = half == 0 ? -kSpan : 0.0, xb = half == 0 ? 0.0 : kSpan;
      const auto zc = parabolaControls(xa, xb, ribCentre);
      // Degree 2 in every direction (linear in y and z: control points at the Greville
      // points 0, 1/2, 1 of one span).
      NurbsPatch rib = patchFromFunction({2, 2, 2}, [&](int i, int j, int k) {
        const double x = xa + (xb - xa) * i / 2.0;
        return glm::dvec4(x, y0 + j, zc[i] + (k / 2.0 - 0.5) * kRibDepth, 1.0);
      });
      m.patches.push_back(refine(rib, {28 * r, 4 * r, 4 * r}));
    }
  }
  // Abutment piers at x in [54, 56] (and mirrored), from the ground to the deck.
  for (int sx = -1; sx <= 1; sx += 2)
    for (int side = 0; side < 2; ++side) {
      const double y0 = side == 0 ? -5.0 : 3.0;
      const double xa = sx < 0 ? -56.0 : 54.0;
      m.patches.push_back(
          box(xa, xa + 2.0, y0, y0 + 2.0, 0.0, kDeckBottom, {4 * r, 4 * r, 24 * r}));
    }
  // Spandrel columns at x in [29, 31] (and mirrored): the bottom face is the rib's top
  // surface over that x range (a parabola: exact quadratic), the top is the deck bottom.
  const auto ribTop = [](double x) { return ribCentre(x) + 0.5 * kRibDepth; };
  for (int sx = -1; sx <= 1; sx += 2)
    for (int side = 0; side < 2; ++side) {
      const double y0 = side == 0 ? -5.0 : 3.0;
      const double xa = sx < 0 ? -31.0 : 29.0, xb = xa + 2.0;
      const auto zb = parabolaControls(xa, xb, ribTop);
      NurbsPatch col = patchFromFunction({2, 2, 2}, [&](int i, int j, int k) {
        const double x = xa + (xb - xa) * i / 2.0;
        return glm::dvec4(x, y0 + j, zb[i] + (kDeckBottom - zb[i]) * k / 2.0, 1.0);
      });
      m.patches.push_back(refine(col, {4 * r, 4 * r, 14 * r}));
    }
  // Fields of a dead load plus a lane load near x = 15.
  const auto sag = [](const glm::dvec3& x) {
    const double c = std::cos(M_PI * x.x / 120.0);
    return c * c * (0.6 + 0.4 * std::exp(-((x.x - 15.0) * (x.x - 15.0)) / 400.0));
  };
  const auto displacement = [&](const glm::dvec3& x) {
    return 0.08 * sag(x) * std::clamp(x.z / kDeckTop, 0.0, 1.0) * (1.0 + 0.05 * x.y / 6.0);
  };
  const auto strain = [&](const glm::dvec3& x) {
    // Bending of the deck about its mid-plane, compression down the piers and columns
    // (growing towards the ground, with a wave along the span), a transverse twist near
    // the lane load.
    const double s = std::clamp((x.z - 19.0) / 1.5, 0.0, 1.0);
    const double deck = s * s * (3.0 - 2.0 * s);  // smoothstep: 1 in the deck, 0 below
    const double bending = 1.0e-3 * std::cos(M_PI * x.x / 60.0) * (x.z - 21.0);
    const double compression =
        -0.6e-3 * (1.0 + 0.4 * std::clamp((kDeckBottom - x.z) / kDeckBottom, 0.0, 1.0)) *
        (1.0 + 0.25 * std::sin(0.8 * x.x + 0.5 * x.y));
    const double lane = 0.4e-3 * std::exp(-((x.x - 15.0) * (x.x - 15.0)) / 200.0) * x.y / 6.0;
    return deck * bending + (1.0 - deck) * compression + lane;
  };
  const auto stress = [&](const glm::dvec3& x) {
    double conc = 0.0;
    for (double xc : {-30.0, 30.0}) {
      const double dz = x.z - (ribCentre(xc) + 0.5 * kRibDepth);
      conc += 60.0 * std::exp(-((x.x - xc) * (x.x - xc) + dz * dz) / 6.0);
    }
    return 210e3 * std::abs(strain(x)) + conc;
  };
  addSampledAttributes(m, {{"displacement", displacement}, {"strain", strain}, {"stress", stress}});
  return m;
}

}  // namespace igacast::gen
