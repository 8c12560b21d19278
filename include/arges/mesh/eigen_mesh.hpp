// arges/mesh/eigen_mesh.hpp: a triangle mesh as an Eigen V (#V x 3) / F (#F x 3) pair, as in
// libigl.
#pragma once

#include <Eigen/Core>

#include "arges/mesh/triangle_mesh.hpp"

namespace arges {

/// Vertices V (#V x 3, double) and faces F (#F x 3, 0-based vertex indices, counter-clockwise
/// seen from outside). A plain aggregate: `arges::eigen_mesh m{V, F};`.
struct eigen_mesh {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
};

template <>
struct mesh_traits<eigen_mesh> {
  static std::size_t vertex_count(const eigen_mesh& m) {
    return static_cast<std::size_t>(m.V.rows());
  }
  static std::size_t face_count(const eigen_mesh& m) {
    return static_cast<std::size_t>(m.F.rows());
  }
  static Eigen::Vector3d position(const eigen_mesh& m, std::size_t v) {
    return m.V.row(static_cast<Eigen::Index>(v)).transpose();
  }
  static std::array<std::size_t, 3> face(const eigen_mesh& m, std::size_t f) {
    const auto r = static_cast<Eigen::Index>(f);
    // A negative index_t becomes a huge one, which validation reports as out of range.
    return {static_cast<std::size_t>(m.F(r, 0)), static_cast<std::size_t>(m.F(r, 1)),
            static_cast<std::size_t>(m.F(r, 2))};
  }
};

static_assert(triangle_mesh<eigen_mesh>);

}  // namespace arges
