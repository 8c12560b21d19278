// arges/segmentation/merge_tree/superlevel_branches.hpp: the merge tree of a vertex function's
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
// Definitions: superlevel_branches.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <span>
#include <vector>

#include "arges/compiled.hpp"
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
std::vector<merge_tree_branch> superlevel_branches(const topology& t, std::span<const double> f,
                                                   std::vector<index_t>* rank = nullptr);

/// The vertices reached from `start` over vertices of rank below `limit` (higher in the sweep
/// than the vertex of rank `limit`) that `claim(v)` takes, into `out`, `start` first:
/// `claim(v)` marks v and returns true, or returns false when v is taken already or not
/// allowed (it is not called on `start`). A component of a superlevel set, within what `claim`
/// allows: a limb's region above its meeting (merge_tree.hpp), a core's end (core_neck.hpp).
template <class Claim>
void superlevel_component(const topology& t, std::span<const index_t> rank, index_t start,
                          index_t limit, Claim&& claim, std::vector<index_t>& out) {
  out.assign(1, start);
  for (std::size_t k = 0; k < out.size(); ++k) {
    const index_t u = out[k];
    for (index_t e = t.vertex_offsets[u]; e < t.vertex_offsets[u + 1]; ++e) {
      const index_t w = t.neighbors[e];
      if (rank[w] < limit && claim(w)) out.push_back(w);
    }
  }
}

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/segmentation/merge_tree/superlevel_branches.ipp"
#endif
