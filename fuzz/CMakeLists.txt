# libFuzzer targets (docs/fuzzing.md): fuzz_off, fuzz_obj, fuzz_ply, fuzz_stl (the mesh
# readers), fuzz_database (the database loader), fuzz_options (the option parsers). Clang only.
# ctest replays each target's corpus/ and regressions/ (fuzz.<target>.replay) and runs it for
# ARGES_FUZZ_SECONDS (fuzz.<target>.run, new inputs kept in the build tree only).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ARGES_BUILD_FUZZERS needs Clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
set(ARGES_FUZZ_SECONDS 20 CACHE STRING "How long ctest's fuzz.<target>.run entries fuzz each target")
include(argesWarnings)

function(arges_fuzzer name source library)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${library})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_compile_options(${name} PRIVATE ${sanitizers} -g -fno-omit-frame-pointer)
  target_link_options(${name} PRIVATE ${sanitizers})
  target_compile_definitions(${name} PRIVATE ${ARGN})
  arges_warnings(${name})
  set(corpora "")
  foreach(kind corpus regressions)  # git keeps no empty folder
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${name})
      list(APPEND corpora ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${name})
    endif()
  endforeach()
  set(options -rss_limit_mb=2048 -timeout=10)
  add_test(NAME fuzz.${name}.replay COMMAND ${name} ${options} -runs=0 ${corpora})
  set(found ${CMAKE_CURRENT_BINARY_DIR}/found/${name})
  add_test(NAME fuzz.${name}.run
           COMMAND ${CMAKE_COMMAND} -E env sh -c "mkdir -p '${found}' && exec \"$0\" \"$@\""
                   $<TARGET_FILE:${name}> ${options} -max_total_time=${ARGES_FUZZ_SECONDS}
                   -print_final_stats=1 -artifact_prefix=${found}/ ${found} ${corpora})
  set_tests_properties(fuzz.${name}.replay fuzz.${name}.run PROPERTIES LABELS fuzz
                       ENVIRONMENT UBSAN_OPTIONS=print_stacktrace=1)
  math(EXPR limit "${ARGES_FUZZ_SECONDS} + 300")
  set_tests_properties(fuzz.${name}.run PROPERTIES TIMEOUT ${limit})
endfunction()

foreach(format off obj ply stl)
  arges_fuzzer(fuzz_${format} mesh_reader.cpp arges::arges ARGES_FUZZ_FORMAT=".${format}")
endforeach()
arges_fuzzer(fuzz_database database_loader.cpp arges::cgal)
arges_fuzzer(fuzz_options option_parser.cpp arges::cgal)
