# fem: the deal.II plane-strain contact model (needs meshes/, never bem/).
add_library(stripcheck_fem STATIC model.cc output.cc history.cc)
target_include_directories(stripcheck_fem PUBLIC ${PROJECT_SOURCE_DIR})
stripcheck_setup_deal_ii_target(stripcheck_fem)
target_link_libraries(stripcheck_fem stripcheck_meshes)
