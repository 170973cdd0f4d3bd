#include "model/bezier_net.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "model/knot_insertion.h"

namespace igacast {

namespace {

double binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

std::vector<double> distinct(const std::vector<double>& U) {
  std::vector<double> b;
  for (double u : U)
    if (b.empty() || u > b.back()) b.push_back(u);
  return b;
}

// Degree elevation p -> q of each of `spans` Bezier segments as the banded map that
// applyRefinement applies: new point s q + j = sum_i C(p,i) C(q-p,j-i) / C(q,j) old s p + i.
KnotRefinement elevationMap(int p, int q, int spans) {
  KnotRefinement r;
  r.degree = p;
  r.inCount = spans * p + 1;
  r.outCount = spans * q + 1;
  r.first.resize(r.outCount);
  r.coef.assign(static_cast<size_t>(r.outCount) * (p + 1), 0.0);
  for (int n = 0; n < r.outCount; ++n) {
    const int s = std::min(n / q, spans - 1), j = n - s * q;
    r.first[n] = s * p;
    for (int i = std::max(0, j - (q - p)); i <= std::min(p, j); ++i)
      r.coef[static_cast<size_t>(n) * (p + 1) + i] =
          binomial(p, i) * binomial(q - p, j - i) / binomial(q, j);
  }
  return r;
}

}  // namespace

std::vector<double> BezierNet::knots(int d) const {
  std::vector<double> U(static_cast<size_t>(degree[d]) + 1, breaks[d].front());
  for (int s = 1; s < spans(d); ++s) U.insert(U.end(), degree[d], breaks[d][s]);
  U.insert(U.end(), static_cast<size_t>(degree[d]) + 1, breaks[d].back());
  return U;
}

BezierNet toBezierNet(const std::array<int, 3>& degree,
                      const std::array<std::vector<double>, 3>& knots,
                      const std::array<int, 3>& size, int comps, std::vector<double> data) {
  BezierNet net;
  net.degree = degree;
  net.comps = comps;
  std::array<int, 3> dims = size;
  for (int d = 0; d < 3; ++d) {
    const KnotRefinement r =
        insertKnots(degree[d], knots[d], bezierExtractionKnots(degree[d], knots[d]));
    data = applyRefinement(r, d, dims, comps, data);
    dims[d] = r.outCount;
    net.breaks[d] = distinct(knots[d]);
    assert(dims[d] == net.dim(d));
  }
  net.data = std::move(data);
  return net;
}

BezierNet elevateNet(const BezierNet& net, const std::array<int, 3>& degree) {
  BezierNet out = net;
  for (int d = 0; d < 3; ++d) {
    assert(degree[d] >= net.degree[d]);
    if (degree[d] == out.degree[d]) continue;
    const std::array<int, 3> dims = out.dims();
    out.data = applyRefinement(elevationMap(out.degree[d], degree[d], out.spans(d)), d, dims,
                               out.comps, out.data);
    out.degree[d] = degree[d];
  }
  return out;
}

BezierNet multiplyNets(const BezierNet& a, const BezierNet& b) {
  assert(b.comps == 1);
  BezierNet out;
  out.breaks = a.breaks;
  out.comps = a.comps;
  for (int d = 0; d < 3; ++d) out.degree[d] = a.degree[d] + b.degree[d];
  const std::array<int, 3> da = a.dims(), db = b.dims(), dout = out.dims();
  out.data.assign(static_cast<size_t>(dout[0]) * dout[1] * dout[2] * out.comps, 0.0);
  // Per direction: C(pa,i) C(pb,k) / C(pa+pb,i+k), the Bernstein product factor.
  std::array<std::vector<double>, 3> f;
  for (int d = 0; d < 3; ++d)
    for (int i = 0; i <= a.degree[d]; ++i)
      for (int k = 0; k <= b.degree[d]; ++k)
        f[d].push_back(binomial(a.degree[d], i) * binomial(b.degree[d], k) /
                       binomial(out.degree[d], i + k));
  const std::array<int, 3> no = {out.degree[0] + 1, out.degree[1] + 1, out.degree[2] + 1};
  std::vector<double> local(static_cast<size_t>(no[0]) * no[1] * no[2] * out.comps);
  for (int s2 = 0; s2 < a.spans(2); ++s2)
    for (int s1 = 0; s1 < a.spans(1); ++s1)
      for (int s0 = 0; s0 < a.spans(0); ++s0) {
        std::fill(local.begin(), local.end(), 0.0);
        for (int k2 = 0; k2 <= b.degree[2]; ++k2)
          for (int k1 = 0; k1 <= b.degree[1]; ++k1)
            for (int k0 = 0; k0 <= b.degree[0]; ++k0) {
              const double bv =
                  b.data[(s0 * b.degree[0] + k0) +
                         db[0] * (static_cast<size_t>(s1 * b.degree[1] + k1) +
                                  static_cast<size_t>(db[1]) * (s2 * b.degree[2] + k2))];
              for (int i2 = 0; i2 <= a.degree[2]; ++i2)
                for (int i1 = 0; i1 <= a.degree[1]; ++i1)
                  for (int i0 = 0; i0 <= a.degree[0]; ++i0) {
                    const double c = bv * f[0][i0 * (b.degree[0] + 1) + k0] *
                                     f[1][i1 * (b.degree[1] + 1) + k1] *
                                     f[2][i2 * (b.degree[2] + 1) + k2];
                    const size_t ai =
                        (s0 * a.degree[0] + i0) +
                        da[0] * (static_cast<size_t>(s1 * a.degree[1] + i1) +
                                 static_cast<size_t>(da[1]) * (s2 * a.degree[2] + i2));
                    const size_t li = (i0 + k0) + no[0] * ((i1 + k1) + no[1] * (i2 + k2));
                    for (int e = 0; e < a.comps; ++e)
                      local[li * out.comps + e] += c * a.data[ai * a.comps + e];
                  }
            }
        // Points on a span's boundary come out the same from both spans (one term per
        // direction there): written by each, they agree bit for bit.
        for (int l2 = 0; l2 < no[2]; ++l2)
          for (int l1 = 0; l1 < no[1]; ++l1)
            for (int l0 = 0; l0 < no[0]; ++l0) {
              const size_t oi =
                  (s0 * out.degree[0] + l0) +
                  dout[0] * (static_cast<size_t>(s1 * out.degree[1] + l1) +
                             static_cast<size_t>(dout[1]) * (s2 * out.degree[2] + l2));
              const size_t li = l0 + no[0] * (l1 + static_cast<size_t>(no[1]) * l2);
              for (int e = 0; e < out.comps; ++e)
                out.data[oi * out.comps + e] = local[li * out.comps + e];
            }
      }
  return out;
}

BezierNet netComponent(const BezierNet& net, int c) {
  BezierNet out = net;
  out.comps = 1;
  out.data.resize(net.data.size() / net.comps);
  for (size_t i = 0; i < out.data.size(); ++i) out.data[i] = net.data[i * net.comps + c];
  return out;
}

bool proportionalNets(const BezierNet& a, const BezierNet& b, double rel, double& lambda) {
  assert(a.comps == 1 && b.comps == 1 && a.data.size() == b.data.size());
  double sa = 0.0, sb = 0.0;
  for (size_t i = 0; i < a.data.size(); ++i) sa += a.data[i], sb += b.data[i];
  if (sa == 0.0) return false;
  lambda = sb / sa;
  for (size_t i = 0; i < a.data.size(); ++i)
    if (std::abs(b.data[i] - lambda * a.data[i]) > rel * std::abs(b.data[i])) return false;
  return true;
}

}  // namespace igacast
