// arges/segmentation/merge_tree/superlevel_branches.ipp: the definitions of
// superlevel_branches.hpp. Included by superlevel_branches.hpp when header-only, by
// src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <algorithm>
#include <numeric>

#include "arges/segmentation/merge_tree/superlevel_branches.hpp"

namespace arges {

ARGES_INLINE std::vector<merge_tree_branch> superlevel_branches(const topology& t,
                                                                std::span<const double> f,
                                                                std::vector<index_t>* rank) {
  const auto n = static_cast<index_t>(t.vertex_count());
  std::vector<index_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](index_t a, index_t b) { return f[a] > f[b] || (f[a] == f[b] && a < b); });
  std::vector<index_t> parent(n, -1);  // union-find over processed vertices; -1: not yet
  std::vector<int> branch_of(n, -1);   // the branch owning each root
  const auto root = [&](index_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::vector<merge_tree_branch> out;
  std::vector<index_t> roots;
  for (index_t v : order) {
    roots.clear();
    for (index_t s = t.vertex_offsets[v]; s < t.vertex_offsets[v + 1]; ++s) {
      const index_t w = t.neighbors[s];
      if (parent[w] < 0) continue;
      const index_t r = root(w);
      if (std::find(roots.begin(), roots.end(), r) == roots.end()) roots.push_back(r);
    }
    parent[v] = v;
    if (roots.empty()) {
      branch_of[v] = static_cast<int>(out.size());
      out.push_back({.maximum = v});
      continue;
    }
    // The oldest component (highest maximum: the smallest branch number) survives.
    index_t keep = roots[0];
    for (index_t r : roots)
      if (branch_of[r] < branch_of[keep]) keep = r;
    for (index_t r : roots)
      if (r != keep) {
        auto& b = out[branch_of[r]];
        b.saddle = v;
        b.into = branch_of[keep];
        b.persistence = f[b.maximum] - f[v];
        parent[r] = keep;
      }
    parent[v] = keep;
  }
  if (!out.empty()) out[0].persistence = f[out[0].maximum] - f[order.back()];
  if (rank) {
    rank->assign(n, 0);
    for (index_t i = 0; i < n; ++i) (*rank)[order[i]] = i;
  }
  return out;
}

}  // namespace arges
