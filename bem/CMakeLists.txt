# bem: needs Eigen only (no other project library, no deal.II).
add_library(stripcheck_bem STATIC
  strip_kernels.cc
  frictionless_sliding.cc
  solution.cc
  history.cc
  reused_factorisation.cc)
target_include_directories(stripcheck_bem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stripcheck_bem PUBLIC Eigen3::Eigen)
target_compile_options(stripcheck_bem PRIVATE -Wall -Wextra)
