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
#pragma once

#include <algorithm>
#include <concepts>
#include <numeric>
#include <span>
#include <vector>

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
      visit("path_fraction", o.path_fraction);
    }
  };
  options opt{};

  core_approximation operator()(const topology& t, std::span<const double> pf,
                                const salient_points& s) const {
    const auto n = static_cast<index_t>(t.vertex_count());
    core_approximation out;
    out.in_core.assign(n, 0);
    std::vector<char> on_path(n, 0);
    dijkstra_search<> search(t);
    const auto& reps = s.representatives;
    const auto mark = [&](index_t target) {
      for (index_t w = target; w != -1; w = search.predecessor(w)) on_path[w] = 1;
    };
    if (reps.empty()) {
      std::fill(out.in_core.begin(), out.in_core.end(), 1);
      out.pf_threshold = *std::max_element(pf.begin(), pf.end());
      return out;
    }
    if (reps.size() == 1) {
      search.run(reps[0]);
      mark(static_cast<index_t>(std::min_element(pf.begin(), pf.end()) - pf.begin()));
    }
    for (std::size_t i = 0; i + 1 < reps.size(); ++i) {
      search.run(reps[i]);
      for (std::size_t j = i + 1; j < reps.size(); ++j) mark(reps[j]);
    }
    for (index_t v = 0; v < n; ++v)
      if (on_path[v]) out.paths.push_back(v);

    std::vector<index_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](index_t a, index_t b) { return pf[a] < pf[b] || (pf[a] == pf[b] && a < b); });
    const auto wanted = static_cast<std::size_t>(
        std::ceil(opt.path_fraction * static_cast<double>(out.paths.size())));
    std::size_t have = 0;
    for (index_t v : order) {
      if (have >= wanted && have > 0) break;
      out.in_core[v] = 1;
      out.pf_threshold = pf[v];
      have += on_path[v];
    }
    return out;
  }
};

}  // namespace core

static_assert(core_policy<core::paper>);

}  // namespace arges
