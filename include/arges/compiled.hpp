// arges/compiled.hpp: ARGES_INLINE, how the core's non-template functions are defined:
// header-only, or compiled once.
//
// The core's algorithms on a `topology` (the segmentations and their stages, the part
// geometry, the EMD solvers, the scores) are not templates. Each is declared in its header
// and defined in the .ipp file beside it.
//   - Header-only (target arges::arges, the default): the header includes its .ipp, the
//     functions are `inline`, and every translation unit that includes the header parses them
//     and instantiates what they use (Eigen's solvers, LEMON's graphs, oneTBB's loops):
//     `#include <arges/arges.hpp>` alone costs about twice the dependencies' own headers.
//   - Compiled (target arges::compiled, CMake option ARGES_BUILD_COMPILED): the target defines
//     ARGES_COMPILED for its users, the headers only declare the functions and include
//     neither LEMON nor oneTBB, and the library arges_compiled (src/compiled.cpp) compiles
//     them once (docs/compile-times.md).
// Every translation unit of a program must see the same choice: link one of the two targets.
// The cgal component does the same with ARGES_CGAL_COMPILED (cgal/compiled.hpp).
#pragma once

#ifdef ARGES_COMPILED
#define ARGES_INLINE
#else
#define ARGES_INLINE inline
#endif
