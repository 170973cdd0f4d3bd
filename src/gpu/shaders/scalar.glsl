// The scalar type of a shader compiled twice (shaders.cmake igacast_add_scalar_shaders):
// SCALAR is float or double, SCALAR_IS_DOUBLE 0 or 1. The kernel's GLSL twins write
// SCALAR and the vector and matrix names below where src/kernel/ writes its template parameter T,
// so one source gives both the float and the double module.
#ifndef IGACAST_SCALAR_GLSL
#define IGACAST_SCALAR_GLSL

#if !defined(SCALAR) || !defined(SCALAR_IS_DOUBLE)
#error "compile with -DSCALAR=float|double -DSCALAR_IS_DOUBLE=0|1 (igacast_add_scalar_shaders)"
#endif

#if SCALAR_IS_DOUBLE
#define SCALAR2 dvec2
#define SCALAR3 dvec3
#define SCALAR4 dvec4
#define SCALARMAT3 dmat3
#else
#define SCALAR2 vec2
#define SCALAR3 vec3
#define SCALAR4 vec4
#define SCALARMAT3 mat3
#endif

#endif  // IGACAST_SCALAR_GLSL
