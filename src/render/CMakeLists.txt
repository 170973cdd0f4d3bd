add_library(igacast_render STATIC
  camera.cpp
  progress.cpp
)
target_link_libraries(igacast_render PUBLIC igacast_kernel fmt::fmt PRIVATE igacast_warnings)
