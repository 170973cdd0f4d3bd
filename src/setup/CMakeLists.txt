# From a scene and the command line to the settings of a frame (one path for the
# commands, the bench runner and the tests): input, the option table, resolution.
add_library(igacast_setup STATIC input.cpp options.cpp settings.cpp render.cpp)
target_include_directories(igacast_setup PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(igacast_setup
  PUBLIC igacast_model igacast_accel igacast_render igacast_truth igacast_scenes CLI11::CLI11
         nlohmann_json::nlohmann_json
  PRIVATE igacast_gpu TBB::tbb fmt::fmt igacast_warnings)
