// arges/segmentation/merge_tree/segmenter.hpp: the default merge-tree segmentation, its
// passes in their order:
//   pf          the protrusion function (stages.hpp)
//   min_cut     the minimum cut's settings (stages.hpp)
//   limbs       the persistent branches of pf's merge tree, where each part ends (limbs.hpp)
//   wall        a limb that is one side of a thin wall is core (wall.hpp)
//   cut         each limb cut at its base, or a blade's neck (cut.hpp)
//   refinement  the part from the cut, by the Katz-Tal minimum cut (refinement.hpp)
//   neck        a core of two bodies cut at their neck (neck.hpp)
//   crease      a limb that meets the body at no concave crease is body (crease.hpp)
//   handles     the core's handles, a part each (handles.hpp)
//   labels      the face labels and the parts' kinds (stages.hpp)
// Its keys are recorded in the order its databases have them (pipeline.hpp, Record).
// docs/merge-tree.md: each pass, its defaults and what they measured.
#pragma once

#include "arges/segmentation/merge_tree/crease.hpp"
#include "arges/segmentation/merge_tree/cut.hpp"
#include "arges/segmentation/merge_tree/handles.hpp"
#include "arges/segmentation/merge_tree/limbs.hpp"
#include "arges/segmentation/merge_tree/neck.hpp"
#include "arges/segmentation/merge_tree/pipeline.hpp"
#include "arges/segmentation/merge_tree/refinement.hpp"
#include "arges/segmentation/merge_tree/stages.hpp"
#include "arges/segmentation/merge_tree/wall.hpp"

namespace arges {

namespace merge_tree {
/// The default's passes, in the order they run.
using default_passes =
    passes<pf, min_cut, limbs, wall, cut, refinement, neck, crease, handles, labels>;
/// The order its keys are recorded in.
using default_record =
    passes<pf, limbs, cut, refinement, crease, neck, wall, handles, min_cut, labels>;
}  // namespace merge_tree

/// The merge-tree segmentation ("merge_tree" in database files): a core and one part per
/// limb of the merge tree of pf's superlevel sets.
///   arges::merge_tree_segmenter seg;
///   seg.opt.crease = 0;                         // a pass off by its switch
///   arges::segmentation s = seg(topo);
using merge_tree_segmenter =
    merge_tree::pipeline<merge_tree::default_passes, merge_tree::default_record>;

static_assert(segmentation_policy<merge_tree_segmenter>);

}  // namespace arges
