add_library(igacast_cli STATIC common.cpp info.cpp eval.cpp render_setup.cpp render.cpp truth.cpp diff.cpp
  trace.cpp ${PROJECT_SOURCE_DIR}/bench/runner/matrix.cpp ${PROJECT_SOURCE_DIR}/bench/runner/runner.cpp)
target_include_directories(igacast_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(igacast_cli PUBLIC igacast_model igacast_render igacast_truth igacast_scenes
                      nlohmann_json::nlohmann_json CLI11::CLI11 PRIVATE igacast_warnings)

add_executable(igacast main.cpp)
target_link_libraries(igacast PRIVATE igacast_cli CLI11::CLI11 igacast_warnings)
