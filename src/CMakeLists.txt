# The kernel: header-only, templated on the scalar, no allocation (DESIGN.md).
add_library(igacast_kernel INTERFACE)
target_include_directories(igacast_kernel INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(igacast_kernel INTERFACE glm::glm)
# The scalar kernel is the reference the GLSL twin is diffed against, and lavapipe does
# not fuse multiply-add: no contraction of a*b+c into fma anywhere the kernel is
# compiled, so float renders can agree to the last bit (DESIGN.md "The GPU twin").
target_compile_options(igacast_kernel INTERFACE -ffp-contract=off)

# The vectorised twin of the point evaluation (--kernel simd): compiled by Highway for
# every x86 target and chosen at run time (kernel/simd/evaluate_simd.cpp). It fuses
# multiply-adds explicitly (hn::MulAdd, std::fma), still with -ffp-contract=off.
add_library(igacast_simd STATIC kernel/simd/evaluate_simd.cpp)
target_include_directories(igacast_simd PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(igacast_simd PUBLIC glm::glm hwy::hwy PRIVATE igacast_warnings)
target_compile_options(igacast_simd PRIVATE -ffp-contract=off)
target_link_libraries(igacast_kernel INTERFACE igacast_simd)

# CGAL lives in this one small library, linked PRIVATE (TOOLCHAIN.md: -frounding-math
# and GMP/MPFR must not spread to everything else).
add_library(igacast_hull STATIC model/hull_cgal.cpp)
target_link_libraries(igacast_hull PRIVATE CGAL::CGAL igacast_kernel)

add_library(igacast_model STATIC
  model/nurbs.cpp
  model/deboor.cpp
  model/knot_insertion.cpp
  model/bezier_net.cpp
  model/cells.cpp
  model/faces.cpp
  model/proxies.cpp
  model/bins.cpp
  model/model.cpp
  model/kernel_arrays.cpp
  model/io/xml.cpp
  model/io/model_io.cpp
  model/io/json_model.cpp
  model/io/gismo.cpp
  model/io/mfem.cpp
  model/io/mfem_dofs.cpp
  model/io/mfem_space.cpp
  model/io/eval_points.cpp
  model/io/vtk_hex.cpp
  model/io/vtu_codec.cpp
  model/io/vtu_read.cpp
  model/io/vtu_write.cpp
)
target_link_libraries(igacast_model
  PUBLIC igacast_kernel TBB::tbb fmt::fmt
  PRIVATE igacast_hull nlohmann_json::nlohmann_json ZLIB::ZLIB igacast_warnings)

add_subdirectory(render)
add_subdirectory(truth)
