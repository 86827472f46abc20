# meshes: the roller–strip triangulations (deal.II only, no other project library).
add_library(stripcheck_meshes STATIC meshes.cc)
target_include_directories(stripcheck_meshes PUBLIC ${PROJECT_SOURCE_DIR})
stripcheck_setup_deal_ii_target(stripcheck_meshes)
