// arges/segmentation/segment.hpp: the library's default segmentation, and one call to run it.
//
// The default is the merge tree (segmentation/merge_tree.hpp: one part per persistent maximum
// of the protrusion function, cut where the limb meets the body). On the PSB it finds more
// limbs than the paper's procedure, at a lower Rand Index error and with better retrieval
// (docs/results.md, "The default segmentation"). The paper's procedure (section 3.1) stays one name away:
// `segmenter<>` (segmentation/segmenter.hpp), or `segment_paper(t)`.
// Definitions: segment.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include "arges/compiled.hpp"
#include "arges/mesh/topology.hpp"
#include "arges/segmentation/merge_tree.hpp"
#include "arges/segmentation/segmenter.hpp"

namespace arges {

/// The segmentation policy `database` and `segment` use when none is named.
using default_segmentation = merge_tree_segmenter;

/// One-shot: the default segmentation of `t`.
inline segmentation segment(const topology& t) { return default_segmentation{}(t); }

/// One-shot: the paper's segmentation of `t` (section 3.1, every value the paper's).
segmentation segment_paper(const topology& t);

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/segmentation/segment.ipp"
#endif
