cmake_minimum_required(VERSION 3.21) # CMakePresets.json version 3; gtest DISCOVERY_MODE
project(stripcheck VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STRIPCHECK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STRIPCHECK_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} /usr/share/cmake/deal.II)

# deal_ii_setup_target gives a target deal.II's own flags (Debian's: -g -O2 after ours),
# so a Release build would compile the FEM, the front end and the tests at -O2 -g. Put the
# project's Release flags back after them: the last -O wins.
# STRIPCHECK_PROJECT_RELEASE_FLAGS=OFF keeps deal.II's flags (for measuring what they cost).
option(STRIPCHECK_PROJECT_RELEASE_FLAGS "Release: the project's -O3 after deal.II's -g -O2" ON)
function(stripcheck_setup_deal_ii_target target)
  deal_ii_setup_target(${target})
  if(STRIPCHECK_PROJECT_RELEASE_FLAGS)
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O3 -g0>)
  endif()
endfunction()

# Each folder is a small library with one public header.
add_subdirectory(bem)
add_subdirectory(meshes)
add_subdirectory(fem)
add_subdirectory(compare)

if(STRIPCHECK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
