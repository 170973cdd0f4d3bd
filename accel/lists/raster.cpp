#include "accel/lists/raster.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

namespace igacast {

ScreenVertex toScreen(const CameraFrame<double>& cam, const glm::dvec3& world, const glm::dvec2& uv) {
  ScreenVertex v;
  v.world = world;
  v.uv = uv;
  const glm::dvec3 d = world - cam.eye;
  v.z = glm::dot(d, cam.f);
  const double xc = glm::dot(d, cam.r), yc = glm::dot(d, cam.u);
  // Inverse of DESIGN.md's ray: sx = xc / z = (2 (col + 0.5) / W - 1) tan(fov/2) W/H.
  v.x = (xc / (v.z * cam.tanHalf * cam.aspect) + 1.0) * 0.5 * cam.width;
  v.y = (1.0 - yc / (v.z * cam.tanHalf)) * 0.5 * cam.height;
  return v;
}

namespace {

// Sutherland-Hodgman against z >= zNear in world space (exact interpolation).
int clipNear(const CameraFrame<double>& cam, double zNear, const ScreenVertex in[3], ScreenVertex out[4]) {
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const ScreenVertex& a = in[i];
    const ScreenVertex& b = in[(i + 1) % 3];
    const bool ain = a.z >= zNear, bin = b.z >= zNear;
    if (ain) out[n++] = a;
    if (ain != bin) {
      const double w = (zNear - a.z) / (b.z - a.z);
      out[n++] = toScreen(cam, a.world + w * (b.world - a.world), a.uv + w * (b.uv - a.uv));
    }
  }
  return n;
}

// The triangles of a hull after near clipping, with canonical vertex ids for the
// watertight edge test (clipped vertices get ids of their own).
template <class F>
void forEachTriangle(const Model& m, const HullProjection& proj, const ScreenHull& h, F&& f) {
  const ScreenVertex* v = proj.vertices(h);
  const uint32_t t0 = m.hulls.triangleBegin[h.hull], t1 = m.hulls.triangleBegin[h.hull + 1];
  for (uint32_t t = t0; t < t1; ++t) {
    const auto& tri = m.hulls.triangles[t];
    ScreenVertex in[3] = {v[tri[0]], v[tri[1]], v[tri[2]]};
    const bool back = glm::dot(glm::cross(in[1].world - in[0].world, in[2].world - in[0].world),
                               in[0].world - proj.camera().eye) > 0.0;
    if (!h.clipped ||
        (in[0].z >= proj.zNear() && in[1].z >= proj.zNear() && in[2].z >= proj.zNear())) {
      const uint32_t ids[3] = {tri[0], tri[1], tri[2]};
      f(in, ids, back);
      continue;
    }
    ScreenVertex poly[4];
    const int n = clipNear(proj.camera(), proj.zNear(), in, poly);
    for (int k = 1; k + 1 < n; ++k) {
      const ScreenVertex sub[3] = {poly[0], poly[k], poly[k + 1]};
      const uint32_t ids[3] = {1000000u, 1000001u + k, 1000002u + k};
      f(sub, ids, back);
    }
  }
}

double cross2(double ax, double ay, double bx, double by) {
  return ax * by - ay * bx;
}

// Edge function of edge (a, b) at p, always computed from the vertex with the lower id
// so that two triangles sharing the edge get exactly opposite values.
double edge(const ScreenVertex& a, uint32_t ia, const ScreenVertex& b, uint32_t ib, double px,
            double py) {
  if (ia < ib) return cross2(b.x - a.x, b.y - a.y, px - a.x, py - a.y);
  return -cross2(a.x - b.x, a.y - b.y, px - b.x, py - b.y);
}

// Ties on an edge go to exactly one of its two triangles.
bool topLeft(const ScreenVertex& a, const ScreenVertex& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  return dy > 0.0 || (dy == 0.0 && dx < 0.0);
}

}  // namespace

void HullProjection::project(const Model& m, const CameraFrame<double>& cam,
                             const std::vector<uint32_t>& surfaces, double zNear) {
  cam_ = cam;
  zNear_ = zNear;
  hulls_.clear();
  vertexBegin_.clear();
  size_t nv = 0;
  for (uint32_t s : surfaces) {
    const int32_t h = m.hulls.of[s];
    if (h < 0) continue;
    const uint32_t v0 = m.hulls.vertexBegin[h], v1 = m.hulls.vertexBegin[h + 1];
    if (v1 - v0 < 3) continue;
    hulls_.push_back({s, h, m.hulls.flat[h] != 0, false, 0, 0, 0, 0});
    vertexBegin_.push_back(nv);
    nv += v1 - v0;
  }
  verts_.resize(nv);
  tbb::parallel_for(size_t(0), hulls_.size(), [&](size_t i) {
    ScreenHull& sh = hulls_[i];
    const uint32_t v0 = m.hulls.vertexBegin[sh.hull], v1 = m.hulls.vertexBegin[sh.hull + 1];
    ScreenVertex* out = &verts_[vertexBegin_[i]];
    for (uint32_t v = v0; v < v1; ++v) {
      out[v - v0] = toScreen(cam, m.hulls.position[v], m.hulls.uv[v]);
      if (out[v - v0].z < zNear) sh.clipped = true;
    }
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    forEachTriangle(m, *this, sh, [&](const ScreenVertex* t, const uint32_t*, bool) {
      for (int k = 0; k < 3; ++k) {
        x0 = std::min(x0, t[k].x), x1 = std::max(x1, t[k].x);
        y0 = std::min(y0, t[k].y), y1 = std::max(y1, t[k].y);
      }
    });
    sh.x0 = x0, sh.y0 = y0, sh.x1 = x1, sh.y1 = y1;
  });
}

bool rasterizeHull(const Model& m, const HullProjection& proj, const ScreenHull& h, int row0,
                   int row1, int col0, int col1, FragmentLists& lists, uint64_t& fragments) {
  const CameraFrame<double>& cam = proj.camera();
  bool ok = true;
  forEachTriangle(m, proj, h, [&](const ScreenVertex* v, const uint32_t* id, bool back) {
    if (!ok) return;
    double area = cross2(v[1].x - v[0].x, v[1].y - v[0].y, v[2].x - v[0].x, v[2].y - v[0].y);
    if (!(std::abs(area) > 0.0) || !std::isfinite(area)) return;
    const double sign = area > 0.0 ? 1.0 : -1.0;
    const double xmin = std::min({v[0].x, v[1].x, v[2].x}),
                 xmax = std::max({v[0].x, v[1].x, v[2].x});
    const double ymin = std::min({v[0].y, v[1].y, v[2].y}),
                 ymax = std::max({v[0].y, v[1].y, v[2].y});
    const int c0 = std::max(col0, static_cast<int>(std::ceil(xmin - 0.5)));
    const int c1 = std::min(col1 - 1, static_cast<int>(std::floor(xmax - 0.5)));
    const int r0 = std::max(row0, static_cast<int>(std::ceil(ymin - 0.5)));
    const int r1 = std::min(row1 - 1, static_cast<int>(std::floor(ymax - 0.5)));
    // Edge k is opposite vertex k; its top-left flag in the triangle's own winding.
    const int ea[3] = {1, 2, 0}, eb[3] = {2, 0, 1};
    bool tl[3];
    for (int k = 0; k < 3; ++k)
      tl[k] = sign > 0 ? topLeft(v[ea[k]], v[eb[k]]) : topLeft(v[eb[k]], v[ea[k]]);
    uint32_t flags = h.surface;
    if (h.flat)
      flags |= Fragment::kFlat;
    else if (back)
      flags |= Fragment::kBack;
    for (int r = r0; r <= r1 && ok; ++r) {
      const double py = r + 0.5;
      for (int c = c0; c <= c1; ++c) {
        const double px = c + 0.5;
        double e[3];
        bool inside = true;
        for (int k = 0; k < 3 && inside; ++k) {
          e[k] = sign * edge(v[ea[k]], id[ea[k]], v[eb[k]], id[eb[k]], px, py);
          inside = e[k] > 0.0 || (e[k] == 0.0 && tl[k]);
        }
        if (!inside) continue;
        // Perspective-correct barycentrics: screen weights divided by camera depth.
        const double l0 = e[0] / v[0].z, l1 = e[1] / v[1].z, l2 = e[2] / v[2].z;
        const double sum = l0 + l1 + l2;
        if (!(sum > 0.0)) continue;
        const glm::dvec3 P = (l0 * v[0].world + l1 * v[1].world + l2 * v[2].world) / sum;
        const glm::dvec2 uv = (l0 * v[0].uv + l1 * v[1].uv + l2 * v[2].uv) / sum;
        const double t = glm::dot(P - cam.eye, rayDirection(cam, r, c));
        // Conservative float depth: entries rounded down, exits up.
        float tf = static_cast<float>(t);
        if (!back && static_cast<double>(tf) > t) tf = std::nextafter(tf, -INFINITY);
        if (back && static_cast<double>(tf) < t) tf = std::nextafter(tf, INFINITY);
        if (!lists.append(r, c, {tf, flags, static_cast<float>(uv.x), static_cast<float>(uv.y)})) {
          ok = false;
          break;
        }
        ++fragments;
      }
    }
  });
  return ok;
}

void forEachRasterTriangle(const Model& m, const HullProjection& proj, const ScreenHull& h, int row0,
                           int row1, int col0, int col1,
                           const std::function<void(const RasterTriangle&)>& f) {
  // rasterizeHull's set-up of each triangle, step for step.
  forEachTriangle(m, proj, h, [&](const ScreenVertex* v, const uint32_t* id, bool back) {
    double area = cross2(v[1].x - v[0].x, v[1].y - v[0].y, v[2].x - v[0].x, v[2].y - v[0].y);
    if (!(std::abs(area) > 0.0) || !std::isfinite(area)) return;
    RasterTriangle t;
    t.sign = area > 0.0 ? 1.0 : -1.0;
    const double xmin = std::min({v[0].x, v[1].x, v[2].x}),
                 xmax = std::max({v[0].x, v[1].x, v[2].x});
    const double ymin = std::min({v[0].y, v[1].y, v[2].y}),
                 ymax = std::max({v[0].y, v[1].y, v[2].y});
    t.c0 = std::max(col0, static_cast<int>(std::ceil(xmin - 0.5)));
    t.c1 = std::min(col1 - 1, static_cast<int>(std::floor(xmax - 0.5)));
    t.r0 = std::max(row0, static_cast<int>(std::ceil(ymin - 0.5)));
    t.r1 = std::min(row1 - 1, static_cast<int>(std::floor(ymax - 0.5)));
    const int ea[3] = {1, 2, 0}, eb[3] = {2, 0, 1};
    for (int k = 0; k < 3; ++k)
      t.topLeft[k] = t.sign > 0 ? topLeft(v[ea[k]], v[eb[k]]) : topLeft(v[eb[k]], v[ea[k]]);
    for (int k = 0; k < 3; ++k) t.v[k] = v[k], t.id[k] = id[k];
    t.back = back;
    f(t);
  });
}

}  // namespace igacast
