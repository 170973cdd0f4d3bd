#include "model/io/vtk_hex.h"

#include <cassert>
#include <cmath>
#include <utility>

namespace igacast::vtkhex {

int pointIndex(int i, int j, int k, const std::array<int, 3>& degree, bool oldKEdges) {
  const int p = degree[0], q = degree[1], r = degree[2];
  const bool ib = i == 0 || i == p, jb = j == 0 || j == q, kb = k == 0 || k == r;
  const int nb = int(ib) + int(jb) + int(kb);
  // Corners (0,0) (p,0) (p,q) (0,q) of the bottom, then of the top.
  const auto corner = [&](bool hi, bool hj) { return hi ? (hj ? 2 : 1) : (hj ? 3 : 0); };
  if (nb == 3) return corner(i != 0, j != 0) + (k != 0 ? 4 : 0);
  int offset = 8;
  if (nb == 2) {
    if (!ib)
      return offset + (i - 1) + (j != 0 ? (p - 1) + (q - 1) : 0) +
             (k != 0 ? 2 * (p - 1 + q - 1) : 0);
    if (!jb)
      return offset + (j - 1) + (i != 0 ? (p - 1) : 2 * (p - 1) + (q - 1)) +
             (k != 0 ? 2 * (p - 1 + q - 1) : 0);
    int edge = corner(i != 0, j != 0);
    if (oldKEdges && edge >= 2) edge = 5 - edge;  // (p,q) and (0,q) swapped
    return offset + 4 * (p - 1) + 4 * (q - 1) + (k - 1) + (r - 1) * edge;
  }
  offset += 4 * (p - 1) + 4 * (q - 1) + 4 * (r - 1);
  if (nb == 1) {
    if (ib) return offset + (j - 1) + (q - 1) * (k - 1) + (i != 0 ? (q - 1) * (r - 1) : 0);
    offset += 2 * (q - 1) * (r - 1);
    if (jb) return offset + (i - 1) + (p - 1) * (k - 1) + (j != 0 ? (p - 1) * (r - 1) : 0);
    offset += 2 * (p - 1) * (r - 1);
    return offset + (i - 1) + (p - 1) * (j - 1) + (k != 0 ? (p - 1) * (q - 1) : 0);
  }
  offset += 2 * ((q - 1) * (r - 1) + (p - 1) * (r - 1) + (p - 1) * (q - 1));
  return offset + (i - 1) + (p - 1) * ((j - 1) + (q - 1) * (k - 1));
}

std::vector<int> lexicographicOfVtk(const std::array<int, 3>& degree, bool oldKEdges) {
  const int n0 = degree[0] + 1, n1 = degree[1] + 1, n2 = degree[2] + 1;
  std::vector<int> out(static_cast<size_t>(n0) * n1 * n2, -1);
  for (int k = 0; k < n2; ++k)
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i) {
        const int v = pointIndex(i, j, k, degree, oldKEdges);
        assert(v >= 0 && v < static_cast<int>(out.size()) && out[v] < 0);
        out[v] = i + n0 * (j + n1 * k);
      }
  return out;
}

namespace {

// Bernstein polynomial B_i^n(t).
double bernstein(int n, int i, double t) {
  double c = 1.0;
  for (int m = 1; m <= i; ++m) c = c * (n - i + m) / m;
  return c * std::pow(t, i) * std::pow(1.0 - t, n - i);
}

// Solves M x = b for every right-hand side along one direction of the grid.
void solveDirection(int n, const std::vector<double>& M, const std::array<int, 3>& size, int dir,
                    int stride, std::vector<double>& values) {
  const int len = n + 1;
  const int step = dir == 0 ? 1 : dir == 1 ? size[0] : size[0] * size[1];
  std::vector<double> a(len * len), b(len);
  for (int k = 0; k < (dir == 2 ? 1 : size[2]); ++k)
    for (int j = 0; j < (dir == 1 ? 1 : size[1]); ++j)
      for (int i = 0; i < (dir == 0 ? 1 : size[0]); ++i) {
        const int base = i + size[0] * (j + size[1] * k);
        for (int s = 0; s < stride; ++s) {
          a = M;
          for (int m = 0; m < len; ++m) b[m] = values[(base + m * step) * stride + s];
          for (int c = 0; c < len; ++c) {  // elimination with partial pivoting
            int piv = c;
            for (int rr = c + 1; rr < len; ++rr)
              if (std::abs(a[rr * len + c]) > std::abs(a[piv * len + c])) piv = rr;
            if (piv != c) {
              for (int cc = 0; cc < len; ++cc) std::swap(a[c * len + cc], a[piv * len + cc]);
              std::swap(b[c], b[piv]);
            }
            for (int rr = c + 1; rr < len; ++rr) {
              const double f = a[rr * len + c] / a[c * len + c];
              if (f == 0.0) continue;
              for (int cc = c; cc < len; ++cc) a[rr * len + cc] -= f * a[c * len + cc];
              b[rr] -= f * b[c];
            }
          }
          for (int c = len - 1; c >= 0; --c) {
            double x = b[c];
            for (int cc = c + 1; cc < len; ++cc) x -= a[c * len + cc] * b[cc];
            b[c] = x / a[c * len + c];
          }
          for (int m = 0; m < len; ++m) values[(base + m * step) * stride + s] = b[m];
        }
      }
}

}  // namespace

void lagrangeToBezier(const std::array<int, 3>& degree, int stride, std::vector<double>& values) {
  const std::array<int, 3> size = {degree[0] + 1, degree[1] + 1, degree[2] + 1};
  assert(values.size() == static_cast<size_t>(size[0]) * size[1] * size[2] * stride);
  for (int d = 0; d < 3; ++d) {
    const int n = degree[d];
    if (n <= 1) continue;  // linear: the nodes are the control points
    // M[a][i] = B_i^n(a / n): node a's value from the coefficients.
    std::vector<double> M((n + 1) * (n + 1));
    for (int a = 0; a <= n; ++a)
      for (int i = 0; i <= n; ++i) M[a * (n + 1) + i] = bernstein(n, i, double(a) / n);
    solveDirection(n, M, size, d, stride, values);
  }
}

}  // namespace igacast::vtkhex
