// arges/segmentation/merge_tree/core_neck.hpp: a core that is two bodies joined by a neck (the
// lenses of a pair of glasses at their bridge, a bust's head on its shoulders) cut in two at the
// neck.
//
//   const auto cut = arges::core_neck(t, pf, in_part, min_persistence, {.ratio = 2.0});
//   if (cut) ... cut->faces, the smaller body, a part of its own (merge_tree/neck.hpp)
//
// The core is what the limbs' parts leave. The merge tree of pf over the core's vertices
// (merge_tree.hpp's superlevel branches; the other vertices come last) has a branch per end
// of the core, the component of {pf > c} in the core that grows from it, dying where it meets
// an older one. For the most persistent such branch, the body on its side (its component just
// above the saddle) and the rest of the core are two bodies joined by a neck when the
// saddle's level set across the core is short against them: its length below `ratio` times
// the square root of the smaller body's area, and the smaller body holding at least `balance`
// of the core's area, so that a small end of the core (where a limb was cut off) is not a
// body; and the neck no longer than `narrowing` times the widest level set of the branch's
// body (8 levels from the saddle to its maximum), so that the middle of a long board (a
// table's top), as wide as the board, is no neck. The smaller body is returned. How the ratio
// and the narrowing were chosen, and what the rule does to retrieval: docs/merge-tree.md,
// "The neck".
// Definitions: core_neck.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/mesh/topology.hpp"

namespace arges {

struct core_neck_options {
  double ratio = 2.0;     // the neck's length against sqrt(the smaller body's area)
  double balance = 0.25;  // the smaller body's least share of the core's area
  double narrowing = 1.0;  // the neck at most this share of the body's widest section (0: any)
};

/// The smaller of the two bodies the core is cut into at its neck, as ascending faces, and the
/// branch maximum on its side; nothing when the core has no neck.
struct core_neck_cut {
  std::vector<index_t> faces;
  index_t maximum = -1;
};

/// The cut of the core (the faces with `in_part[f] == 0`) at its neck (see the header
/// comment); `min_persistence`: the least persistence of a branch that counts as an end.
std::optional<core_neck_cut> core_neck(const topology& t, std::span<const double> pf,
                                       std::span<const char> in_part, double min_persistence,
                                       const core_neck_options& opt = {});

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/segmentation/merge_tree/core_neck.ipp"
#endif
