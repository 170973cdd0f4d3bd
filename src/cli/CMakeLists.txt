# The igacast executable: one file per subcommand over the setup layer.
add_library(igacast_cli STATIC info.cpp eval.cpp export.cpp render.cpp truth.cpp diff.cpp trace.cpp
                        devices.cpp)
target_include_directories(igacast_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(igacast_cli PUBLIC igacast_setup igacast_bench_runner
                      nlohmann_json::nlohmann_json CLI11::CLI11 PRIVATE igacast_gpu igacast_warnings)

add_executable(igacast main.cpp)
target_link_libraries(igacast PRIVATE igacast_cli CLI11::CLI11 igacast_warnings)
