// arges/segmentation/merge_tree/handles.ipp: the definitions of handles.hpp. Included by
// handles.hpp when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include "arges/segmentation/merge_tree/core_handles.hpp"
#include "arges/segmentation/merge_tree/handles.hpp"

namespace arges::merge_tree {

ARGES_INLINE void handles::operator()(state& st) const {
  if (!opt.on()) return;
  const handle_options o{opt.handles, opt.handle_ratio, opt.handle_min_area};
  st.handle_group = static_cast<int>(st.s.boundaries.size());
  for (auto& h : core_handles(st.t, st.s.pf, st.in_parts(), o))
    st.add_part(h.top, std::move(h.faces));
  st.lap("handles");
}

}  // namespace arges::merge_tree
