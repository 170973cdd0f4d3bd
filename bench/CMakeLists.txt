# Google Benchmark micro benchmarks (bench/micro) -> igacast_micro. The comparison
# runner (bench/runner) is a library over the setup layer that the igacast executable
# runs as `igacast bench`, and as `igacast bench-peer` for VTK's triangles (Embree).
find_package(embree 3 REQUIRED)
add_library(igacast_bench_runner STATIC runner/matrix.cpp runner/runner.cpp runner/results_doc.cpp
            runner/truth_cache.cpp runner/peer_mesh.cpp runner/peer.cpp)
target_include_directories(igacast_bench_runner PUBLIC ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(igacast_bench_runner PUBLIC igacast_setup PRIVATE fmt::fmt embree TBB::tbb
                      igacast_warnings)

find_package(benchmark REQUIRED)
add_executable(igacast_micro micro/micro_common.cpp micro/micro_kernel.cpp
               micro/micro_frontend.cpp micro/micro_peak.cpp micro/micro_multiversion.cpp)
target_include_directories(igacast_micro PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(igacast_micro PRIVATE igacast_model igacast_render igacast_scenes igacast_setup
                      benchmark::benchmark igacast_warnings)
target_compile_definitions(igacast_micro PRIVATE IGACAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The compiler's multiversioning contracts multiply-adds itself (micro_multiversion.h).
set_source_files_properties(micro/micro_multiversion.cpp PROPERTIES COMPILE_OPTIONS
                            "-ffp-contract=fast")
