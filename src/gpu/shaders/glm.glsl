// glm's geometric and matrix functions as the kernel's C++ calls them, written out in
// glm's own order (glm/detail/func_geometric.inl, func_exponential.inl,
// func_matrix.inl, type_mat3x3.inl), so that the twins round like the C++ whatever a
// driver's built-in dot, cross, length, normalize, inverse or matrix product does.
// (lavapipe's built-ins are not relied on; docs/gpu.md.) Defined for float and double
// (vec3/mat3 and dvec3/dmat3 overloads) in every module: the camera (camera.glsl)
// computes in double in the float module too.
//
// glm's order: dot = (a.x b.x + a.y b.y) + a.z b.z; length = sqrt(dot(v, v));
// normalize = v * inversesqrt(dot(v, v)) with inversesqrt(x) = 1 / sqrt(x);
// cross, determinant, inverse, transpose and the products as in the glm sources.
#ifndef IGACAST_GLM_GLSL
#define IGACAST_GLM_GLSL

#define IGACAST_GLM_FUNCTIONS(T, V, M)                                                  \
  /* x + 0 as IEEE rounds it: x, but +0 for -0 (docs/gpu.md: lavapipe folds x + 0 to */  \
  /* x when the 0 is a constant, so a twin of an addition of a known 0 calls this) */  \
  T glmPlusZero(T x) { return x == T(0) ? T(0) : x; }                                   \
  T glmDot(V a, V b) {                                                                  \
    const V tmp = a * b;                                                                \
    return tmp.x + tmp.y + tmp.z;                                                       \
  }                                                                                     \
  V glmCross(V x, V y) {                                                                \
    return V(x.y * y.z - y.y * x.z, x.z * y.x - y.z * x.x, x.x * y.y - y.x * x.y);      \
  }                                                                                     \
  T glmLength(V v) { return sqrt(glmDot(v, v)); }                                       \
  T glmInversesqrt(T x) { return T(1) / sqrt(x); }                                      \
  V glmNormalize(V v) { return v * glmInversesqrt(glmDot(v, v)); }                      \
  T glmDeterminant(M m) {                                                               \
    return +m[0][0] * (m[1][1] * m[2][2] - m[2][1] * m[1][2]) -                         \
           m[1][0] * (m[0][1] * m[2][2] - m[2][1] * m[0][2]) +                          \
           m[2][0] * (m[0][1] * m[1][2] - m[1][1] * m[0][2]);                           \
  }                                                                                     \
  M glmInverse(M m) {                                                                   \
    const T OneOverDeterminant = T(1) / (+m[0][0] * (m[1][1] * m[2][2] - m[2][1] * m[1][2]) - \
                                         m[1][0] * (m[0][1] * m[2][2] - m[2][1] * m[0][2]) + \
                                         m[2][0] * (m[0][1] * m[1][2] - m[1][1] * m[0][2])); \
    M Inverse;                                                                          \
    Inverse[0][0] = +(m[1][1] * m[2][2] - m[2][1] * m[1][2]) * OneOverDeterminant;      \
    Inverse[1][0] = -(m[1][0] * m[2][2] - m[2][0] * m[1][2]) * OneOverDeterminant;      \
    Inverse[2][0] = +(m[1][0] * m[2][1] - m[2][0] * m[1][1]) * OneOverDeterminant;      \
    Inverse[0][1] = -(m[0][1] * m[2][2] - m[2][1] * m[0][2]) * OneOverDeterminant;      \
    Inverse[1][1] = +(m[0][0] * m[2][2] - m[2][0] * m[0][2]) * OneOverDeterminant;      \
    Inverse[2][1] = -(m[0][0] * m[2][1] - m[2][0] * m[0][1]) * OneOverDeterminant;      \
    Inverse[0][2] = +(m[0][1] * m[1][2] - m[1][1] * m[0][2]) * OneOverDeterminant;      \
    Inverse[1][2] = -(m[0][0] * m[1][2] - m[1][0] * m[0][2]) * OneOverDeterminant;      \
    Inverse[2][2] = +(m[0][0] * m[1][1] - m[1][0] * m[0][1]) * OneOverDeterminant;      \
    return Inverse;                                                                     \
  }                                                                                     \
  M glmTranspose(M m) {                                                                 \
    M Result;                                                                           \
    for (int c = 0; c < 3; ++c)                                                         \
      for (int r = 0; r < 3; ++r) Result[c][r] = m[r][c];                               \
    return Result;                                                                      \
  }                                                                                     \
  /* m * v: row r is (m[0][r] v.x + m[1][r] v.y) + m[2][r] v.z */                      \
  V glmMul(M m, V v) {                                                                  \
    return V(m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z,                             \
             m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z,                             \
             m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z);                            \
  }                                                                                     \
  /* m1 * m2: Result[c][r] = (m1[0][r] m2[c][0] + m1[1][r] m2[c][1]) + m1[2][r] m2[c][2] */ \
  M glmMul(M m1, M m2) {                                                                \
    M Result;                                                                           \
    for (int c = 0; c < 3; ++c)                                                         \
      for (int r = 0; r < 3; ++r)                                                       \
        Result[c][r] = m1[0][r] * m2[c][0] + m1[1][r] * m2[c][1] + m1[2][r] * m2[c][2]; \
    return Result;                                                                      \
  }

IGACAST_GLM_FUNCTIONS(float, vec3, mat3)
IGACAST_GLM_FUNCTIONS(double, dvec3, dmat3)

#undef IGACAST_GLM_FUNCTIONS

#endif  // IGACAST_GLM_GLSL
