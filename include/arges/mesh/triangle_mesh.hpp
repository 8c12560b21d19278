// arges/mesh/triangle_mesh.hpp: the concept of an indexed triangle mesh.
//
// An algorithm of arges reads a user's mesh through exactly four functions of
// `mesh_traits<M>`: the vertex count, the face count, a vertex's position and a face's three
// vertex indices (0-based, counter-clockwise seen from outside). The default traits call the
// members of the same names, so a user type models the concept by having them:
//
//   struct my_mesh {
//     std::size_t vertex_count() const;
//     std::size_t face_count() const;
//     Eigen::Vector3d position(std::size_t v) const;
//     std::array<std::size_t, 3> face(std::size_t f) const;
//   };
//
// Types that cannot have members added (CGAL::Surface_mesh, Eigen matrices) specialise
// `mesh_traits` instead: see mesh/eigen_mesh.hpp and cgal/surface_mesh.hpp.
#pragma once

#include <Eigen/Core>
#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>

namespace arges {

/// Index of a vertex, an edge or a face inside a `topology`. 32 bits: meshes of up to 2^31
/// elements, half the memory of size_t in the adjacency arrays.
using index_t = std::int32_t;

/// How arges reads a mesh type M. The primary template forwards to M's members, each function
/// only where M has that member with a usable result: so `triangle_mesh` checks the members
/// themselves, and a type without one is rejected where it is passed, not deep inside.
template <class M>
struct mesh_traits {
  static std::size_t vertex_count(const M& m)
    requires requires { { m.vertex_count() } -> std::convertible_to<std::size_t>; }
  {
    return m.vertex_count();
  }
  static std::size_t face_count(const M& m)
    requires requires { { m.face_count() } -> std::convertible_to<std::size_t>; }
  {
    return m.face_count();
  }
  static Eigen::Vector3d position(const M& m, std::size_t v)
    requires requires { { m.position(v) } -> std::convertible_to<Eigen::Vector3d>; }
  {
    return m.position(v);
  }
  static std::array<std::size_t, 3> face(const M& m, std::size_t f)
    requires requires { { m.face(f) } -> std::convertible_to<std::array<std::size_t, 3>>; }
  {
    return m.face(f);
  }
};

/// An indexed triangle mesh, read through `mesh_traits<M>`.
template <class M>
concept triangle_mesh = requires(const M& m, std::size_t i) {
  { mesh_traits<M>::vertex_count(m) } -> std::convertible_to<std::size_t>;
  { mesh_traits<M>::face_count(m) } -> std::convertible_to<std::size_t>;
  { mesh_traits<M>::position(m, i) } -> std::convertible_to<Eigen::Vector3d>;
  { mesh_traits<M>::face(m, i) } -> std::convertible_to<std::array<std::size_t, 3>>;
};

}  // namespace arges
