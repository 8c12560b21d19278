// arges/cgal/component.hpp: the guard of the cgal component, included first by every header of
// include/arges/cgal/.
//
// The headers of cgal/ need CGAL (headers and libraries); the CMake target arges::cgal (the
// `cgal` component of the installed package, find_package(arges COMPONENTS cgal)) brings it
// and defines ARGES_WITH_CGAL for its users. A program built on the core alone (arges::arges)
// that includes one of them stops here, at compile time, instead of compiling CGAL's code and
// failing to link. Without CMake: give CGAL to the compiler and linker and define
// ARGES_WITH_CGAL.
#pragma once

#ifndef ARGES_WITH_CGAL
#error "arges: this header belongs to the arges cgal component (include/arges/cgal/): link the CMake target arges::cgal (find_package(arges COMPONENTS cgal)), which defines ARGES_WITH_CGAL; arges::arges is the core, without CGAL"
#endif
