// arges/cgal/surface_mesh.hpp: CGAL::Surface_mesh as an arges `triangle_mesh`, and the
// functions of file input that take or return one (`read_surface_mesh`, `to_surface_mesh`;
// the rest of file input, without Surface_mesh, is cgal/io.hpp).
//
// Vertices and faces are read by their indices, so the mesh must have no garbage (call
// `collect_garbage()` after removing elements); faces must be triangles.
//
// The definition of `read_surface_mesh` is in surface_mesh.ipp: included here (header-only,
// target arges::cgal), or compiled once into libarges_cgal_compiled (cgal/compiled.hpp).
#pragma once

#include "arges/cgal/component.hpp"

#include <CGAL/Surface_mesh.h>

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <filesystem>

#include "arges/cgal/compiled.hpp"
#include "arges/cgal/io.hpp"
#include "arges/mesh/triangle_mesh.hpp"

namespace arges {

template <class P>
struct mesh_traits<CGAL::Surface_mesh<P>> {
  using mesh = CGAL::Surface_mesh<P>;
  static std::size_t vertex_count(const mesh& m) { return m.number_of_vertices(); }
  static std::size_t face_count(const mesh& m) { return m.number_of_faces(); }
  static Eigen::Vector3d position(const mesh& m, std::size_t v) {
    const P& p = m.point(typename mesh::Vertex_index(static_cast<typename mesh::size_type>(v)));
    return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  }
  static std::array<std::size_t, 3> face(const mesh& m, std::size_t f) {
    std::array<std::size_t, 3> q{};
    int k = 0;
    const auto h = m.halfedge(typename mesh::Face_index(static_cast<typename mesh::size_type>(f)));
    for (auto v : CGAL::vertices_around_face(h, m)) {
      if (k == 3) break;  // not a triangle: the fourth vertex is ignored, validation never sees it
      q[k++] = static_cast<std::size_t>(v.idx());
    }
    return q;
  }
};

/// Reads and validates a mesh (as `read_topology`) and returns it as a CGAL::Surface_mesh
/// with the file's vertex and face order.
ARGES_CGAL_INLINE CGAL::Surface_mesh<cgal_point> read_surface_mesh(
    const std::filesystem::path& path);

/// A `triangle_mesh` as a CGAL::Surface_mesh, vertex i and face f keeping their indices.
/// Precondition: `mesh` is valid (make_topology accepts it), so that every face can be added.
template <triangle_mesh M>
CGAL::Surface_mesh<cgal_point> to_surface_mesh(const M& mesh) {
  using traits = mesh_traits<M>;
  using sm = CGAL::Surface_mesh<cgal_point>;
  sm out;
  const std::size_t nv = traits::vertex_count(mesh), nf = traits::face_count(mesh);
  out.reserve(static_cast<sm::size_type>(nv), static_cast<sm::size_type>(3 * nf / 2),
              static_cast<sm::size_type>(nf));
  for (std::size_t v = 0; v < nv; ++v) {
    const Eigen::Vector3d p = traits::position(mesh, v);
    out.add_vertex(cgal_point(p.x(), p.y(), p.z()));
  }
  for (std::size_t f = 0; f < nf; ++f) {
    const auto q = traits::face(mesh, f);
    out.add_face(sm::Vertex_index(static_cast<sm::size_type>(q[0])),
                 sm::Vertex_index(static_cast<sm::size_type>(q[1])),
                 sm::Vertex_index(static_cast<sm::size_type>(q[2])));
  }
  return out;
}

}  // namespace arges

#ifndef ARGES_CGAL_COMPILED
#include "arges/cgal/surface_mesh.ipp"
#endif
