// arges/segmentation/merge_tree/core_handles.hpp: the handles of a core (a cup's handle, a vase's
// ears): the thin tubes that join the body at both ends, found by the level sets of pf that go
// round them without cutting the surface in two.
//
//   const auto found = arges::core_handles(t, pf, in_part, {});
//   for (const auto& h : found) ... h.faces, a part of its own (merge_tree/handles.hpp)
//
// A handle is a loop of the surface, not a branch: it has no maximum of pf of its own (or a low
// one), so the merge tree never sees it as a limb. What it has is its meridian: a short closed
// curve round the tube that does not cut the surface in two, which a curve round a limb, a bump
// or the body always does. The level sets of pf give the candidates: at `levels` levels across
// the core's range of pf (the faces with `in_part[f] == 0`), every loop of the iso-contour that
// lies in the core and is shorter than `ratio` times the longest loop of its level (the body's
// section there) is a meridian when the two ends of one of its edges stay joined by a path of
// the vertex graph that crosses none of its edges (a search from both ends at once, which
// stops as soon as one side runs out: a small loop costs its inside). Cut along all meridians
// at once, the core falls into the body (its largest piece, which holds the handles' ends at
// their attachments) and slices of tube between meridians of consecutive levels; the slices
// joined across a meridian are one handle, returned when it holds `min_area` to `max_area` of
// the surface. Exact topology, so the noise of a mesh makes no handle; a ring (a bearing), whose
// two sections at a level are as long as each other, has no short meridian.
// Definitions: core_handles.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <span>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/mesh/topology.hpp"

namespace arges {

struct handle_options {
  int levels = 64;          // pf levels across the core's range searched for meridians
  double ratio = 0.3;       // a meridian: shorter than this share of its level's longest loop
  double min_area = 0.005;  // a handle's least share of the surface
  double max_area = 0.3;    // and its largest
};

/// A handle: its faces (ascending) and its vertex of highest pf.
struct core_handle {
  std::vector<index_t> faces;
  index_t top = -1;
};

/// The handles of the core (the faces with `in_part[f] == 0`; see the header comment), by
/// their first face.
std::vector<core_handle> core_handles(const topology& t, std::span<const double> pf,
                                      std::span<const char> in_part,
                                      const handle_options& opt = {});

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/segmentation/merge_tree/core_handles.ipp"
#endif
