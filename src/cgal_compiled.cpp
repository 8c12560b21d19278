// src/cgal_compiled.cpp: libarges_cgal_compiled (target arges::cgal_compiled): the CGAL-heavy
// functions of the cgal component compiled once, for programs whose translation units then
// only declare them (cgal/compiled.hpp). ARGES_CGAL_COMPILED is defined for this file too, so
// the definitions below are ordinary (not inline) functions.
#include "arges/cgal/attributes/crsp.ipp"
#include "arges/cgal/attributes/mpeg7.ipp"
#include "arges/cgal/face_tracing.ipp"
#include "arges/cgal/generate/creature.ipp"
#include "arges/cgal/io.ipp"
#include "arges/cgal/repair.ipp"
#include "arges/cgal/surface_mesh.ipp"
