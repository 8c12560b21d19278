// arges/mesh/smoothed_dihedrals.hpp: the signed dihedral angle of each edge of a surface
// smoothed by a few Laplacian steps: its concavity at the scale of a few edges.
//
//   const std::vector<double> angles = arges::smoothed_dihedrals(t, 5);
//   // angles[e]: as t.edge_dihedral[e] (positive convex, negative concave), smoothed
//
// The Katz-Tal minimum cut (segmentation/refine.hpp) follows concave edges. On a scanned or
// noisy surface every edge is a little concave or convex at random, and the cut wanders along
// the noise instead of the crease where a limb meets the body. Each step moves every vertex
// halfway to the mean of its neighbours (an umbrella step, on a copy of the positions): noise
// of the size of an edge fades within a few steps, a crease a limb's width across stays.
// Smoothing shrinks the surface a little, which changes no angle that matters here. 0 steps
// gives t.edge_dihedral. Cost O(steps (V + E)).
// Definitions: smoothed_dihedrals.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <vector>

#include "arges/compiled.hpp"
#include "arges/mesh/topology.hpp"

namespace arges {

/// The signed dihedral angle of every edge of `t` after `steps` umbrella steps of its
/// positions (see the header comment).
std::vector<double> smoothed_dihedrals(const topology& t, int steps);

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/mesh/smoothed_dihedrals.ipp"
#endif
