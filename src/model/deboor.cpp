#include "model/deboor.h"

#include <algorithm>
#include <cassert>

#include "kernel/types.h"

namespace igacast {

int findSpan(const std::vector<double>& U, int p, int n, double u) {
  // Valid spans are p .. n-1; the last non-empty one serves u == U[n].
  int last = n - 1;
  while (last > p && U[last] == U[last + 1]) --last;
  if (u >= U[last]) return last;
  int first = p;
  while (first < last && U[first] == U[first + 1]) ++first;
  if (u <= U[first]) return first;
  // Largest s with U[s] <= u (right-hand span at a knot).
  const auto it = std::upper_bound(U.begin() + first, U.begin() + last + 1, u);
  return static_cast<int>(it - U.begin()) - 1;
}

void basisFunctionsWithDerivative(const std::vector<double>& U, int p, int s, double u, double* N,
                                  double* dN) {
  double ndu[kMaxOrder][kMaxOrder];
  double left[kMaxOrder], right[kMaxOrder];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - U[s + 1 - j];
    right[j] = U[s + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];  // lower triangle: knot differences
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for (int j = 0; j <= p; ++j) N[j] = ndu[j][p];
  // First derivative: p (N_{r,p-1} / (U_{r+p} - U_r) - N_{r+1,p-1} / (U_{r+p+1} - U_{r+1})).
  for (int r = 0; r <= p; ++r) {
    double d = 0.0;
    if (r >= 1) d += ndu[r - 1][p - 1] / ndu[p][r - 1];
    if (r <= p - 1) d -= ndu[r][p - 1] / ndu[p][r];
    dN[r] = d * p;
  }
}

PatchPoint evaluatePatchPoint(const NurbsPatch& patch, const glm::dvec3& uvw, int attribute) {
  int span[3];
  double N[3][kMaxOrder], dN[3][kMaxOrder];
  for (int d = 0; d < 3; ++d) {
    span[d] = findSpan(patch.knots[d], patch.degree[d], patch.size[d], uvw[d]);
    basisFunctionsWithDerivative(patch.knots[d], patch.degree[d], span[d], uvw[d], N[d], dN[d]);
  }
  const std::vector<double>* attr = attribute >= 0 ? &patch.attributes[attribute] : nullptr;
  glm::dvec4 H[4] = {glm::dvec4(0.0), glm::dvec4(0.0), glm::dvec4(0.0), glm::dvec4(0.0)};
  glm::dvec4 A(0.0);  // (A, A_u, A_v, A_w) of the homogeneous attribute w a
  for (int k = 0; k <= patch.degree[2]; ++k) {
    for (int j = 0; j <= patch.degree[1]; ++j) {
      for (int i = 0; i <= patch.degree[0]; ++i) {
        const int I = patch.index(span[0] - patch.degree[0] + i, span[1] - patch.degree[1] + j,
                                  span[2] - patch.degree[2] + k);
        const glm::dvec4& c = patch.control[I];
        const glm::dvec4 h(c.x * c.w, c.y * c.w, c.z * c.w, c.w);
        const glm::dvec4 b(N[0][i] * N[1][j] * N[2][k], dN[0][i] * N[1][j] * N[2][k],
                           N[0][i] * dN[1][j] * N[2][k], N[0][i] * N[1][j] * dN[2][k]);
        for (int q = 0; q < 4; ++q) H[q] += b[q] * h;
        if (attr) A += b * (c.w * (*attr)[I]);
      }
    }
  }
  PatchPoint r;
  const double W = H[0].w;
  r.x = glm::dvec3(H[0]) / W;
  for (int c = 0; c < 3; ++c) r.J[c] = (glm::dvec3(H[c + 1]) - r.x * H[c + 1].w) / W;
  if (attr) {
    r.a = A[0] / W;
    for (int c = 0; c < 3; ++c) r.da[c] = (A[c + 1] - r.a * H[c + 1].w) / W;
  }
  return r;
}

PatchSample evaluatePatch(const NurbsPatch& patch, const glm::dvec3& uvw) {
  const PatchPoint g = evaluatePatchPoint(patch, uvw, -1);
  PatchSample r;
  r.x = g.x;
  r.J = g.J;
  for (size_t a = 0; a < patch.attributes.size(); ++a) {
    const PatchPoint p = evaluatePatchPoint(patch, uvw, static_cast<int>(a));
    r.a.push_back(p.a);
    r.da.push_back(p.da);
  }
  return r;
}

}  // namespace igacast
