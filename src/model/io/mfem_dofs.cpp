#include "model/io/mfem_dofs.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace igacast::mfem {

namespace {

// Mesh::GetQuadOrientation(base, test).
int quadOrientation(const std::array<int, 4>& base, const std::array<int, 4>& test) {
  int i = 0;
  while (i < 4 && test[i] != base[0]) ++i;
  return test[(i + 1) % 4] == base[1] ? 2 * i : 2 * i + 1;
}

int or1d(int n, int N, int o) {
  return o > 0 ? n : N - 1 - n;
}

int or2d(int n1, int n2, int N1, int N2, int o) {
  switch (o) {
    case 0:
      return n1 + n2 * N1;
    case 1:
      return n2 + n1 * N2;
    case 2:
      return n2 + (N1 - 1 - n1) * N2;
    case 3:
      return (N1 - 1 - n1) + n2 * N1;
    case 4:
      return (N1 - 1 - n1) + (N2 - 1 - n2) * N1;
    case 5:
      return (N2 - 1 - n2) + (N1 - 1 - n1) * N2;
    case 6:
      return (N2 - 1 - n2) + n1 * N2;
    default:
      return n1 + (N2 - 1 - n2) * N1;
  }
}

int band(int n, int N) {
  return n < 0 ? 0 : (n >= N ? 2 : 1);
}

}  // namespace

void numberDofs(Mesh& m, const Tokens& tk) {
  std::map<std::array<int, 4>, int> faceOf;
  for (const auto& v : m.elems) {
    std::array<int, 6> fl{};
    for (int lf = 0; lf < 6; ++lf) {
      std::array<int, 4> gv;
      for (int q = 0; q < 4; ++q) gv[q] = v[kHexFaces[lf][q]];
      const auto key = sortedKey(gv);
      auto it = faceOf.find(key);
      if (it == faceOf.end()) {
        it = faceOf.emplace(key, static_cast<int>(m.faces.size())).first;
        m.faces.push_back(gv);
      }
      fl[lf] = it->second;
    }
    m.elemFaces.push_back(fl);
  }
  for (const auto& [key, g] : m.grids) {
    for (int i = 0; i < 4; ++i) m.masterEdges.insert(m.edge(g.pv[i], g.pv[(i + 1) % 4], tk));
    const auto it = faceOf.find(key);
    if (it == faceOf.end()) tk.fail("vertex_to_knotspan", "parent face is no element face");
    m.masterFaces.insert(it->second);
  }
  // Counted in 64 bits: knot vectors of a few thousand knots each would overflow an int
  // in a patch interior (n0 n1 n2); dof numbers are ints, so more than INT_MAX is refused.
  int64_t off = m.nv;
  const auto add = [&](int64_t n) {
    off += n;
    if (off > std::numeric_limits<int>::max())
      throw ModelError(fmt::format("{}:{}", tk.file(), m.kvLine), -1, m.kvField,
                       fmt::format("the knot vectors give more than {} dofs (dof numbers are "
                                   "32-bit)",
                                   std::numeric_limits<int>::max()));
  };
  for (size_t e = 0; e < m.edges.size(); ++e) {
    m.eoff.push_back(static_cast<int>(off));
    if (!m.masterEdges.count(static_cast<int>(e))) add(m.ncpOfEdge(static_cast<int>(e)) - 2);
  }
  for (size_t f = 0; f < m.faces.size(); ++f) {
    m.foff.push_back(static_cast<int>(off));
    if (m.masterFaces.count(static_cast<int>(f))) continue;
    const auto& g = m.faces[f];
    add(int64_t(m.ncpOfEdge(m.edge(g[0], g[1], tk)) - 2) *
        (m.ncpOfEdge(m.edge(g[1], g[2], tk)) - 2));
  }
  for (const auto& v : m.elems) {
    m.poff.push_back(static_cast<int>(off));
    const int64_t n0 = m.ncpOfEdge(m.edge(v[0], v[1], tk));
    const int64_t n1 = m.ncpOfEdge(m.edge(v[0], v[3], tk));
    const int64_t n2 = m.ncpOfEdge(m.edge(v[0], v[4], tk));
    add((n0 - 2) * (n1 - 2) * (n2 - 2));
  }
  m.ndof = static_cast<int>(off);
}

std::vector<int> patchDofs(const Mesh& m, int ei, std::array<int, 3>& size, const Tokens& tk) {
  const auto& v = m.elems[ei];
  int E[12], oe[12], Fo[6], of[6];
  for (int le = 0; le < 12; ++le) {
    const int a = v[kHexEdges[le][0]], b = v[kHexEdges[le][1]];
    E[le] = m.eoff[m.edge(a, b, tk)];
    oe[le] = a < b ? 1 : -1;
  }
  for (int lf = 0; lf < 6; ++lf) {
    const int f = m.elemFaces[ei][lf];
    Fo[lf] = m.foff[f];
    std::array<int, 4> test;
    for (int q = 0; q < 4; ++q) test[q] = v[kHexFaces[lf][q]];
    of[lf] = quadOrientation(m.faces[f], test);
  }
  size = {m.ncpOfEdge(m.edge(v[0], v[1], tk)), m.ncpOfEdge(m.edge(v[0], v[3], tk)),
          m.ncpOfEdge(m.edge(v[0], v[4], tk))};
  const int I = size[0] - 2, J = size[1] - 2, K = size[2] - 2;
  const int po = m.poff[ei];
  std::vector<int> dofs;
  dofs.reserve(static_cast<size_t>(size[0]) * size[1] * size[2]);
  for (int k = 0; k < size[2]; ++k)
    for (int j = 0; j < size[1]; ++j)
      for (int i = 0; i < size[0]; ++i) {
        const int i1 = i - 1, j1 = j - 1, k1 = k - 1;
        int d = 0;
        switch (9 * band(k1, K) + 3 * band(j1, J) + band(i1, I)) {
          case 0:
            d = v[0];
            break;
          case 1:
            d = E[0] + or1d(i1, I, oe[0]);
            break;
          case 2:
            d = v[1];
            break;
          case 3:
            d = E[3] + or1d(j1, J, oe[3]);
            break;
          case 4:
            d = Fo[0] + or2d(i1, J - 1 - j1, I, J, of[0]);
            break;
          case 5:
            d = E[1] + or1d(j1, J, oe[1]);
            break;
          case 6:
            d = v[3];
            break;
          case 7:
            d = E[2] + or1d(i1, I, oe[2]);
            break;
          case 8:
            d = v[2];
            break;
          case 9:
            d = E[8] + or1d(k1, K, oe[8]);
            break;
          case 10:
            d = Fo[1] + or2d(i1, k1, I, K, of[1]);
            break;
          case 11:
            d = E[9] + or1d(k1, K, oe[9]);
            break;
          case 12:
            d = Fo[4] + or2d(J - 1 - j1, k1, J, K, of[4]);
            break;
          case 13:
            d = po + I * (J * k1 + j1) + i1;
            break;
          case 14:
            d = Fo[2] + or2d(j1, k1, J, K, of[2]);
            break;
          case 15:
            d = E[11] + or1d(k1, K, oe[11]);
            break;
          case 16:
            d = Fo[3] + or2d(I - 1 - i1, k1, I, K, of[3]);
            break;
          case 17:
            d = E[10] + or1d(k1, K, oe[10]);
            break;
          case 18:
            d = v[4];
            break;
          case 19:
            d = E[4] + or1d(i1, I, oe[4]);
            break;
          case 20:
            d = v[5];
            break;
          case 21:
            d = E[7] + or1d(j1, J, oe[7]);
            break;
          case 22:
            d = Fo[5] + or2d(i1, j1, I, J, of[5]);
            break;
          case 23:
            d = E[5] + or1d(j1, J, oe[5]);
            break;
          case 24:
            d = v[7];
            break;
          case 25:
            d = E[6] + or1d(i1, I, oe[6]);
            break;
          default:
            d = v[6];
            break;
        }
        dofs.push_back(d);
      }
  return dofs;
}

void applyHangingVertices(const Mesh& m, int ei, const std::array<int, 3>& n,
                          std::vector<int>& dofs) {
  if (m.grids.empty()) return;
  const auto& v = m.elems[ei];
  const std::array<std::array<int, 3>, 8> corner = {{{0, 0, 0},
                                                     {n[0] - 1, 0, 0},
                                                     {n[0] - 1, n[1] - 1, 0},
                                                     {0, n[1] - 1, 0},
                                                     {0, 0, n[2] - 1},
                                                     {n[0] - 1, 0, n[2] - 1},
                                                     {n[0] - 1, n[1] - 1, n[2] - 1},
                                                     {0, n[1] - 1, n[2] - 1}}};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::array<int, 3> ijk = {i, j, k};
        int onBoundary = 0;
        for (int d = 0; d < 3; ++d) onBoundary += (ijk[d] == 0 || ijk[d] == n[d] - 1);
        if (onBoundary == 0 || onBoundary == 3) continue;  // interior point or corner
        for (int lf = 0; lf < 6; ++lf) {
          std::array<std::array<int, 3>, 4> lc;
          std::array<int, 4> fv;
          for (int q = 0; q < 4; ++q) lc[q] = corner[kHexFaces[lf][q]], fv[q] = v[kHexFaces[lf][q]];
          // Does (i, j, k) lie on this face? The face fixes the coordinate its corners share.
          bool on = true;
          for (int d = 0; d < 3; ++d)
            if (lc[0][d] == lc[1][d] && lc[1][d] == lc[2][d] && lc[2][d] == lc[3][d] &&
                ijk[d] != lc[0][d])
              on = false;
          if (!on) continue;
          const auto g = m.grids.find(sortedKey(fv));
          if (g == m.grids.end()) continue;
          int ax1 = 0, ax2 = 0;
          for (int d = 0; d < 3; ++d) {
            if (lc[1][d] != lc[0][d]) ax1 = d;
            if (lc[3][d] != lc[0][d]) ax2 = d;
          }
          const int t1 = std::abs(ijk[ax1] - lc[0][ax1]), t2 = std::abs(ijk[ax2] - lc[0][ax2]);
          const int s1 = std::abs(lc[1][ax1] - lc[0][ax1]), s2 = std::abs(lc[3][ax2] - lc[0][ax2]);
          std::array<std::pair<int, int>, 4> gc;
          for (int q = 0; q < 4; ++q) gc[q] = g->second.pos.at(fv[q]);
          const int a = gc[0].first + (t1 * (gc[1].first - gc[0].first)) / s1 +
                        (t2 * (gc[3].first - gc[0].first)) / s2;
          const int b = gc[0].second + (t1 * (gc[1].second - gc[0].second)) / s1 +
                        (t2 * (gc[3].second - gc[0].second)) / s2;
          const auto hv = g->second.at.find({a, b});
          if (hv != g->second.at.end()) dofs[i + n[0] * (j + n[1] * k)] = hv->second;
          break;
        }
      }
}

}  // namespace igacast::mfem
