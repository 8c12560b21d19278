// arges/mesh/validate.hpp: the checks that make a mesh safe for every later stage.
//
// arges works on single closed, consistently oriented 2-manifolds with finite coordinates and
// non-degenerate faces, the objects the paper's segmentation is defined on (section 3.1).
// `make_topology` runs these checks as it builds the adjacency, so a mesh is validated exactly
// once; `validate(mesh)` (mesh/topology.hpp) runs them alone. Each throws `invalid_mesh` naming
// the defect and the vertices or faces where it is (0-based indices, as in the file).
//
// Several connected components are rejected rather than reduced to the largest: dropping
// geometry silently would change retrieval results, and a user who wants the largest component
// asks the repair stage for it (cgal/repair.hpp), which says what it removed.
// Definitions: validate.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/error.hpp"
#include "arges/mesh/triangle_mesh.hpp"

namespace arges {

namespace detail {

std::string face_text(std::size_t f, const std::array<index_t, 3>& q);

std::string edge_text(const std::array<index_t, 2>& e);

// The checks of the mesh's elements, in the order make_topology runs them as it reads the mesh:
// the counts, every position, then each face (its indices, before narrowing to index_t).
void check_counts(std::size_t nv, std::size_t nf);

void check_positions(std::span<const Eigen::Vector3d> positions);

[[noreturn]] inline void bad_face(const std::array<std::size_t, 3>& q, std::size_t f,
                                  std::size_t nv) {
  for (int k = 0; k < 3; ++k)
    if (q[k] >= nv)
      throw invalid_mesh(mesh_defect::index_out_of_range,
                         "face index out of range: face " + std::to_string(f) +
                             " names vertex " + std::to_string(static_cast<long long>(q[k])) +
                             " of " + std::to_string(nv));
  throw invalid_mesh(mesh_defect::degenerate_face,
                     "degenerate face: face " + std::to_string(f) + " repeats a vertex (" +
                         std::to_string(q[0]) + ", " + std::to_string(q[1]) + ", " +
                         std::to_string(q[2]) + ")");
}

// Face `f` of a mesh of `nv` vertices, checked and narrowed to index_t. The messages are built
// out of line (bad_face): this runs once per face.
std::array<index_t, 3> checked_face(const std::array<std::size_t, 3>& q, std::size_t f,
                                    std::size_t nv);

[[noreturn]] inline void degenerate_area(std::size_t f, const std::array<index_t, 3>& q) {
  throw invalid_mesh(mesh_defect::degenerate_face,
                     "degenerate face: " + face_text(f, q) + " has zero area");
}

[[noreturn]] inline void open_edge(const std::array<index_t, 2>& e, index_t f) {
  throw invalid_mesh(mesh_defect::open_boundary, "open boundary: " + edge_text(e) +
                                                     " belongs to one face only (" +
                                                     std::to_string(f) + ")");
}

bool same_vertices(const std::array<index_t, 3>& a, const std::array<index_t, 3>& b);

[[noreturn]] inline void duplicated(index_t f, index_t g,
                                    std::span<const std::array<index_t, 3>> fs) {
  throw invalid_mesh(mesh_defect::duplicated_face, "duplicated face: " + face_text(f, fs[f]) +
                                                       " and " + face_text(g, fs[g]) +
                                                       " have the same vertices");
}

[[noreturn]] inline void non_manifold_edge(const std::array<index_t, 2>& e,
                                           std::span<const index_t> on_edge,
                                           std::span<const std::array<index_t, 3>> fs) {
  for (std::size_t i = 0; i < on_edge.size(); ++i)
    for (std::size_t j = i + 1; j < on_edge.size(); ++j)
      if (same_vertices(fs[on_edge[i]], fs[on_edge[j]])) duplicated(on_edge[i], on_edge[j], fs);
  std::string list;
  for (index_t f : on_edge) list += (list.empty() ? "" : ", ") + std::to_string(f);
  throw invalid_mesh(mesh_defect::non_manifold_edge,
                     "non-manifold edge: " + edge_text(e) + " belongs to " +
                         std::to_string(on_edge.size()) + " faces (" + list + ")");
}

[[noreturn]] inline void same_direction(const std::array<index_t, 2>& e, index_t f, index_t g,
                                        std::span<const std::array<index_t, 3>> fs) {
  if (same_vertices(fs[f], fs[g])) duplicated(f, g, fs);
  throw invalid_mesh(mesh_defect::inconsistent_orientation,
                     "inconsistent orientation: " + face_text(f, fs[f]) + " and " +
                         face_text(g, fs[g]) + " traverse " + edge_text(e) +
                         " in the same direction");
}

[[noreturn]] inline void inside_out(double volume) {
  throw invalid_mesh(mesh_defect::inside_out,
                     "inside out: the faces are consistently oriented but point inwards (enclosed "
                     "volume " + std::to_string(volume) + ")");
}

// After the edges are paired (every edge has two faces, traversed in opposite directions) and
// the vertex graph is built: two faces on the same three vertices with opposite orientation
// (a closed "pillow"), a vertex with no face, a vertex whose faces form several fans, and
// several connected components.
void check_fans_components_and_duplicates(std::span<const std::array<index_t, 3>> faces,
                                          std::span<const std::array<index_t, 3>> face_neighbors,
                                          std::span<const index_t> vertex_offsets,
                                          std::span<const index_t> neighbor_edge,
                                          std::span<const std::array<index_t, 2>> edge_faces);

}  // namespace detail

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/mesh/validate.ipp"
#endif
