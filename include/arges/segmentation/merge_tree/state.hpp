// arges/segmentation/merge_tree/state.hpp: what the passes of the merge-tree segmentation
// (pipeline.hpp) share: the mesh, the segmentation being built, and what one pass leaves for
// the next (the merge tree's branches, the limbs and where they meet, their regions, the
// minimum cut's settings and angles, the groups of the parts found on the core).
// Definitions: state.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <optional>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/mesh/topology.hpp"
#include "arges/segmentation/merge_tree/superlevel_branches.hpp"
#include "arges/segmentation/merge_tree/thin_wall.hpp"
#include "arges/segmentation/refine.hpp"
#include "arges/segmentation/segmenter.hpp"

namespace arges::merge_tree {

/// The working state the passes read and write, in the order they run (pipeline.hpp).
struct state {
  explicit state(const topology& mesh) : t(mesh) {}
  state(const state&) = delete;
  state& operator=(const state&) = delete;

  const topology& t;
  segmentation s;      // the result: pf, salient points, boundaries, parts, labels
  stage_timer lap{s};  // lap("stage") records a stage's time in s.timings_ms
  bool paper = false;  // cut=paper: the paper's stages replace the region passes
  bool done = false;   // the labels are final: the passes after are skipped

  // limbs.hpp: the merge tree of pf and the persistent limbs.
  std::vector<merge_tree_branch> branches;  // by decreasing pf of their maximum
  std::vector<index_t> rank;                // each vertex's place in that order
  double range = 0;                         // the range of pf (the global maximum's persistence)
  double floor_pf = 0;                      // the least pf, the body's size
  double least = 0;                         // the limbs' least persistence
  std::vector<int> limbs;                   // the persistent branches
  std::vector<index_t> meet;  // per branch: the vertex where its part ends (-1: no part)

  // The limbs' regions (find_regions): region g is the component of limb region_branch[g]
  // above its meeting vertex.
  bool regions_found = false;
  std::vector<int> region_branch;
  std::vector<int> region_of;  // per vertex: its region, -1 in none

  // stages.hpp's min_cut and refinement.hpp: the minimum cut and the edges' angles it used.
  refine::katz_tal katz{};
  std::vector<double> angles;  // empty unless the refinement computed them
  bool refine_angles = false;  // the refinement's `refine`: `angles` are katz's (maybe empty)

  std::optional<thin_wall_options> wall;  // wall.hpp: the thin-wall rule, when it is on
  int neck_group = -1;                    // neck.hpp: the group of the body cut at a neck
  int handle_group = -1;                  // handles.hpp: the group of the first handle

  /// The salient points of the limbs that have a part (one group each), `least` as the
  /// groups' distance (for inspection).
  void set_salient();
  /// The regions of the limbs that have a part, anew; the core approximation is the rest.
  void find_regions();
  /// find_regions, unless done already.
  void ensure_regions() {
    if (!regions_found) find_regions();
  }
  /// Per face: 1 when a valid part so far holds it.
  std::vector<char> in_parts() const;
  /// One more group and valid part (a part found on the core: a body, a handle), represented
  /// by `top`.
  void add_part(index_t top, std::vector<index_t> faces);
};

}  // namespace arges::merge_tree

#ifndef ARGES_COMPILED
#include "arges/segmentation/merge_tree/state.ipp"
#endif
