// arges/cgal/surface_mesh.ipp: the definition of cgal/surface_mesh.hpp's `read_surface_mesh`.
// Included by surface_mesh.hpp when header-only, by src/cgal_compiled.cpp otherwise.
#pragma once

#include "arges/cgal/io.ipp"
#include "arges/cgal/surface_mesh.hpp"

namespace arges {

ARGES_CGAL_INLINE CGAL::Surface_mesh<cgal_point> read_surface_mesh(
    const std::filesystem::path& path) {
  const eigen_mesh m = read_mesh(path);
  try {
    validate(m);
  } catch (const invalid_mesh& e) {
    throw invalid_mesh(e.defect(), path.string() + ": " + e.what());
  }
  return to_surface_mesh(m);
}

}  // namespace arges
