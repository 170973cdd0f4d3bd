# The front ends (DESIGN.md "The front-end interface"): one library over the kernel and
# the model, below the renderer; a test can link it alone.
find_package(embree 3 REQUIRED)

add_library(igacast_accel STATIC
  factory.cpp
  common/intervals.cpp
  common/surfaces.cpp
  common/occupancy.cpp
  common/parallelepipeds.cpp
  common/parallelepiped_front_end.cpp
  common/crossing_tiles.cpp
  lists/fragment_lists.cpp
  lists/raster.cpp
  lists/lists.cpp
  grid/grid_build.cpp
  grid/grid.cpp
  octree/octree_build.cpp
  octree/octree.cpp
  embree/embree_scene.cpp
  embree/embree_trace.cpp
  embree/embree.cpp
  brute/brute.cpp
)
target_include_directories(igacast_accel PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(igacast_accel
  PUBLIC igacast_kernel igacast_model fmt::fmt TBB::tbb
  PRIVATE embree igacast_warnings)
