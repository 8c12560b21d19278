// arges/segmentation/merge_tree/handles.hpp: the handles of the core (a cup's handle, a vase's
// ears: loops of the surface, not branches of the merge tree), found by their meridians, short
// level sets of pf that do not cut the surface in two (core_handles,
// segmentation/merge_tree/core_handles.hpp): each is a part of the labels, of kind `handle`, and
// part of the core in the object's ARG (arg_labels: as a protrusion it cost retrieval).
// docs/merge-tree.md, "Handles". Definitions: handles.ipp (compiled.hpp: header-only, or compiled
// once).
#pragma once

#include "arges/compiled.hpp"
#include "arges/parameters.hpp"
#include "arges/segmentation/merge_tree/state.hpp"

namespace arges::merge_tree {

/// A part per handle of the core the limbs and the body leave (st.handle_group the first);
/// lap "handles". Off with `handles` 0.
struct handles {
  struct options {
    int handles = 64;                // pf levels searched for meridians, count (0: off)
    double handle_ratio = 0.3;       // a meridian: at most this ratio of its level's longest loop
    double handle_min_area = 0.005;  // a handle: at least this ratio of the surface's area
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("handles", o.handles,
            option_spec{.range = {0, 1024},
                        .unit = "levels",
                        .help = "pf levels searched for the core's handles (0: none)"});
      visit("handle_ratio", o.handle_ratio,
            option_spec{.range = {0, 1},
                        .unit = "share of the level's longest loop",
                        .help = "a handle's meridian is at most this long"});
      visit("handle_min_area", o.handle_min_area,
            option_spec{.range = {0, 1},
                        .unit = "share of the surface area",
                        .help = "a handle's least area"});
    }
    bool on() const { return handles > 0; }
  };
  options opt{};

  void operator()(state& st) const;
};

}  // namespace arges::merge_tree

#ifndef ARGES_COMPILED
#include "arges/segmentation/merge_tree/handles.ipp"
#endif
