// arges/geodesic/iso_contour.ipp: the definitions of iso_contour.hpp. Included by iso_contour.hpp
// when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include "arges/geodesic/iso_contour.hpp"

namespace arges {

ARGES_INLINE double iso_segment_length(const topology& t, const std::array<index_t, 3>& q,
                                       std::span<const double> f, double level) {
  Eigen::Vector3d p[2];
  int m = 0;
  for (int e = 0; e < 3 && m < 2; ++e) {
    const index_t a = q[e], b = q[(e + 1) % 3];
    if ((f[a] < level) != (f[b] < level)) {
      const double u = (level - f[a]) / (f[b] - f[a]);
      p[m++] = t.positions[a] + u * (t.positions[b] - t.positions[a]);
    }
  }
  return m == 2 ? (p[1] - p[0]).norm() : 0.0;
}

ARGES_INLINE std::vector<contour_loop> iso_contours(const topology& t, std::span<const double> f,
                                                    double level) {
  const std::size_t ne = t.edge_count();
  const auto crosses = [&](index_t e) {
    const auto [a, b] = t.edge_vertices[e];
    return (f[a] < level) != (f[b] < level);
  };
  std::vector<char> used(ne, 0);
  std::vector<contour_loop> loops;
  for (index_t e0 = 0; e0 < static_cast<index_t>(ne); ++e0) {
    if (used[e0] || !crosses(e0)) continue;
    contour_loop loop;
    index_t e = e0, face = t.edge_faces[e0][0];
    do {
      used[e] = 1;
      loop.edges.push_back(e);
      const auto [a, b] = t.edge_vertices[e];
      const double s = (level - f[a]) / (f[b] - f[a]);
      loop.points.push_back(t.positions[a] + s * (t.positions[b] - t.positions[a]));
      // The other crossed edge of `face`, then step across it to the next face.
      index_t next = -1;
      for (index_t g : t.face_edges[face])
        if (g != e && crosses(g)) next = g;
      e = next;
      face = t.edge_faces[e][0] == face ? t.edge_faces[e][1] : t.edge_faces[e][0];
    } while (e != e0);
    for (std::size_t i = 0; i < loop.points.size(); ++i)
      loop.perimeter += (loop.points[(i + 1) % loop.points.size()] - loop.points[i]).norm();
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace arges
