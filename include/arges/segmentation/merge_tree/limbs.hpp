// arges/segmentation/merge_tree/limbs.hpp: the limbs, the persistent branches of the merge
// tree of pf's superlevel sets (superlevel_branches.hpp), and where each limb's part ends.
//
// A maximum of pf is a limb when its persistence (the length of its limb in pf) is at least
// `min_height` times the least pf (the body's size) and `persistence` times pf's range: the
// body's size keeps a gull's short head and tail beside its long wings, the range a mesh's
// noise out. A mesh with no limb so (a bust, a machine part) falls back to the range alone
// (`fallback`). A limb's part ends at its first meeting with another limb, or lower: an ear
// joins its head (`absorb`, `nested`), digits join the limb below their stem (`stem`).
// Why and what was measured: docs/merge-tree.md, "Limbs".
// Definitions: limbs.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include "arges/compiled.hpp"
#include "arges/parameters.hpp"
#include "arges/segmentation/merge_tree/state.hpp"

namespace arges::merge_tree {

/// The limbs and their meetings; lap "merge tree".
struct limbs {
  struct options {
    double persistence = 0.15;  // a limb's least persistence: ratio of pf's range
    double min_height = 0.18;   // ... and at least: ratio of the least pf (the body's size)
    double absorb = 0;          // a limb lower than this ratio of its elder's height joins it
    double stem = 0.2;          // a stem: a gap of at least this ratio of the least pf (0: off)
    double fallback = 0.2;      // no limb so: persistence this ratio of pf's range (0: off)
    double fallback_min_height = 0.05;  // ... and at least this ratio of the least pf
    bool nested = false;                // an absorbed limb stays a part, inside its elder's
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("persistence", o.persistence,
            option_spec{.range = {0, 1},
                        .unit = "share of pf's range",
                        .help = "a limb's least persistence"});
      visit("min_height", o.min_height,
            option_spec{.range = {0, 10},
                        .unit = "share of the least pf",
                        .help = "a limb's least persistence against the body's size"});
      visit("absorb", o.absorb,
            option_spec{.range = {0, 10},
                        .unit = "share of the elder's height",
                        .help = "a limb lower than this above its elder's next meeting joins the "
                                "elder (0: never)"});
      visit("stem", o.stem,
            option_spec{.range = {0, 10},
                        .unit = "share of the least pf",
                        .help = "the limbs above a stem this long join its limb (0: never)"});
      visit("fallback", o.fallback,
            option_spec{
                .range = {0, 1},
                .unit = "share of pf's range",
                .help = "with no limb by the body's size, the limbs' least persistence (0: none)"});
      visit("fallback_min_height", o.fallback_min_height,
            option_spec{
                .range = {0, 10},
                .unit = "share of the least pf",
                .help = "with no limb by the body's size, their least persistence against it"});
      visit("nested", o.nested,
            option_spec{.help = "an absorbed limb stays a part, inside its elder's"});
    }
  };
  options opt{};

  void operator()(state& st) const;
};

namespace detail {
// The branches of persistence at least `threshold`, by decreasing pf of their maximum.
std::vector<int> limbs_above(const state& st, double threshold);
// st.meet for each limb: its first meeting not absorbed, or below its stem.
void find_meetings(state& st, const limbs::options& opt);
// An absorbed limb's part joins the nearest elder's that has one (unless `nested`).
void absorb_into_elders(state& st);
}  // namespace detail

}  // namespace arges::merge_tree

#ifndef ARGES_COMPILED
#include "arges/segmentation/merge_tree/limbs.ipp"
#endif
