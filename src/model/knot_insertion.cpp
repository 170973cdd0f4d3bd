#include "model/knot_insertion.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace igacast {

namespace {

// One new control point as a combination of consecutive old ones: old first + q.
struct Row {
  int first = 0;
  std::vector<double> c;
};

// a x + (1 - a) y over the union of both windows, exact zeros trimmed.
Row blend(double a, const Row& x, const Row& y) {
  const int lo = std::min(x.first, y.first);
  const int hi =
      std::max(x.first + static_cast<int>(x.c.size()), y.first + static_cast<int>(y.c.size()));
  Row r;
  r.first = lo;
  r.c.assign(hi - lo, 0.0);
  for (size_t q = 0; q < x.c.size(); ++q) r.c[x.first - lo + q] += a * x.c[q];
  for (size_t q = 0; q < y.c.size(); ++q) r.c[y.first - lo + q] += (1.0 - a) * y.c[q];
  while (r.c.size() > 1 && r.c.back() == 0.0) r.c.pop_back();
  while (r.c.size() > 1 && r.c.front() == 0.0) {
    r.c.erase(r.c.begin());
    ++r.first;
  }
  return r;
}

}  // namespace

KnotRefinement insertKnots(int p, const std::vector<double>& U, std::vector<double> X) {
  std::sort(X.begin(), X.end());
  const int n = static_cast<int>(U.size()) - p - 1;
  std::vector<Row> P(n);
  for (int i = 0; i < n; ++i) P[i] = Row{i, {1.0}};
  std::vector<double> knots = U;
  for (double t : X) {
    // Boehm: span k with knots[k] <= t < knots[k+1], current multiplicity s of t.
    const int m = static_cast<int>(knots.size()) - p - 1;  // current point count
    int k = static_cast<int>(std::upper_bound(knots.begin(), knots.end(), t) - knots.begin()) - 1;
    k = std::min(k, m - 1);
    int s = 0;
    for (int i = k; i >= 0 && knots[i] == t; --i) ++s;
    if (s >= p) continue;  // already at full multiplicity: nothing changes
    std::vector<Row> Q(m + 1);
    for (int i = 0; i <= k - p; ++i) Q[i] = P[i];
    for (int i = k - p + 1; i <= k - s; ++i) {
      const double a = (t - knots[i]) / (knots[i + p] - knots[i]);
      Q[i] = blend(a, P[i], P[i - 1]);
    }
    for (int i = k - s + 1; i <= m; ++i) Q[i] = P[i - 1];
    P.swap(Q);
    knots.insert(knots.begin() + k + 1, t);
  }
  KnotRefinement r;
  r.degree = p;
  r.knots = std::move(knots);
  r.inCount = n;
  r.outCount = static_cast<int>(P.size());
  r.first.resize(r.outCount);
  r.coef.assign(static_cast<size_t>(r.outCount) * (p + 1), 0.0);
  for (int i = 0; i < r.outCount; ++i) {
    // B-spline locality: a new point mixes at most p+1 consecutive old points.
    assert(static_cast<int>(P[i].c.size()) <= p + 1);
    const int lo = std::clamp(P[i].first, 0, n - p - 1);
    r.first[i] = lo;
    for (size_t q = 0; q < P[i].c.size(); ++q)
      r.coef[static_cast<size_t>(i) * (p + 1) + (P[i].first - lo + q)] = P[i].c[q];
  }
  return r;
}

std::vector<double> bezierExtractionKnots(int p, const std::vector<double>& U) {
  const int n = static_cast<int>(U.size()) - p - 1;
  std::vector<double> X;
  for (int i = p + 1; i < n;) {
    int j = i;
    while (j + 1 < n && U[j + 1] == U[i]) ++j;
    const int mult = j - i + 1;
    for (int r = mult; r < p; ++r) X.push_back(U[i]);
    i = j + 1;
  }
  return X;
}

std::vector<double> applyRefinement(const KnotRefinement& r, int d, const std::array<int, 3>& dims,
                                    int comps, const std::vector<double>& in) {
  std::array<int, 3> out = dims;
  out[d] = r.outCount;
  assert(dims[d] == r.inCount);
  std::vector<double> res(static_cast<size_t>(out[0]) * out[1] * out[2] * comps, 0.0);
  const int p = r.degree;
  auto inIndex = [&](int i, int j, int k) {
    return (static_cast<size_t>(i) + dims[0] * (static_cast<size_t>(j) + dims[1] * k)) * comps;
  };
  auto outIndex = [&](int i, int j, int k) {
    return (static_cast<size_t>(i) + out[0] * (static_cast<size_t>(j) + out[1] * k)) * comps;
  };
  for (int k = 0; k < out[2]; ++k)
    for (int j = 0; j < out[1]; ++j)
      for (int i = 0; i < out[0]; ++i) {
        int idx[3] = {i, j, k};
        const int row = idx[d];
        double* dst = &res[outIndex(i, j, k)];
        for (int q = 0; q <= p; ++q) {
          const double c = r.coef[static_cast<size_t>(row) * (p + 1) + q];
          if (c == 0.0) continue;
          idx[d] = r.first[row] + q;
          const double* src = &in[inIndex(idx[0], idx[1], idx[2])];
          for (int e = 0; e < comps; ++e) dst[e] += c * src[e];
        }
      }
  return res;
}

std::vector<double> packHomogeneous(const NurbsPatch& patch) {
  const int comps = 4 + static_cast<int>(patch.attributes.size());
  const int n = patch.controlCount();
  std::vector<double> h(static_cast<size_t>(n) * comps);
  for (int i = 0; i < n; ++i) {
    const glm::dvec4& c = patch.control[i];
    double* o = &h[static_cast<size_t>(i) * comps];
    o[0] = c.x * c.w;
    o[1] = c.y * c.w;
    o[2] = c.z * c.w;
    o[3] = c.w;
    for (size_t a = 0; a < patch.attributes.size(); ++a) o[4 + a] = c.w * patch.attributes[a][i];
  }
  return h;
}

NurbsPatch refinePatch(const NurbsPatch& patch, const std::array<std::vector<double>, 3>& X) {
  const int comps = 4 + static_cast<int>(patch.attributes.size());
  std::vector<double> h = packHomogeneous(patch);
  std::array<int, 3> dims = patch.size;
  NurbsPatch out;
  out.degree = patch.degree;
  for (int d = 0; d < 3; ++d) {
    const KnotRefinement r = insertKnots(patch.degree[d], patch.knots[d], X[d]);
    h = applyRefinement(r, d, dims, comps, h);
    dims[d] = r.outCount;
    out.knots[d] = r.knots;
  }
  out.size = dims;
  const int n = out.controlCount();
  out.control.resize(n);
  out.attributes.assign(patch.attributes.size(), std::vector<double>(n));
  for (int i = 0; i < n; ++i) {
    const double* o = &h[static_cast<size_t>(i) * comps];
    const double w = o[3];
    out.control[i] = glm::dvec4(o[0] / w, o[1] / w, o[2] / w, w);
    for (size_t a = 0; a < patch.attributes.size(); ++a) out.attributes[a][i] = o[4 + a] / w;
  }
  return out;
}

NurbsPatch subdividePatch(const NurbsPatch& patch, const std::array<int, 3>& split) {
  std::array<std::vector<double>, 3> X;
  for (int d = 0; d < 3; ++d) {
    const auto& U = patch.knots[d];
    for (size_t i = 0; i + 1 < U.size(); ++i) {
      if (!(U[i + 1] > U[i])) continue;
      for (int s = 1; s < split[d]; ++s) X[d].push_back(U[i] + (U[i + 1] - U[i]) * s / split[d]);
    }
  }
  return refinePatch(patch, X);
}

}  // namespace igacast
