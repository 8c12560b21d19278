cmake_minimum_required(VERSION 3.25)
project(arges VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Retrieval of 3D articulated objects by their parts")

# Tests, benchmarks and examples are on by default only when arges is the main project,
# so that add_subdirectory(arges) in a user's tree builds nothing but the targets.
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(ARGES_MAIN_PROJECT ON)
else()
  set(ARGES_MAIN_PROJECT OFF)
endif()
option(ARGES_BUILD_TESTS "Build the tests" ${ARGES_MAIN_PROJECT})
option(ARGES_BUILD_BENCHMARKS "Build the benchmarks" ${ARGES_MAIN_PROJECT})
option(ARGES_BUILD_EXAMPLES "Build the examples and the arges tool" ${ARGES_MAIN_PROJECT})
option(ARGES_WITH_CGAL "Provide arges::cgal (CGAL adapters, file input, repair)" ON)
option(ARGES_INSTALL "Generate the install target" ${ARGES_MAIN_PROJECT})
option(ARGES_BUILD_COMPILED
       "Build arges::compiled and arges::cgal_compiled: the .ipp definitions compiled once"
       ${ARGES_MAIN_PROJECT})
include(CMakeDependentOption)
cmake_dependent_option(ARGES_BUILD_TOOL "Build the arges command-line tool (with the examples)" ON
                       "ARGES_BUILD_EXAMPLES;ARGES_WITH_CGAL" OFF)
cmake_dependent_option(ARGES_PACKAGE_TESTS "Test the install and the use from another project" ON
                       "ARGES_BUILD_TESTS;ARGES_INSTALL" OFF)
option(ARGES_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (Clang; docs/fuzzing.md)" OFF)
option(ARGES_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(ARGES_TESTS "" CACHE STRING
    "The test files to build, by area (\"emd;mesh\" builds test_emd and test_mesh; core: every file not named test_cgal_*); empty: all")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(argesDependencies)
if(ARGES_SANITIZE)
  # Any report stops the program, so that a test that triggers one fails.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()

# arges::arges: the core, Eigen and oneTBB (parallel loops) only.
add_library(arges INTERFACE)
add_library(arges::arges ALIAS arges)
target_compile_features(arges INTERFACE cxx_std_20)
target_include_directories(arges INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(arges INTERFACE Eigen3::Eigen TBB::tbb arges::lemon)

# arges_compiled_library(NAME SOURCE DEFINITION LIBRARIES...): the static library arges::NAME
# (target arges_NAME) that compiles SOURCE's .ipp definitions once and defines DEFINITION for
# its users, whose headers then only declare them (compiled.hpp).
function(arges_compiled_library name source definition)
  add_library(arges_${name} STATIC ${source})
  add_library(arges::${name} ALIAS arges_${name})
  set_target_properties(arges_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_compile_definitions(arges_${name} PUBLIC ${definition})
  target_link_libraries(arges_${name} PUBLIC ${ARGN})
  if(ARGES_MAIN_PROJECT)
    include(argesWarnings)
    arges_warnings(arges_${name})
  endif()
endfunction()

# arges::compiled: the same, with the core's non-template functions (the segmentations, the part
# geometry, the EMD solvers, the scores) compiled once into a static library instead of in
# every translation unit that includes them; its users' headers then include neither LEMON nor
# oneTBB (`#include <arges/arges.hpp>`: half the header-only CPU; docs/compile-times.md).
if(ARGES_BUILD_COMPILED)
  arges_compiled_library(compiled src/compiled.cpp ARGES_COMPILED arges)
endif()

# arges::cgal: adds CGAL for the Surface_mesh adapter, file input, repair, hulls, ray casting.
if(ARGES_WITH_CGAL)
  add_library(arges_cgal INTERFACE)
  add_library(arges::cgal ALIAS arges_cgal)
  set_target_properties(arges_cgal PROPERTIES EXPORT_NAME cgal)
  # CGAL::CGAL is an alias of CGAL's target `CGAL`, which an export would name instead: the
  # installed package links CGAL::CGAL itself, after finding CGAL (argesConfig.cmake.in).
  target_link_libraries(arges_cgal INTERFACE arges $<BUILD_INTERFACE:CGAL::CGAL>)
  # The headers of include/arges/cgal/ stop with an #error without it (cgal/component.hpp): a
  # program on the core alone that includes one fails to compile, naming the component.
  target_compile_definitions(arges_cgal INTERFACE ARGES_WITH_CGAL)
  # arges::cgal_compiled: the same, with the readers, the repair, the creature mesher, the hull
  # and the ray casting compiled once into a static library instead of in every translation
  # unit that includes them, over arges::compiled (example 01: a quarter of the header-only
  # CPU; docs/compile-times.md).
  if(ARGES_BUILD_COMPILED)
    arges_compiled_library(cgal_compiled src/cgal_compiled.cpp ARGES_CGAL_COMPILED arges_cgal
                           arges_compiled)
  endif()
endif()

# The Python module (python/): on by default as the main project when pybind11 is found, for
# Debian's /usr/bin/python3 (the interpreter Debian's pybind11 and numpy are built for), and with
# the tool, whose policy choosers (examples/arges/) it compiles and whose results its tests
# compare with (scripts/test's Clang build leaves both out, for time).
if(ARGES_MAIN_PROJECT AND TARGET arges_cgal_compiled)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python of the arges module")
  endif()
  find_package(Python 3.9 QUIET COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
cmake_dependent_option(ARGES_BUILD_PYTHON "Build the Python module arges (python/)" ON
                       "pybind11_FOUND;Python_FOUND;TARGET arges_cgal_compiled;ARGES_BUILD_TOOL"
                       OFF)

if(ARGES_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ARGES_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(ARGES_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(fuzz)
endif()
if(ARGES_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(ARGES_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(ARGES_INSTALL)
  include(argesInstall)
endif()
