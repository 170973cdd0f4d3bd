# The GPU twin's host side (Vulkan 1.3 through the system loader) and its shaders,
# compiled and embedded at build time (shaders.cmake). The lists passes take the
# preprocessed model and reuse the CPU front end's hull projection (igacast_accel).
include(${CMAKE_CURRENT_SOURCE_DIR}/shaders.cmake)

add_library(igacast_gpu STATIC
  error.cpp
  instance.cpp
  devices.cpp
  context.cpp
  buffer.cpp
  descriptors.cpp
  compute.cpp
  shader_registry.cpp
  lists_passes.cpp
  renderer.cpp
)
target_include_directories(igacast_gpu PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(igacast_gpu PUBLIC Vulkan::Vulkan igacast_render igacast_accel
                      PRIVATE fmt::fmt igacast_warnings)

# One entry per module; embeddedShader("selftest_float") etc. finds them at run time.
igacast_add_scalar_shaders(SOURCE selftest.comp)
igacast_add_scalar_shaders(SOURCE eval_test.comp)
igacast_add_scalar_shaders(SOURCE face_test.comp)
igacast_add_scalar_shaders(SOURCE invert_test.comp)
igacast_add_scalar_shaders(SOURCE camera_test.comp)
igacast_add_scalar_shaders(SOURCE linalg_test.comp)
igacast_add_scalar_shaders(SOURCE face_hits_test.comp)
igacast_add_scalar_shaders(SOURCE iso_test.comp)
igacast_add_scalar_shaders(SOURCE shade_test.comp)
# The evaluation twins again with the degree variants (evaluate.glsl), which the cast
# pass uses on devices other than CPUs (renderer.cpp).
igacast_add_scalar_shaders(SOURCE eval_test.comp NAME eval_test_variants
                           DEFINES IGACAST_DEGREE_VARIANTS=1)
igacast_add_scalar_shaders(SOURCE face_test.comp NAME face_test_variants
                           DEFINES IGACAST_DEGREE_VARIANTS=1)
# The same tests with IGACAST_TRACE (trace.glsl's events and buffers), so that the
# twins' trace path compiles and validates too; the tests run them once as well.
foreach(test face_hits_test iso_test)
  igacast_add_shader(SOURCE ${test}.comp NAME ${test}_trace_float
                     DEFINES SCALAR=float SCALAR_IS_DOUBLE=0 IGACAST_TRACE)
  igacast_add_shader(SOURCE ${test}.comp NAME ${test}_trace_double
                     DEFINES SCALAR=double SCALAR_IS_DOUBLE=1 IGACAST_TRACE)
endforeach()
# The lists front end's generate and sort passes (lists_passes.h).
igacast_add_shader(SOURCE generate.vert NAME generate_vert)
igacast_add_shader(SOURCE generate.frag NAME generate_frag)
igacast_add_shader(SOURCE sort.comp NAME sort_count DEFINES SORT_STEP=0)
igacast_add_shader(SOURCE sort.comp NAME sort_fragments DEFINES SORT_STEP=1)
igacast_add_shader(SOURCE sort.comp NAME sort_intervals DEFINES SORT_STEP=2)
igacast_add_shader(SOURCE prefix.comp)
# Pass 3, cast: the kernel's walk; its trace variant records one pixel's events.
igacast_add_scalar_shaders(SOURCE cast.comp)
igacast_add_scalar_shaders(SOURCE cast.comp NAME cast_trace DEFINES IGACAST_TRACE=1)
igacast_add_scalar_shaders(SOURCE cast.comp NAME cast_variants DEFINES IGACAST_DEGREE_VARIANTS=1)
igacast_embed_shaders(TARGET igacast_gpu)
