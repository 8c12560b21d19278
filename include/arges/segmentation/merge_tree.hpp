// arges/segmentation/merge_tree.hpp: a segmentation into a core and one part per limb from
// the merge tree (persistence) of the protrusion function's superlevel sets.
//
//   arges::merge_tree_segmenter seg;          // "merge_tree" in database files
//   arges::segmentation s = seg(topo);
//
// pf (protrusion.hpp, eq. 1) is high at the tips of the limbs and low in the body. Sweep a
// level c down from max pf: the superlevel set {pf > c} is born at the tips, one component
// per maximum, and its components grow down the limbs until two of them meet at a saddle on
// the body. By the elder rule the component of the lower maximum dies there; its persistence
// is pf(maximum) - pf(saddle), the length of its limb in pf. A maximum is a limb when its
// persistence is at least `min_height` (0.18) times the least pf, the body's own size (its
// area times the mean geodesic distance from its centre), and at least `persistence` (0.15)
// times the range of pf: heads, tails, legs and short thick limbs have much persistence, bumps
// of the body, fingers of a human hand and a mesh's noise little, and a knee or an ankle, where
// pf has no maximum, never splits a limb. The body's size is the main scale because the range
// is that of the longest limb: beside a gull's long wings its head and tail are short against
// the range (the rule of persistence 0.25 of the range alone missed them) but not against its
// body; on a sphere the range is the mesh's noise, and the body's size rejects it. A mesh with
// no limb by that rule (a bust, a machine part: a large body with short protrusions, which the
// humans still cut) falls back to the range alone: its limbs are the maxima of persistence at
// least `fallback` (0.2) times the range and `fallback_min_height` (0.05) times the least pf,
// which keeps a sphere's noise out (README: cross-validated, and better for retrieval too).
//
// A limb's part ends at its first meeting with another limb (its death, or the first death of
// a limb into it), so the regions of different limbs are disjoint; with `absorb` > 0 a limb
// lower than `absorb` times its elder's height above the elder's next meeting joins the
// elder's part instead (an ear its head; `nested` keeps it a part inside the elder's). Below
// a limb's meetings there may be a stem: a gap between two of its meetings of at least `stem`
// (0.2) times the least pf that is longer than every limb that met it above the gap. Those
// limbs are then digits of this one (a fluke's two lobes above a tail's stalk, the fingers of
// an arm), with no part of their own, and its part ends below the stem;
// prongs longer than their stem (two legs that meet at a crotch) stay limbs. The region is the
// limb's component above its meeting level, which lies on the body, so the region may hold a
// piece of the body. The cut (`cut`):
//   - `saddle`: the region as it is, the contour at the saddle level.
//   - `jump` (default): the level in the region's sweep where the cross-section shrinks to the
//     limb's: the perimeter of {pf = c} in the region at levels `step` (0.03) times the least
//     pf apart from the saddle up (with `step` 0: `steps` levels from the saddle to the tip);
//     over the lower `search_fraction` of the sweep, the level k whose perimeter is the most
//     times smaller than that `window` levels below (the body side); the cut is the limb's
//     base, the lowest level whose section is at most `base_tolerance` times the limb's (the
//     least section of the jump's levels), bisected between two levels. Without a ratio of
//     at least `min_ratio` (a short thick limb, whose section never shrinks) the saddle is
//     kept. Levels anchored at the body's size and a bisected base do not move when a hole
//     at the tip lowers it or the grid falls elsewhere (README: the cut that moved with the
//     grid, `narrowest`, up to the narrowest level above the jump, cost 0.01-0.02 of RI).
//     A limb that ends in a blade (a fish's fluke and fins, an airplane's wings and fins) is
//     cut at the blade's neck instead, where the humans cut it, not where the stalk below
//     meets the body (a fish's body narrows into its tail without a jump, so the tail was
//     cut at the saddle, halfway along the body): the neck is the narrowest level at or
//     above the jump within the lower `blade_reach` (0.55) of the sweep; it is a blade's when
//     the widest section above it is at least `blade` (1.5) times as long and flat: its
//     loops' aspect (iso_contour.hpp, loop_aspect: the ratio of a loop's principal widths,
//     1 for a circle, 0.14-0.34 for the PSB's flukes), weighted by length, below
//     `blade_aspect` (0.3). A hand's palm or a foot is rounder (one hand of the PSB's 20
//     humans is flatter), a head on a neck round (README: measured, cross-validated, and
//     on a noisy copy).
//   - `paper`: the paper's core approximation, eq. 2 sweep (kept at D_coremin when it finds
//     no jump) and Katz-Tal refinement on the limbs' maxima as the groups of salient points.
// With `refine` (default) the contour is refined by the Katz-Tal minimum cut of the paper
// (refine.hpp, 3.1.4) in the band [0.9, 1.1] of the limb's own field, pf below its tip, at the
// contour's level: a band along the level sets, its angles those of the surface after 5
// smoothing steps (`katz_tal.smoothing`; a noisy scan's cut then follows the crease, not the
// noise; README: measured). Without, the part is the faces with two
// vertices in the region above the level. With `neck` > 0 (default 2) a core that is two bodies
// joined by a neck (a pair of glasses' lenses) is cut in two there (core_neck.hpp): the smaller
// body is a part of the labels, marked `body`, and part of the core in the object's ARG
// (`arg_labels`: as a protrusion it cost retrieval, README). With `crease` > 0 (default 0.25
// radians) a limb whose cut is at least `crease_length` (0.8) times sqrt(area) long and across
// which the surface turns concave by less than `crease` on average within `crease_band`
// (0.04) sqrt(area) of it, on the surface after `crease_smoothing` (5) smoothing steps, is
// body (cut_crease.hpp: the minima rule, a person sees a part end at a concave crease): a
// fish's head, which the sweep cuts halfway along a convex body where the snout's and the
// tail's superlevel sets meet, or half a machine part cut across a flat side; a leg, a wing
// or a fin meets the body at a crease, and a short cut (a finger's, a tentacle's) is a limb's
// whatever its crease. Unless one of `crease_levels` (2) level sets of its region, evenly
// spaced over the lower `crease_reach` (0.5) of the sweep above the cut, turns more: a thick
// head on a short neck is cut at its saddle inside the body and meets the body at a crease
// above. The rule runs on the labels after the neck (a body cut there keeps its own rule) and
// before the handles; a limb it merges stays a protrusion of the object's ARG (`body_limbs`,
// segmenter.hpp's arg_labels: as core it cost retrieval; README: measured, cross-validated).
// With `wall` > 0
// (default 0.06) a limb's region of at least `wall_min_area` (0.05) of the surface that lies
// over `wall_share` (0.7) of its area within `wall` sqrt(area) of surface facing it from
// outside the region is one side of a thin wall (a cup's inside against its outside,
// thin_wall.hpp): it is part of the core, and so is a body cut at a neck that is such a side
// (the rim of a cup is a neck by its length). With `handles` > 0 (default 64 levels) the
// core's handles (a cup's handle, a vase's ears: loops of the surface, not branches of the
// merge tree) are found by their meridians, short level sets of pf that do not cut the surface
// in two (handles.hpp): each is a part of the labels, marked `handle`, and part of the core in
// the object's ARG (as a protrusion it cost retrieval, README). The merge tree itself is
// superlevel_branches.hpp's. Labels follow the paper's pipeline (segmenter.hpp,
// `assign_labels`); limbs are numbered by decreasing pf of their maximum. README: the measured
// choices (two-fold cross-validation on the PSB).
// Definitions: merge_tree.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/mesh/topology.hpp"
#include "arges/parameters.hpp"
#include "arges/segmentation/refine.hpp"
#include "arges/segmentation/segmenter.hpp"

namespace arges {

/// Where a limb is cut (see the header comment).
enum class limb_cut { saddle, jump, paper };

inline const char* to_string(limb_cut c) {
  return c == limb_cut::saddle ? "saddle" : c == limb_cut::jump ? "jump" : "paper";
}
/// Sets `c` from its name; false when `text` names none.
inline bool from_string(std::string_view text, limb_cut& c) {
  return enum_from_string(text, c, {limb_cut::saddle, limb_cut::jump, limb_cut::paper});
}

/// The merge-tree segmentation (see the header comment).
struct merge_tree_segmenter {
  struct options {
    int base_vertices = 64;     // pf samples (protrusion::sampled)
    double persistence = 0.15;  // a limb's persistence, as a fraction of the range of pf
    double min_height = 0.18;   // and at least this share of the least pf (see operator())
    double absorb = 0;          // a limb shorter than this share of its elder's part joins it
    double stem = 0.2;          // limbs above a stem this share of the least pf join its limb
    double fallback = 0.2;      // no limb by the body's size: persistence this share of range
    double fallback_min_height = 0.05;  // ... and this share of the least pf
    bool nested = false;        // an absorbed limb is still a part (inside its elder's)
    limb_cut cut = limb_cut::jump;
    double step = 0.03;         // the sweep's levels this share of the least pf apart
    int steps = 16;             // step 0: this many levels from the saddle to the tip
    int window = 2;             // the jump compares a level with the one this many steps below
    double search_fraction = 0.6;  // the jump is looked for over this lower share of the sweep
    double min_ratio = 1.5;     // the least perimeter ratio that counts as a jump
    double base_tolerance = 1.2;  // the cut: the first section this close to the limb's
    bool narrowest = false;     // the cut: the narrowest level above the jump instead
    double blade = 1.5;         // a flat end this many times a neck's length is cut there (0: never)
    double blade_aspect = 0.3;  // ... flat: its widest section's width / length below this
    double blade_reach = 0.55;  // ... the neck within this lower share of the sweep
    bool refine = true;         // Katz-Tal minimum cut around the chosen contour
    double crease = 0.25;       // a cut turning less concave (radians): no limb's base (0: never)
    double crease_length = 0.8;  // ... when it is at least this share of sqrt(area) long
    double crease_band = 0.04;  // ... the turn measured within this share of sqrt(area) of it
    int crease_smoothing = 5;   // ... on the surface after this many smoothing steps
    double crease_reach = 0.5;  // ... nor at level sets over this lower share of the sweep
    int crease_levels = 2;      // ... this many of them, evenly spaced (0: the cut only)
    double neck = 2;            // a core with a neck shorter than this is cut (core_neck.hpp)
    double neck_balance = 0.25;  // ... when its smaller body holds this share of the core
    double neck_narrowing = 1;   // ... and the neck is no wider than that body's sections
    double neck_persistence = 0.5;  // the core's ends: this share of the limbs' persistence
    double wall = 0.06;         // a limb against other surface within this share of sqrt(area)
    double wall_share = 0.7;    // ... over this share of its area is a wall's side (thin_wall.hpp)
    double wall_min_area = 0.05;  // ... when it holds this share of the surface
    int handles = 64;           // pf levels searched for the core's handles (handles.hpp; 0: none)
    double handle_ratio = 0.3;  // a handle's meridian: below this share of its level's longest
    double handle_min_area = 0.005;  // a handle's least share of the surface
    refine::katz_tal::options katz_tal{.smoothing = 5};  // refine.hpp; 5: README
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("B", o.base_vertices, value_range{1, 1024});
      visit("persistence", o.persistence, value_range{0, 1});
      visit("min_height", o.min_height, value_range{0, 10});
      visit("absorb", o.absorb, value_range{0, 10});
      visit("stem", o.stem, value_range{0, 10});
      visit("fallback", o.fallback, value_range{0, 1});
      visit("fallback_min_height", o.fallback_min_height, value_range{0, 10});
      visit("nested", o.nested);
      visit("cut", o.cut);
      visit("step", o.step, value_range{0.001, 1, true});
      visit("steps", o.steps, value_range{1, 1000});
      visit("window", o.window, value_range{1, 64});
      visit("search_fraction", o.search_fraction, value_range{0, 1});
      visit("min_ratio", o.min_ratio, value_range{1, 100});
      visit("base_tolerance", o.base_tolerance, value_range{1, 100});
      visit("narrowest", o.narrowest);
      visit("blade", o.blade, value_range{0, 100});
      visit("blade_aspect", o.blade_aspect, value_range{0, 1});
      visit("blade_reach", o.blade_reach, value_range{0, 1});
      visit("refine", o.refine);
      visit("crease", o.crease, value_range{0, 3.2});
      visit("crease_length", o.crease_length, value_range{0, 10});
      visit("crease_band", o.crease_band, value_range{0, 1});
      visit("crease_smoothing", o.crease_smoothing, value_range{0, 100});
      visit("crease_reach", o.crease_reach, value_range{0, 1});
      visit("crease_levels", o.crease_levels, value_range{0, 64});
      visit("neck", o.neck, value_range{0, 100});
      visit("neck_balance", o.neck_balance, value_range{0, 1});
      visit("neck_narrowing", o.neck_narrowing, value_range{0, 100});
      visit("neck_persistence", o.neck_persistence, value_range{0, 10});
      visit("wall", o.wall, value_range{0, 1});
      visit("wall_share", o.wall_share, value_range{0, 1});
      visit("wall_min_area", o.wall_min_area, value_range{0, 1});
      visit("handles", o.handles, value_range{0, 1024});
      visit("handle_ratio", o.handle_ratio, value_range{0, 1});
      visit("handle_min_area", o.handle_min_area, value_range{0, 1});
      refine::katz_tal::options::fields(o.katz_tal, visit);
    }
  };
  options opt{};

  /// Its name in database files (segmenter.hpp, `segmentation_policy`).
  static constexpr std::string_view name = "merge_tree";
  std::string parameters() const { return parameters_of(opt); }
  /// The segmenter whose `parameters()` are `text`. Absent keys keep their defaults, except
  /// in parameters recorded before a key existed (a database's), which keep the behaviour of
  /// that time: without `fallback` none, without `step` `steps` levels and the narrowest,
  /// without `neck` no neck, without `neck_narrowing` none and the limbs' persistence,
  /// without `wall` no wall, without `handles` no handles, without `smoothing` the mesh's own
  /// angles, without `blade` no blades, without `crease` no crease rule.
  static merge_tree_segmenter from_parameters(std::string_view text) {
    options base{};
    if (!text.empty()) {
      const auto pairs = parameter_pairs(text);
      const auto has = [&](std::string_view key) {
        return std::any_of(pairs.begin(), pairs.end(),
                           [&](const auto& p) { return p.first == key; });
      };
      if (!has("fallback")) base.fallback = 0;
      if (!has("step")) {
        base.step = 0;
        base.narrowest = true;
      }
      if (!has("neck")) base.neck = 0;
      if (!has("neck_narrowing")) {
        base.neck_narrowing = 0;
        base.neck_persistence = 1;
      }
      if (!has("wall")) base.wall = 0;
      if (!has("handles")) base.handles = 0;
      if (!has("smoothing")) base.katz_tal.smoothing = 0;
      if (!has("blade")) base.blade = 0;
      if (!has("crease")) base.crease = 0;
    }
    return {options_from<options>(text, "merge_tree_segmenter", base)};
  }

  segmentation operator()(const topology& t) const;

 private:
  // The level of the cut of region g by the jump rule and the blade rule (see the header
  // comment); `low` when neither applies. `perimeter` is a scratch buffer.
  double cut_level(const topology& t, std::span<const double> pf,
                   const std::vector<int>& region_of, int g, double low, double high,
                   double floor_pf, std::vector<double>& perimeter) const;
};

static_assert(segmentation_policy<merge_tree_segmenter>);

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/segmentation/merge_tree.ipp"
#endif
