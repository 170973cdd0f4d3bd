// GLSL twin of the limits in src/kernel/types.h (the vector names are scalar.glsl's).
// Vec3<T> is SCALAR3; Mat3<T> is a mat3/dmat3 of columns, J[c] = d x / d u_c, as in glm.
#ifndef IGACAST_TYPES_GLSL
#define IGACAST_TYPES_GLSL

#include "scalar.glsl"

// Highest polynomial degree per direction the kernel's fixed-size arrays hold: the
// build passes kernel/types.h's kMaxDegree as IGACAST_MAX_DEGREE (shaders.cmake).
#ifndef IGACAST_MAX_DEGREE
#error "IGACAST_MAX_DEGREE comes from src/kernel/types.h through src/gpu/shaders.cmake"
#endif
const int kMaxDegree = IGACAST_MAX_DEGREE;
const int kMaxOrder = kMaxDegree + 1;

#endif  // IGACAST_TYPES_GLSL
