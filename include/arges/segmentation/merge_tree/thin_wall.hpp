// arges/segmentation/merge_tree/thin_wall.hpp: which regions of a surface are one side of a thin
// wall (the inside of a cup against its outside).
//
//   const auto side = arges::thin_wall_sides(t, region_of, regions,
//                                            {.thickness = 0.06 * std::sqrt(t.area)});
//   // side[g]: region g lies against oppositely facing surface outside it over most of its area
//
// A vessel's inside and outside are one surface folded over at the rim. pf (protrusion.hpp)
// is low along the rim and high at the two bottoms, so the merge tree (merge_tree.hpp) sees the
// inside and the outside as two limbs, each holding a third of the cup, where a person sees one
// body and its handle. What sets such a region apart from a limb is that nearly all of it lies
// close against other surface facing the other way: the wall's other side. A limb's surface faces
// the air; two legs pressed together touch along a strip, and a wing's two sides are one region.
// A vertex of region g lies against the wall's other side when a vertex outside g (another
// region or the rest, -1) lies within `thickness` of it and its normal points against g's
// (cosine below -0.5). Region g is a side when it holds at least `min_area` of the surface and
// such vertices hold at least `share` of its vertex area. Vertices are bucketed in a grid of
// cells `thickness` wide, so a vertex looks at 27 cells; a region's scan stops as soon as its
// answer is known (most limbs fail within the first third of their vertices).
// Definitions: thin_wall.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <span>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/mesh/topology.hpp"

namespace arges {

struct thin_wall_options {
  double thickness = 0;   // the wall's largest thickness, in the mesh's units
  double share = 0.7;     // a side's least share of its area against the other side
  double min_area = 0.0;  // a side's least share of the surface
};

/// For each region 0..regions-1 of `region_of` (per vertex; -1: no region), whether it is one
/// side of a thin wall (see the header comment).
std::vector<char> thin_wall_sides(const topology& t, std::span<const int> region_of,
                                  int regions, const thin_wall_options& opt);

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/segmentation/merge_tree/thin_wall.ipp"
#endif
