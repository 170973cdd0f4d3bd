# The GPU twin's host side (Vulkan 1.3 through the system loader) and its shaders,
# compiled and embedded at build time (shaders.cmake). No CGAL here, nor anything
# from the model: the passes get plain arrays.
include(${CMAKE_CURRENT_SOURCE_DIR}/shaders.cmake)

add_library(igacast_gpu STATIC
  error.cpp
  instance.cpp
  devices.cpp
  context.cpp
  buffer.cpp
  compute.cpp
  shader_registry.cpp
)
target_include_directories(igacast_gpu PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(igacast_gpu PUBLIC Vulkan::Vulkan PRIVATE fmt::fmt igacast_warnings)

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
# The same tests with IGACAST_TRACE (trace.glsl's events and buffers), so that the
# twins' trace path compiles and validates too; the tests run them once as well.
foreach(test face_hits_test iso_test)
  igacast_add_shader(SOURCE ${test}.comp NAME ${test}_trace_float
                     DEFINES SCALAR=float SCALAR_IS_DOUBLE=0 IGACAST_TRACE)
  igacast_add_shader(SOURCE ${test}.comp NAME ${test}_trace_double
                     DEFINES SCALAR=double SCALAR_IS_DOUBLE=1 IGACAST_TRACE)
endforeach()
igacast_embed_shaders(TARGET igacast_gpu)
