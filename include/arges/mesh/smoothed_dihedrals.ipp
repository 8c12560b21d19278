// arges/mesh/smoothed_dihedrals.ipp: the definitions of smoothed_dihedrals.hpp. Included by
// smoothed_dihedrals.hpp when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <utility>
#include <vector>

#include "arges/mesh/smoothed_dihedrals.hpp"

namespace arges {

ARGES_INLINE std::vector<double> smoothed_dihedrals(const topology& t, int steps) {
  if (steps <= 0) return {t.edge_dihedral.begin(), t.edge_dihedral.end()};
  const std::size_t n = t.vertex_count();
  std::vector<Eigen::Vector3d> p(t.positions.begin(), t.positions.end()), next(n);
  for (int step = 0; step < steps; ++step) {
    for (std::size_t v = 0; v < n; ++v) {
      const index_t begin = t.vertex_offsets[v], end = t.vertex_offsets[v + 1];
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (index_t k = begin; k < end; ++k) sum += p[t.neighbors[k]];
      next[v] = end > begin ? Eigen::Vector3d(0.5 * p[v] + 0.5 * sum / double(end - begin)) : p[v];
    }
    p.swap(next);
  }
  const auto normal = [&](index_t f) {
    const auto& q = t.faces[f];
    const Eigen::Vector3d c = (p[q[1]] - p[q[0]]).cross(p[q[2]] - p[q[0]]);
    const double length = c.norm();
    return length > 0 ? Eigen::Vector3d(c / length) : Eigen::Vector3d::Zero();
  };
  std::vector<double> angles(t.edge_count());
  for (std::size_t e = 0; e < t.edge_count(); ++e) angles[e] = detail::edge_dihedral(t, e, p, normal);
  return angles;
}

}  // namespace arges
