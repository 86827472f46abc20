# compare: solver-neutral profiles and outputs (no solver, no deal.II).
add_library(stripcheck_compare STATIC output.cc output_folder.cc metrics.cc)
target_include_directories(stripcheck_compare PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(stripcheck_compare PRIVATE -Wall -Wextra)

# The front end: the only place that wires solvers to the comparator. Scene parsing is
# the only translation unit that needs deal.II.
add_library(stripcheck_scene STATIC app/scene.cc)
target_include_directories(stripcheck_scene PUBLIC ${PROJECT_SOURCE_DIR})
stripcheck_setup_deal_ii_target(stripcheck_scene)

# The exchange of results between MPI ranks (converge, paper under mpirun): MPI's headers
# come with deal.II's setup, as for the FEM.
add_library(stripcheck_ranks STATIC app/ranks.cc)
target_include_directories(stripcheck_ranks PUBLIC ${PROJECT_SOURCE_DIR})
stripcheck_setup_deal_ii_target(stripcheck_ranks)
target_link_libraries(stripcheck_ranks stripcheck_bem stripcheck_fem stripcheck_compare)

add_library(stripcheck_app STATIC app/run_bem.cc app/run_fem.cc app/paper.cc app/paper_history.cc app/compare_command.cc app/report_html.cc app/converge_command.cc
  app/cli_common.cc app/cli_solve.cc app/cli_mesh.cc app/cli_compare.cc app/cli_converge.cc app/cli_paper.cc)
target_include_directories(stripcheck_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stripcheck_app PUBLIC stripcheck_bem stripcheck_fem stripcheck_compare stripcheck_scene stripcheck_ranks)
target_compile_options(stripcheck_app PRIVATE -Wall -Wextra)

# The front end proper, build/libexec/stripcheck, is run by the launcher build/stripcheck,
# which sets glibc's malloc tunable for huge pages first (launch.cc says why). The
# launcher links nothing but the C++ runtime, so it starts in about a millisecond.
add_executable(stripcheck_main app/main.cc)
target_link_libraries(stripcheck_main PRIVATE stripcheck_app)
set_target_properties(stripcheck_main PROPERTIES OUTPUT_NAME stripcheck RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/libexec)
add_executable(stripcheck app/launch.cc)
target_compile_options(stripcheck PRIVATE -Wall -Wextra)
set_target_properties(stripcheck PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_dependencies(stripcheck stripcheck_main)
