cmake_minimum_required(VERSION 3.25)
project(igacast VERSION 0.1.0 LANGUAGES CXX)

# Everything comes from Debian's packages (scripts/setup.sh installs them); see
# docs/toolchain.md for the package names and the pitfalls found so far.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(IGACAST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(IGACAST_BUILD_TESTS "Build the GoogleTest suite" ON)
option(IGACAST_TSAN "Build with ThreadSanitizer" OFF)
option(IGACAST_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; with ASan and UBSan)" OFF)

# Eigen before CGAL: CGAL ships a FindEigen3.cmake that defines no target.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(ZLIB REQUIRED)
find_package(hwy REQUIRED)

add_library(igacast_warnings INTERFACE)
target_compile_options(igacast_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                   -Wno-missing-field-initializers)
if(IGACAST_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(IGACAST_TSAN)
  # TBB's headers notify its task hand-offs (tests/tsan/tbb_itt_tsan.cpp).
  add_compile_definitions(TBB_USE_PROFILING_TOOLS=2)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(IGACAST_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "IGACAST_FUZZ needs clang (libFuzzer): use the fuzz preset")
  endif()
  # Coverage feedback in every library; the fuzz targets alone link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# Invariants are asserted in debug and sanitizer builds; release builds define NDEBUG.

add_subdirectory(src)
add_subdirectory(src/gpu)
add_subdirectory(accel)
add_subdirectory(scenes)
add_subdirectory(src/setup)
add_subdirectory(bench)
add_subdirectory(src/cli)
if(IGACAST_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()

if(IGACAST_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
