# fem: the deal.II plane-strain contact model (needs meshes/, never bem/).
add_library(stripcheck_fem STATIC model.cc setup.cc assembly.cc output.cc history.cc schur.cc)
target_include_directories(stripcheck_fem PUBLIC ${PROJECT_SOURCE_DIR})
stripcheck_setup_deal_ii_target(stripcheck_fem)
target_link_libraries(stripcheck_fem stripcheck_meshes)
# CHOLMOD (libsuitesparse-dev, a dependency of libdeal.ii-dev): the condensation's sparse
# Cholesky with the contact DoFs ordered last (schur.cc); private to the library.
find_path(CHOLMOD_INCLUDE_DIR suitesparse/cholmod.h REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
target_include_directories(stripcheck_fem PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(stripcheck_fem ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
# OpenMP's runtime alone (no -fopenmp for our sources): schur.cc runs CHOLMOD's supernodal
# factorisation, which opens an OpenMP region per large supernode, on the calling thread.
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(stripcheck_fem ${OpenMP_CXX_LIBRARIES})
