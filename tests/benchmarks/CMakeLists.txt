find_package(benchmark REQUIRED)
add_executable(bench_bem bench_bem.cc)
target_link_libraries(bench_bem PRIVATE stripcheck_bem benchmark::benchmark)
