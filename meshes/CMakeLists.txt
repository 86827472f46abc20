# meshes: the roller–strip triangulations (deal.II only, no other project library).
find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} /usr/share/cmake/deal.II)
add_library(stripcheck_meshes STATIC meshes.cc)
target_include_directories(stripcheck_meshes PUBLIC ${PROJECT_SOURCE_DIR})
deal_ii_setup_target(stripcheck_meshes)
