// arges/segmentation/merge_tree/crease.hpp: the minima rule (cut_crease.hpp): people see a
// part end at a concave crease. A limb whose cut is long and across which the surface hardly
// turns concave is no limb but body: a fish's head, which the sweep cuts halfway along a
// convex body where the snout's and the tail's superlevel sets meet, or half a machine part.
// A leg, a wing or a fin meets the body at a crease, and a short cut (a finger's) is a limb's
// whatever its crease; so is a thick head on a short neck, cut at its saddle inside the body,
// when one of a few level sets of its region above the cut turns more. It runs after the neck
// (a body cut there keeps its own rule) and before the handles; a limb it merges stays a
// protrusion of the object's ARG (segmentation::body_limbs, arg_labels).
// docs/merge-tree.md, "The crease".
// Definitions: crease.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <span>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/parameters.hpp"
#include "arges/segmentation/merge_tree/state.hpp"

namespace arges::merge_tree {

/// Merges the limbs that meet the body at no crease into the core (st.s.body_limbs); lap
/// "crease". Off with `crease` 0.
struct crease {
  struct options {
    double crease = 0.25;        // a limb's base: the least mean concave turn, radians (0: off)
    double crease_length = 0.8;  // ... looked at on cuts at least this ratio of sqrt(area) long
    double crease_band = 0.04;   // ... the turn within this ratio of sqrt(area) of the cut
    int crease_smoothing = 5;    // ... on the surface after this many smoothing steps, count
    double crease_reach = 0.5;   // ... nor at level sets over this lower ratio of the sweep
    int crease_levels = 2;       // ... this many of them, evenly spaced, count (0: the cut only)
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("crease", o.crease,
            option_spec{
                .range = {0, 3.2},
                .unit = "radians",
                .help =
                    "a limb whose cut turns less concave than this on average is body (0: never)"});
      visit("crease_length", o.crease_length,
            option_spec{.range = {0, 10},
                        .unit = "share of sqrt(area)",
                        .help = "the crease rule looks at cuts at least this long"});
      visit("crease_band", o.crease_band,
            option_spec{.range = {0, 1},
                        .unit = "share of sqrt(area)",
                        .help = "the turn is measured within this distance of the cut"});
      visit("crease_smoothing", o.crease_smoothing,
            option_spec{.range = {0, 100},
                        .unit = "smoothing steps",
                        .help = "the turn is measured on the surface after this many steps"});
      visit("crease_reach", o.crease_reach,
            option_spec{
                .range = {0, 1},
                .unit = "share of the sweep",
                .help =
                    "level sets over this lower share of the sweep that turn more keep the limb"});
      visit("crease_levels", o.crease_levels,
            option_spec{.range = {0, 64},
                        .unit = "levels",
                        .help = "that many level sets, evenly spaced (0: the cut only)"});
    }
    bool on() const { return crease > 0; }
  };
  options opt{};

  void operator()(state& st) const;
};

namespace detail {
// The groups of the limbs the rule merges, the labels assigned: `group_of` per label its
// group, `owner` per face.
std::vector<int> crease_merged(const state& st, const crease::options& opt,
                               std::span<const int> group_of, std::span<const int> owner,
                               std::span<const double> turn);
// Whether one of `crease_levels` level sets of region g above its cut turns concave enough.
bool crease_above(const state& st, const crease::options& opt, int g, std::span<const double> turn,
                  double band, std::vector<int>& level_owner);
}  // namespace detail

}  // namespace arges::merge_tree

#ifndef ARGES_COMPILED
#include "arges/segmentation/merge_tree/crease.ipp"
#endif
