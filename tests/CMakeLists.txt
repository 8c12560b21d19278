# One executable per area, named after it: test_<area>.cpp tests include/arges/<area> (a folder, or
# a header at the top) with the core only, and test_cgal_<area>.cpp holds the cases that need CGAL,
# <area> being the folder or header of include/arges/cgal they test, else the core area they test.
# Files named test_cgal_*.cpp link arges::cgal; the others prove that the core needs Eigen (and
# oneTBB, LEMON) only.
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
  string(REGEX REPLACE "^test_" "" area ${name})
  # ARGES_TESTS names areas; "core" stands for every area tested without CGAL.
  if(ARGES_TESTS AND NOT area IN_LIST ARGES_TESTS
     AND NOT ("core" IN_LIST ARGES_TESTS AND NOT name MATCHES "^test_cgal"))
    continue()
  endif()
  if(name MATCHES "^test_cgal" AND NOT ARGES_WITH_CGAL)
    continue()
  endif()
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

# Every option's key is its C++ field's name (parameters.hpp: the one declaration of an option).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_FOUND)
  add_test(NAME options.keys_are_field_names
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_option_keys.py
                   ${PROJECT_SOURCE_DIR}/include)
endif()

if(ARGES_PACKAGE_TESTS)
  add_subdirectory(package)
endif()

# Concepts that check what the library calls: each file of concepts/ compiles as it is (its
# type models the concept minimally) and fails with ARGES_BREAK (one requirement taken away),
# the compiler naming the concept where the type was passed.
file(GLOB concept_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/concepts/*.cpp)
get_target_property(eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(TRANSFORM eigen_include PREPEND -I)
set(concept_flags -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include ${eigen_include})
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND concept_flags -fconcepts-diagnostics-depth=2)
endif()
foreach(source ${concept_sources})
  get_filename_component(concept ${source} NAME_WE)
  add_test(NAME concept.${concept}.models
           COMMAND ${CMAKE_CXX_COMPILER} ${concept_flags} ${source})
  add_test(NAME concept.${concept}.rejects
           COMMAND ${CMAKE_CXX_COMPILER} ${concept_flags} -DARGES_BREAK ${source})
  # GCC: "required for the satisfaction of 'C<T>'"; Clang: "does not satisfy 'C'".
  set_tests_properties(concept.${concept}.rejects PROPERTIES
    PASS_REGULAR_EXPRESSION "(satisfaction of [^a-z]*|does not satisfy [^a-z]*)${concept}[^a-z_]")
endforeach()

# Every path a comment or a doc cites, and every heading a link names, exists.
find_package(Python3 QUIET COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME docs.cited_paths
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/cited_paths_test.py ${PROJECT_SOURCE_DIR})
endif()

# The layers of include/arges (tests/layers.cmake: the table; docs/design.md, "The layers").
add_test(NAME layers
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layers.cmake)

# A core-only program (arges::arges) that includes a cgal header fails to compile with the
# #error of cgal/component.hpp: the target is built by the test only, and must fail so.
add_executable(core_only_includes_cgal EXCLUDE_FROM_ALL component/core_includes_cgal.cpp)
target_link_libraries(core_only_includes_cgal PRIVATE arges::arges)
add_test(NAME component.core_only
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target core_only_includes_cgal)
set_tests_properties(component.core_only PROPERTIES
  PASS_REGULAR_EXPRESSION "arges: this header belongs to the arges cgal component")
