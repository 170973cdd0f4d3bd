// GLSL twin of src/kernel/ray.h: a ray as the kernel sees it, origin, unit direction
// and the unit normals of two orthogonal planes containing it (paper eq. 2). SCALAR:
// scalar.glsl; cross and normalize are glm's (glm.glsl). Constants that are not exact
// in float are written as double literals converted to SCALAR, as the C++'s T(0.6)
// converts the double 0.6.
#ifndef IGACAST_RAY_GLSL
#define IGACAST_RAY_GLSL

#include "glm.glsl"
#include "scalar.glsl"

struct Ray {
  SCALAR3 o;       // origin (the eye)
  SCALAR3 d;       // unit direction
  SCALAR3 n1, n2;  // unit normals of two orthogonal planes containing the ray
  SCALAR pixelPerT;  // pixel footprint per unit of depth: footprint(t) = pixelPerT t
  SCALAR tNear;      // nothing before this depth is visible
};

// std::numeric_limits<SCALAR>::epsilon()
#if SCALAR_IS_DOUBLE
const double kScalarEpsilon = 2.220446049250313080847263336181640625e-16LF;  // 2^-52
#else
const float kScalarEpsilon = 1.1920928955078125e-7;  // 2^-23
#endif

Ray makeRay(SCALAR3 o, SCALAR3 d, SCALAR pixelPerT, SCALAR tNear) {
  Ray r;
  r.o = o;
  r.d = d;
  // n1 orthogonal to d from the axis least aligned with d, n2 = d x n1.
  const SCALAR3 a = abs(d.x) < SCALAR(0.6LF)   ? SCALAR3(1, 0, 0)
                    : abs(d.y) < SCALAR(0.6LF) ? SCALAR3(0, 1, 0)
                                               : SCALAR3(0, 0, 1);
  r.n1 = glmNormalize(glmCross(d, a));
  r.n2 = glmCross(d, r.n1);
  r.pixelPerT = pixelPerT;
  r.tNear = tNear;
  return r;
}

// pixelPerT * std::max(t, tNear) (std::max(a, b) is a < b ? b : a).
SCALAR footprint(Ray r, SCALAR t) {
  return r.pixelPerT * (t < r.tNear ? r.tNear : t);
}

// Newton tolerance at depth t: epsPx footprints, but never below what the scalar can
// resolve at that distance from the origin. (The C++'s local `floor` is `lowest` here:
// floor is a GLSL built-in.)
SCALAR newtonTolerance(Ray r, SCALAR t, SCALAR epsPx) {
  const SCALAR lowest =
      SCALAR(16) * kScalarEpsilon * (abs(r.o.x) + abs(r.o.y) + abs(r.o.z) + abs(t));
  const SCALAR e = epsPx * footprint(r, t);
  return e < lowest ? lowest : e;
}

SCALAR3 rayPoint(Ray r, SCALAR t) {
  return r.o + r.d * t;
}

#endif  // IGACAST_RAY_GLSL
