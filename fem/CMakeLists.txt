# fem: the deal.II plane-strain contact model (needs meshes/, never bem/).
find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} /usr/share/cmake/deal.II)
add_library(stripcheck_fem STATIC model.cc history.cc)
target_include_directories(stripcheck_fem PUBLIC ${PROJECT_SOURCE_DIR})
deal_ii_setup_target(stripcheck_fem)
target_link_libraries(stripcheck_fem stripcheck_meshes)
