// arges/geodesic/iso_contour.ipp: the definitions of iso_contour.hpp. Included by iso_contour.hpp
// when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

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

ARGES_INLINE double loop_aspect(const contour_loop& loop) {
  const std::size_t n = loop.points.size();
  if (!(loop.perimeter > 0) || n < 3) return 0;
  // Each segment's length, split between its two points.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d moments = Eigen::Matrix3d::Zero();
  double total = 0;
  std::vector<double> weight(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double l = (loop.points[(i + 1) % n] - loop.points[i]).norm();
    weight[i] += 0.5 * l;
    weight[(i + 1) % n] += 0.5 * l;
  }
  for (std::size_t i = 0; i < n; ++i) {
    mean += weight[i] * loop.points[i];
    total += weight[i];
  }
  mean /= total;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d d = loop.points[i] - mean;
    moments += weight[i] * d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(moments, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d l = solver.eigenvalues();  // increasing
  return l(2) > 0 ? std::sqrt(std::max(l(1), 0.0) / l(2)) : 0.0;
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
