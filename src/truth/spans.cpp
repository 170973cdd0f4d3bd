#include "truth/spans.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

#include "model/hull.h"

namespace igacast {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Ray vs axis-aligned box: the parameter range inside (t >= 0), or false.
bool rayBox(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& lo, const glm::dvec3& hi,
            double& t0, double& t1) {
  t0 = 0.0;
  t1 = kInf;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) {
      if (o[k] < lo[k] || o[k] > hi[k]) return false;
      continue;
    }
    double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  return true;
}

// The half-spaces of the convex hull of x: a unit normal per facet, offset by the
// largest n . x of the points plus pad. The offsets, not the hull's vertices, make
// them hold every point: the bound is sound whatever the facets are.
std::vector<glm::dvec4> hullPlanes(const std::vector<glm::dvec3>& x, double extent, double pad) {
  std::vector<glm::dvec4> planes;
  if (x.size() < 4) return planes;
  const HullResult h = convexHull(x.data(), static_cast<int>(x.size()), 1e-9 * extent);
  if (!h.valid) return planes;
  for (const auto& t : h.triangles) {
    const glm::dvec3 a = x[h.vertices[t[0]]], b = x[h.vertices[t[1]]], c = x[h.vertices[t[2]]];
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double len = glm::length(n);
    if (!(len > 0.0)) continue;
    for (int side = 0; side < (h.flat ? 2 : 1); ++side) {  // a polygon: both sides of its plane
      const glm::dvec3 u = (side ? -n : n) / len;
      double w = -kInf;
      for (const glm::dvec3& q : x) w = std::max(w, glm::dot(u, q));
      planes.push_back(glm::dvec4(u, w + pad));
    }
  }
  return planes;
}

struct Piece {
  TruthSpan span;
  std::vector<glm::dvec3> points;  // empty: a weight is not positive (no hull)
};

}  // namespace

void blossomMatrix(const std::vector<double>& U, int p, int s, double a, double b, double* out) {
  std::array<double, 16> dv{};
  for (int i = 0; i <= p; ++i)
    for (int j = 0; j <= p; ++j) {
      // de Boor's algorithm with argument t_r at level r evaluates the blossom.
      for (int k = 0; k <= p; ++k) dv[k] = k == j ? 1.0 : 0.0;
      for (int r = 1; r <= p; ++r) {
        const double t = r <= p - i ? a : b;
        for (int k = p; k >= r; --k) {
          const double alpha = (t - U[s - p + k]) / (U[s + 1 + k - r] - U[s - p + k]);
          dv[k] = (1.0 - alpha) * dv[k - 1] + alpha * dv[k];
        }
      }
      out[i * (p + 1) + j] = dv[p];
    }
}

std::array<std::vector<int>, 3> nonEmptySpans(const NurbsPatch& P) {
  std::array<std::vector<int>, 3> spans;
  for (int d = 0; d < 3; ++d)
    for (int s = P.degree[d]; s < P.size[d]; ++s)
      if (P.knots[d][s + 1] > P.knots[d][s]) spans[d].push_back(s);
  return spans;
}

TruthSpans buildTruthSpans(const NurbsModel& m, int targetPieces) {
  TruthSpans r;
  std::vector<std::array<std::vector<int>, 3>> spanKnots;
  size_t spanCount = 0;
  for (const NurbsPatch& P : m.patches) {
    spanKnots.push_back(nonEmptySpans(P));
    const auto& k = spanKnots.back();
    spanCount += k[0].size() * k[1].size() * k[2].size();
  }
  int pieces = 1;
  while (spanCount > 0 && double(spanCount) * std::pow(pieces + 1, 3) <= targetPieces) ++pieces;

  std::vector<Piece> all;
  glm::dvec3 lo(kInf), hi(-kInf);
  for (size_t pi = 0; pi < m.patches.size(); ++pi) {
    const NurbsPatch& P = m.patches[pi];
    const std::array<std::vector<int>, 3>& spanKnot = spanKnots[pi];
    const int o[3] = {P.degree[0] + 1, P.degree[1] + 1, P.degree[2] + 1};
    std::vector<glm::dvec4> H(o[0] * o[1] * o[2]), Q(H.size());
    // Per direction and piece index: the piece's parameter range and blossom matrix.
    std::array<std::vector<double>, 3> plo, phi;
    std::array<std::vector<std::vector<double>>, 3> M;
    for (size_t k = 0; k < spanKnot[2].size(); ++k)
      for (size_t j = 0; j < spanKnot[1].size(); ++j)
        for (size_t i = 0; i < spanKnot[0].size(); ++i) {
          const int s[3] = {spanKnot[0][i], spanKnot[1][j], spanKnot[2][k]};
          bool positive = true;
          for (int c = 0; c < o[2]; ++c)
            for (int b = 0; b < o[1]; ++b)
              for (int a = 0; a < o[0]; ++a) {
                const glm::dvec4 cp = P.control[P.index(
                    s[0] - P.degree[0] + a, s[1] - P.degree[1] + b, s[2] - P.degree[2] + c)];
                positive = positive && cp.w > 0.0;
                lo = glm::min(lo, glm::dvec3(cp));
                hi = glm::max(hi, glm::dvec3(cp));
                H[a + o[0] * (b + o[1] * c)] = glm::dvec4(glm::dvec3(cp) * cp.w, cp.w);
              }
          for (int d = 0; d < 3; ++d) {
            const double u0 = P.knots[d][s[d]], u1 = P.knots[d][s[d] + 1];
            plo[d].resize(pieces);
            phi[d].resize(pieces);
            M[d].resize(pieces);
            for (int q = 0; q < pieces; ++q) {
              plo[d][q] = u0 + (u1 - u0) * q / pieces;
              phi[d][q] = q + 1 == pieces ? u1 : u0 + (u1 - u0) * (q + 1) / pieces;
              M[d][q].resize(o[d] * o[d]);
              blossomMatrix(P.knots[d], P.degree[d], s[d], plo[d][q], phi[d][q], M[d][q].data());
            }
          }
          for (int pc = 0; pc < pieces; ++pc)
            for (int pb = 0; pb < pieces; ++pb)
              for (int pa = 0; pa < pieces; ++pa) {
                Piece piece;
                TruthSpan& sp = piece.span;
                sp.patch = static_cast<int>(pi);
                sp.plo = glm::dvec3(plo[0][pa], plo[1][pb], plo[2][pc]);
                sp.phi = glm::dvec3(phi[0][pa], phi[1][pb], phi[2][pc]);
                const double* M0 = M[0][pa].data();
                const double* M1 = M[1][pb].data();
                const double* M2 = M[2][pc].data();
                // The piece's homogeneous Bezier control points: M0 x M1 x M2 applied to H.
                for (int c = 0; c < o[2]; ++c)
                  for (int b = 0; b < o[1]; ++b)
                    for (int a = 0; a < o[0]; ++a) {
                      glm::dvec4 q(0.0);
                      for (int z = 0; z < o[2]; ++z)
                        for (int y = 0; y < o[1]; ++y) {
                          const double myz = M1[b * o[1] + y] * M2[c * o[2] + z];
                          for (int x = 0; x < o[0]; ++x)
                            q += (M0[a * o[0] + x] * myz) * H[x + o[0] * (y + o[1] * z)];
                        }
                      Q[a + o[0] * (b + o[1] * c)] = q;
                    }
                sp.lo = glm::dvec3(kInf);
                sp.hi = glm::dvec3(-kInf);
                for (const glm::dvec4& q : Q) {
                  const glm::dvec3 x = glm::dvec3(q) / q.w;
                  sp.lo = glm::min(sp.lo, x);
                  sp.hi = glm::max(sp.hi, x);
                  // The hull property needs positive weights (the box too; readers ask them).
                  if (positive) piece.points.push_back(x);
                }
                all.push_back(std::move(piece));
              }
        }
  }
  r.size = glm::length(hi - lo);
  const double pad = 1e-9 * r.size;
  r.spans.resize(all.size());
  tbb::parallel_for(size_t(0), all.size(), [&](size_t i) {
    TruthSpan& sp = all[i].span;
    sp.lo -= glm::dvec3(pad);
    sp.hi += glm::dvec3(pad);
    sp.planes = hullPlanes(all[i].points, glm::length(sp.hi - sp.lo), pad);
    r.spans[i] = std::move(sp);
  });
  return r;
}

double spanGap(const TruthSpan& sp, const glm::dvec3& p) {
  const glm::dvec3 gap = glm::max(glm::max(sp.lo - p, p - sp.hi), glm::dvec3(0.0));
  double g = glm::length(gap);
  for (const glm::dvec4& h : sp.planes) g = std::max(g, glm::dot(glm::dvec3(h), p) - h.w);
  return g;
}

bool clipRayToSpan(const TruthSpan& sp, const glm::dvec3& o, const glm::dvec3& d, double& t0,
                   double& t1) {
  if (!rayBox(o, d, sp.lo, sp.hi, t0, t1)) return false;
  for (const glm::dvec4& h : sp.planes) {
    const glm::dvec3 n(h);
    const double num = h.w - glm::dot(n, o), den = glm::dot(n, d);
    if (den > 0.0)
      t1 = std::min(t1, num / den);
    else if (den < 0.0)
      t0 = std::max(t0, num / den);
    else if (num < 0.0)
      return false;
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace igacast
