# libFuzzer targets, one per reader (README "Fuzzing"): the fuzz preset builds them
# (target igacast_fuzz, nothing else) and its tests run each for IGACAST_FUZZ_SECONDS
# through scripts/fuzz.sh, which knows the seed corpora.
set(IGACAST_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz target runs under ctest")
add_custom_target(igacast_fuzz)

function(igacast_fuzz_target name)
  add_executable(fuzz_${name} ${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN} igacast_warnings)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(fuzz_${name} PRIVATE IGACAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(igacast_fuzz fuzz_${name})
  # A fixed seed under ctest (CI): the same inputs in the same order each run, so that a
  # red run is this change's, not chance's; scripts/fuzz.sh by hand picks a new seed.
  add_test(NAME Fuzz.${name}
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh ${name} ${IGACAST_FUZZ_SECONDS} -seed=1
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  math(EXPR limit "${IGACAST_FUZZ_SECONDS} + 120")
  set_tests_properties(Fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${limit}
                       ENVIRONMENT IGACAST_FUZZ_BUILD=${CMAKE_BINARY_DIR})
endfunction()

igacast_fuzz_target(model_json igacast_model)
igacast_fuzz_target(gismo_xml igacast_model)
igacast_fuzz_target(mfem_mesh igacast_model)
igacast_fuzz_target(gridfunction igacast_model)
igacast_fuzz_target(eval_points igacast_model)
igacast_fuzz_target(vtu igacast_model)
igacast_fuzz_target(scene_json igacast_scenes)
igacast_fuzz_target(exr igacast_render)
