find_package(OpenEXR 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(embree 3 REQUIRED)

add_library(igacast_render STATIC
  camera.cpp
  progress.cpp
  framebuffer.cpp
  image_io.cpp
  renderer.cpp
  stats.cpp
  compare.cpp
  ${PROJECT_SOURCE_DIR}/accel/factory.cpp
  ${PROJECT_SOURCE_DIR}/accel/lists/fragment_lists.cpp
  ${PROJECT_SOURCE_DIR}/accel/lists/raster.cpp
  ${PROJECT_SOURCE_DIR}/accel/common/intervals.cpp
  ${PROJECT_SOURCE_DIR}/accel/common/report.cpp
  ${PROJECT_SOURCE_DIR}/accel/common/box_proxies.cpp
  ${PROJECT_SOURCE_DIR}/accel/grid/grid_build.cpp
  ${PROJECT_SOURCE_DIR}/accel/grid/grid.cpp
  ${PROJECT_SOURCE_DIR}/accel/octree/octree_build.cpp
  ${PROJECT_SOURCE_DIR}/accel/octree/octree.cpp
  ${PROJECT_SOURCE_DIR}/accel/embree/embree_scene.cpp
  ${PROJECT_SOURCE_DIR}/accel/embree/embree_trace.cpp
  ${PROJECT_SOURCE_DIR}/accel/embree/embree.cpp
  ${PROJECT_SOURCE_DIR}/accel/lists/lists.cpp
)
target_include_directories(igacast_render PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(igacast_render
  PUBLIC igacast_kernel igacast_model fmt::fmt TBB::tbb
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE OpenEXR::OpenEXR ZLIB::ZLIB embree igacast_warnings)
