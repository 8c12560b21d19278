# One executable per area: tests/test_<area>.cpp. Files named test_cgal_*.cpp link arges::cgal;
# the others prove that the core needs Eigen (and oneTBB, LEMON) only.
include(argesWarnings)
find_package(doctest REQUIRED)
include(doctest)

add_library(arges_test_main OBJECT main.cpp)
target_link_libraries(arges_test_main PRIVATE doctest::doctest)

# Where the Princeton Segmentation Benchmark was unpacked (empty: the tests that need it skip).
set(ARGES_PSB_DIR "" CACHE PATH "Folder holding labels.tsv, off/ and seg/ of the PSB")

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source} $<TARGET_OBJECTS:arges_test_main>)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE doctest::doctest)
  if(name MATCHES "^test_cgal")
    target_link_libraries(${name} PRIVATE arges::cgal)
  else()
    target_link_libraries(${name} PRIVATE arges::arges)
  endif()
  # Read at run time, not compiled in, so that the objects do not depend on where the data is
  # (and ccache serves fresh clones): an expression, not a string literal.
  target_compile_definitions(${name} PRIVATE
    [[ARGES_PSB_DIR=(std::getenv("ARGES_PSB_DIR") ? std::getenv("ARGES_PSB_DIR") : "")]])
  target_compile_options(${name} PRIVATE -include cstdlib)
  arges_warnings(${name})
  # One ctest entry per test case. An entry that runs no test case or no assertion fails: a
  # name that ctest splits (at a ';') filters nothing, and doctest would report success. A case
  # whose data is missing says so (tests/skip.hpp) and is reported as skipped.
  doctest_discover_tests(${name} PROPERTIES
    ENVIRONMENT "ARGES_PSB_DIR=${ARGES_PSB_DIR}"
    SKIP_REGULAR_EXPRESSION "ARGES-SKIPPED: "
    FAIL_REGULAR_EXPRESSION "(test cases|assertions): +0 [|]")
endforeach()

add_subdirectory(package)
