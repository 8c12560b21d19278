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
// flat regions the shorter one wins; off by default, as in Katz and Tal (README: measured).
#pragma once

#include <lemon/preflow.h>
#include <lemon/smart_graph.h>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <span>
#include <vector>

#include "arges/geodesic/dijkstra.hpp"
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
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("band_low", o.band_low);
      visit("band_high", o.band_high);
      visit("convex_eta", o.convex_eta);
      visit("length_weighted", o.length_weighted);
    }
  };
  options opt{};

  refined_part operator()(const topology& t, const partition_boundary& b) const {
    refined_part out;
    if (!b.valid || b.contour.edges.empty()) return out;
    dijkstra_search<> search(t);
    search.run(b.source);
    const auto& g = search.distances();

    double sum = 0;
    for (index_t e : b.contour.edges) {
      const auto [u, v] = t.edge_vertices[e];
      // Interpolate g where the contour crosses the edge, as the contour's point was.
      const double s = (b.level - b.distance[u]) / (b.distance[v] - b.distance[u]);
      sum += g[u] + s * (g[v] - g[u]);
    }
    out.avg_geod_dist = sum / static_cast<double>(b.contour.edges.size());
    const double lo = opt.band_low * out.avg_geod_dist, hi = opt.band_high * out.avg_geod_dist;
    refined_part cut_part = cut(t, b.source, g, lo, hi);
    cut_part.avg_geod_dist = out.avg_geod_dist;
    return cut_part;
  }

  /// The minimum cut through the band C of the faces whose values of `field` (per vertex)
  /// reach into [lo, hi], between the faces reached from `source` without entering C (A) and
  /// the others (B): the cut of `operator()`, whose field is the geodesic distance from the
  /// refined source. Another field (segmentation/merge_tree.hpp: pf) gives a band along its
  /// level sets.
  refined_part cut(const topology& t, index_t source, std::span<const double> field, double lo,
                   double hi) const {
    refined_part out;
    const auto& g = field;
    const std::size_t nf = t.face_count();
    enum : char { none, in_a, in_c };
    std::vector<char> region(nf, none);
    for (std::size_t f = 0; f < nf; ++f) {
      const auto& q = t.faces[f];
      const double fmin = std::min({g[q[0]], g[q[1]], g[q[2]]});
      const double fmax = std::max({g[q[0]], g[q[1]], g[q[2]]});
      if (fmin <= hi && fmax >= lo) region[f] = in_c;
    }
    index_t seed = -1;  // a face at the source outside C
    for (std::size_t f = 0; f < nf && seed < 0; ++f)
      for (index_t v : t.faces[f])
        if (v == source && region[f] != in_c) seed = static_cast<index_t>(f);
    if (seed < 0) return out;
    std::vector<index_t> stack{seed};
    region[seed] = in_a;
    std::size_t a_count = 1;
    while (!stack.empty()) {
      const index_t f = stack.back();
      stack.pop_back();
      for (index_t h : t.face_neighbors[f])
        if (region[h] == none) {
          region[h] = in_a;
          ++a_count;
          stack.push_back(h);
        }
    }
    out.fuzzy_faces = static_cast<std::size_t>(std::count(region.begin(), region.end(), in_c));
    if (out.fuzzy_faces == 0 || a_count + out.fuzzy_faces >= nf) return out;  // B empty

    // Flow network on C: source terminal linked to C's faces next to A, sink to those next to B.
    std::vector<double> ang(t.edge_count());
    double mean_ang = 0;
    for (std::size_t e = 0; e < t.edge_count(); ++e) {
      const double alpha = t.edge_dihedral[e];
      ang[e] = (alpha < 0 ? 1.0 : opt.convex_eta) * (1 - std::cos(alpha));
      mean_ang += ang[e];
    }
    mean_ang /= static_cast<double>(t.edge_count());
    if (!(mean_ang > 0)) mean_ang = 1;

    lemon::SmartDigraph net;
    lemon::SmartDigraph::ArcMap<double> cap(net);
    std::vector<int> node_of(nf, -1);
    std::vector<index_t> c_faces;
    for (std::size_t f = 0; f < nf; ++f)
      if (region[f] == in_c) {
        node_of[f] = net.id(net.addNode());
        c_faces.push_back(static_cast<index_t>(f));
      }
    const auto s_node = net.addNode(), t_node = net.addNode();
    const double infinite = 1e30;
    const auto arc = [&](lemon::SmartDigraph::Node x, lemon::SmartDigraph::Node y, double c) {
      cap[net.addArc(x, y)] = c;
    };
    for (index_t f : c_faces) {
      const auto x = net.nodeFromId(node_of[f]);
      for (int k = 0; k < 3; ++k) {
        const index_t h = t.face_neighbors[f][k];
        if (region[h] == in_a) {
          arc(s_node, x, infinite);
        } else if (region[h] == none) {
          arc(x, t_node, infinite);
        } else if (h > f) {
          const index_t e = t.face_edges[f][k];
          double c = 1.0 / (1.0 + ang[e] / mean_ang);
          if (opt.length_weighted) c *= t.edge_length[e] / t.mean_edge_length;
          const auto y = net.nodeFromId(node_of[h]);
          arc(x, y, c);
          arc(y, x, c);
        }
      }
    }
    lemon::Preflow<lemon::SmartDigraph, lemon::SmartDigraph::ArcMap<double>> flow(net, cap, s_node,
                                                                                  t_node);
    flow.runMinCut();
    for (std::size_t f = 0; f < nf; ++f)
      if (region[f] == in_a || (region[f] == in_c && flow.minCut(net.nodeFromId(node_of[f]))))
        out.faces.push_back(static_cast<index_t>(f));
    out.valid = !out.faces.empty();
    return out;
  }
};

}  // namespace refine

static_assert(refine_policy<refine::katz_tal>);

}  // namespace arges
