#include "accel/embree/embree_trace.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace igacast {

namespace {

// Embree hands the filter its context: ours extends it with the ray's data.
struct CollectContext {
  RTCIntersectContext base;
  const EmbreeScene* scene;
  const Model* model;
  glm::dvec3 o, d;
  std::vector<Fragment>* out;
};

}  // namespace

void embreeCollectFilter(const RTCFilterFunctionNArguments* args) {
  const auto* c = reinterpret_cast<const CollectContext*>(args->context);
  const auto& tris = c->scene->triangles();
  const HullSet& hulls = c->model->hulls;
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    args->valid[i] = 0;  // reject: the traversal continues to the next crossing
    const EmbreeTriangle& tri = tris[RTCHitN_primID(args->hit, args->N, i)];
    // The crossing again in double (Embree's is in float): the ray meets the
    // triangle's plane at t; barycentrics of that point, clamped to the triangle.
    const glm::dvec3 &a = hulls.position[tri.v[0]], &b = hulls.position[tri.v[1]],
                     &q = hulls.position[tri.v[2]];
    const glm::dvec3 e1 = b - a, e2 = q - a, n = glm::cross(e1, e2);
    const double denom = glm::dot(n, c->d);
    double u = RTCHitN_u(args->hit, args->N, i), v = RTCHitN_v(args->hit, args->N, i);
    double t = RTCRayN_tfar(args->ray, args->N, i);
    if (std::abs(denom) > 1e-12 * glm::length(n)) {
      t = glm::dot(n, a - c->o) / denom;
      const glm::dvec3 p = c->o + t * c->d - a;
      const double d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
      const double p1 = glm::dot(p, e1), p2 = glm::dot(p, e2), det = d11 * d22 - d12 * d12;
      if (det > 0) {
        u = std::clamp((d22 * p1 - d12 * p2) / det, 0.0, 1.0);
        v = std::clamp((d11 * p2 - d12 * p1) / det, 0.0, 1.0 - u);
      }
    }
    const double w = 1.0 - u - v;
    const glm::dvec2 st = w * hulls.uv[tri.v[0]] + u * hulls.uv[tri.v[1]] + v * hulls.uv[tri.v[2]];
    c->out->push_back(crossingFragment(t, denom > 0.0, tri.flat, tri.surface, st.x, st.y));
  }
}

void traceHullCrossings(const EmbreeScene& scene, const Model& m, const glm::dvec3& o,
                        const glm::dvec3& d, double tNear, std::vector<Fragment>& out) {
  CollectContext c;
  rtcInitIntersectContext(&c.base);
  c.scene = &scene;
  c.model = &m;
  c.o = o;
  c.d = d;
  c.out = &out;
  RTCRayHit rh;
  rh.ray.org_x = static_cast<float>(o.x);
  rh.ray.org_y = static_cast<float>(o.y);
  rh.ray.org_z = static_cast<float>(o.z);
  rh.ray.dir_x = static_cast<float>(d.x);
  rh.ray.dir_y = static_cast<float>(d.y);
  rh.ray.dir_z = static_cast<float>(d.z);
  rh.ray.tnear = static_cast<float>(tNear);
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene.scene(), &c.base, &rh);
}

}  // namespace igacast
