# Tests of the packaging itself (the nlohmann/json and {fmt} pattern): a tiny program built
# against arges through add_subdirectory, and through find_package on an installed copy, once
# with the core alone (CGAL disabled, so a core user needs none) and once with the cgal
# component.
set(consumer ${CMAKE_CURRENT_SOURCE_DIR}/consumer)
set(work ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME package.install
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${work}/prefix)
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP arges_installed)
add_test(NAME package.installed_files
  COMMAND ${CMAKE_COMMAND} -DPREFIX=${work}/prefix -DWITH_CGAL=${ARGES_WITH_CGAL}
          -DWITH_TOOL=${ARGES_BUILD_TOOL} -DWITH_COMPILED=$<TARGET_EXISTS:arges_cgal_compiled>
          -DWITH_CORE_COMPILED=$<TARGET_EXISTS:arges_compiled>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/installed_files.cmake)
set_tests_properties(package.installed_files PROPERTIES FIXTURES_REQUIRED arges_installed)

set(components core)
if(ARGES_WITH_CGAL)
  list(APPEND components cgal)
endif()
foreach(component ${components})
  set(options -DARGES_CONSUMER_COMPONENT=${component})
  if(component STREQUAL "core")
    list(APPEND options -DCMAKE_DISABLE_FIND_PACKAGE_CGAL=ON)
  endif()
  add_test(NAME package.add_subdirectory.${component}
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${consumer} ${work}/add_subdirectory_${component}
            --build-generator ${CMAKE_GENERATOR}
            --build-options -DARGES_CONSUMER_MODE=add_subdirectory
                            -DARGES_SOURCE_DIR=${PROJECT_SOURCE_DIR} ${options}
            --test-command consumer)
  add_test(NAME package.find_package.${component}
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${consumer} ${work}/find_package_${component}
            --build-generator ${CMAKE_GENERATOR}
            --build-options -DARGES_CONSUMER_MODE=find_package -DCMAKE_PREFIX_PATH=${work}/prefix
                            ${options}
            --test-command consumer)
  set_tests_properties(package.find_package.${component} PROPERTIES FIXTURES_REQUIRED arges_installed)
endforeach()
# The core's compiled library as installed, without CGAL: a program that computes a volume
# through it (find_package only: through add_subdirectory it would compile the library again).
if(TARGET arges_compiled)
  add_test(NAME package.find_package.compiled
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${consumer} ${work}/find_package_compiled
            --build-generator ${CMAKE_GENERATOR}
            --build-options -DARGES_CONSUMER_MODE=find_package -DCMAKE_PREFIX_PATH=${work}/prefix
                            -DARGES_CONSUMER_COMPONENT=compiled -DCMAKE_DISABLE_FIND_PACKAGE_CGAL=ON
            --test-command consumer)
  set_tests_properties(package.find_package.compiled PROPERTIES FIXTURES_REQUIRED arges_installed)
endif()
# The compiled library as installed: a program that reads a mesh through it (find_package only:
# through add_subdirectory it would compile the library once more).
if(TARGET arges_cgal_compiled)
  add_test(NAME package.find_package.cgal_compiled
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${consumer} ${work}/find_package_cgal_compiled
            --build-generator ${CMAKE_GENERATOR}
            --build-options -DARGES_CONSUMER_MODE=find_package -DCMAKE_PREFIX_PATH=${work}/prefix
                            -DARGES_CONSUMER_COMPONENT=cgal_compiled
            --test-command consumer)
  set_tests_properties(package.find_package.cgal_compiled PROPERTIES
                       FIXTURES_REQUIRED arges_installed)
endif()
