# Installs the headers, the targets (one export set per component), the package files, the
# LICENSE and, when it is built, the arges tool.
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(config_dir ${CMAKE_INSTALL_DATADIR}/cmake/arges)
install(TARGETS arges EXPORT argesTargets)
if(TARGET arges_compiled)
  install(TARGETS arges_compiled EXPORT argesTargets)
endif()
install(EXPORT argesTargets NAMESPACE arges:: DESTINATION ${config_dir})
if(ARGES_WITH_CGAL)
  install(TARGETS arges_cgal EXPORT argesCgalTargets)
  if(TARGET arges_cgal_compiled)
    install(TARGETS arges_cgal_compiled EXPORT argesCgalTargets)
  endif()
  install(EXPORT argesCgalTargets NAMESPACE arges:: DESTINATION ${config_dir})
endif()
if(TARGET arges_tool)
  install(TARGETS arges_tool)
endif()
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/arges)
configure_package_config_file(cmake/argesConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/argesConfig.cmake INSTALL_DESTINATION ${config_dir})
# Header-only, the version file does not depend on the architecture; with the compiled
# libraries (arges::compiled, arges::cgal_compiled) it does.
if(TARGET arges_compiled)
  set(arch_independent)
else()
  set(arch_independent ARCH_INDEPENDENT)
endif()
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/argesConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ${arch_independent})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/argesConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/argesConfigVersion.cmake
              cmake/argesDependencies.cmake
        DESTINATION ${config_dir})
