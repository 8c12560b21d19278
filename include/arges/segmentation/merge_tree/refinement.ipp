// arges/segmentation/merge_tree/refinement.ipp: the definitions of refinement.hpp. Included
// by refinement.hpp when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <vector>

#include "arges/segmentation/merge_tree/refinement.hpp"

namespace arges::merge_tree {

ARGES_INLINE void refinement::operator()(state& st) const {
  const auto& t = st.t;
  auto& s = st.s;
  st.refine_angles = opt.refine;
  if (opt.refine && !s.boundaries.empty()) st.angles = st.katz.edge_angles(t);
  for (std::size_t g = 0; g < s.boundaries.size(); ++g) {
    const auto& b = s.boundaries[g];
    refined_part part;
    if (opt.refine && b.valid)
      part = st.katz.cut(t, b.source, b.distance, st.katz.opt.band_low * b.level,
                         st.katz.opt.band_high * b.level, st.angles);
    if (!part.valid) {
      part = {};
      for (std::size_t f = 0; f < t.face_count(); ++f) {
        int inside = 0;
        for (index_t v : t.faces[f])
          inside += st.region_of[v] == static_cast<int>(g) && b.distance[v] < b.level;
        if (inside >= 2) part.faces.push_back(static_cast<index_t>(f));
      }
      part.valid = !part.faces.empty();
    }
    s.refined.push_back(std::move(part));
  }
  st.lap("refine");
}

}  // namespace arges::merge_tree
