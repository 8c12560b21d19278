// arges/segmentation/merge_tree.hpp: the merge-tree segmentation, arges' default: a core and
// one part per limb, the limbs the persistent maxima of the protrusion function's superlevel
// sets. Its passes are in merge_tree/ (merge_tree/segmenter.hpp lists them); what each does,
// why, and how to change one: docs/merge-tree.md.
//
//   arges::merge_tree_segmenter seg;          // "merge_tree" in database files
//   arges::segmentation s = seg(topo);
#pragma once

#include "arges/segmentation/merge_tree/segmenter.hpp"
