// arges/segmentation/superlevel_branches.hpp: the merge tree of a vertex function's
// superlevel sets, as one branch per maximum (persistence, elder rule).
//
//   std::vector<arges::index_t> rank;
//   const auto branches = arges::superlevel_branches(t, f, &rank);
//
// Sweep a level c down from max f: each maximum starts a component of {f > c}; where two
// components meet (a saddle) the one of the lower maximum dies into the other, and its
// persistence is f(maximum) - f(saddle). Union-find over the vertices in descending order:
// O(V log V) for the sort, nearly linear after. The segmentations of merge_tree.hpp (the limbs)
// and core_neck.hpp (the core's ends) read it.
#pragma once

#include <algorithm>
#include <numeric>
#include <span>
#include <vector>

#include "arges/mesh/topology.hpp"

namespace arges {

/// One maximum of a vertex function in the merge tree of its superlevel sets.
struct merge_tree_branch {
  index_t maximum = -1;    // the vertex where the component is born
  index_t saddle = -1;     // the vertex where it meets an older component (-1: never)
  int into = -1;           // the branch it merges into (-1: the global maximum)
  double persistence = 0;  // f(maximum) - f(saddle); the global maximum: f(max) - f(min)
};

/// The branches of the superlevel merge tree of `f` over the vertex graph, ordered by
/// decreasing f of their maximum (ties to the smaller vertex, as everywhere in the pipeline).
/// `rank`, if given, receives each vertex's position in that descending order.
inline std::vector<merge_tree_branch> superlevel_branches(const topology& t,
                                                          std::span<const double> f,
                                                          std::vector<index_t>* rank = nullptr) {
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
