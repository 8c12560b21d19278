// arges/segmentation/merge_tree/neck.ipp: the definitions of neck.hpp. Included by neck.hpp
// when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <vector>

#include "arges/segmentation/merge_tree/core_neck.hpp"
#include "arges/segmentation/merge_tree/neck.hpp"
#include "arges/segmentation/merge_tree/thin_wall.hpp"

namespace arges::merge_tree {

// The core's ends need `neck_persistence` of a limb's least persistence: a lens of a pair of
// glasses can stand less above the bridge than a temple above the frame.
ARGES_INLINE void neck::operator()(state& st) const {
  if (!opt.on()) return;
  const auto& t = st.t;
  const core_neck_options o{opt.neck, opt.neck_balance, opt.neck_narrowing};
  auto cut = core_neck(t, st.s.pf, st.in_parts(), opt.neck_persistence * st.least, o);
  if (cut && st.wall) {
    std::vector<int> body(t.vertex_count(), -1);
    for (index_t f : cut->faces)
      for (index_t v : t.faces[f]) body[v] = 0;
    if (thin_wall_sides(t, body, 1, *st.wall)[0]) cut.reset();
  }
  if (cut) {
    st.neck_group = static_cast<int>(st.s.boundaries.size());
    st.add_part(cut->maximum, std::move(cut->faces));
  }
  st.lap("neck");
}

}  // namespace arges::merge_tree
