// arges/segmentation/merge_tree/wall.ipp: the definitions of wall.hpp. Included by wall.hpp
// when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <cmath>

#include "arges/segmentation/merge_tree/thin_wall.hpp"
#include "arges/segmentation/merge_tree/wall.hpp"

namespace arges::merge_tree {

// A wall's side is a large share of the surface: a small limb (an ear, a tail) may lie
// against the body over most of its area (Armadillo's, on the PSB).
ARGES_INLINE void wall::operator()(state& st) const {
  if (!opt.on() || st.paper) return;
  st.wall = thin_wall_options{opt.wall * std::sqrt(st.t.area), opt.wall_share, opt.wall_min_area};
  st.ensure_regions();
  if (st.region_branch.empty()) return;
  const auto side =
      thin_wall_sides(st.t, st.region_of, static_cast<int>(st.region_branch.size()), *st.wall);
  bool dropped = false;
  for (std::size_t g = 0; g < st.region_branch.size(); ++g)
    if (side[g]) {
      st.meet[st.region_branch[g]] = -1;
      dropped = true;
    }
  if (dropped) {
    st.find_regions();
    st.set_salient();
  }
  st.lap("wall");
}

}  // namespace arges::merge_tree
