// arges/segmentation/merge_tree/wall.hpp: the thin-wall rule (thin_wall.hpp). A cup's inside
// is a limb of the merge tree (pf is low along the rim, high at the two bottoms), but it is
// one side of a wall: a limb's region that lies against surface facing it from outside over
// most of its area is part of the core. The neck pass asks the same of a body it cuts (a
// vessel's rim is a neck by its length). docs/merge-tree.md, "Thin walls".
// Definitions: wall.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include "arges/compiled.hpp"
#include "arges/parameters.hpp"
#include "arges/segmentation/merge_tree/state.hpp"

namespace arges::merge_tree {

/// Drops the limbs that are a wall's side; lap "wall" when there were regions to look at.
/// Off with `wall` 0.
struct wall {
  struct options {
    double wall = 0.06;           // the wall's thickness: ratio of sqrt(area) (0: off)
    double wall_share = 0.7;      // a side: this ratio of its area within that of the other side
    double wall_min_area = 0.05;  // a side: at least this ratio of the surface's area
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("wall", o.wall,
            option_spec{.range = {0, 1},
                        .unit = "share of sqrt(area)",
                        .help = "a limb this close to surface facing it from outside is a wall's "
                                "side (0: never)"});
      visit("wall_share", o.wall_share,
            option_spec{
                .range = {0, 1},
                .unit = "share of the limb's area",
                .help = "a wall's side lies that close over at least this share of its area"});
      visit("wall_min_area", o.wall_min_area,
            option_spec{.range = {0, 1},
                        .unit = "share of the surface area",
                        .help = "a wall's side holds at least this"});
    }
    bool on() const { return wall > 0; }
  };
  options opt{};

  void operator()(state& st) const;
};

}  // namespace arges::merge_tree

#ifndef ARGES_COMPILED
#include "arges/segmentation/merge_tree/wall.ipp"
#endif
