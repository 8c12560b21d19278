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
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "arges/error.hpp"
#include "arges/mesh/triangle_mesh.hpp"

namespace arges {

namespace detail {

inline std::string face_text(std::size_t f, const std::array<index_t, 3>& q) {
  return "face " + std::to_string(f) + " (" + std::to_string(q[0]) + ", " +
         std::to_string(q[1]) + ", " + std::to_string(q[2]) + ")";
}

inline std::string edge_text(const std::array<index_t, 2>& e) {
  return "edge (" + std::to_string(e[0]) + ", " + std::to_string(e[1]) + ")";
}

// The checks of the mesh's elements, in the order make_topology runs them as it reads the mesh:
// the counts, every position, then each face (its indices, before narrowing to index_t).
inline void check_counts(std::size_t nv, std::size_t nf) {
  if (nv == 0 || nf == 0)
    throw invalid_mesh(mesh_defect::empty, "empty mesh: " + std::to_string(nv) +
                                               " vertices, " + std::to_string(nf) + " faces");
  if (nv >= (std::size_t{1} << 31) || 3 * nf >= (std::size_t{1} << 31))
    throw invalid_mesh(mesh_defect::index_out_of_range, "mesh too large for 32-bit indices");
}

inline void check_positions(std::span<const Eigen::Vector3d> positions) {
  for (std::size_t v = 0; v < positions.size(); ++v)
    if (!positions[v].allFinite())
      throw invalid_mesh(mesh_defect::non_finite_coordinate,
                         "non-finite coordinate: vertex " + std::to_string(v) + " is (" +
                             std::to_string(positions[v].x()) + ", " +
                             std::to_string(positions[v].y()) + ", " +
                             std::to_string(positions[v].z()) + ")");
}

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
inline std::array<index_t, 3> checked_face(const std::array<std::size_t, 3>& q, std::size_t f,
                                           std::size_t nv) {
  if (q[0] >= nv || q[1] >= nv || q[2] >= nv || q[0] == q[1] || q[1] == q[2] || q[0] == q[2])
    bad_face(q, f, nv);
  return {static_cast<index_t>(q[0]), static_cast<index_t>(q[1]), static_cast<index_t>(q[2])};
}

[[noreturn]] inline void degenerate_area(std::size_t f, const std::array<index_t, 3>& q) {
  throw invalid_mesh(mesh_defect::degenerate_face,
                     "degenerate face: " + face_text(f, q) + " has zero area");
}

[[noreturn]] inline void open_edge(const std::array<index_t, 2>& e, index_t f) {
  throw invalid_mesh(mesh_defect::open_boundary, "open boundary: " + edge_text(e) +
                                                     " belongs to one face only (" +
                                                     std::to_string(f) + ")");
}

inline bool same_vertices(const std::array<index_t, 3>& a, const std::array<index_t, 3>& b) {
  auto x = a, y = b;
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  return x == y;
}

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
inline void check_fans_components_and_duplicates(
    std::span<const std::array<index_t, 3>> faces,
    std::span<const std::array<index_t, 3>> face_neighbors,
    std::span<const index_t> vertex_offsets, std::span<const index_t> neighbor_edge,
    std::span<const std::array<index_t, 2>> edge_faces) {
  const std::size_t nf = faces.size();
  // Face g across side k of f shares that side's two vertices: the same three vertices iff
  // it also holds the corner of f opposite the side.
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const index_t g = face_neighbors[f][k];
      const index_t opposite = faces[f][(k + 2) % 3];
      if (g > static_cast<index_t>(f) &&
          std::find(faces[g].begin(), faces[g].end(), opposite) != faces[g].end())
        duplicated(static_cast<index_t>(f), g, faces);
    }

  const std::size_t nv = vertex_offsets.size() - 1;
  for (std::size_t v = 0; v < nv; ++v) {
    // With two faces on every edge, a vertex has as many faces as edges.
    const index_t degree = vertex_offsets[v + 1] - vertex_offsets[v];
    if (degree == 0)
      throw invalid_mesh(mesh_defect::unreferenced_vertex,
                         "unreferenced vertex: vertex " + std::to_string(v) + " is in no face");
    // Walk the fan of v from its last face: cross the edge that ends at v to the next face.
    index_t start = 0;
    for (index_t slot = vertex_offsets[v]; slot < vertex_offsets[v + 1]; ++slot)
      for (index_t g : edge_faces[neighbor_edge[slot]]) start = std::max(start, g);
    index_t f = start, steps = 0;
    do {
      int k = 0;
      while (faces[f][k] != static_cast<index_t>(v)) ++k;
      f = face_neighbors[f][(k + 2) % 3];
      ++steps;
    } while (f != start && steps <= degree);
    if (steps != degree)
      throw invalid_mesh(mesh_defect::non_manifold_vertex,
                         "non-manifold vertex: the " + std::to_string(degree) +
                             " faces around vertex " + std::to_string(v) +
                             " form more than one fan (one fan has " + std::to_string(steps) +
                             ")");
  }

  std::vector<char> seen(nf, 0);
  std::vector<index_t> stack{0};
  seen[0] = 1;
  std::size_t reached = 1;
  while (!stack.empty()) {
    const index_t f = stack.back();
    stack.pop_back();
    for (index_t g : face_neighbors[f])
      if (!seen[g]) {
        seen[g] = 1;
        ++reached;
        stack.push_back(g);
      }
  }
  if (reached != nf) {
    std::size_t other = 0;
    while (seen[other]) ++other;
    throw invalid_mesh(mesh_defect::several_components,
                       "several connected components: face 0 reaches " +
                           std::to_string(reached) + " of " + std::to_string(nf) +
                           " faces (face " + std::to_string(other) +
                           " is in another component)");
  }
}

}  // namespace detail

}  // namespace arges
