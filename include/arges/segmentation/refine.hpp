// arges/segmentation/refine.hpp: refinement of a partitioning boundary by the minimum cut of
// Katz and Tal (SIGGRAPH 2003) on the dual graph (paper, section 3.1.4).
//
// AvgGeodDist is the mean geodesic distance (edge-length Dijkstra) from the refined source to
// the points of the detected boundary. The fuzzy region C holds the faces whose vertices'
// distances reach into [0.9, 1.1] AvgGeodDist (a face is in C when the range of its three
// vertex distances meets the interval, so that C is a closed band even where it is thinner
// than an edge). A = the faces reached breadth-first from the source without entering C (the
// protrusion); B = the remaining faces (the body). The cut through C minimises the sum of
// Katz-Tal capacities
//     cap(f, g) = 1 / (1 + ang(f, g) / mean ang),   ang = eta (1 - cos alpha),
// alpha the angle between the normals of f and g, eta = 1 on concave edges and
// `convex_eta` = 0.1 on convex ones (Katz and Tal use a small eta for convex edges so that cuts
// prefer concavities, after Hoffman and Richards' minima rule), the mean taken over all edges
// of the mesh. LEMON's Preflow computes the maximum flow. `length_weighted` multiplies each
// capacity by its edge's length (relative to the mean), so that among cuts through equally
// flat regions the shorter one wins; off by default, as in Katz and Tal (measured: docs/method.md#9-choices-where-the-paper-is-silent).
// `smoothing` > 0 takes alpha on the surface after that many umbrella steps
// (mesh/smoothed_dihedrals.hpp), so that on a noisy surface the cut follows the crease and not
// the noise; 0, the paper's, takes the mesh's own angles (the merge-tree segmentation's
// choice: docs/experiments/merge-tree.md#a-scans-noise-the-cut-on-smoothed-angles-default).
// Definitions: refine.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <concepts>
#include <span>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/geodesic/dijkstra.hpp"
#include "arges/mesh/smoothed_dihedrals.hpp"
#include "arges/mesh/topology.hpp"
#include "arges/segmentation/boundary.hpp"

namespace arges {

/// The faces of one protrusion after refinement, with the regions that produced them.
struct refined_part {
  std::vector<index_t> faces;   // ascending
  double avg_geod_dist = 0;
  std::size_t fuzzy_faces = 0;  // |C|
  bool valid = false;           // false: no fuzzy band, or A or B empty
};

/// A stage that turns a partitioning boundary into the faces of its protrusion.
template <class R>
concept refine_policy = requires(const R& r, const topology& t, const partition_boundary& b) {
  { r(t, b) } -> std::convertible_to<refined_part>;
};

namespace refine {

/// The paper's refinement: Katz-Tal minimum cut (3.1.4).
struct katz_tal {
  struct options {
    double band_low = 0.9;    // C from 0.9 AvgGeodDist, 3.1.4
    double band_high = 1.1;   // to 1.1 AvgGeodDist, 3.1.4
    double convex_eta = 0.1;  // Katz and Tal 2003: small on convex edges (their 0.1 to 0.2)
    bool length_weighted = false;  // multiply each capacity by its edge's length / mean length
    int smoothing = 0;        // alpha after this many smoothing steps (0: the mesh's own)
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("band_low", o.band_low,
            option_spec{.range = {0, 10},
                        .unit = "AvgGeodDist",
                        .help = "the minimum cut band starts here (3.1.4)"});
      visit("band_high", o.band_high,
            option_spec{.range = {0, 10}, .unit = "AvgGeodDist", .help = "and ends here (3.1.4)"});
      visit("convex_eta", o.convex_eta,
            option_spec{.range = {0, 1},
                        .help = "the capacity's factor on convex edges (Katz and Tal 2003)"});
      visit("length_weighted", o.length_weighted,
            option_spec{.help = "the min-cut capacities weighted by edge length"});
      visit("smoothing", o.smoothing,
            option_spec{.range = {0, 100},
                        .unit = "smoothing steps",
                        .help = "the cut's concavities are those of the surface smoothed so (0: "
                                "the mesh's own)"});
    }
  };
  options opt{};

  refined_part operator()(const topology& t, const partition_boundary& b) const;
  /// The same with the edges' alpha given (`edge_angles(t)`, computed once for a mesh's cuts).
  refined_part operator()(const topology& t, const partition_boundary& b,
                          std::span<const double> angles) const;

  /// The minimum cut through the band C of the faces whose values of `field` (per vertex)
  /// reach into [lo, hi], between the faces reached from `source` without entering C (A) and
  /// the others (B): the cut of `operator()`, whose field is the geodesic distance from the
  /// refined source. Another field (segmentation/merge_tree.hpp: pf) gives a band along its
  /// level sets. `angles` are the edges' alpha: `edge_angles(t)`, computed once for the
  /// cuts of one mesh (another count than t's edges: `invalid_argument`).
  refined_part cut(const topology& t, index_t source, std::span<const double> field, double lo,
                   double hi, std::span<const double> angles) const;

  /// The edges' alpha under these options: t.edge_dihedral, or smoothed (`smoothing`). The
  /// mesh's own are read in place by the calls that take no `angles`.
  std::vector<double> edge_angles(const topology& t) const;
};

}  // namespace refine

static_assert(refine_policy<refine::katz_tal>);

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/segmentation/refine.ipp"
#endif
