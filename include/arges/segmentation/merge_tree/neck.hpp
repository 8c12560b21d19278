// arges/segmentation/merge_tree/neck.hpp: a core that is two bodies joined by a neck (a pair
// of glasses' lenses, core_neck.hpp) is cut in two there: the smaller body is a part of the
// labels, of kind `body`, and part of the core in the object's ARG (arg_labels: as a
// protrusion it cost retrieval). A body that is one side of a thin wall (wall.hpp, when on)
// stays whole: a vessel's inside and outside meet at its rim, a neck by its length.
// docs/merge-tree.md, "The neck".
// Definitions: neck.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include "arges/compiled.hpp"
#include "arges/parameters.hpp"
#include "arges/segmentation/merge_tree/state.hpp"

namespace arges::merge_tree {

/// One more part, the smaller body (st.neck_group); lap "neck". Off with `neck` 0.
struct neck {
  struct options {
    double neck = 2;  // a neck: its length at most this ratio of sqrt(body's area) (0: off)
    double neck_balance = 0.25;     // the smaller body: at least this ratio of the core's area
    double neck_narrowing = 1;      // the neck at most this ratio of the body's sections (0: any)
    double neck_persistence = 0.5;  // the core's ends: this ratio of the limbs' persistence
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("neck", o.neck,
            option_spec{
                .range = {0, 100},
                .unit = "share of sqrt(the body's area)",
                .help = "a core with a neck shorter than this is cut in two there (0: never)"});
      visit("neck_balance", o.neck_balance,
            option_spec{.range = {0, 1},
                        .unit = "share of the core's area",
                        .help = "the smaller body holds at least this"});
      visit(
          "neck_narrowing", o.neck_narrowing,
          option_spec{.range = {0, 100},
                      .unit = "ratio of sections",
                      .help = "the neck is at most this times the body's widest section (0: any)"});
      visit("neck_persistence", o.neck_persistence,
            option_spec{.range = {0, 10},
                        .unit = "share of the limbs' persistence",
                        .help = "the core's ends' least persistence"});
    }
    bool on() const { return neck > 0; }
  };
  options opt{};

  void operator()(state& st) const;
};

}  // namespace arges::merge_tree

#ifndef ARGES_COMPILED
#include "arges/segmentation/merge_tree/neck.ipp"
#endif
