// arges/segmentation/core.hpp: the approximation of the core, the object's main body
// (paper, section 3.1.2).
//
// P is the set of vertices on the minimum-cost (geodesic) paths between every pair of
// representative salient points. Vertices are added in ascending order of pf until the set
// holds `path_fraction` = 15% of the vertices of P: the low-pf part of every path, which lies
// in the body, is then inside, and the protrusions are separated from each other.
//
// With a single representative there are no pairs; P is then the path from it to the vertex
// of least pf, which keeps the definition's intent (the core is the low end of the paths from
// the protrusions). With none, the whole mesh is core.
// Definitions: core.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <algorithm>
#include <concepts>
#include <span>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/geodesic/dijkstra.hpp"
#include "arges/mesh/topology.hpp"
#include "arges/segmentation/salient.hpp"

namespace arges {

/// The core approximation: `in_core[v]` is 1 for core vertices, the first vertices in
/// ascending (pf, index) order up to the one that completed the share of P (its pf is
/// `pf_threshold`); `paths` are the vertices of P, each once, ascending.
struct core_approximation {
  std::vector<char> in_core;
  std::vector<index_t> paths;
  double pf_threshold = 0;

  std::size_t size() const {
    return static_cast<std::size_t>(std::count(in_core.begin(), in_core.end(), 1));
  }
};

/// A stage that approximates the core from the protrusion function and the salient points.
template <class C>
concept core_policy =
    requires(const C& c, const topology& t, std::span<const double> pf, const salient_points& s) {
      { c(t, pf, s) } -> std::convertible_to<core_approximation>;
    };

namespace core {

/// The paper's core approximation (3.1.2).
struct paper {
  struct options {
    double path_fraction = 0.15;  // share of P's vertices the core must contain, 3.1.2
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("path_fraction", o.path_fraction,
            option_spec{.range = {0, 1},
                        .unit = "share of P's vertices",
                        .help = "the least the core contains (3.1.2)"});
    }
  };
  options opt{};

  core_approximation operator()(const topology& t, std::span<const double> pf,
                                const salient_points& s) const;
};

}  // namespace core

static_assert(core_policy<core::paper>);

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/segmentation/core.ipp"
#endif
