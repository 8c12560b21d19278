// arges/segmentation/boundary.hpp: the partitioning boundary between each protrusion and the
// core (paper, section 3.1.3, eq. 2).
//
// For each group of salient points:
//  1. The source is refined: the vertex of least pf in the area enclosing the group's salient
//     points, taken as the union of the geodesic paths from the representative to each of
//     them (a single-point group keeps its representative). A geodesic ball reaching the
//     farthest point was tried first: on humans it reaches past the protrusion into the core.
//  2. D = Dijkstra from the source with eq. 2's cost
//       cost(u, v) = delta length(u, v) / avg_length + (1 - delta) |pf(u) - pf(v)| / avg_prot.
//  3. D_coremin = the least D over the core approximation. Iso-contours D = Dc are swept over
//     [(1 - d1) D_coremin, (1 + d2) D_coremin] in `steps` equal steps. At each level the loop
//     kept is the one that separates the source from the core: of the loops bounding the
//     region D < Dc, the one whose outer side holds the most core vertices.
//  4. The sweep stops at the first step whose perimeter exceeds r_max times the previous one:
//     the volume of the object changes abruptly there. The contour *before* the jump is the
//     partitioning boundary, the last one that still lies on the protrusion (the paper says
//     "the closed boundary in which this abrupt change occurs"; the contour after the jump
//     already runs on the body).
//  When the jump comes at the first step, the sweep may have started past the junction: the
//  paper assumes the core approximation reaches close to every protrusion, which fails on
//  round bodies whose pf is nearly flat (the core is then a small cap far from some limbs).
//  `extend_below` then steps below the interval, in the same steps, while the contour below
//  is more than r_max times shorter, and keeps the last one (measured: docs/method.md#9-choices-where-the-paper-is-silent).
//  A sweep without a jump finds no protrusion: the volume never changes abruptly, as on an
//  ellipsoid's ends, so the group has no valid boundary (`valid` false, `jump_found` false)
//  and is dropped. `keep_without_jump` instead falls back to the level D_coremin, the border
//  of the core approximation, which the paper names the first approximation of the boundary.
//  A group whose source lies in the core, or whose sweep finds no loop, is dropped too.
// Definitions: boundary.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <optional>
#include <span>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/geodesic/dijkstra.hpp"
#include "arges/geodesic/iso_contour.hpp"
#include "arges/mesh/topology.hpp"
#include "arges/segmentation/core.hpp"
#include "arges/segmentation/salient.hpp"

namespace arges {

/// The partitioning boundary of one protrusion, with the sweep that found it.
struct partition_boundary {
  int group = -1;
  index_t representative = -1;
  index_t source = -1;            // the refined source
  double d_coremin = 0;
  std::vector<double> levels;     // the swept levels Dc ...
  std::vector<double> perimeters; // ... and the perimeter of the separating loop at each
  bool jump_found = false;
  bool valid = false;
  double level = 0;               // the level of the chosen contour
  contour_loop contour;           // the chosen contour
  std::vector<double> distance;   // D of eq. 2 from the source, per vertex
};

/// A stage that finds one partitioning boundary per group of salient points.
template <class B>
concept boundary_policy = requires(const B& b, const topology& t, std::span<const double> pf,
                                   const salient_points& s, const core_approximation& c) {
  { b(t, pf, s, c) } -> std::convertible_to<std::vector<partition_boundary>>;
};

/// The edge cost of eq. 2 (section 3.1.3, after Lin, Liao and Lin 2007).
struct protrusion_cost {
  std::span<const double> pf;
  double delta = 0.4;
  double avg_length = 1, avg_prot = 1;

  double operator()(const topology& t, index_t u, index_t v, index_t slot) const {
    return delta * t.neighbor_length(slot) / avg_length +
           (1 - delta) * std::abs(pf[u] - pf[v]) / avg_prot;
  }
};

namespace boundary {

/// The paper's partitioning boundary detection (3.1.3).
struct paper {
  struct options {
    double delta = 0.4;   // eq. 2, 3.1.3
    double d1 = 0.1;      // sweep from (1 - d1) D_coremin, 3.1.3
    double d2 = 0.4;      // to (1 + d2) D_coremin, 3.1.3
    double r_max = 1.3;   // perimeter ratio that stops the sweep, 3.1.3
    int steps = 5;        // "fixed steps", each of 10% D_coremin (docs/method.md, section 9)
    bool keep_without_jump = false;  // no jump: drop the group (false) or cut at D_coremin
    bool extend_below = true;        // a jump at the sweep's first step: look below it
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit(
          "delta", o.delta,
          option_spec{.range = {0, 1}, .help = "the weight of length against protrusion (eq. 2)"});
      visit("d1", o.d1,
            option_spec{.range = {0, 1},
                        .unit = "share of D_coremin",
                        .help = "the sweep starts at (1 - d1) D_coremin"});
      visit("d2", o.d2,
            option_spec{.range = {0, 10},
                        .unit = "share of D_coremin",
                        .help = "and ends at (1 + d2) D_coremin"});
      visit("r_max", o.r_max,
            option_spec{.range = {1, 100}, .help = "the perimeter ratio that marks the boundary"});
      visit("steps", o.steps,
            option_spec{.range = {1, 100},
                        .help = "the sweep's steps over [1 - d1, 1 + d2] D_coremin"});
      visit("keep_without_jump", o.keep_without_jump,
            option_spec{
                .help = "a sweep without a jump cuts at D_coremin instead of dropping the part"});
      visit("extend_below", o.extend_below,
            option_spec{.help = "a jump at the sweep's first step: look below the interval (0: the "
                                "paper's literal procedure)"});
    }
  };
  options opt{};

  std::vector<partition_boundary> operator()(const topology& t, std::span<const double> pf,
                                             const salient_points& s,
                                             const core_approximation& c) const;

  static index_t refined_source(std::span<const double> pf, const salient_points& s, std::size_t g,
                                dijkstra_search<>& geodesic);

  void sweep(const topology& t, const core_approximation& c, partition_boundary& b) const;

  // The sweep jumped at its first step, so its first contour may already lie past the
  // junction, on the body: step down while the contour below is more than r_max times
  // shorter, and keep the last contour before that jump.
  void descend(const topology& t, const core_approximation& c, partition_boundary& b) const;

  // Of the loops of D = level, the one whose outer side (D >= level) holds the most core
  // vertices; ties to the longer loop, then to the first.
  static std::optional<contour_loop> separating_loop(const topology& t, const core_approximation& c,
                                                     std::span<const double> d, double level);
};

}  // namespace boundary

static_assert(boundary_policy<boundary::paper>);

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/segmentation/boundary.ipp"
#endif
