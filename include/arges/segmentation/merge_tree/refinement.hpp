// arges/segmentation/merge_tree/refinement.hpp: each limb's part from its cut. With `refine`
// the contour is refined by the paper's Katz-Tal minimum cut (refine.hpp, 3.1.4) in the band
// [0.9, 1.1] of the limb's own field, pf below its tip: a band along the level sets, so the
// part ends at the concave crease near the cut, not at a level. Without, or when the cut
// finds no band, the part is the faces with two vertices in the region above the cut's level.
// docs/merge-tree.md, "The refinement".
// Definitions: refinement.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include "arges/compiled.hpp"
#include "arges/parameters.hpp"
#include "arges/segmentation/merge_tree/state.hpp"

namespace arges::merge_tree {

/// A part per boundary (st.s.refined); lap "refine". The minimum cut's settings are
/// min_cut's (st.katz). The limbs have no parts without this pass: `refine` 0 turns the
/// minimum cut off, not the pass.
struct refinement {
  struct options {
    bool refine = true;  // the Katz-Tal minimum cut around the cut's contour
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("refine", o.refine, option_spec{.help = "refine each cut by the Katz-Tal minimum cut"});
    }
  };
  options opt{};

  void operator()(state& st) const;
};

}  // namespace arges::merge_tree

#ifndef ARGES_COMPILED
#include "arges/segmentation/merge_tree/refinement.ipp"
#endif
