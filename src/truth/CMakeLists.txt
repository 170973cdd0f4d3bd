# The brute-force reference: NURBS patches and de Boor evaluation only (no kernel code
# but the shading formulas, so that colours compare).
add_library(igacast_truth STATIC truth.cpp spans.cpp)
target_include_directories(igacast_truth PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(igacast_truth PUBLIC igacast_model igacast_render TBB::tbb PRIVATE igacast_hull igacast_warnings)
