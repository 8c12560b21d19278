# The Python module `arges` (pybind11, numpy in and out): one translation unit over the library's
# headers, linking the compiled CGAL functions. The build leaves the module and its type stubs
# in build/python (PYTHONPATH=build/python python3 -c "import arges"); the install puts them in
# ARGES_PYTHON_INSTALL_DIR.
# NO_EXTRAS: no link-time optimisation, which doubles the build for no measured gain and
# brings GCC's false -Wstringop-overflow warnings at link time.
pybind11_add_module(arges_python MODULE NO_EXTRAS arges_module.cpp)
set_target_properties(arges_python PROPERTIES OUTPUT_NAME arges
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(arges_python PRIVATE arges::cgal_compiled)
arges_warnings(arges_python)

# The stubs beside the module, so that editors and type checkers find them in build/python.
# Copied whenever they change, the module rebuilt or not.
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/python/arges.pyi
                   COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/arges.pyi
                           ${PROJECT_BINARY_DIR}/python/arges.pyi
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/arges.pyi)
add_custom_target(arges_python_stubs DEPENDS ${PROJECT_BINARY_DIR}/python/arges.pyi)
add_dependencies(arges_python arges_python_stubs)

# Where `cmake --install` puts the module, under the prefix: lib/python3.X/dist-packages for
# Debian's Python (with the default prefix /usr/local, a folder on its sys.path),
# lib/python3.X/site-packages for another.
if(Python_SITEARCH MATCHES "dist-packages")
  set(arges_python_dir lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
else()
  set(arges_python_dir lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages)
endif()
set(ARGES_PYTHON_INSTALL_DIR ${arges_python_dir} CACHE STRING
    "Where the Python module is installed, relative to CMAKE_INSTALL_PREFIX")
if(ARGES_INSTALL)
  install(TARGETS arges_python LIBRARY DESTINATION ${ARGES_PYTHON_INSTALL_DIR})
  install(FILES arges.pyi DESTINATION ${ARGES_PYTHON_INSTALL_DIR})
endif()

# The module's tests (tests/python), with pytest, against the tool's results on the same meshes.
if(ARGES_BUILD_TESTS)
  # The tool is defined after this folder (examples/): looked up when generating.
  set(arges_tool_file $<$<TARGET_EXISTS:arges_tool>:$<TARGET_FILE:arges_tool>>)
  set(tests ${PROJECT_SOURCE_DIR}/tests/python)
  add_test(NAME python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${tests}
                   --ignore=${tests}/test_dask.py)
  # examples/python/index_with_dask.py on a local cluster of 2 workers (skipped without Debian's
  # python3-distributed).
  add_test(NAME python.dask
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs
                   ${tests}/test_dask.py)
  # The installed module and its stubs, imported from the install folder.
  if(ARGES_INSTALL)
    add_test(NAME python.install
             COMMAND bash ${tests}/install_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/install_test ${ARGES_PYTHON_INSTALL_DIR}
                     ${Python_EXECUTABLE})
  endif()
  # `pip install .` and `pip wheel .` in a fresh virtual environment (pyproject.toml).
  add_test(NAME python.pip_install
           COMMAND bash ${tests}/pip_install_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/pip_install_test ${Python_EXECUTABLE})
  foreach(t pytest dask)
    set_tests_properties(python.${t} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ARGES_TOOL=${arges_tool_file};ARGES_PSB_DIR=${ARGES_PSB_DIR};ARGES_TEST_DIR=${CMAKE_CURRENT_BINARY_DIR}/${t}_work")
  endforeach()
endif()
