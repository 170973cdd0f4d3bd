#include "accel/common/parallelepipeds.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "accel/common/surfaces.h"

namespace igacast {

namespace {

glm::dvec2 boxPlaneCoords(const Parallelepiped& b, const glm::dvec3& p) {
  const glm::dvec3 q = p - b.center;
  return {glm::dot(q, b.axis[0]), glm::dot(q, b.axis[1])};
}

float floatBelow(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, -HUGE_VALF);
  return f;
}

float floatAbove(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) < x) f = std::nextafter(f, HUGE_VALF);
  return f;
}

// The face parameters of the ray's first and last crossing of the surface's hull,
// interpolated from its vertices'; false if it has no hull or the ray passes it.
bool hullCrossings(const HullSet& hulls, uint32_t surface, const glm::dvec3& o, const glm::dvec3& d,
                   glm::dvec2& first, glm::dvec2& last) {
  if (surface >= hulls.of.size() || hulls.of[surface] < 0) return false;
  const int32_t k = hulls.of[surface];
  const uint32_t v0 = hulls.vertexBegin[k];
  double t0 = HUGE_VAL, t1 = -HUGE_VAL;
  for (uint32_t tri = hulls.triangleBegin[k]; tri < hulls.triangleBegin[k + 1]; ++tri) {
    const auto& ix = hulls.triangles[tri];
    const glm::dvec3 &a = hulls.position[v0 + ix[0]], &b = hulls.position[v0 + ix[1]],
                     &c = hulls.position[v0 + ix[2]];
    const glm::dvec3 e1 = b - a, e2 = c - a, pv = glm::cross(d, e2);
    const double det = glm::dot(e1, pv);
    if (!(std::abs(det) > 0.0)) continue;
    const glm::dvec3 q = o - a;
    const double u = glm::dot(q, pv) / det;
    if (u < 0.0 || u > 1.0) continue;
    const glm::dvec3 r = glm::cross(q, e1);
    const double v = glm::dot(d, r) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double t = glm::dot(e2, r) / det;
    const glm::dvec2 st =
        (1.0 - u - v) * hulls.uv[v0 + ix[0]] + u * hulls.uv[v0 + ix[1]] + v * hulls.uv[v0 + ix[2]];
    if (t < t0) t0 = t, first = st;
    if (t > t1) t1 = t, last = st;
  }
  return t1 >= t0;
}

}  // namespace

void buildParallelepipedProxies(Model& model, const FrameSetup& setup,
                                ParallelepipedProxies& proxies) {
  proxies.model = &model;
  proxies.parallelepipeds = &model.parallelepipeds;
  proxies.hulls = nullptr;
  if (setup.options.hullGuesses) {
    ensureHulls(model, renderedSurfaces(model, setup));
    proxies.hulls = &model.hulls;
  }
  proxies.st.assign(model.parallelepipeds.size(), StMap{});
  tbb::parallel_for(size_t(0), model.parallelepipeds.size(), [&](size_t s) {
    const uint32_t id = model.faces.surfaces[s];
    const FaceNet net = faceNet(model.cells, id / kFacesPerCell, id % kFacesPerCell);
    const Parallelepiped& b = model.parallelepipeds[s];
    // Least squares over the control points, whose parameters are (i / ns, j / nt).
    const int n = net.count();
    glm::dvec2 cm(0.0), sm(0.0);
    for (int j = 0; j <= net.nt; ++j)
      for (int i = 0; i <= net.ns; ++i) {
        cm += boxPlaneCoords(b, net.at(i, j));
        sm += glm::dvec2(double(i) / net.ns, double(j) / net.nt);
      }
    cm /= double(n);
    sm /= double(n);
    glm::dmat2 C(0.0), X(0.0);  // column-major: C[col][row]
    for (int j = 0; j <= net.nt; ++j)
      for (int i = 0; i <= net.ns; ++i) {
        const glm::dvec2 c = boxPlaneCoords(b, net.at(i, j)) - cm;
        const glm::dvec2 st = glm::dvec2(double(i) / net.ns, double(j) / net.nt) - sm;
        C += glm::outerProduct(c, c);
        X += glm::outerProduct(st, c);
      }
    // A collapsed direction leaves C singular: a small ridge keeps the fit finite.
    const double ridge = 1e-9 * (C[0][0] + C[1][1]) + 1e-300;
    C[0][0] += ridge;
    C[1][1] += ridge;
    StMap& m = proxies.st[s];
    m.m = (C[0][0] + C[1][1] > 1e-290) ? X * glm::inverse(C) : glm::dmat2(0.0);
    m.b = sm - m.m * cm;
  });
}

Interval parallelepipedInterval(const ParallelepipedProxies& p, uint32_t surface,
                                const glm::dvec3& o, const glm::dvec3& d,
                                const ParallelepipedHit& h) {
  const Parallelepiped& b = p.parallelepiped(surface);
  const StMap& m = p.st[surface];
  glm::dvec2 sIn, sOut;
  if (!(p.hulls && hullCrossings(*p.hulls, surface, o, d, sIn, sOut))) {
    sIn = glm::clamp(m.m * boxPlaneCoords(b, o + h.t0 * d) + m.b, 0.0, 1.0);
    sOut = glm::clamp(m.m * boxPlaneCoords(b, o + h.t1 * d) + m.b, 0.0, 1.0);
  }
  Interval iv;
  iv.surface = surface;
  iv.tIn = floatBelow(h.t0);
  iv.tOut = floatAbove(h.t1);
  iv.stIn[0] = static_cast<float>(sIn.x);
  iv.stIn[1] = static_cast<float>(sIn.y);
  iv.stOut[0] = static_cast<float>(sOut.x);
  iv.stOut[1] = static_cast<float>(sOut.y);
  return iv;
}

bool parallelepipedOverlapsBox(const Parallelepiped& b, const glm::dvec3& lo, const glm::dvec3& hi,
                               double eps) {
  const glm::dvec3 ha = 0.5 * (hi - lo) + glm::dvec3(eps), hb = b.half + glm::dvec3(eps);
  const glm::dvec3 T = b.center - 0.5 * (lo + hi);
  auto separated = [&](const glm::dvec3& L) {
    double ra = 0, rb = 0;
    for (int k = 0; k < 3; ++k) {
      ra += ha[k] * std::abs(L[k]);
      rb += hb[k] * std::abs(glm::dot(L, b.axis[k]));
    }
    return std::abs(glm::dot(T, L)) > ra + rb;
  };
  for (int k = 0; k < 3; ++k) {
    glm::dvec3 e(0.0);
    e[k] = 1.0;
    if (separated(e) || separated(b.axis[k])) return false;
  }
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      glm::dvec3 e(0.0);
      e[i] = 1.0;
      const glm::dvec3 L = glm::cross(e, b.axis[k]);
      if (glm::dot(L, L) > 1e-20 && separated(L)) return false;  // parallel axes: covered above
    }
  return true;
}

void parallelepipedBounds(const Parallelepiped& b, glm::dvec3& lo, glm::dvec3& hi) {
  glm::dvec3 r(0.0);
  for (int k = 0; k < 3; ++k) r += glm::abs(b.axis[k]) * b.half[k];
  lo = b.center - r;
  hi = b.center + r;
}

void parallelepipedBounds(const std::vector<Parallelepiped>& parallelepipeds, double eps,
                          glm::dvec3& lo, glm::dvec3& hi) {
  lo = glm::dvec3(HUGE_VAL);
  hi = glm::dvec3(-HUGE_VAL);
  for (const Parallelepiped& b : parallelepipeds) {
    glm::dvec3 a, z;
    parallelepipedBounds(b, a, z);
    lo = glm::min(lo, a);
    hi = glm::max(hi, z);
  }
  if (parallelepipeds.empty()) lo = hi = glm::dvec3(0.0);
  lo -= glm::dvec3(eps);
  hi += glm::dvec3(eps);
}

}  // namespace igacast
