// arges/cgal/compiled.hpp: ARGES_CGAL_INLINE, how the CGAL-heavy functions of the cgal
// component are defined: header-only, or compiled once.
//
// The functions that instantiate CGAL's heavy packages (the readers, the repair, the creature
// mesher, the convex hull of the MPEG-7 attributes, the ray casting of CRSP) are not templates:
// each is declared in its header (io.hpp, surface_mesh.hpp, repair.hpp, generate/creature.hpp,
// attributes/mpeg7.hpp, attributes/crsp.hpp) and defined in the .ipp file beside it.
//   - Header-only (target arges::cgal, the default): the header includes its .ipp, the
//     functions are `inline`, and every translation unit that includes the header parses
//     those CGAL packages and compiles what it calls (docs/compile-times.md).
//   - Compiled (target arges::cgal_compiled, CMake option ARGES_BUILD_COMPILED): the target
//     defines ARGES_CGAL_COMPILED for its users, the headers only declare the functions, and
//     the library arges_cgal (src/cgal_compiled.cpp) compiles them once.
// Every translation unit of a program must see the same choice: link one of the two targets.
#pragma once

#include "arges/cgal/component.hpp"

#ifdef ARGES_CGAL_COMPILED
#define ARGES_CGAL_INLINE
#else
#define ARGES_CGAL_INLINE inline
#endif
