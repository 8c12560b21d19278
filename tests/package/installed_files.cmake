# cmake -DPREFIX=DIR -DWITH_CGAL=ON|OFF -DWITH_TOOL=ON|OFF -DWITH_COMPILED=1|0
# -DWITH_CORE_COMPILED=1|0 -P installed_files.cmake: the install holds the headers, the core's
# package files and the LICENSE; the cgal component's package files (arges::cgal defining
# ARGES_WITH_CGAL), the compiled libraries and the tool when they were built.
set(files include/arges/arges.hpp include/arges/math/norms.hpp
          include/arges/matching/arg_ground_distance.hpp include/arges/generate/holes.hpp
          include/arges/cgal/component.hpp include/arges/cgal/attributes/crsp.hpp
          share/cmake/arges/argesConfig.cmake share/cmake/arges/argesTargets.cmake
          share/doc/arges/LICENSE)
if(WITH_CGAL)
  list(APPEND files share/cmake/arges/argesCgalTargets.cmake)
endif()
if(WITH_TOOL)
  list(APPEND files bin/arges)
endif()
if(WITH_COMPILED)
  list(APPEND files lib/libarges_cgal_compiled.a)
endif()
if(WITH_CORE_COMPILED)
  list(APPEND files lib/libarges_compiled.a)
endif()
foreach(file ${files})
  if(NOT EXISTS "${PREFIX}/${file}")
    message(FATAL_ERROR "not installed: ${PREFIX}/${file}")
  endif()
endforeach()
if(WITH_CGAL)
  file(READ "${PREFIX}/share/cmake/arges/argesConfig.cmake" config)
  if(NOT config MATCHES "INTERFACE_LINK_LIBRARIES CGAL::CGAL")
    message(FATAL_ERROR "arges::cgal does not link CGAL::CGAL in the installed package")
  endif()
  # The headers of cgal/ stop with an #error without it (cgal/component.hpp).
  file(READ "${PREFIX}/share/cmake/arges/argesCgalTargets.cmake" targets)
  if(NOT targets MATCHES "INTERFACE_COMPILE_DEFINITIONS \"[^\"]*ARGES_WITH_CGAL")
    message(FATAL_ERROR "arges::cgal does not define ARGES_WITH_CGAL in the installed package")
  endif()
endif()
message(STATUS "installed: ${files}")
