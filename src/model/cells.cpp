#include "model/cells.h"

#include <algorithm>
#include <cassert>
#include <limits>

#include <tbb/parallel_for.h>

#include "kernel/evaluate.h"
#include "model/knot_insertion.h"

namespace igacast {

namespace {

// Span layout of one refined direction: for each non-empty span, the refined knot
// index s (control points s-p .. s are its Bezier points).
struct SpanLayout {
  std::vector<int> spanKnot;
  std::vector<double> breaks;
  std::vector<int> mult;
};

SpanLayout layoutOf(int p, const std::vector<double>& refined, const std::vector<double>& orig) {
  SpanLayout L;
  const int n = static_cast<int>(refined.size()) - p - 1;
  for (int s = p; s < n; ++s)
    if (refined[s + 1] > refined[s]) L.spanKnot.push_back(s);
  L.breaks.push_back(refined[p]);
  for (int s : L.spanKnot) L.breaks.push_back(refined[s + 1]);
  // Multiplicity of each interior break in the original knot vector.
  for (size_t b = 1; b + 1 < L.breaks.size(); ++b)
    L.mult.push_back(static_cast<int>(std::count(orig.begin(), orig.end(), L.breaks[b])));
  return L;
}

}  // namespace

void extractCells(const NurbsModel& model, CellSet& cells, std::vector<PatchCells>& patches) {
  const size_t np = model.patches.size();
  const size_t na = model.attributeNames.size();
  patches.assign(np, PatchCells{});
  std::vector<std::array<SpanLayout, 3>> layouts(np);
  std::vector<KnotRefinement> refinements(3 * np);

  // Per patch and direction: the knot insertion that raises every interior knot to
  // multiplicity p (Boehm), and the layout of the resulting Bezier spans.
  tbb::parallel_for(size_t(0), np, [&](size_t pi) {
    const NurbsPatch& P = model.patches[pi];
    for (int d = 0; d < 3; ++d) {
      refinements[3 * pi + d] =
          insertKnots(P.degree[d], P.knots[d], bezierExtractionKnots(P.degree[d], P.knots[d]));
      layouts[pi][d] = layoutOf(P.degree[d], refinements[3 * pi + d].knots, P.knots[d]);
    }
  });

  // Cell numbering and where each patch's Bezier net goes.
  size_t nc = 0;
  uint64_t npts = 0;
  for (size_t pi = 0; pi < np; ++pi) {
    PatchCells& pc = patches[pi];
    pc.firstCell = static_cast<uint32_t>(nc);
    pc.firstPoint = npts;
    for (int d = 0; d < 3; ++d) {
      pc.spans[d] = static_cast<int>(layouts[pi][d].spanKnot.size());
      pc.breaks[d] = layouts[pi][d].breaks;
      pc.knotMult[d] = layouts[pi][d].mult;
      pc.netSize[d] = refinements[3 * pi + d].outCount;
    }
    nc += static_cast<size_t>(pc.spans[0]) * pc.spans[1] * pc.spans[2];
    npts += static_cast<uint64_t>(pc.netSize[0]) * pc.netSize[1] * pc.netSize[2];
  }
  if (nc > std::numeric_limits<uint32_t>::max() / 8)
    throw std::length_error("model has too many cells for 32-bit face ids");
  cells.patch.resize(nc);
  cells.span.resize(nc);
  cells.spanBounds.resize(nc);
  cells.degree.resize(nc);
  cells.offset.resize(nc);
  cells.stride.resize(nc);
  cells.size.resize(nc);
  cells.orientation.resize(nc);
  cells.lo.resize(nc);
  cells.hi.resize(nc);
  cells.ctrl.resize(4 * npts);
  cells.attr.resize(na);
  for (auto& a : cells.attr) a.resize(npts);
  cells.bounds.assign(na, std::vector<glm::dvec2>(nc));

  // Apply the insertions to the homogeneous net (geometry and attributes together) and
  // store it: homogeneous points, plain attribute values.
  tbb::parallel_for(size_t(0), np, [&](size_t pi) {
    const NurbsPatch& P = model.patches[pi];
    const int comps = 4 + static_cast<int>(na);
    std::vector<double> h = packHomogeneous(P);
    std::array<int, 3> dm = P.size;
    for (int d = 0; d < 3; ++d) {
      h = applyRefinement(refinements[3 * pi + d], d, dm, comps, h);
      dm[d] = refinements[3 * pi + d].outCount;
    }
    const uint64_t base = patches[pi].firstPoint;
    const size_t n = static_cast<size_t>(dm[0]) * dm[1] * dm[2];
    for (size_t q = 0; q < n; ++q) {
      const double* src = &h[q * comps];
      double* dst = &cells.ctrl[4 * (base + q)];
      for (int e = 0; e < 4; ++e) dst[e] = src[e];
      for (size_t a = 0; a < na; ++a) cells.attr[a][base + q] = src[4 + a] / src[3];
    }
  });

  // Cells: their place in the net, box, bounds (TBB over cells).
  tbb::parallel_for(size_t(0), nc, [&](size_t c) {
    const size_t pi = static_cast<size_t>(
        std::upper_bound(patches.begin(), patches.end(), static_cast<uint32_t>(c),
                         [](uint32_t x, const PatchCells& p) { return x < p.firstCell; }) -
        patches.begin() - 1);
    const PatchCells& pc = patches[pi];
    const auto& dg = model.patches[pi].degree;
    const auto& L = layouts[pi];
    const size_t local = c - pc.firstCell;
    const int si = static_cast<int>(local % pc.spans[0]);
    const int sj = static_cast<int>((local / pc.spans[0]) % pc.spans[1]);
    const int sk = static_cast<int>(local / (static_cast<size_t>(pc.spans[0]) * pc.spans[1]));
    cells.patch[c] = static_cast<uint32_t>(pi);
    cells.span[c] = {si, sj, sk};
    const int sp[3] = {si, sj, sk};
    for (int d = 0; d < 3; ++d) {
      cells.spanBounds[c][d] = glm::dvec2(L[d].breaks[sp[d]], L[d].breaks[sp[d] + 1]);
      cells.degree[c][d] = static_cast<uint8_t>(dg[d]);
    }
    const int i0 = L[0].spanKnot[si] - dg[0];
    const int j0 = L[1].spanKnot[sj] - dg[1];
    const int k0 = L[2].spanKnot[sk] - dg[2];
    cells.stride[c] = {pc.netSize[0], pc.netSize[0] * pc.netSize[1]};
    cells.offset[c] = pc.firstPoint + static_cast<uint64_t>(i0) +
                      static_cast<uint64_t>(j0) * pc.netSize[0] +
                      static_cast<uint64_t>(k0) * pc.netSize[0] * pc.netSize[1];
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (size_t a = 0; a < na; ++a)
      cells.bounds[a][c] =
          glm::dvec2(std::numeric_limits<double>::max(), -std::numeric_limits<double>::max());
    for (int k = 0; k <= dg[2]; ++k)
      for (int j = 0; j <= dg[1]; ++j)
        for (int i = 0; i <= dg[0]; ++i) {
          const uint64_t q = cells.pointIndex(c, i, j, k);
          const double* hq = &cells.ctrl[4 * q];
          const glm::dvec3 x = glm::dvec3(hq[0], hq[1], hq[2]) / hq[3];
          lo = glm::min(lo, x);
          hi = glm::max(hi, x);
          // Attribute bounds: min/max of the control values (convex-hull property: the
          // rational basis is a partition of unity with positive weights).
          for (size_t a = 0; a < na; ++a) {
            glm::dvec2& b = cells.bounds[a][c];
            const double v = cells.attr[a][q];
            b = glm::dvec2(std::min(b.x, v), std::max(b.y, v));
          }
        }
    cells.lo[c] = lo;
    cells.hi[c] = hi;
    cells.size[c] = glm::length(hi - lo);
    // Whether the parameters are a right- or left-handed frame inside the cell (the
    // kernel tells entering from leaving a face by it, 6.4).
    const double det = glm::determinant(evaluateCell(cells.view(c), glm::dvec3(0.5)).J);
    cells.orientation[c] = det < 0.0 ? -1 : 1;
  });
}

CellLocation locateCell(const PatchCells& pc, const glm::dvec3& uvw) {
  int s[3];
  glm::dvec3 local;
  for (int d = 0; d < 3; ++d) {
    const auto& B = pc.breaks[d];
    // Largest span whose start is <= u (right-hand span), clamped to the range.
    int i = static_cast<int>(std::upper_bound(B.begin(), B.end(), uvw[d]) - B.begin()) - 1;
    i = std::clamp(i, 0, pc.spans[d] - 1);
    s[d] = i;
    local[d] = (uvw[d] - B[i]) / (B[i + 1] - B[i]);
  }
  return {pc.cell(s[0], s[1], s[2]), local};
}

}  // namespace igacast
