include(argesWarnings)

# The programs that need CGAL link the compiled library when it is built (cgal/compiled.hpp):
# what each of their translation units would compile of CGAL is compiled once.
if(TARGET arges::cgal_compiled)
  set(arges_cgal_target arges::cgal_compiled)
else()
  set(arges_cgal_target arges::cgal)
endif()

# The command-line tool (it needs the cgal component).
if(ARGES_BUILD_TOOL)
  add_executable(arges_tool arges/main.cpp)
  set_target_properties(arges_tool PROPERTIES OUTPUT_NAME arges
                        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_link_libraries(arges_tool PRIVATE ${arges_cgal_target})
  arges_warnings(arges_tool)
endif()

# The library examples, each built and run by the tests so that they cannot rot.
function(arges_example name library)
  add_executable(example_${name} ${name}.cpp)
  target_link_libraries(example_${name} PRIVATE ${library})
  arges_warnings(example_${name})
  if(ARGES_BUILD_TESTS)
    add_test(NAME example.${name} COMMAND example_${name})
  endif()
endfunction()

arges_example(02_custom_ground_distance arges::arges)  # a ground distance of one's own
arges_example(04_custom_arg_distance arges::arges)  # ARGs under a ground distance of one's own
if(ARGES_WITH_CGAL)
  arges_example(01_compare_two_objects ${arges_cgal_target})  # segment, build ARGs, compare, swap a policy
  arges_example(03_custom_attributes ${arges_cgal_target})  # an attribute policy of one's own
endif()

# The tool as a user runs it (tests/cli_test.sh): segment, index, query, eval, a broken file.
if(ARGES_BUILD_TESTS AND ARGES_BUILD_TOOL)
  add_test(NAME cli.end_to_end
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli_test.sh $<TARGET_FILE:arges_tool>
                   ${CMAKE_CURRENT_BINARY_DIR}/cli_test)
  # Every count and size in its range, recorded values and attributes checked on load.
  add_test(NAME cli.option_ranges
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli_ranges_test.sh $<TARGET_FILE:arges_tool>
                   ${CMAKE_CURRENT_BINARY_DIR}/cli_ranges_test)
  # Database files of version 8 load, their keys renamed, their answers unchanged.
  add_test(NAME cli.version_8
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli_v8_test.sh $<TARGET_FILE:arges_tool>
                   ${PROJECT_SOURCE_DIR}/tests/data/v8 ${CMAKE_CURRENT_BINARY_DIR}/cli_v8_test)
  # seg-eval --labels on the PSB's human segmentations (skipped without the PSB).
  add_test(NAME cli.labels_humans
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli_labels_test.sh $<TARGET_FILE:arges_tool>
                   "${ARGES_PSB_DIR}" ${CMAKE_CURRENT_BINARY_DIR}/cli_labels_test)
  set_tests_properties(cli.labels_humans PROPERTIES SKIP_RETURN_CODE 77)
  # The pages and pictures (query --html, eval --html, match --svg) in headless Chromium: loaded
  # without errors, every picture drawn (skipped where no Chromium is installed).
  add_test(NAME cli.pages_in_browser
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/browser_test.py
                   $<TARGET_FILE:arges_tool> ${CMAKE_CURRENT_BINARY_DIR}/browser_test)
  set_tests_properties(cli.pages_in_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
