#include "model/faces.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "kernel/evaluate.h"
#include "kernel/scene.h"

namespace igacast {

static_assert(static_cast<uint8_t>(FaceKind::Outer) == kKindOuter &&
              static_cast<uint8_t>(FaceKind::Inner) == kKindInner &&
              static_cast<uint8_t>(FaceKind::Degenerate) == kKindDegenerate);

std::string faceName(int local) {
  static const char* names[6] = {"u=0", "u=1", "v=0", "v=1", "w=0", "w=1"};
  return names[local];
}

FaceNet faceNet(const CellSet& cells, uint32_t cell, int f) {
  FaceNet net;
  int deg[3];
  for (int d = 0; d < 3; ++d) deg[d] = cells.degree[cell][d];
  net.ns = deg[faceAxisS(f)];
  net.nt = deg[faceAxisT(f)];
  for (int j = 0; j <= net.nt; ++j)
    for (int i = 0; i <= net.ns; ++i) {
      int ijk[3];
      faceControlPoint(deg, f, i, j, ijk);
      const double* h = cells.ctrl.data() + 4 * cells.pointIndex(cell, ijk[0], ijk[1], ijk[2]);
      net.p[i + (net.ns + 1) * j] = glm::dvec3(h[0], h[1], h[2]) / h[3];
      net.w[i + (net.ns + 1) * j] = h[3];
    }
  return net;
}

namespace {

double dist2(const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 d = a - b;
  return glm::dot(d, d);
}

// Section 8: faces that collapse to an edge or a point are excluded. A face collapses
// if it does not depend on one of its parameters (every row or every column of its
// net is one point), or if all its control points lie on one line.
bool isDegenerate(const FaceNet& net, double tol) {
  const double t2 = tol * tol;
  bool constS = true, constT = true;
  for (int j = 0; j <= net.nt && constS; ++j)
    for (int i = 1; i <= net.ns; ++i)
      if (dist2(net.at(i, j), net.at(0, j)) > t2) {
        constS = false;
        break;
      }
  for (int i = 0; i <= net.ns && constT; ++i)
    for (int j = 1; j <= net.nt; ++j)
      if (dist2(net.at(i, j), net.at(i, 0)) > t2) {
        constT = false;
        break;
      }
  if (constS || constT) return true;
  // Collinear: distance of every point to the line through p0 and the point farthest
  // from it (any two distinct points of a collinear set span its line).
  const int n = net.count();
  int b = 0;
  double best = -1.0;
  for (int i = 1; i < n; ++i) {
    const double d = dist2(net.p[i], net.p[0]);
    if (d > best) best = d, b = i;
  }
  if (best <= t2) return true;
  const glm::dvec3 dir = (net.p[b] - net.p[0]) / std::sqrt(best);
  for (int i = 1; i < n; ++i) {
    const glm::dvec3 v = net.p[i] - net.p[0];
    const glm::dvec3 perp = v - dir * glm::dot(v, dir);
    if (glm::dot(perp, perp) > t2) return false;
  }
  return true;
}

// Index of face point (i, j) of A in the net of B under orientation o (see FaceSet).
bool orientedIndex(int o, int i, int j, int ns, int nt, const FaceNet& b, int& out) {
  int x = i, y = j, nx = ns, ny = nt;
  if (o & 1) std::swap(x, y), std::swap(nx, ny);
  if (nx != b.ns || ny != b.nt) return false;
  if (o & 2) x = nx - x;
  if (o & 4) y = ny - y;
  out = x + (b.ns + 1) * y;
  return true;
}

// 0: no match; 1: match (orientation in o); 2: same points but weights not proportional.
int matchNets(const FaceNet& a, const FaceNet& b, double tol, int& orientation) {
  const double t2 = tol * tol;
  bool weightsDiffer = false;
  for (int o = 0; o < 8; ++o) {
    bool ok = true;
    int q0 = -1;
    for (int j = 0; j <= a.nt && ok; ++j)
      for (int i = 0; i <= a.ns; ++i) {
        int q;
        if (!orientedIndex(o, i, j, a.ns, a.nt, b, q) || dist2(a.at(i, j), b.p[q]) > t2) {
          ok = false;
          break;
        }
        if (q0 < 0) q0 = q;
      }
    if (!ok) continue;
    // Rational faces: weights equal up to one common factor.
    const double ratio = b.w[q0] / a.w[0];
    for (int j = 0; j <= a.nt && ok; ++j)
      for (int i = 0; i <= a.ns; ++i) {
        int q = 0;
        orientedIndex(o, i, j, a.ns, a.nt, b, q);
        if (std::abs(b.w[q] - ratio * a.w[i + (a.ns + 1) * j]) > 1e-9 * b.w[q]) {
          ok = false;
          break;
        }
      }
    if (ok) {
      orientation = o;
      return 1;
    }
    weightsDiffer = true;
  }
  return weightsDiffer ? 2 : 0;
}

struct Key {
  int64_t x, y, z;
  bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct KeyHash {
  size_t operator()(const Key& k) const {
    uint64_t h = static_cast<uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<uint64_t>(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return static_cast<size_t>(h);
  }
};
Key keyOf(const glm::dvec3& p, double h) {
  return {static_cast<int64_t>(std::floor(p.x / h)), static_cast<int64_t>(std::floor(p.y / h)),
          static_cast<int64_t>(std::floor(p.z / h))};
}

glm::dvec3 centroid(const FaceNet& n) {
  glm::dvec3 c(0.0);
  for (int i = 0; i < n.count(); ++i) c += n.p[i];
  return c / double(n.count());
}

// Closest point of face f of `cell` to x by Gauss-Newton from the best of a 5x5 grid,
// on the face's own net (evaluateFace: the bits of evaluateCell on the face, a third of
// its work for quadratics; the bridge's preprocessing spent a third of its time here);
// returns the distance and sets st (may lie slightly outside [0,1]^2).
double projectOnFace(const CellSet& cells, uint32_t cell, int f, const glm::dvec3& x,
                     glm::dvec2& st) {
  const CellView<double> v = cells.view(cell);
  double best = 1e300;
  st = glm::dvec2(0.5);
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) {
      const glm::dvec2 s(i / 4.0, j / 4.0);
      const double d = dist2(evaluateFace(v, f, s).x, x);
      if (d < best) best = d, st = s;
    }
  for (int it = 0; it < 30; ++it) {
    const FacePoint<double> p = evaluateFace(v, f, st);
    const glm::dvec3 r = p.x - x;
    const glm::dvec3 ja = p.Cs, jb = p.Ct;
    const double m00 = glm::dot(ja, ja), m01 = glm::dot(ja, jb), m11 = glm::dot(jb, jb);
    const double g0 = glm::dot(ja, r), g1 = glm::dot(jb, r);
    const double det = m00 * m11 - m01 * m01;
    if (!(std::abs(det) > 1e-300)) break;
    const glm::dvec2 step((m11 * g0 - m01 * g1) / det, (m00 * g1 - m01 * g0) / det);
    st -= step;
    st = glm::clamp(st, glm::dvec2(-0.5), glm::dvec2(1.5));
    if (glm::length(step) < 1e-14) break;
  }
  return glm::length(evaluateFace(v, f, st).x - x);
}

}  // namespace

void buildFaces(const NurbsModel& model, const CellSet& cells,
                const std::vector<PatchCells>& patches, double modelSize, const FaceOptions& opt,
                FaceSet& faces, std::vector<std::string>& warnings,
                std::vector<std::string>& notes) {
  const size_t nc = cells.count();
  const size_t nf = nc * kFacesPerCell;
  faces.kind.assign(nf, FaceKind::Outer);
  faces.twin.assign(nf, -1);
  faces.twinOrientation.assign(nf, 0);
  faces.flags.assign(nf, 0);
  const double degTol = opt.degenerateTolerance * modelSize;
  const double tol = opt.matchTolerance * modelSize;

  // Degenerate faces and the structural neighbours inside a patch. A neighbour across
  // a knot of multiplicity >= degree + 1 does not share control points: those faces
  // go to the matcher like patch boundaries do.
  std::vector<uint8_t> candidate(nf, 0);
  tbb::parallel_for(size_t(0), nc, [&](size_t c) {
    const PatchCells& pc = patches[cells.patch[c]];
    const int p = static_cast<int>(cells.patch[c]);
    for (int f = 0; f < kFacesPerCell; ++f) {
      const size_t id = c * kFacesPerCell + f;
      if (isDegenerate(faceNet(cells, static_cast<uint32_t>(c), f), degTol)) {
        faces.kind[id] = FaceKind::Degenerate;
        continue;
      }
      const int d = faceDirection(f), side = faceSide(f);
      const int s = cells.span[c][d];
      const int ns = s + (side ? 1 : -1);
      if (ns < 0 || ns >= pc.spans[d]) {
        candidate[id] = 1;
        continue;
      }
      const int breakIndex = side ? s : s - 1;  // interior break between s and ns
      if (pc.knotMult[d][breakIndex] > model.patches[p].degree[d]) {
        candidate[id] = 1;
        continue;
      }
      std::array<int32_t, 3> sp = cells.span[c];
      sp[d] = ns;
      const uint32_t nb = pc.cell(sp[0], sp[1], sp[2]);
      faces.kind[id] = FaceKind::Inner;
      faces.twin[id] = static_cast<int32_t>(nb * kFacesPerCell + (f ^ 1));
    }
  });

  // Matching across patches by control points: hash the centroids, verify the nets.
  std::vector<uint32_t> cand;
  for (size_t id = 0; id < nf; ++id)
    if (candidate[id] && faces.kind[id] == FaceKind::Outer)
      cand.push_back(static_cast<uint32_t>(id));
  std::vector<FaceNet> nets(cand.size());
  std::vector<glm::dvec3> centre(cand.size());
  tbb::parallel_for(size_t(0), cand.size(), [&](size_t i) {
    nets[i] = faceNet(cells, cand[i] / kFacesPerCell, cand[i] % kFacesPerCell);
    centre[i] = centroid(nets[i]);
  });
  const double h = std::max(8.0 * tol, 1e-300);
  std::unordered_map<Key, std::vector<uint32_t>, KeyHash> grid;
  grid.reserve(cand.size());
  for (size_t i = 0; i < cand.size(); ++i)
    grid[keyOf(centre[i], h)].push_back(static_cast<uint32_t>(i));
  std::map<std::pair<int, int>, int> weightMismatch;
  std::vector<int32_t> matchOf(cand.size(), -1);
  for (size_t i = 0; i < cand.size(); ++i) {
    if (matchOf[i] >= 0) continue;
    const Key k = keyOf(centre[i], h);
    for (int dz = -1; dz <= 1 && matchOf[i] < 0; ++dz)
      for (int dy = -1; dy <= 1 && matchOf[i] < 0; ++dy)
        for (int dx = -1; dx <= 1 && matchOf[i] < 0; ++dx) {
          const auto it = grid.find({k.x + dx, k.y + dy, k.z + dz});
          if (it == grid.end()) continue;
          for (uint32_t j : it->second) {
            if (j == i || matchOf[j] >= 0 || cand[j] / kFacesPerCell == cand[i] / kFacesPerCell)
              continue;
            int o = 0;
            const int m = matchNets(nets[i], nets[j], tol, o);
            if (m == 2) {
              const int pa = static_cast<int>(cells.patch[cand[i] / kFacesPerCell]);
              const int pb = static_cast<int>(cells.patch[cand[j] / kFacesPerCell]);
              ++weightMismatch[{std::min(pa, pb), std::max(pa, pb)}];
            }
            if (m != 1) continue;
            matchOf[i] = static_cast<int32_t>(j);
            matchOf[j] = static_cast<int32_t>(i);
            faces.kind[cand[i]] = faces.kind[cand[j]] = FaceKind::Inner;
            faces.twin[cand[i]] = static_cast<int32_t>(cand[j]);
            faces.twin[cand[j]] = static_cast<int32_t>(cand[i]);
            faces.twinOrientation[cand[i]] = static_cast<uint8_t>(o);
            // The inverse map: a swap commutes with the flips by exchanging them.
            int inv = o & 1;
            if (o & 1)
              inv |= ((o & 2) ? 4 : 0) | ((o & 4) ? 2 : 0);
            else
              inv |= o & 6;
            faces.twinOrientation[cand[j]] = static_cast<uint8_t>(inv);
            break;
          }
        }
  }
  for (const auto& [pp, n] : weightMismatch)
    warnings.push_back(fmt::format(
        "{}: patches {} and {}: {} faces have the same control points but different weights; "
        "they are not joined (treated as outer boundary)",
        model.source, pp.first, pp.second, n));

  // Faces that overlap another face without matching it: a non-conforming interface.
  // The centre of each unmatched candidate is projected onto the unmatched faces whose
  // box holds it; a hit makes both inner transitions without a twin, with a warning.
  std::vector<uint32_t> rest;
  for (size_t i = 0; i < cand.size(); ++i)
    if (matchOf[i] < 0) rest.push_back(static_cast<uint32_t>(i));
  if (!rest.empty()) {
    std::vector<glm::dvec3> lo(rest.size()), hi(rest.size());
    double meanSize = 0.0;
    for (size_t r = 0; r < rest.size(); ++r) {
      const FaceNet& n = nets[rest[r]];
      lo[r] = hi[r] = n.p[0];
      for (int q = 1; q < n.count(); ++q)
        lo[r] = glm::min(lo[r], n.p[q]), hi[r] = glm::max(hi[r], n.p[q]);
      lo[r] -= glm::dvec3(tol);
      hi[r] += glm::dvec3(tol);
      meanSize += glm::length(hi[r] - lo[r]);
    }
    const double cellSize = std::max(meanSize / rest.size(), 1e-300);
    std::unordered_map<Key, std::vector<uint32_t>, KeyHash> parallelepipeds;
    for (size_t r = 0; r < rest.size(); ++r) {
      const Key a = keyOf(lo[r], cellSize), b = keyOf(hi[r], cellSize);
      if ((b.x - a.x + 1) * (b.y - a.y + 1) * (b.z - a.z + 1) > 4096) continue;  // huge face
      for (int64_t z = a.z; z <= b.z; ++z)
        for (int64_t y = a.y; y <= b.y; ++y)
          for (int64_t x = a.x; x <= b.x; ++x)
            parallelepipeds[{x, y, z}].push_back(static_cast<uint32_t>(r));
    }
    // Faces on an interface the file declares (NurbsModel::interfaces): the patch
    // across, whose faces alone they are probed against, within declaredTolerance.
    std::map<std::pair<int, int>, int> across;  // (patch, cell face) -> patch
    for (const PatchInterface& pi : model.interfaces) {
      across[{pi.patch[0], pi.face[0]}] = pi.patch[1];
      across[{pi.patch[1], pi.face[1]}] = pi.patch[0];
    }
    const double looseTol = opt.declaredTolerance * modelSize;
    std::vector<int> declared(rest.size(), -1);  // the patch across, or -1
    std::map<int, std::vector<uint32_t>> restOfPatch;
    for (size_t r = 0; r < rest.size(); ++r) {
      const uint32_t id = cand[rest[r]], c = id / kFacesPerCell;
      const int f = id % kFacesPerCell, p = static_cast<int>(cells.patch[c]);
      restOfPatch[p].push_back(static_cast<uint32_t>(r));
      const int d = faceDirection(f), s = cells.span[c][d];
      const bool onPatchFace = faceSide(f) ? s == patches[p].spans[d] - 1 : s == 0;
      const auto it = across.find({p, f});
      if (onPatchFace && it != across.end()) declared[r] = it->second;
    }
    // Probe 5x5 points of each face (the outer ones close to its edges) against the
    // faces of other cells. On a non-conforming interface every probe lies on some face
    // of the other side (points on edges count): the face is an inner transition. A face
    // only partly covered (a column standing on a beam) stays outer: its uncovered part
    // is boundary. A face on a declared interface is probed against the faces of the
    // patch across within looseTol (their surfaces need not coincide: mirrored knot
    // breaks with shared control points make two slightly different surfaces).
    std::vector<uint8_t> covered(rest.size(), 0);
    std::vector<double> gap(rest.size(), 0.0);  // largest probe distance, declared faces
    tbb::parallel_for(size_t(0), rest.size(), [&](size_t r) {
      const uint32_t id = cand[rest[r]];
      const uint32_t cell = id / kFacesPerCell;
      const int f = id % kFacesPerCell;
      const double at[5] = {0.02, 0.25, 0.5, 0.75, 0.98};
      const double e = 1e-6;
      std::vector<uint32_t> near;  // declared: the faces across whose boxes meet this one's
      const auto acrossFaces = restOfPatch.find(declared[r]);  // find: threads read it
      if (acrossFaces != restOfPatch.end())
        for (uint32_t o : acrossFaces->second)
          if (!glm::any(glm::lessThan(hi[r] + looseTol, lo[o])) &&
              !glm::any(glm::greaterThan(lo[r] - looseTol, hi[o])))
            near.push_back(o);
      for (int q = 0; q < 25; ++q) {
        const glm::dvec2 s(at[q % 5], at[q / 5]);
        const glm::dvec3 x = evaluateFace(cells.view(cell), f, s).x;
        if (declared[r] >= 0) {
          double best = 1e300;
          for (uint32_t o : near) {
            const uint32_t oid = cand[rest[o]];
            glm::dvec2 st(0.5);
            const double d = projectOnFace(cells, oid / kFacesPerCell, oid % kFacesPerCell, x, st);
            if (st.x >= -e && st.x <= 1 + e && st.y >= -e && st.y <= 1 + e)
              best = std::min(best, d);
          }
          if (best <= looseTol) ++covered[r], gap[r] = std::max(gap[r], best);
          continue;
        }
        const auto it = parallelepipeds.find(keyOf(x, cellSize));
        if (it == parallelepipeds.end()) continue;
        for (uint32_t o : it->second) {
          const uint32_t oid = cand[rest[o]];
          if (o == r || oid / kFacesPerCell == cell) continue;
          if (glm::any(glm::lessThan(x, lo[o])) || glm::any(glm::greaterThan(x, hi[o]))) continue;
          glm::dvec2 st(0.5);
          const double d = projectOnFace(cells, oid / kFacesPerCell, oid % kFacesPerCell, x, st);
          if (d <= 10.0 * tol && st.x >= -e && st.x <= 1 + e && st.y >= -e && st.y <= 1 + e) {
            ++covered[r];
            break;
          }
        }
      }
    });
    std::map<int, int> pairs;    // patch -> faces on a non-conforming interface
    std::map<int, int> partial;  // patch -> faces partly in contact with another patch
    std::map<int, int> joined;   // patch -> faces joined on a declared interface
    double joinedGap = 0.0;
    for (size_t r = 0; r < rest.size(); ++r) {
      if (!covered[r]) continue;
      const uint32_t id = cand[rest[r]];
      const int patch = static_cast<int>(cells.patch[id / kFacesPerCell]);
      if (covered[r] == 25) {
        faces.kind[id] = FaceKind::Inner;
        faces.flags[id] |= kFaceNonConforming;
        if (declared[r] >= 0)
          ++joined[patch], joinedGap = std::max(joinedGap, gap[r]);
        else
          ++pairs[patch];
      } else {
        faces.flags[id] |= kFacePartialContact;
        ++partial[patch];
      }
    }
    auto listOf = [](const std::map<int, int>& m, size_t& total) {
      std::string list;
      total = 0;
      for (const auto& [patch, n] : m) {
        list += fmt::format("{}{} ({} faces)", list.empty() ? "" : ", ", patch, n);
        total += n;
      }
      return list;
    };
    if (!partial.empty()) {
      size_t total = 0;
      const std::string list = listOf(partial, total);
      (model.contactsByDesign ? notes : warnings)
          .push_back(fmt::format("{}: {} patch-boundary faces are partly in contact with faces of "
                                 "another patch (patches {}); they stay outer boundary",
                                 model.source, total, list));
    }
    if (!joined.empty()) {
      size_t total = 0;
      const std::string list = listOf(joined, total);
      warnings.push_back(fmt::format(
          "{}: {} faces on interfaces the file declares do not match the faces across them "
          "(their knot breaks differ; patches {}); they are joined as inner transitions "
          "without a twin; the two sides are up to {:.3g} apart ({:.2g} of the model size)",
          model.source, total, list, joinedGap, joinedGap / modelSize));
    }
    if (!pairs.empty()) {
      size_t total = 0;
      const std::string list = listOf(pairs, total);
      (model.contactsByDesign ? notes : warnings)
          .push_back(fmt::format(
              "{}: non-conforming interface: {} patch-boundary faces overlap faces of another "
              "patch "
              "without matching their control points (patches {}); they are treated as inner "
              "transitions without a twin",
              model.source, total, list));
    }
  }

  size_t outer = 0, inner = 0, deg = 0, nonc = 0;
  for (size_t id = 0; id < nf; ++id) {
    switch (faces.kind[id]) {
      case FaceKind::Outer:
        ++outer;
        break;
      case FaceKind::Degenerate:
        ++deg;
        break;
      case FaceKind::Inner:
        if (faces.twin[id] < 0)
          ++inner, ++nonc;
        else if (static_cast<size_t>(faces.twin[id]) > id)
          ++inner;
        break;
    }
  }
  faces.surfaces.clear();
  faces.surfaceOf.assign(nf, -1);
  for (size_t id = 0; id < nf; ++id) {
    if (!faces.primary(id)) continue;
    faces.surfaceOf[id] = static_cast<int32_t>(faces.surfaces.size());
    if (faces.twin[id] >= 0) faces.surfaceOf[faces.twin[id]] = faces.surfaceOf[id];
    faces.surfaces.push_back(static_cast<uint32_t>(id));
  }
  faces.kernelKind.resize(nf);
  for (size_t id = 0; id < nf; ++id)
    faces.kernelKind[id] =
        faces.kind[id] == FaceKind::Outer && (faces.flags[id] & kFacePartialContact)
            ? kKindPartialContact
            : static_cast<uint8_t>(faces.kind[id]);
  faces.outer = outer;
  faces.inner = inner;
  faces.degenerate = deg;
  faces.nonConforming = nonc;
}

}  // namespace igacast
