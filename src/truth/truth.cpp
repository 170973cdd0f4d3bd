#include "truth/truth.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

#include "kernel/shade.h"
#include "model/deboor.h"
#include "render/camera.h"

namespace igacast {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Least-squares Newton step J x = r with damping for singular J.
glm::dvec3 newtonStep(const glm::dmat3& J, const glm::dvec3& r) {
  const double det = glm::determinant(J);
  const double scale = glm::length(J[0]) * glm::length(J[1]) * glm::length(J[2]);
  if (std::abs(det) > 1e-13 * scale && scale > 0.0) return glm::inverse(J) * r;
  const glm::dmat3 JtJ = glm::transpose(J) * J;
  const double lambda = 1e-8 * (JtJ[0][0] + JtJ[1][1] + JtJ[2][2]) + 1e-300;
  return glm::inverse(JtJ + glm::dmat3(lambda)) * (glm::transpose(J) * r);
}

// Which side of a bisection a midpoint lies on (Side::Stop: the search ends there).
enum class Side { Lo, Hi, Stop };

// Bisection of [lo, hi] until it is no wider than tol, at most 200 halvings: side(mid)
// says which end the midpoint replaces (and may keep what the caller needs of it). The
// truth's four searches (a boundary crossing, an isosurface crossing, the end of a patch
// and the start of the next) are this loop with their own side.
template <class SideOf>
void bisect(double& lo, double& hi, double tol, SideOf side) {
  for (int k = 0; k < 200 && hi - lo > tol; ++k) {
    const double mid = 0.5 * (lo + hi);
    const Side s = side(mid);
    if (s == Side::Stop) break;
    (s == Side::Lo ? lo : hi) = mid;
  }
}

}  // namespace

TruthRenderer::TruthRenderer(const NurbsModel& model, const TruthSettings& settings)
    : m_(model), s_(settings) {
  if (s_.attribute >= 0) {
    double lo = kInf, hi = -kInf;
    for (const NurbsPatch& P : m_.patches)
      for (double a : P.attributes[s_.attribute]) lo = std::min(lo, a), hi = std::max(hi, a);
    if (hi >= lo) attributeSpan_ = hi - lo;
  }
  uint32_t cell = 0;
  for (const NurbsPatch& P : m_.patches) {
    std::array<std::vector<double>, 3> br;
    glm::dvec3 plo, phi;
    size_t cells = 1;
    const std::array<std::vector<int>, 3> nonEmpty = nonEmptySpans(P);
    for (int d = 0; d < 3; ++d) {
      const auto& U = P.knots[d];
      br[d].push_back(U[P.degree[d]]);
      for (int s : nonEmpty[d]) br[d].push_back(U[s + 1]);
      plo[d] = U[P.degree[d]];
      phi[d] = U[P.size[d]];
      cells *= br[d].size() - 1;
    }
    // Tears: at U[i] = .. = U[i + p] the pieces' control points are rows i - 1 (the
    // left piece's last) and i (the right's first); the geometry is torn there where
    // they differ by more than rounding (1e-12 of the patch's control box).
    std::array<std::vector<double>, 3> tears, torn;
    glm::dvec3 clo(kInf), chi(-kInf);
    for (const glm::dvec4& q : P.control) {
      clo = glm::min(clo, glm::dvec3(q) / q.w);
      chi = glm::max(chi, glm::dvec3(q) / q.w);
    }
    const double same = 1e-12 * glm::length(chi - clo);
    for (int d = 0; d < 3; ++d) {
      const auto& U = P.knots[d];
      const int p = P.degree[d];
      for (int i = p + 1; i < P.size[d]; ++i) {
        if (!(U[i] > U[i - 1] && U[i] < U[P.size[d]] && U[i + p] == U[i])) continue;
        tears[d].push_back(U[i]);
        const int e = (d + 1) % 3, f = (d + 2) % 3;
        bool apart = false;
        for (int j = 0; j < P.size[e]; ++j)
          for (int k = 0; k < P.size[f]; ++k) {
            int l[3], r[3];
            l[d] = i - 1, r[d] = i, l[e] = r[e] = j, l[f] = r[f] = k;
            const glm::dvec4 ql = P.control[P.index(l[0], l[1], l[2])];
            const glm::dvec4 qr = P.control[P.index(r[0], r[1], r[2])];
            apart |= glm::length(glm::dvec3(ql) / ql.w - glm::dvec3(qr) / qr.w) > same;
          }
        if (apart) torn[d].push_back(U[i]);
      }
    }
    tears_.push_back(tears);
    torn_.push_back(torn);
    patchLo_.push_back(plo);
    patchHi_.push_back(phi);
    patchFirstCell_.push_back(cell);
    breaks_.push_back(br);
    cell += static_cast<uint32_t>(cells);
  }
  TruthSpans spans = buildTruthSpans(m_, kTruthPieces);
  spans_ = std::move(spans.spans);
  size_ = spans.size;
}

// Bound-constrained Gauss-Newton on |x(u) - p| over the patch's parameter box, from u:
// a Newton step, and where it leaves the box the coordinates at their bounds are held
// and the step is solved again for the free ones (so it converges on a face or an edge
// too). Inside if it reaches p (within 1e-11 of the model size); Outside if it settles
// at a point of the box boundary (the closest point there); u is the last iterate.
TruthRenderer::Inversion TruthRenderer::invertInPatch(int patch, const glm::dvec3& p, glm::dvec3& u,
                                                      int maxIterations, uint64_t& evals) const {
  const NurbsPatch& P = m_.patches[patch];
  const glm::dvec3 lo = patchLo_[patch], hi = patchHi_[patch];
  const double tol = 1e-11 * size_;
  const double uTol = 1e-13 * glm::length(hi - lo);
  u = glm::clamp(u, lo, hi);
  PatchPoint pt = evaluatePatchPoint(P, u, -1);
  ++evals;
  double dist = glm::length(pt.x - p);
  for (int it = 0; it < maxIterations && dist > tol; ++it) {
    const glm::dvec3 r = pt.x - p;
    glm::dvec3 step = newtonStep(pt.J, r);
    // Hold the coordinates that would leave the box, solve for the others.
    bool held[3] = {false, false, false};
    for (int pass = 0; pass < 3; ++pass) {
      bool changed = false;
      for (int d = 0; d < 3; ++d) {
        const double v = u[d] - step[d];
        if (!held[d] && (v < lo[d] || v > hi[d]) && (u[d] == lo[d] || u[d] == hi[d] || pass > 0)) {
          held[d] = true;
          changed = true;
        }
      }
      if (!changed) break;
      // Least squares over the free columns: (J_F^T J_F) s = J_F^T r.
      int free[3], nf = 0;
      for (int d = 0; d < 3; ++d)
        if (!held[d]) free[nf++] = d;
      step = glm::dvec3(0.0);
      if (nf == 2) {
        const glm::dvec3 a = pt.J[free[0]], b = pt.J[free[1]];
        const double m00 = glm::dot(a, a), m01 = glm::dot(a, b), m11 = glm::dot(b, b);
        const double g0 = glm::dot(a, r), g1 = glm::dot(b, r);
        const double det = m00 * m11 - m01 * m01;
        if (std::abs(det) > 1e-300) {
          step[free[0]] = (m11 * g0 - m01 * g1) / det;
          step[free[1]] = (m00 * g1 - m01 * g0) / det;
        }
      } else if (nf == 1) {
        const glm::dvec3 a = pt.J[free[0]];
        const double m = glm::dot(a, a);
        if (m > 0) step[free[0]] = glm::dot(a, r) / m;
      }
    }
    double scale = 1.0;
    bool moved = false;
    for (int k = 0; k < 8; ++k, scale *= 0.5) {
      const glm::dvec3 un = glm::clamp(u - scale * step, lo, hi);
      const PatchPoint q = evaluatePatchPoint(P, un, -1);
      ++evals;
      const double dn = glm::length(q.x - p);
      if (dn < dist) {
        moved = glm::length(un - u) > uTol;
        u = un;
        pt = q;
        dist = dn;
        break;
      }
    }
    if (!moved) break;  // settled
  }
  if (dist <= tol) return Inversion::Inside;
  bool onBox = false;
  for (int d = 0; d < 3; ++d) onBox = onBox || u[d] == lo[d] || u[d] == hi[d];
  return onBox ? Inversion::Outside : Inversion::Failed;
}

TruthRenderer::Inside TruthRenderer::locate(const glm::dvec3& p, const std::vector<int>& cands,
                                            const Inside& prev, uint64_t& evals) const {
  // Continuation from the previous sample (inside or not) first.
  Inside r;
  r.patch = prev.patch;
  r.u = prev.u;
  r.distance = kInf;
  if (prev.patch >= 0) {
    glm::dvec3 u = prev.u;
    const Inversion inv = invertInPatch(prev.patch, p, u, 30, evals);
    if (inv == Inversion::Inside) return {true, prev.patch, u, 0.0};
    r.u = u;
  }
  // Then the pieces whose bounds hold p, deepest inside its box first, at most three per
  // patch: where many bounds overlap (collapsed corners, apexes) more pieces of one patch
  // find nothing new.
  struct Cand {
    int span;
    double depth;
  };
  Cand order[64];
  int nc = 0;
  for (int c : cands) {
    const TruthSpan& sp = spans_[c];
    // Outside the piece's bound: a lower bound of the distance to the piece.
    const double gap = spanGap(sp, p);
    if (gap > 0.0) {
      r.distance = std::min(r.distance, gap);
      continue;
    }
    const glm::dvec3 ext = glm::max(sp.hi - sp.lo, glm::dvec3(1e-300));
    const glm::dvec3 depth = glm::min(p - sp.lo, sp.hi - p) / ext;
    const Cand cand{c, std::min(depth.x, std::min(depth.y, depth.z))};
    if (nc < 64) {
      order[nc++] = cand;
    } else {  // more bounds hold p (a collapsed corner of many pieces): keep the deepest
      Cand* shallowest = std::min_element(
          order, order + nc, [](const Cand& a, const Cand& b) { return a.depth < b.depth; });
      if (shallowest->depth < cand.depth) *shallowest = cand;
    }
  }
  std::sort(order, order + nc, [](const Cand& a, const Cand& b) { return a.depth > b.depth; });
  int tried[4][2] = {{-1, 0}, {-1, 0}, {-1, 0}, {-1, 0}};  // patch, spans tried (small cache)
  for (int q = 0; q < nc; ++q) {
    const TruthSpan& sp = spans_[order[q].span];
    int slot = -1;
    for (int k = 0; k < 4; ++k)
      if (tried[k][0] == sp.patch) slot = k;
    if (slot >= 0 && tried[slot][1] >= 3) continue;
    if (slot < 0) {
      slot = 0;
      while (slot < 3 && tried[slot][0] >= 0) ++slot;
      tried[slot][0] = sp.patch;
      tried[slot][1] = 0;
    }
    ++tried[slot][1];
    // Starts: the span's centre, then two more (near opposite corners of the span's
    // box), all three whatever the first finds: an "outside" verdict is a local minimum
    // of the distance on the parameter box's boundary, which does not show that the
    // point is outside, near the patch or far from it (data/pipe at 96x96, pixel 60,19:
    // from the centre, Newton ran onto the face u = 0, 1.7 from a point inside the patch
    // near its face v = 1; the truth saw a gap between two patches joined by their
    // control points, and drew two boundary layers the model does not have). Trusting
    // a far verdict, as the truth did, halved its time on the test scenes.
    const glm::dvec3 ext = sp.phi - sp.plo;
    const glm::dvec3 starts[3] = {sp.plo + 0.5 * ext, sp.plo + 0.15 * ext, sp.plo + 0.85 * ext};
    for (int k = 0; k < 3; ++k) {
      glm::dvec3 u = starts[k];
      const Inversion inv = invertInPatch(sp.patch, p, u, 30, evals);
      if (inv == Inversion::Inside) return {true, sp.patch, u, 0.0};
      if (r.patch < 0) r.patch = sp.patch, r.u = u;
      if (inv == Inversion::Outside) {
        // The closest point of the patch near here (a local minimum of the distance).
        ++evals;
        const double dist = glm::length(evaluatePatchPoint(m_.patches[sp.patch], u, -1).x - p);
        r.distance = std::min(r.distance, dist);
      }
    }
  }
  r.inside = false;
  return r;
}

// The nearest of the faces of u's piece (in parameter units relative to the patch's
// range): the patch's own, and those at the torn tears on either side of u (where the
// geometry is continuous the pieces' faces are inside the model). A piece's high
// face at a tear is evaluated just below it (the knot itself belongs to the next piece,
// as in de Boor's span search).
TruthRenderer::BoundaryFace TruthRenderer::boundaryFace(int patch, const glm::dvec3& u) const {
  BoundaryFace best{0, patchLo_[patch][0]};
  double bestDist = kInf;
  for (int d = 0; d < 3; ++d) {
    const std::vector<double>& k = torn_[patch][d];
    const auto next = std::upper_bound(k.begin(), k.end(), u[d]);
    const double lo = next == k.begin() ? patchLo_[patch][d] : *(next - 1);
    const double hi = next == k.end()
                          ? patchHi_[patch][d]
                          : std::nextafter(*next, -std::numeric_limits<double>::infinity());
    const double range = patchHi_[patch][d] - patchLo_[patch][d];
    const double a = (u[d] - lo) / range, b = (hi - u[d]) / range;
    if (a < bestDist) bestDist = a, best = {2 * d, lo};
    if (b < bestDist) bestDist = b, best = {2 * d + 1, hi};
  }
  return best;
}

// Newton on the face (its parameter d fixed at the face's value) against the two
// planes that contain the ray; returns the depth, or NaN if it does not converge.
double TruthRenderer::polishOnFace(int patch, BoundaryFace face, const glm::dvec3& o,
                                   const glm::dvec3& d, glm::dvec3& u, double tGuess,
                                   uint64_t& evals) const {
  const NurbsPatch& P = m_.patches[patch];
  const int dir = face.face / 2;
  const int a = dir == 0 ? 1 : 0, b = dir == 2 ? 1 : 2;
  glm::dvec3 x = u;
  x[dir] = face.value;
  const glm::dvec3 h = std::abs(d.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 n1 = glm::normalize(glm::cross(d, h)), n2 = glm::cross(d, n1);
  for (int it = 0; it < 40; ++it) {
    const PatchPoint pt = evaluatePatchPoint(P, x, -1);
    ++evals;
    const glm::dvec3 q = pt.x - o;
    const double f1 = glm::dot(n1, q), f2 = glm::dot(n2, q);
    if (std::hypot(f1, f2) <= 1e-13 * size_) {
      const double range = glm::length(patchHi_[patch] - patchLo_[patch]);
      if (x[a] < patchLo_[patch][a] - 1e-9 * range || x[a] > patchHi_[patch][a] + 1e-9 * range ||
          x[b] < patchLo_[patch][b] - 1e-9 * range || x[b] > patchHi_[patch][b] + 1e-9 * range)
        return std::nan("");
      const double t = glm::dot(d, q);
      if (std::abs(t - tGuess) > 1e-6 * size_) return std::nan("");
      u = x;
      return t;
    }
    const double j11 = glm::dot(n1, pt.J[a]), j12 = glm::dot(n1, pt.J[b]);
    const double j21 = glm::dot(n2, pt.J[a]), j22 = glm::dot(n2, pt.J[b]);
    const double det = j11 * j22 - j12 * j21;
    if (!(std::abs(det) > 0.0)) return std::nan("");
    x[a] -= (j22 * f1 - j12 * f2) / det;
    x[b] -= (j11 * f2 - j21 * f1) / det;
  }
  return std::nan("");
}

void TruthRenderer::cellOf(int patch, const glm::dvec3& u, uint32_t& cell,
                           glm::dvec3& local) const {
  int s[3], n[3];
  for (int d = 0; d < 3; ++d) {
    const auto& B = breaks_[patch][d];
    n[d] = static_cast<int>(B.size()) - 1;
    int i = static_cast<int>(std::upper_bound(B.begin(), B.end(), u[d]) - B.begin()) - 1;
    i = std::clamp(i, 0, n[d] - 1);
    s[d] = i;
    local[d] = (u[d] - B[i]) / (B[i + 1] - B[i]);
  }
  cell = patchFirstCell_[patch] + static_cast<uint32_t>(s[0] + n[0] * (s[1] + n[1] * s[2]));
}

bool TruthRenderer::samePiece(const Inside& a, const Inside& b) const {
  if (a.patch != b.patch) return false;
  for (int d = 0; d < 3; ++d) {
    const std::vector<double>& k = tears_[a.patch][d];
    if (std::upper_bound(k.begin(), k.end(), a.u[d]) !=
        std::upper_bound(k.begin(), k.end(), b.u[d]))
      return false;
  }
  return true;
}

std::vector<TruthEvent> TruthRenderer::traceRay(const glm::dvec3& o, const glm::dvec3& d,
                                                double pixelPerT, bool stopAtBoundary,
                                                uint64_t* evalCount) const {
  uint64_t evals = 0;
  std::vector<TruthEvent> events;
  // Pieces whose bounds the ray crosses, by entry depth, merged into ranges to march.
  struct Hit {
    double t0, t1;
    int span;
  };
  std::vector<Hit> hits;
  for (size_t i = 0; i < spans_.size(); ++i) {
    double t0, t1;
    if (clipRayToSpan(spans_[i], o, d, t0, t1)) hits.push_back({t0, t1, static_cast<int>(i)});
  }
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.t0 < b.t0; });
  const int attr = s_.attribute;
  const double tolT = 1e-13 * size_;
  std::vector<int> active;
  size_t next = 0;
  Inside prev;
  double tPrev = 0.0;
  bool havePrev = false;
  bool stop = false;
  auto attributeAt = [&](const Inside& in) {
    if (attr < 0) return 0.0;
    ++evals;
    return evaluatePatchPoint(m_.patches[in.patch], in.u, attr).a;
  };
  auto insideAt = [&](double t, const Inside& guess) {
    return locate(o + t * d, active, guess, evals);
  };
  // Isosurface crossings between two inside points (tA, aA) and (tB, aB): bisection on
  // Psi - rho, nearest first.
  auto isoCrossings = [&](double tA, double aA, const Inside& inA, double tB, double aB) {
    std::vector<TruthEvent> found;
    for (size_t i = 0; i < s_.iso.size(); ++i) {
      const double rho = s_.iso[i].value;
      if ((aA < rho) == (aB < rho)) continue;
      double lo = tA, hi = tB, flo = aA - rho;
      Inside in = inA;
      bisect(lo, hi, 1e-12 * size_, [&](double mid) {
        const Inside im = insideAt(mid, in);
        if (!im.inside) return Side::Stop;  // left the model between the points
        in = im;
        const double fm = attributeAt(im) - rho;
        if ((fm < 0.0) != (flo < 0.0)) return Side::Hi;
        flo = fm;
        return Side::Lo;
      });
      found.push_back({0.5 * (lo + hi), true, static_cast<int>(i), false, in.patch, in.u, -1});
    }
    std::sort(found.begin(), found.end(),
              [](const TruthEvent& x, const TruthEvent& y) { return x.t < y.t; });
    events.insert(events.end(), found.begin(), found.end());
  };
  // The crossings between two inside points, in each piece on its own (a patch, or its
  // part between interior knots of full multiplicity: samePiece): where the points lie
  // in different pieces, the end of the first is found by bisection, then the start of
  // the next (past a gap, if the ray leaves the model between them), and each is
  // searched up to the interface with its own piece's attribute there, for up to 4
  // interfaces between the points. The attribute may jump across an interface (a
  // non-conforming one: the bridge's; a knot of full multiplicity), and a jump over an
  // isovalue is no crossing of either piece's isosurface (revisions 5, 6); where the two
  // sides differ by no more than rounding and the bracket's 1e-13 model sizes can
  // explain (1e-9 of the attribute's span or value), an isovalue between them is a
  // crossing at the interface. (A ray that leaves a piece and comes back to it within
  // one step is searched as one.)
  auto crossingsSince = [&](double tA, double aA, Inside inA, double tB, double aB,
                            const Inside& inB) {
    for (int interfaces = 0; !samePiece(inA, inB) && interfaces < 4; ++interfaces) {
      double lo = tA, hi = tB;  // lo in inA's piece, hi not
      Inside inLo = inA;
      bisect(lo, hi, tolT, [&](double mid) {
        const Inside im = insideAt(mid, inLo);
        if (!im.inside || !samePiece(im, inA)) return Side::Hi;
        inLo = im;
        return Side::Lo;
      });
      double tGap = hi, tNext = tB;  // tGap outside the model, tNext inside it
      Inside inNext = inB;
      const Inside atHi = insideAt(hi, inB);
      if (atHi.inside) {
        tNext = hi, inNext = atHi;
      } else {
        bisect(tGap, tNext, tolT, [&](double mid) {
          const Inside im = insideAt(mid, inB);
          if (!im.inside) return Side::Lo;
          inNext = im;
          return Side::Hi;
        });
      }
      const double aLo = attributeAt(inLo), aNext = attributeAt(inNext);
      isoCrossings(tA, aA, inA, lo, aLo);
      const double rounding = 1e-9 * std::max({attributeSpan_, std::abs(aLo), std::abs(aNext)});
      if (atHi.inside && std::abs(aNext - aLo) <= rounding)
        for (size_t i = 0; i < s_.iso.size(); ++i)
          if ((aLo < s_.iso[i].value) != (aNext < s_.iso[i].value))
            events.push_back(
                {0.5 * (lo + hi), true, static_cast<int>(i), false, inLo.patch, inLo.u, -1});
      tA = tNext, aA = aNext, inA = inNext;
    }
    isoCrossings(tA, aA, inA, tB, aB);
  };
  while (next < hits.size() && !stop) {
    // A range of overlapping bounds.
    double a = hits[next].t0, b = hits[next].t1;
    size_t j = next;
    while (j < hits.size() && hits[j].t0 <= b) b = std::max(b, hits[j].t1), ++j;
    active.clear();
    for (size_t k = next; k < j; ++k) active.push_back(hits[k].span);
    next = j;
    havePrev = false;
    prev = Inside();
    // The last inside point: a sample or a boundary entry (tLast, aLast, inLast).
    double tLast = 0.0, aLast = 0.0;
    Inside inLast;
    for (double t = a;;) {
      const Inside cur = insideAt(t, prev);
      const double aCur = cur.inside ? attributeAt(cur) : 0.0;
      if (havePrev && cur.inside != prev.inside) {
        // Boundary crossing in (tPrev, t): bisection, then Newton on the patch face.
        double lo = tPrev, hi = t;
        Inside in = prev.inside ? prev : cur;
        bisect(lo, hi, tolT, [&](double mid) {
          const Inside im = insideAt(mid, in);
          if (im.inside) in = im;
          return im.inside == prev.inside ? Side::Lo : Side::Hi;
        });
        double tb = 0.5 * (lo + hi);
        const BoundaryFace face = boundaryFace(in.patch, in.u);
        glm::dvec3 u = in.u;
        const double tp = polishOnFace(in.patch, face, o, d, u, tb, evals);
        if (std::isfinite(tp))
          tb = tp;
        else
          u = in.u;
        Inside onFace = in;
        onFace.u = u;
        const double aFace = attr >= 0 ? attributeAt(onFace) : 0.0;
        if (!cur.inside && attr >= 0) crossingsSince(tLast, aLast, inLast, tb, aFace, onFace);
        events.push_back({tb, false, -1, cur.inside, in.patch, u, face.face});
        if (stopAtBoundary && cur.inside) stop = true;
        if (cur.inside) tLast = tb, aLast = aFace, inLast = onFace;  // entering
      }
      // Inside again: crossings since the last inside point (a sample or the entry).
      if (!stop && cur.inside && attr >= 0 && havePrev && (prev.inside || tLast > tPrev))
        crossingsSince(tLast, aLast, inLast, t, aCur, cur);
      if (stop) break;
      if (cur.inside) tLast = t, aLast = aCur, inLast = cur;
      prev = cur;
      tPrev = t;
      havePrev = true;
      if (t >= b) break;
      // Outside, no step may reach further than the distance to the model (sphere
      // tracing), down to sliverStep of a step: thin slivers at silhouettes and corners
      // are not skipped where they are longer than that along the ray.
      double step = std::max(s_.stepPx * pixelPerT * t, 1e-9 * size_);
      if (!cur.inside && cur.distance < step)
        step = std::max(0.9 * cur.distance, s_.sliverStep * step);
      t = std::min(b, t + step);
    }
  }
  std::sort(events.begin(), events.end(),
            [](const TruthEvent& x, const TruthEvent& y) { return x.t < y.t; });
  if (evalCount) *evalCount += evals;
  return events;
}

Framebuffer TruthRenderer::render(const Camera& camera) const {
  const CameraFrame<double> k = cameraFrame(camera);
  Framebuffer fb;
  fb.resize(camera.width, camera.height);
  const PixelWindow w = s_.window.value_or(PixelWindow::image(camera.width, camera.height));
  const double footprintPerT = pixelPerT(k);
  std::atomic<int> rowsDone{0};
  tbb::parallel_for(w.row0, w.row1, [&](int row) {
    for (int col = w.col0; col < w.col1; ++col) {
      const glm::dvec3 d = rayDirection(k, row, col);
      uint64_t evals = 0;
      const std::vector<TruthEvent> ev =
          traceRay(k.eye, d, footprintPerT, s_.boundary == BoundaryMode::Opaque, &evals);
      // Composite front to back exactly as the render does (kernel/shade.h).
      glm::dvec4 acc(0.0);
      int kind = 0;
      for (const TruthEvent& e : ev) {
        if (!e.iso && s_.boundary == BoundaryMode::Off) continue;
        const NurbsPatch& P = m_.patches[e.patch];
        const PatchPoint pt = evaluatePatchPoint(P, e.u, s_.attribute);
        glm::dvec3 n, base;
        double alpha;
        if (e.iso) {
          n = glm::inverse(glm::transpose(pt.J)) * pt.da;
          base = s_.iso[e.isoIndex].color;
          alpha = s_.iso[e.isoIndex].opacity;
          if (!(fb.at(kZiso, row, col) <= e.t)) {
            fb.at(kZiso, row, col) = static_cast<float>(e.t);
            fb.depthIso[static_cast<size_t>(row) * fb.width + col] = e.t;
          }
        } else {
          const int dir = e.face / 2;
          const int a = dir == 0 ? 1 : 0, b = dir == 2 ? 1 : 2;
          n = glm::cross(pt.J[a], pt.J[b]);
          const double range = s_.legendHi - s_.legendLo;
          base = s_.attribute >= 0 ? colormap(range > 0 ? (pt.a - s_.legendLo) / range : 0.5)
                                   : glm::dvec3(0.7);
          alpha = s_.boundary == BoundaryMode::Opaque ? 1.0 : s_.boundaryOpacity;
        }
        const glm::dvec3 color = headlight(base, n, d);
        if (kind == 0) {
          kind = e.iso ? 2 : 1;
          uint32_t cell;
          glm::dvec3 local;
          cellOf(e.patch, e.u, cell, local);
          fb.at(kZ, row, col) = static_cast<float>(e.t);
          fb.depth[static_cast<size_t>(row) * fb.width + col] = e.t;
          fb.at(kKind, row, col) = static_cast<float>(kind);
          fb.at(kNX, row, col) = static_cast<float>(n.x);
          fb.at(kNY, row, col) = static_cast<float>(n.y);
          fb.at(kNZ, row, col) = static_cast<float>(n.z);
          fb.at(kCell, row, col) = static_cast<float>(cell);
          fb.at(kU, row, col) = static_cast<float>(local.x);
          fb.at(kV, row, col) = static_cast<float>(local.y);
          fb.at(kW, row, col) = static_cast<float>(local.z);
        }
        compositeFrontToBack(acc, color, alpha);
        if (acc.a >= s_.opacityCutoff) break;
      }
      fb.at(kR, row, col) = static_cast<float>(acc.r);
      fb.at(kG, row, col) = static_cast<float>(acc.g);
      fb.at(kB, row, col) = static_cast<float>(acc.b);
      fb.at(kA, row, col) = static_cast<float>(acc.a);
      fb.at(kEvals, row, col) = static_cast<float>(evals);
    }
    if (s_.progress) s_.progress(double(++rowsDone) / double(w.row1 - w.row0));
  });
  return fb;
}

}  // namespace igacast
