// arges/segmentation/merge_tree/stages.ipp: the definitions of stages.hpp. Included by
// stages.hpp when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include "arges/segmentation/merge_tree/stages.hpp"
#include "arges/segmentation/protrusion.hpp"
#include "arges/segmentation/segmenter.hpp"

namespace arges::merge_tree {

ARGES_INLINE void pf::operator()(state& st) const {
  protrusion::sampled stage;
  stage.opt.base_vertices = opt.base_vertices;
  st.s.pf = stage(st.t);
  st.lap("protrusion");
}

ARGES_INLINE void labels::operator()(state& st) const {
  auto& s = st.s;
  segmenter<>::assign_labels(st.t, s);
  if (st.neck_group >= 0 && s.group_label[st.neck_group] > 0)
    s.parts[s.group_label[st.neck_group]].kind = part_kind::body;
  for (int g = st.handle_group; g >= 0 && g < static_cast<int>(s.group_label.size()); ++g)
    if (s.group_label[g] > 0) s.parts[s.group_label[g]].kind = part_kind::handle;
  st.lap("labels");
  st.done = true;
}

}  // namespace arges::merge_tree
