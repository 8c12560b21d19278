// arges/segmentation/merge_tree/thin_wall.ipp: the definitions of thin_wall.hpp. Included by
// thin_wall.hpp when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include "arges/segmentation/merge_tree/thin_wall.hpp"

namespace arges {

ARGES_INLINE std::vector<char> thin_wall_sides(const topology& t, std::span<const int> region_of,
                                               int regions, const thin_wall_options& opt) {
  const std::size_t count = static_cast<std::size_t>(std::max(regions, 0));
  std::vector<char> side(count, 0);
  const std::size_t n = t.vertex_count();
  if (count == 0 || !(opt.thickness > 0) || n == 0) return side;
  // The regions' vertices and areas; a region below the least area is no side.
  std::vector<std::vector<index_t>> members(count);
  std::vector<double> area(count, 0.0);
  for (std::size_t v = 0; v < n; ++v) {
    const int g = region_of[v];
    if (g < 0 || g >= regions) continue;
    members[static_cast<std::size_t>(g)].push_back(static_cast<index_t>(v));
    area[static_cast<std::size_t>(g)] += t.vertex_areas[v];
  }
  bool any = false;
  for (std::size_t g = 0; g < count; ++g) any |= area[g] > 0 && area[g] >= opt.min_area * t.area;
  if (!any) return side;

  // Area-weighted vertex normals.
  std::vector<Eigen::Vector3d> normal(n, Eigen::Vector3d::Zero());
  for (std::size_t f = 0; f < t.face_count(); ++f) {
    const Eigen::Vector3d w = t.face_areas[f] * t.face_normal(static_cast<index_t>(f));
    for (index_t v : t.faces[f]) normal[v] += w;
  }
  for (auto& v : normal) v.normalize();
  // The grid: vertices sorted by cell, cells `thickness` wide from the box's corner (at least
  // 1e-5 of its diagonal, so that the cell keys stay far from overflow), and each cell's run.
  const Eigen::Vector3d origin = t.bounding_box.min();
  const double cell = std::max(opt.thickness, 1e-5 * t.bounding_box.diagonal().norm());
  const Eigen::Vector3d extent = t.bounding_box.sizes() / cell;
  const std::array<std::int64_t, 3> dims{static_cast<std::int64_t>(extent.x()) + 1,
                                         static_cast<std::int64_t>(extent.y()) + 1,
                                         static_cast<std::int64_t>(extent.z()) + 1};
  const auto cell_of = [&](const Eigen::Vector3d& p) {
    std::array<std::int64_t, 3> c{};
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp(static_cast<std::int64_t>((p[k] - origin[k]) / cell), std::int64_t{0},
                        dims[k] - 1);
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
  std::unordered_map<std::int64_t, std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && vertex_key[order[j]] == vertex_key[order[i]]) ++j;
    runs.emplace(vertex_key[order[i]], std::make_pair(i, j));
    i = j;
  }

  const double limit = opt.thickness * opt.thickness;
  const auto against = [&](index_t v, int g) {
    const auto c = cell_of(t.positions[v]);
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const std::array<std::int64_t, 3> d{c[0] + dx, c[1] + dy, c[2] + dz};
          if (d[0] < 0 || d[1] < 0 || d[2] < 0 || d[0] >= dims[0] || d[1] >= dims[1] ||
              d[2] >= dims[2])
            continue;
          const auto it = runs.find(key(d));
          if (it == runs.end()) continue;
          for (std::size_t i = it->second.first; i < it->second.second; ++i) {
            const index_t w = order[i];
            if (region_of[w] != g && normal[w].dot(normal[v]) < -0.5 &&
                (t.positions[w] - t.positions[v]).squaredNorm() < limit)
              return true;
          }
        }
    return false;
  };
  for (std::size_t g = 0; g < count; ++g) {
    if (!(area[g] > 0) || area[g] < opt.min_area * t.area) continue;
    // Stop as soon as the share is reached, or can no longer be.
    const double needed = opt.share * area[g];
    double found = 0, left = area[g];
    for (index_t v : members[g]) {
      left -= t.vertex_areas[v];
      if (against(v, static_cast<int>(g))) found += t.vertex_areas[v];
      if (found >= needed || found + left < needed) break;
    }
    side[g] = found >= needed;
  }
  return side;
}

}  // namespace arges
