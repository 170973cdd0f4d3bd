# Google Benchmark micro benchmarks (bench/micro) -> igacast_micro. The comparison
# runner (bench/runner) is part of the igacast executable (`igacast bench`).
find_package(benchmark REQUIRED)
add_executable(igacast_micro micro/micro_common.cpp micro/micro_kernel.cpp
               micro/micro_frontend.cpp micro/micro_peak.cpp)
target_include_directories(igacast_micro PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(igacast_micro PRIVATE igacast_model igacast_render igacast_scenes
                      benchmark::benchmark igacast_warnings)
target_compile_definitions(igacast_micro PRIVATE IGACAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
