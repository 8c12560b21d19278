# Finds arges' dependencies; shared by the build tree and the installed argesConfig.cmake.
include(CMakeFindDependencyMacro)
include(GNUInstallDirs)

find_dependency(Eigen3 3.3 NO_MODULE)
find_dependency(TBB)

# LEMON 1.3.1 ships no target, only variables (docs/design.md): wrap it in an IMPORTED target.
# Preflow on double capacities needs lemon::Tolerance<double>::def_epsilon from the library.
if(NOT TARGET arges::lemon)
  find_package(LEMON QUIET NAMES LEMON lemon)
  find_path(ARGES_LEMON_INCLUDE_DIR lemon/preflow.h HINTS ${LEMON_INCLUDE_DIR})
  find_library(ARGES_LEMON_LIBRARY NAMES lemon HINTS ${LEMON_LIBRARY})
  if(NOT ARGES_LEMON_INCLUDE_DIR OR NOT ARGES_LEMON_LIBRARY)
    message(FATAL_ERROR "arges: LEMON not found (Debian: apt-get install liblemon-dev)")
  endif()
  add_library(arges::lemon INTERFACE IMPORTED)
  target_include_directories(arges::lemon INTERFACE ${ARGES_LEMON_INCLUDE_DIR})
  target_link_libraries(arges::lemon INTERFACE ${ARGES_LEMON_LIBRARY})
endif()

# CGAL only for arges::cgal: the build tree asks for it with ARGES_WITH_CGAL; the installed
# package only for its `cgal` component (argesConfig.cmake).
if(ARGES_WITH_CGAL)
  find_package(CGAL REQUIRED)
endif()
