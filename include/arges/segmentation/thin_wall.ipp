// arges/segmentation/thin_wall.ipp: the definitions of thin_wall.hpp. Included by
// thin_wall.hpp when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <span>
#include <vector>

#include "arges/segmentation/thin_wall.hpp"

namespace arges {

ARGES_INLINE std::vector<double> thin_wall_shares(const topology& t,
                                                  std::span<const int> region_of, int regions,
                                                  double thickness) {
  std::vector<double> share(static_cast<std::size_t>(std::max(regions, 0)), 0.0);
  const std::size_t n = t.vertex_count();
  if (regions <= 0 || !(thickness > 0) || n == 0) return share;
  // Area-weighted vertex normals.
  std::vector<Eigen::Vector3d> normal(n, Eigen::Vector3d::Zero());
  for (std::size_t f = 0; f < t.face_count(); ++f) {
    const Eigen::Vector3d w = t.face_areas[f] * t.face_normal(static_cast<index_t>(f));
    for (index_t v : t.faces[f]) normal[v] += w;
  }
  for (auto& v : normal) v.normalize();
  // The grid: vertices sorted by cell, cells `thickness` wide from the box's corner (at
  // least 1e-5 of its diagonal, so that the cell keys stay far from overflow).
  const Eigen::Vector3d origin = t.bounding_box.min();
  const double cell = std::max(thickness, 1e-5 * t.bounding_box.diagonal().norm());
  const Eigen::Vector3d extent = t.bounding_box.sizes() / cell;
  const std::array<std::int64_t, 3> dims{static_cast<std::int64_t>(extent.x()) + 1,
                                         static_cast<std::int64_t>(extent.y()) + 1,
                                         static_cast<std::int64_t>(extent.z()) + 1};
  const auto cell_of = [&](const Eigen::Vector3d& p) {
    std::array<std::int64_t, 3> c{};
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp(static_cast<std::int64_t>((p[k] - origin[k]) / cell),
                        std::int64_t{0}, dims[k] - 1);
    return c;
  };
  const auto key = [&](const std::array<std::int64_t, 3>& c) {
    return (c[2] * dims[1] + c[1]) * dims[0] + c[0];
  };
  std::vector<std::int64_t> vertex_key(n);
  for (std::size_t v = 0; v < n; ++v) vertex_key[v] = key(cell_of(t.positions[v]));
  std::vector<index_t> order(n);
  std::iota(order.begin(), order.end(), index_t{0});
  std::sort(order.begin(), order.end(), [&](index_t a, index_t b) {
    return vertex_key[a] < vertex_key[b] || (vertex_key[a] == vertex_key[b] && a < b);
  });
  std::vector<std::int64_t> sorted_keys(n);
  for (std::size_t i = 0; i < n; ++i) sorted_keys[i] = vertex_key[order[i]];

  std::vector<double> area(share.size(), 0.0);
  const double limit = thickness * thickness;
  for (std::size_t v = 0; v < n; ++v) {
    const int g = region_of[v];
    if (g < 0 || g >= regions) continue;
    area[static_cast<std::size_t>(g)] += t.vertex_areas[v];
    const auto c = cell_of(t.positions[v]);
    bool against = false;
    for (std::int64_t dz = -1; dz <= 1 && !against; ++dz)
      for (std::int64_t dy = -1; dy <= 1 && !against; ++dy)
        for (std::int64_t dx = -1; dx <= 1 && !against; ++dx) {
          const std::array<std::int64_t, 3> d{c[0] + dx, c[1] + dy, c[2] + dz};
          if (d[0] < 0 || d[1] < 0 || d[2] < 0 || d[0] >= dims[0] || d[1] >= dims[1] ||
              d[2] >= dims[2])
            continue;
          const auto [lo, hi] = std::equal_range(sorted_keys.begin(), sorted_keys.end(), key(d));
          for (auto it = lo; it != hi && !against; ++it) {
            const index_t w = order[static_cast<std::size_t>(it - sorted_keys.begin())];
            against = region_of[w] != g && normal[w].dot(normal[v]) < -0.5 &&
                      (t.positions[w] - t.positions[v]).squaredNorm() < limit;
          }
        }
    if (against) share[static_cast<std::size_t>(g)] += t.vertex_areas[v];
  }
  for (std::size_t g = 0; g < share.size(); ++g)
    share[g] = area[g] > 0 ? share[g] / area[g] : 0.0;
  return share;
}

}  // namespace arges
