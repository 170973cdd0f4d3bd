# The procedural scene generators and the scene-file loader.
add_library(igacast_scenes STATIC
  scene.cpp
  generators/builder.cpp
  generators/generators.cpp
  generators/basic.cpp
  generators/bridge.cpp
  generators/turbine.cpp
  generators/tricubic.cpp
  generators/twisted.cpp
  generators/degenerate.cpp
  generators/thin.cpp
  generators/singular.cpp
)
target_include_directories(igacast_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(igacast_scenes
  PUBLIC igacast_model igacast_render nlohmann_json::nlohmann_json
  PRIVATE igacast_warnings)
