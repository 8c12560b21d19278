// arges/segmentation/merge_tree/cut_crease.hpp: how long a part's cut is and how concave the
// surface turns across it (the minima rule).
//
//   const auto c = arges::cut_crease(t, owner, part, angles, 0.08 * std::sqrt(t.area));
//   // c.length: the cut's length; c.concavity: the mean concave turn across it (radians)
//
// A person sees a part end where the surface turns concave (the minima rule of Hoffman and
// Richards): an arm at the armpit's crease, a wing where it meets the body, a fin at its root.
// A fish's body is convex from its snout to its tail, and the merge tree (merge_tree.hpp)
// still sees its head as a limb, cut halfway along the body where the head's and the tail's
// superlevel sets meet; the humans keep that half in the body. The cut is the edges between
// the part's faces and faces in no part; the band the surface within `radius` of it on both
// sides (a Dijkstra search from the cut's vertices). Each band edge turns the surface by its
// angle (`angles`: signed, negative concave; smoothed, mesh/smoothed_dihedrals.hpp, so that a
// scan's noise does not count), and across the cut in proportion to how parallel to the cut
// it runs: 1 - (dd / l)^2, dd the change of the distance to the cut along the edge, l its
// length. The concavity is the sum of the concave edges' turns times their lengths and that
// weight, over the cut's length: the mean concave turn the surface makes across the cut (a
// crease of angle a along the whole cut gives a, a convex band 0). Cost: the band's edges.
// Definitions: cut_crease.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <span>

#include "arges/compiled.hpp"
#include "arges/mesh/topology.hpp"

namespace arges {

struct cut_crease_measure {
  double length = 0;     // the cut's length, in the mesh's units
  double concavity = 0;  // the mean concave turn across it, radians (0: no concave edge)
};

/// The cut between the faces with `owner[f] == part` and the faces with `owner[f] < 0` (in no
/// part), and the surface's concave turn across it within `radius` (see the header comment).
/// `angles`: one per edge of `t`; another count of either: `invalid_argument`.
cut_crease_measure cut_crease(const topology& t, std::span<const int> owner, int part,
                              std::span<const double> angles, double radius);

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/segmentation/merge_tree/cut_crease.ipp"
#endif
