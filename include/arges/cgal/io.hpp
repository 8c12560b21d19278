// arges/cgal/io.hpp: reading meshes from OFF, OBJ, PLY and STL files, as CGAL types.
//
// Three levels, each built on the one before:
//   - `read_polygon_soup(path)`: the points and polygons as in the file, checked for what a
//     reader can see (file present and non-empty, known format, complete, every index in range,
//     every coordinate finite). The repair stage (cgal/repair.hpp) starts from here.
//   - `read_mesh(path)`: the same, triangulated, as an `eigen_mesh` (no topological check).
//   - `read_topology(path)`: `make_topology(read_mesh(path))`: a validated closed manifold, or
//     an `invalid_mesh` whose message starts with the path.
// `read_surface_mesh(path)` gives the validated mesh as a CGAL::Surface_mesh instead
// (cgal/surface_mesh.hpp: only what takes or returns a Surface_mesh includes it).
//
// The files are parsed by arges's own readers (arges/io/), not by CGAL's, which trust the
// file: they give the points and polygons CGAL's readers give, in the same order, and refuse
// with a message what CGAL's took without a word (docs/safety.md says what is refused).
// Every error is an `invalid_mesh` whose message starts with the path, names the defect and,
// when known, the line and the element: "m.off: unreadable: line 7: truncated file: ...".
// Read failures carry `mesh_defect::unreadable`, an empty file `empty`, a bad index
// `index_out_of_range`, a NaN or infinite coordinate `non_finite_coordinate`; any other
// exception while reading (memory exhausted) becomes an `unreadable` naming the file.
//
// Polygons with more than three vertices are triangulated by a fan from their first vertex
// when they are convex (the fan is then exact and deterministic) and rejected otherwise: a
// non-convex polygon needs a constrained triangulation whose result depends on the projection
// plane.
//
// A common OFF file of triangles (no comment, no colour) is parsed in one pass straight into
// the `eigen_mesh` (`io::parse_triangle_off`) and validated once; any other file goes through
// the soup. The cost of each path: docs/performance.md (bench_cgal_io).
//
// The definitions of the functions below are in io.ipp: included here (header-only, target
// arges::cgal), or compiled once into libarges_cgal_compiled (target arges::cgal_compiled,
// cgal/compiled.hpp).
#pragma once

#include "arges/cgal/component.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <variant>
#include <vector>

#include "arges/cgal/compiled.hpp"
#include "arges/error.hpp"
#include "arges/mesh/eigen_mesh.hpp"
#include "arges/mesh/topology.hpp"

namespace arges {

/// The CGAL point type of the soups and surface meshes arges reads (double coordinates).
using cgal_point = CGAL::Epick::Point_3;

/// Points and polygons as read from a file: polygons of any size (`triangulate` refuses fewer
/// than 3 vertices), 0-based indices into `points`, counter-clockwise seen from outside when
/// the file is right.
struct polygon_soup {
  std::vector<cgal_point> points;
  std::vector<std::vector<std::size_t>> polygons;
};

/// Reads the points and polygons of an OFF, OBJ, PLY or STL file (chosen by the extension,
/// case-insensitive; `io::read_mesh_soup`). Throws `invalid_mesh` (message "<path>: <defect>:
/// ...") when the file is missing, empty, of an unknown format, malformed or truncated, or has
/// an index out of range or a NaN or infinite coordinate. Polygons keep their size.
ARGES_CGAL_INLINE polygon_soup read_polygon_soup(const std::filesystem::path& path);

/// The triangles of `soup` as an `eigen_mesh`: triangles kept in order, convex polygons of
/// more vertices replaced in place by their fan from the first vertex. Throws `invalid_mesh`,
/// prefixed by `path` when given, on a polygon of fewer than 3 vertices (`degenerate_face`)
/// and on a non-convex polygon (`unreadable`).
ARGES_CGAL_INLINE eigen_mesh triangulate(const polygon_soup& soup,
                                         const std::filesystem::path& path = {});

/// Reads a triangle mesh (OFF, OBJ, PLY, STL) as an `eigen_mesh`, polygons triangulated as
/// `triangulate` does. Checks what `read_polygon_soup` checks, not the topology. A common OFF
/// file of triangles (`io::parse_triangle_off`) is parsed once, directly; any other file
/// goes through `read_polygon_soup`, with the same result.
ARGES_CGAL_INLINE eigen_mesh read_mesh(const std::filesystem::path& path);

/// Reads a mesh and builds its validated topology. Every `invalid_mesh`, of reading or of
/// validation, has its message prefixed by the path and keeps its defect:
/// "m.off: non-manifold edge: edge (3, 9) belongs to 4 faces (1, 2, 7, 8)".
ARGES_CGAL_INLINE topology read_topology(const std::filesystem::path& path);

namespace detail {
/// The file `path`, read once: its triangle mesh when it is a common OFF file of triangles
/// (`io::parse_triangle_off`), else its soup (`read_polygon_soup`'s checks, errors naming the
/// path). What `read_mesh` and `read_repaired` start from.
ARGES_CGAL_INLINE std::variant<eigen_mesh, polygon_soup> read_mesh_or_soup(
    const std::filesystem::path& path);
}  // namespace detail

}  // namespace arges

#ifndef ARGES_CGAL_COMPILED
#include "arges/cgal/io.ipp"
#endif
