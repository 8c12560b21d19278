// arges/mesh/validate.ipp: the definitions of validate.hpp. Included by validate.hpp when
// header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include "arges/mesh/validate.hpp"

namespace arges {

ARGES_INLINE std::string detail::face_text(std::size_t f, const std::array<index_t, 3>& q) {
  return "face " + std::to_string(f) + " (" + std::to_string(q[0]) + ", " + std::to_string(q[1]) +
         ", " + std::to_string(q[2]) + ")";
}

ARGES_INLINE std::string detail::edge_text(const std::array<index_t, 2>& e) {
  return "edge (" + std::to_string(e[0]) + ", " + std::to_string(e[1]) + ")";
}

ARGES_INLINE void detail::check_counts(std::size_t nv, std::size_t nf) {
  if (nv == 0 || nf == 0)
    throw invalid_mesh(mesh_defect::empty, "empty mesh: " + std::to_string(nv) + " vertices, " +
                                               std::to_string(nf) + " faces");
  if (nv >= (std::size_t{1} << 31) || 3 * nf >= (std::size_t{1} << 31))
    throw invalid_mesh(mesh_defect::index_out_of_range, "mesh too large for 32-bit indices");
}

ARGES_INLINE void detail::check_positions(std::span<const Eigen::Vector3d> positions) {
  for (std::size_t v = 0; v < positions.size(); ++v)
    if (!positions[v].allFinite())
      throw invalid_mesh(mesh_defect::non_finite_coordinate,
                         "non-finite coordinate: vertex " + std::to_string(v) + " is (" +
                             std::to_string(positions[v].x()) + ", " +
                             std::to_string(positions[v].y()) + ", " +
                             std::to_string(positions[v].z()) + ")");
}

ARGES_INLINE std::array<index_t, 3> detail::checked_face(const std::array<std::size_t, 3>& q,
                                                         std::size_t f, std::size_t nv) {
  if (q[0] >= nv || q[1] >= nv || q[2] >= nv || q[0] == q[1] || q[1] == q[2] || q[0] == q[2])
    bad_face(q, f, nv);
  return {static_cast<index_t>(q[0]), static_cast<index_t>(q[1]), static_cast<index_t>(q[2])};
}

ARGES_INLINE bool detail::same_vertices(const std::array<index_t, 3>& a,
                                        const std::array<index_t, 3>& b) {
  auto x = a, y = b;
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  return x == y;
}

ARGES_INLINE void detail::check_fans_components_and_duplicates(
    std::span<const std::array<index_t, 3>> faces,
    std::span<const std::array<index_t, 3>> face_neighbors, std::span<const index_t> vertex_offsets,
    std::span<const index_t> neighbor_edge, std::span<const std::array<index_t, 2>> edge_faces) {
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
                             " form more than one fan (one fan has " + std::to_string(steps) + ")");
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
                       "several connected components: face 0 reaches " + std::to_string(reached) +
                           " of " + std::to_string(nf) + " faces (face " + std::to_string(other) +
                           " is in another component)");
  }
}

}  // namespace arges
