# Test programs, one per label; every *.cc in a label's folder belongs to it.
#   ctest -L unit | verification | regression | cli | fem | robustness | heavy
# Each program links only what it tests: the unit tests (bem kernels, compare metrics and
# output folders) build without deal.II, so `ctest -L unit` is a fast loop.
find_package(GTest REQUIRED)
include(GoogleTest)

function(stripcheck_test_program label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/*.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${label} ${sources})
  target_link_libraries(test_${label} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(test_${label} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(test_${label} PRIVATE -Wall -Wextra)
  target_compile_definitions(test_${label} PRIVATE
    STRIPCHECK_EXE="$<TARGET_FILE:stripcheck>"
    STRIPCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STRIPCHECK_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT label STREQUAL "unit")
    add_dependencies(test_${label} stripcheck)
  endif()
  # The FEM runs in the test programs' own processes too: they get the launcher's huge
  # pages (compare/app/launch.cc) through the same glibc tunable.
  set(environment "GLIBC_TUNABLES=glibc.malloc.hugetlb=1")
  # Tests named *Heavy* (over about 10 s) carry the extra label `heavy`.
  # PRE_TEST: the tests are listed when ctest runs, so a new regression folder (one test
  # each) is picked up without a rebuild.
  gtest_discover_tests(test_${label}
    TEST_FILTER "-*Heavy*"
    PROPERTIES LABELS ${label} ENVIRONMENT "${environment}"
    DISCOVERY_TIMEOUT 60
    DISCOVERY_MODE PRE_TEST)
  gtest_discover_tests(test_${label}
    TEST_FILTER "*Heavy*"
    TEST_SUFFIX ".heavy"
    PROPERTIES LABELS "${label};heavy" ENVIRONMENT "${environment}"
    DISCOVERY_TIMEOUT 60
    DISCOVERY_MODE PRE_TEST)
endfunction()

stripcheck_test_program(unit stripcheck_bem stripcheck_compare)
foreach(label verification regression cli fem robustness)
  stripcheck_test_program(${label} stripcheck_app)
endforeach()
# The fem tests read meshes' triangulations (test_mesh_offset.cc): deal.II's include paths and
# definitions as stripcheck_meshes has them (its library is linked already).
foreach(property INCLUDE_DIRECTORIES COMPILE_DEFINITIONS)
  set_property(TARGET test_fem APPEND PROPERTY ${property} $<TARGET_PROPERTY:stripcheck_meshes,${property}>)
endforeach()

if(STRIPCHECK_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
