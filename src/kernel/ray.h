// A ray as the kernel sees it: origin, unit direction, and the two planes that
// contain it (paper eq. 2: a point on the ray is the intersection of three
// orthogonal planes; the two containing the ray are what face intersection solves).
#pragma once

#include <cmath>
#include <limits>

#include "kernel/types.h"

namespace igacast {

template <class T>
struct Ray {
  Vec3<T> o;       // origin (the eye)
  Vec3<T> d;       // unit direction
  Vec3<T> n1, n2;  // unit normals of two orthogonal planes containing the ray
  T pixelPerT;     // pixel footprint per unit of depth: footprint(t) = pixelPerT t
  T tNear;         // nothing before this depth is visible
};

template <class T>
inline Ray<T> makeRay(const Vec3<T>& o, const Vec3<T>& d, T pixelPerT, T tNear) {
  Ray<T> r;
  r.o = o;
  r.d = d;
  // n1 orthogonal to d from the axis least aligned with d, n2 = d x n1.
  const Vec3<T> a = std::abs(d.x) < T(0.6)   ? Vec3<T>(1, 0, 0)
                    : std::abs(d.y) < T(0.6) ? Vec3<T>(0, 1, 0)
                                             : Vec3<T>(0, 0, 1);
  r.n1 = glm::normalize(glm::cross(d, a));
  r.n2 = glm::cross(d, r.n1);
  r.pixelPerT = pixelPerT;
  r.tNear = tNear;
  return r;
}

template <class T>
inline T footprint(const Ray<T>& r, T t) {
  return r.pixelPerT * std::max(t, r.tNear);
}

// Newton tolerance at depth t: epsPx footprints, but never below what the scalar can
// resolve at that distance from the origin (float: a few 1e-7 of the coordinates).
template <class T>
inline T newtonTolerance(const Ray<T>& r, T t, T epsPx) {
  const T floor = T(16) * std::numeric_limits<T>::epsilon() *
                  (std::abs(r.o.x) + std::abs(r.o.y) + std::abs(r.o.z) + std::abs(t));
  return std::max(epsPx * footprint(r, t), floor);
}

template <class T>
inline Vec3<T> rayPoint(const Ray<T>& r, T t) {
  return r.o + r.d * t;
}

}  // namespace igacast
