// arges/segmentation/merge_tree/state.ipp: the definitions of state.hpp. Included by
// state.hpp when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <algorithm>
#include <numeric>
#include <vector>

#include "arges/segmentation/merge_tree/state.hpp"

namespace arges::merge_tree {

ARGES_INLINE void state::set_salient() {
  s.salient = {};
  for (int i : limbs)
    if (meet[i] >= 0) {
      s.salient.group.push_back(static_cast<int>(s.salient.points.size()));
      s.salient.points.push_back(branches[i].maximum);
      s.salient.representatives.push_back(branches[i].maximum);
    }
  s.salient.group_distance = least;
}

// Each limb's region: its component above its meeting vertex (a search that stays on vertices
// of smaller rank), the limbs that meet first searched first, so that a part inside another's
// region (a finger kept apart inside an absorbing hand) keeps its own.
ARGES_INLINE void state::find_regions() {
  const auto n = static_cast<index_t>(t.vertex_count());
  regions_found = true;
  s.core.in_core.assign(n, 1);
  region_branch.clear();
  for (int i : limbs)
    if (meet[i] >= 0) region_branch.push_back(i);
  std::vector<std::size_t> search_order(region_branch.size());
  std::iota(search_order.begin(), search_order.end(), 0);
  std::sort(search_order.begin(), search_order.end(), [&](std::size_t a, std::size_t b) {
    return rank[meet[region_branch[a]]] < rank[meet[region_branch[b]]];
  });
  region_of.assign(n, -1);
  std::vector<index_t> r;
  for (std::size_t g : search_order) {
    const int i = region_branch[g];
    const index_t top = branches[i].maximum, limit = rank[meet[i]];
    const int id = static_cast<int>(g);
    if (region_of[top] >= 0) continue;  // cannot happen: maxima lie in their own regions
    region_of[top] = id;
    const auto claim = [&](index_t w) {
      if (region_of[w] >= 0) return false;  // another limb's region
      region_of[w] = id;
      return true;
    };
    superlevel_component(t, rank, top, limit, claim, r);
    for (index_t v : r) s.core.in_core[v] = 0;
  }
}

ARGES_INLINE std::vector<char> state::in_parts() const {
  std::vector<char> in_part(t.face_count(), 0);
  for (const auto& p : s.refined)
    if (p.valid)
      for (index_t f : p.faces) in_part[f] = 1;
  return in_part;
}

ARGES_INLINE void state::add_part(index_t top, std::vector<index_t> faces) {
  const int g = static_cast<int>(s.boundaries.size());
  s.salient.group.push_back(g);
  s.salient.points.push_back(top);
  s.salient.representatives.push_back(top);
  partition_boundary b;
  b.group = g;
  b.representative = b.source = top;
  s.boundaries.push_back(std::move(b));
  refined_part part;
  part.faces = std::move(faces);
  part.valid = true;
  s.refined.push_back(std::move(part));
}

}  // namespace arges::merge_tree
