find_package(OpenEXR 3 REQUIRED)
find_package(ZLIB REQUIRED)

add_library(igacast_render STATIC
  camera.cpp
  progress.cpp
  framebuffer.cpp
  exr_header.cpp
  image_io.cpp
  renderer.cpp
  stats.cpp
  compare.cpp
)
target_include_directories(igacast_render PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(igacast_render
  PUBLIC igacast_kernel igacast_model igacast_accel fmt::fmt TBB::tbb
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE OpenEXR::OpenEXR ZLIB::ZLIB igacast_warnings)
