include(GoogleTest)

# The tests' shared helpers (test_util.h), compiled once for the three test executables.
add_library(igacast_test_util STATIC test_util.cpp)
target_link_libraries(igacast_test_util PUBLIC igacast_scenes igacast_setup GTest::gtest
                      PRIVATE igacast_warnings)
target_compile_definitions(igacast_test_util PRIVATE
  IGACAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IGACAST_BINARY="$<TARGET_FILE:igacast>")

set(igacast_test_sources
  oracle_test.cpp
  io_mfem_test.cpp
  bezier_net_test.cpp
  extraction_test.cpp
  faces_test.cpp
  proxies_test.cpp
  validation_test.cpp
  io_test.cpp
  scenes_test.cpp
  cli_test.cpp
  truth_test.cpp
  render_test.cpp
  kernel_test.cpp
  face_miss_test.cpp
  face_stop_test.cpp
  quarter_boxes_test.cpp
  consistency_test.cpp
  frontends_test.cpp
  vtu_test.cpp
  peer_test.cpp
  simd_test.cpp
)
# The tsan preset runs only the threaded tests (its test preset's filter): under
# ThreadSanitizer igacast_tests is built from the files that hold them, which saves
# compiling the other fourteen under TSan in CI (a sanitizer build compiles slowly).
if(IGACAST_TSAN)
  set(igacast_test_sources consistency_test.cpp frontends_test.cpp scenes_test.cpp cli_test.cpp)
endif()
add_executable(igacast_tests ${igacast_test_sources})
target_link_libraries(igacast_tests PRIVATE igacast_test_util igacast_model igacast_accel igacast_scenes igacast_truth igacast_render igacast_setup igacast_bench_runner GTest::gtest_main
                      nlohmann_json::nlohmann_json igacast_warnings)
target_compile_definitions(igacast_tests PRIVATE
  IGACAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IGACAST_BINARY="$<TARGET_FILE:igacast>")
add_dependencies(igacast_tests igacast)
gtest_discover_tests(igacast_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 120)

# The tsan preset: the ITT collector that shows TBB's hand-offs to ThreadSanitizer
# (tests/tsan/tbb_itt_tsan.cpp; the tsan test preset names it in INTEL_LIBITTNOTIFY64).
if(IGACAST_TSAN)
  add_library(igacast_tsan_itt MODULE tsan/tbb_itt_tsan.cpp)
  add_dependencies(igacast_tests igacast_tsan_itt)
endif()

# The layers point one way (scripts/check_layers.sh).
add_test(NAME Layers.IncludesPointDown COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_layers.sh)

# The GPU twin on lavapipe (ctest -L gpu). Its own executable, so that the label and
# the Vulkan dependency stay off the CPU suite; IGACAST_SKIP_GPU=1 skips its tests.
add_executable(igacast_gpu_tests gpu_test.cpp gpu_lists_test.cpp gpu_render_test.cpp
               gpu_face_hits_twin_test.cpp gpu_iso_twin_test.cpp)
# igacast_scenes (and through it the model and render/kernel_data.h): the kernel twins'
# tests evaluate the scenes' cells on both sides.
target_link_libraries(igacast_gpu_tests PRIVATE igacast_test_util igacast_gpu igacast_scenes igacast_setup igacast_truth GTest::gtest_main
                      igacast_warnings)
# The CPU side of the bit-for-bit comparisons rounds a*b and then +c, like the reference.
target_compile_options(igacast_gpu_tests PRIVATE -ffp-contract=off)
target_compile_definitions(igacast_gpu_tests PRIVATE
  IGACAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IGACAST_BINARY="$<TARGET_FILE:igacast>")
add_dependencies(igacast_gpu_tests igacast)
gtest_discover_tests(igacast_gpu_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 120
                     PROPERTIES LABELS gpu)
# igacast's .vtu against VTK for Python (ctest -L vtk; scripts/vtk_check.py): its own
# executable, so that the label stays off the rest; the tests skip without VTK unless
# IGACAST_REQUIRE_VTK is set.
add_executable(igacast_vtk_tests vtk_test.cpp)
target_link_libraries(igacast_vtk_tests PRIVATE igacast_test_util igacast_model igacast_scenes igacast_setup
                      GTest::gtest_main nlohmann_json::nlohmann_json igacast_warnings)
target_compile_definitions(igacast_vtk_tests PRIVATE
  IGACAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IGACAST_BINARY="$<TARGET_FILE:igacast>")
add_dependencies(igacast_vtk_tests igacast)
gtest_discover_tests(igacast_vtk_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 120
                     PROPERTIES LABELS vtk)
# The longest tests start first under ctest -j (tests/test_costs.cmake).
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/test_costs.cmake)
# The repository needs nothing beside it (scripts/check_self_contained.sh).
add_test(NAME Repository.NamesNothingBesideIt COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_self_contained.sh)

# One precompiled header per test executable: every test file parses test_util.h and
# GoogleTest, about 7 of the 15 to 20 seconds that a short test file took to compile
# (g++ 12, -O3, measured on the 2-core CI machine kind). Each executable compiles its
# own (their flags differ), once.
set(igacast_test_pch <gtest/gtest.h> <nlohmann/json.hpp> <fstream> <random>
    "${CMAKE_CURRENT_SOURCE_DIR}/test_util.h" "${PROJECT_SOURCE_DIR}/src/model/model.h")
foreach(t igacast_tests igacast_gpu_tests igacast_vtk_tests)
  target_precompile_headers(${t} PRIVATE ${igacast_test_pch})
endforeach()
