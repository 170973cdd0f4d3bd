#include "model/proxies.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "model/hull.h"

namespace igacast {

namespace {

// Any unit vector orthogonal to n.
glm::dvec3 orthogonal(const glm::dvec3& n) {
  const glm::dvec3 a = std::abs(n.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return glm::normalize(glm::cross(n, a));
}

// Frame from the net's chords: s-chords summed give the first axis, the normal comes
// from the t-chords; collapsed directions fall back to the longest available chord.
glm::dmat3 faceFrame(const FaceNet& net) {
  glm::dvec3 es(0.0), et(0.0);
  for (int j = 0; j <= net.nt; ++j) es += net.at(net.ns, j) - net.at(0, j);
  for (int i = 0; i <= net.ns; ++i) et += net.at(i, net.nt) - net.at(i, 0);
  const double ls = glm::length(es), lt = glm::length(et);
  glm::dvec3 a0;
  if (ls >= lt && ls > 0)
    a0 = es / ls;
  else if (lt > 0)
    a0 = et / lt;
  else
    a0 = glm::dvec3(1, 0, 0);
  glm::dvec3 other = ls >= lt ? et : es;
  glm::dvec3 n = glm::cross(a0, other);
  if (!(glm::length(n) > 1e-12 * (ls + lt))) {
    // Chords parallel or collapsed: take the point farthest from the a0 line.
    double best = 0.0;
    glm::dvec3 off(0.0);
    for (int q = 0; q < net.count(); ++q) {
      glm::dvec3 v = net.p[q] - net.p[0];
      v -= a0 * glm::dot(v, a0);
      if (glm::dot(v, v) > best) best = glm::dot(v, v), off = v;
    }
    n = best > 0 ? glm::cross(a0, off) : glm::cross(a0, orthogonal(a0));
  }
  n = glm::normalize(n);
  const glm::dvec3 a1 = glm::cross(n, a0);
  return glm::dmat3(a0, a1, n);
}

}  // namespace

void computeParallelepipeds(const CellSet& cells, const FaceSet& faces,
                            std::vector<Parallelepiped>& parallelepipeds) {
  parallelepipeds.resize(faces.surfaces.size());
  tbb::parallel_for(size_t(0), faces.surfaces.size(), [&](size_t s) {
    const uint32_t id = faces.surfaces[s];
    const FaceNet net = faceNet(cells, id / kFacesPerCell, id % kFacesPerCell);
    Parallelepiped& b = parallelepipeds[s];
    b.axis = faceFrame(net);
    glm::dvec3 lo(1e300), hi(-1e300);
    for (int q = 0; q < net.count(); ++q) {
      const glm::dvec3 c(glm::dot(net.p[q], b.axis[0]), glm::dot(net.p[q], b.axis[1]),
                         glm::dot(net.p[q], b.axis[2]));
      lo = glm::min(lo, c);
      hi = glm::max(hi, c);
    }
    // Pad by a few ulps of the coordinates so that containment survives rounding.
    const double pad = 1e-12 * (glm::length(hi - lo) + glm::length(net.p[0]));
    const glm::dvec3 mid = 0.5 * (lo + hi);
    b.center = b.axis * mid;
    b.half = 0.5 * (hi - lo) + glm::dvec3(pad);
  });
}

size_t computeHulls(const CellSet& cells, const FaceSet& faces, const std::vector<uint32_t>& wanted,
                    double flatTolerance, HullSet& hulls) {
  hulls.of.resize(faces.surfaces.size(), -1);
  std::vector<uint32_t> todo;
  for (uint32_t s : wanted)
    if (hulls.of[s] < 0) todo.push_back(s);
  std::sort(todo.begin(), todo.end());
  todo.erase(std::unique(todo.begin(), todo.end()), todo.end());
  struct One {
    std::vector<glm::dvec3> pos;
    std::vector<glm::dvec2> uv;
    std::vector<std::array<uint32_t, 3>> tri;
    bool flat = false;
  };
  std::vector<One> out(todo.size());
  tbb::parallel_for(size_t(0), todo.size(), [&](size_t k) {
    const uint32_t id = faces.surfaces[todo[k]];
    const FaceNet net = faceNet(cells, id / kFacesPerCell, id % kFacesPerCell);
    const HullResult h = convexHull(net.p, net.count(), flatTolerance);
    One& o = out[k];
    if (!h.valid) return;  // degenerate faces never get here; keep an empty hull
    o.flat = h.flat;
    o.tri = h.triangles;
    for (int v : h.vertices) {
      o.pos.push_back(net.p[v]);
      // Several control points may coincide (collapsed edges): average their (s, t).
      glm::dvec2 st(0.0);
      int n = 0;
      for (int j = 0; j <= net.nt; ++j)
        for (int i = 0; i <= net.ns; ++i)
          if (net.at(i, j) == net.p[v])
            st += glm::dvec2(double(i) / net.ns, double(j) / net.nt), ++n;
      o.uv.push_back(st / double(n));
    }
  });
  for (size_t k = 0; k < todo.size(); ++k) {
    hulls.of[todo[k]] = static_cast<int32_t>(hulls.surface.size());
    hulls.surface.push_back(todo[k]);
    hulls.position.insert(hulls.position.end(), out[k].pos.begin(), out[k].pos.end());
    hulls.uv.insert(hulls.uv.end(), out[k].uv.begin(), out[k].uv.end());
    hulls.triangles.insert(hulls.triangles.end(), out[k].tri.begin(), out[k].tri.end());
    hulls.vertexBegin.push_back(static_cast<uint32_t>(hulls.position.size()));
    hulls.triangleBegin.push_back(static_cast<uint32_t>(hulls.triangles.size()));
    hulls.flat.push_back(out[k].flat ? 1 : 0);
  }
  return todo.size();
}

}  // namespace igacast
