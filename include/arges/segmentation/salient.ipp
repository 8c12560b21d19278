// arges/segmentation/salient.ipp: the definitions of salient.hpp. Included by salient.hpp when
// header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <numeric>

#include "arges/segmentation/salient.hpp"

namespace arges {

ARGES_INLINE salient_points salient::paper::operator()(const topology& t,
                                                       std::span<const double> pf) const {
  const auto n = static_cast<index_t>(t.vertex_count());
  salient_points out;
  out.radius = std::sqrt(opt.radius_area_factor * t.area);
  const auto [lo, hi] = std::minmax_element(pf.begin(), pf.end());
  const double floor = *lo + opt.min_relative_pf * (*hi - *lo);
  // (pf, vertex) ordering: a plateau of equal values yields one maximum, the smallest index.
  const auto above = [&](index_t a, index_t b) {
    return pf[a] > pf[b] || (pf[a] == pf[b] && a < b);
  };

  dijkstra_search<> search(t);
  for (index_t v = 0; v < n; ++v) {
    if (pf[v] < floor) continue;
    bool is_max = true;
    // The 1-ring rejects almost every vertex before a radius search is paid for.
    for (index_t s = t.vertex_offsets[v]; s < t.vertex_offsets[v + 1] && is_max; ++s)
      is_max = above(v, t.neighbors[s]);
    if (!is_max) continue;
    search.run(v, out.radius);
    for (index_t w : search.settled())
      if (w != v && !above(v, w)) {
        is_max = false;
        break;
      }
    if (is_max) out.points.push_back(v);
  }
  std::sort(out.points.begin(), out.points.end(), above);

  const std::size_t k = out.points.size();
  std::vector<std::vector<double>> d(k);
  double sum = 0;
  for (std::size_t i = 0; i < k; ++i) {
    search.run(out.points[i]);
    d[i].resize(k);
    for (std::size_t j = 0; j < k; ++j) d[i][j] = search.distance(out.points[j]);
    for (std::size_t j = 0; j < i; ++j) sum += d[i][j];
  }
  const double pairs = static_cast<double>(k * (k - 1) / 2);
  out.group_distance = k > 1 ? opt.group_factor * sum / pairs : 0;

  out.group.assign(k, -1);
  if (opt.linkage == grouping::representative) {
    // Points are sorted by decreasing pf: each representative precedes its members.
    std::vector<std::size_t> reps;
    for (std::size_t i = 0; i < k; ++i) {
      std::size_t best = k;
      for (std::size_t r : reps)
        if (d[i][r] < out.group_distance && (best == k || d[i][r] < d[i][best])) best = r;
      if (best == k) {
        out.group[i] = static_cast<int>(reps.size());
        reps.push_back(i);
        out.representatives.push_back(out.points[i]);
      } else {
        out.group[i] = out.group[best];
      }
    }
    return out;
  }
  // Union-find; the root of a group is its point of largest pf (the smallest position).
  std::vector<std::size_t> parent(k);
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (d[i][j] < out.group_distance) {
        const auto a = root(i), b = root(j);
        parent[std::max(a, b)] = std::min(a, b);
      }
  std::vector<int> group_of_root(k, -1);
  for (std::size_t i = 0; i < k; ++i) {
    const auto r = root(i);
    if (group_of_root[r] < 0) {
      group_of_root[r] = static_cast<int>(out.representatives.size());
      out.representatives.push_back(out.points[r]);
    }
    out.group[i] = group_of_root[r];
  }
  return out;
}

}  // namespace arges
