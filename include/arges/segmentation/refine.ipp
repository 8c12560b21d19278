// arges/segmentation/refine.ipp: the definitions of refine.hpp. Included by refine.hpp when
// header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <lemon/preflow.h>
#include <lemon/smart_graph.h>
#include <algorithm>
#include <cmath>
#include <string>

#include "arges/error.hpp"
#include "arges/segmentation/refine.hpp"

namespace arges {

ARGES_INLINE refined_part refine::katz_tal::operator()(const topology& t,
                                                       const partition_boundary& b) const {
  if (opt.smoothing > 0) return (*this)(t, b, edge_angles(t));
  return (*this)(t, b, std::span<const double>(t.edge_dihedral.data(), t.edge_dihedral.size()));
}

ARGES_INLINE refined_part refine::katz_tal::operator()(const topology& t,
                                                       const partition_boundary& b,
                                                       std::span<const double> angles) const {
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
  refined_part cut_part = cut(t, b.source, g, lo, hi, angles);
  cut_part.avg_geod_dist = out.avg_geod_dist;
  return cut_part;
}

ARGES_INLINE std::vector<double> refine::katz_tal::edge_angles(const topology& t) const {
  return smoothed_dihedrals(t, opt.smoothing);
}

ARGES_INLINE refined_part refine::katz_tal::cut(const topology& t, index_t source,
                                                std::span<const double> field, double lo,
                                                double hi, std::span<const double> angles) const {
  if (angles.size() != t.edge_count())
    throw invalid_argument("katz_tal::cut: " + std::to_string(angles.size()) + " angles for " +
                           std::to_string(t.edge_count()) + " edges (edge_angles(t) gives them)");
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
    const double alpha = angles[e];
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

}  // namespace arges
