// GLSL twin of src/kernel/linalg.h: the 3x3 solve of the Newton steps, with the damped
// least-squares fall-back for near-singular Jacobians. determinant, length, inverse,
// transpose and the matrix products are glm's, written out in glm's order (glm.glsl).
// solve2 is the 2x2 solve of the face Newton (face_hits.glsl). SCALAR: scalar.glsl.
#ifndef IGACAST_LINALG_GLSL
#define IGACAST_LINALG_GLSL

#include "glm.glsl"
#include "scalar.glsl"

// a * b as IEEE rounds it, whatever the expression around it: `precise`
// (NoContraction) makes the product exact in Mesa's NIR, whose algebraic rules
// otherwise rewrite c * (a * b), with a * b used once (a footprint), as (a * c) * b
// (nir_opt_algebraic "Propagate constants up multiplication chains"; docs/gpu.md).
// The twins call it for a constant times a footprint (face_hits.glsl, iso.glsl). The
// `precise` sits in this small function: on a local of findFaceHits, glslang's
// precise propagation ran out of memory (over 3 GB).
SCALAR exactMul(SCALAR a, SCALAR b) {
  precise SCALAR r = a * b;
  return r;
}

// a + w (b - a) as written: Mesa's NIR turns an unmarked a + w * (b - a) into flrp and
// lowers that, when several share w, to a (1 - w) + b w, which rounds differently
// (Gpu.IsoSearch*: the bisection's final guess a.u + w (b.u - a.u)). `precise` on the
// whole expression keeps it as the C++ computes it.
SCALAR exactLerp(SCALAR a, SCALAR b, SCALAR w) {
  precise SCALAR r = a + w * (b - a);
  return r;
}
SCALAR3 exactLerp(SCALAR3 a, SCALAR3 b, SCALAR w) {
  precise SCALAR3 r = a + w * (b - a);
  return r;
}

// a - b as IEEE rounds it: Mesa's NIR rewrites an unmarked (a + x) - a as x
// (nir_opt_algebraic: ~fadd(fadd(a, b), fneg(a)) -> b), so the polish's step
// tn - m.t, with tn = m.t - f / f', came out as the unrounded -f / f' and the next
// guess m.u + m.du (tn - m.t) a few ulp off (Gpu.IsoSearch*; docs/gpu.md).
SCALAR exactSub(SCALAR a, SCALAR b) {
  precise SCALAR r = a - b;
  return r;
}

// Solves J x = b. Near-singular J (|det| below 1e-12 of the column norms' product)
// takes the damped least-squares step (J^T J + lambda I) x = J^T b instead.
// Returns false if even that is degenerate; x is then left as it was (inout, as the
// C++'s reference).
bool solve3(SCALARMAT3 J, SCALAR3 b, inout SCALAR3 x) {
  const SCALAR det = glmDeterminant(J);
  const SCALAR scale = glmLength(J[0]) * glmLength(J[1]) * glmLength(J[2]);
  if (abs(det) > SCALAR(1e-12LF) * scale && scale > SCALAR(0)) {
    x = glmMul(glmInverse(J), b);
    return true;
  }
  const SCALARMAT3 JtJ = glmMul(glmTranspose(J), J);
  const SCALAR lambda = SCALAR(1e-6LF) * (JtJ[0][0] + JtJ[1][1] + JtJ[2][2]);
  if (!(lambda > SCALAR(0))) return false;
  // JtJ + Mat3(lambda): glm adds the whole diagonal matrix, so the off-diagonal
  // entries are x + 0, which IEEE rounds to +0 for x = -0 (a zero column of J gives
  // -0 entries in J^T J). lavapipe's code generator drops an addition of a constant 0
  // whether or not it is `precise` (x + 0 -> x), so the twin writes x + 0 out as
  // glmPlusZero (glm.glsl); without it solve3's x came out -0 where the C++'s is +0
  // (Gpu.Solve3*).
  SCALARMAT3 A;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) A[c][r] = c == r ? JtJ[c][r] + lambda : glmPlusZero(JtJ[c][r]);
  if (!(abs(glmDeterminant(A)) > SCALAR(0))) return false;
  x = glmMul(glmInverse(A), glmMul(glmTranspose(J), b));
  return true;
}

// Solves the 2x2 system [a b; c d] x = (e, f), same fall-back (damped normal
// equations). x is inout: left as it was when it returns false, as the C++'s reference.
bool solve2(SCALAR a, SCALAR b, SCALAR c, SCALAR d, SCALAR e, SCALAR f, inout SCALAR2 x) {
  const SCALAR det = a * d - b * c;
  const SCALAR scale = sqrt((a * a + c * c) * (b * b + d * d));
  if (abs(det) > SCALAR(1e-12LF) * scale && scale > SCALAR(0)) {
    x = SCALAR2((d * e - b * f) / det, (a * f - c * e) / det);
    return true;
  }
  // Damped normal equations.
  const SCALAR m00 = a * a + c * c, m01 = a * b + c * d, m11 = b * b + d * d;
  const SCALAR lambda = SCALAR(1e-6LF) * (m00 + m11);
  if (!(lambda > SCALAR(0))) return false;
  const SCALAR r0 = a * e + c * f, r1 = b * e + d * f;
  const SCALAR p00 = m00 + lambda, p11 = m11 + lambda;
  const SCALAR dd = p00 * p11 - m01 * m01;
  if (!(abs(dd) > SCALAR(0))) return false;
  x = SCALAR2((p11 * r0 - m01 * r1) / dd, (p00 * r1 - m01 * r0) / dd);
  return true;
}

#endif  // IGACAST_LINALG_GLSL
