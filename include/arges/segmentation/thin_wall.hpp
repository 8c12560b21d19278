// arges/segmentation/thin_wall.hpp: the share of a region's surface that lies against other
// surface across a thin wall (the inside of a cup against its outside).
//
//   const auto share = arges::thin_wall_shares(t, region_of, regions, 0.04 * std::sqrt(t.area));
//   // share[g]: the area share of region g within the distance of oppositely facing surface
//   //           outside region g
//
// A vessel's inside and outside are one surface folded over at the rim. pf (protrusion.hpp)
// is low along the rim and high at the two bottoms, so the merge tree (merge_tree.hpp) sees the
// inside and the outside as two limbs, each holding a third of the cup, where a person sees one
// body and its handle. What sets such a region apart from a limb is that nearly all of it lies
// close against other surface facing the other way: the wall's other side. A limb's surface faces
// the air; two legs pressed together touch along a strip, and a wing's two sides are one region.
// A vertex of region g counts when a vertex outside g (another region or the rest, -1) lies
// within `thickness` of it and its normal points against g's (cosine below -0.5); the share is
// of g's vertex area. Vertices are bucketed in a grid of cells `thickness` wide, so a query
// looks at 27 cells: linear in the vertex count.
// Definitions: thin_wall.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <span>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/mesh/topology.hpp"

namespace arges {

/// For each region 0..regions-1 of `region_of` (per vertex; -1: no region), the share of its
/// vertex area within `thickness` of an oppositely facing vertex outside it (see the header
/// comment).
std::vector<double> thin_wall_shares(const topology& t, std::span<const int> region_of,
                                     int regions, double thickness);

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/segmentation/thin_wall.ipp"
#endif
