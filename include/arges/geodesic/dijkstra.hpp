// arges/geodesic/dijkstra.hpp: shortest paths over the vertex graph of a topology.
//
// Geodesic distances in arges are Dijkstra distances along mesh edges, as in the paper
// (section 3.1: the protrusion function, the salient-point neighbourhoods, the distance D of
// eq. 2). They overestimate the true surface geodesic by a factor that depends on the mesh
// (tests/test_geodesic.cpp, "Dijkstra geodesics on the icosphere", states the bound measured on an
// icosphere).
//
// `dijkstra_search` keeps its buffers between runs and resets only the vertices a run touched,
// so many small radius-limited searches (salient points) cost what they visit, not O(V) each.
// Determinism: the heap orders (distance, vertex) pairs, so ties are broken by vertex index_t.
#pragma once

#include <concepts>
#include <functional>
#include <limits>
#include <queue>
#include <span>
#include <vector>

#include "arges/mesh/topology.hpp"

namespace arges {

/// Cost of the edge from u to v, the `slot`-th entry of the CSR (topology::neighbors).
template <class C>
concept edge_cost = requires(const C& c, const topology& t, index_t u, index_t v, index_t slot) {
  { c(t, u, v, slot) } -> std::convertible_to<double>;
};

/// The default cost: Euclidean edge length.
struct edge_length {
  double operator()(const topology& t, index_t, index_t, index_t slot) const {
    return t.neighbor_length(slot);
  }
};

inline constexpr double unreached = std::numeric_limits<double>::infinity();

/// A reusable single- or multi-source Dijkstra search over `topology` with cost `Cost`
/// (non-negative). After `run`, `distance(v)` is the least cost from any source (`unreached`
/// beyond the radius), `source(v)` the source it came from and `predecessor(v)` the previous
/// vertex on the path (-1 at a source). `settled()` lists the reached vertices by distance.
template <edge_cost Cost = edge_length>
class dijkstra_search {
 public:
  explicit dijkstra_search(const topology& t, Cost cost = {})
      : topo_(&t), cost_(std::move(cost)),
        dist_(t.vertex_count(), unreached),
        pred_(t.vertex_count(), -1),
        src_(t.vertex_count(), -1) {}

  /// Searches from `sources` up to distance `radius` (inclusive).
  void run(std::span<const index_t> sources, double radius = unreached) {
    for (index_t v : touched_) reset(v);  // every settled vertex was touched
    settled_.clear();
    touched_.clear();
    heap_ = {};
    for (index_t s : sources) {
      if (dist_[s] == 0) continue;  // a source listed twice
      dist_[s] = 0;
      src_[s] = s;
      touched_.push_back(s);
      heap_.push({0.0, s});
    }
    const topology& t = *topo_;
    while (!heap_.empty()) {
      const auto [d, u] = heap_.top();
      heap_.pop();
      if (d > dist_[u]) continue;  // a stale entry
      settled_.push_back(u);
      for (index_t slot = t.vertex_offsets[u]; slot < t.vertex_offsets[u + 1]; ++slot) {
        const index_t v = t.neighbors[slot];
        const double nd = d + cost_(t, u, v, slot);
        if (nd < dist_[v] && nd <= radius) {
          if (dist_[v] == unreached) touched_.push_back(v);
          dist_[v] = nd;
          pred_[v] = u;
          src_[v] = src_[u];
          heap_.push({nd, v});
        }
      }
    }
  }
  void run(index_t source, double radius = unreached) {
    run(std::span<const index_t>(&source, 1), radius);
  }

  double distance(index_t v) const { return dist_[v]; }
  index_t predecessor(index_t v) const { return pred_[v]; }
  index_t source(index_t v) const { return src_[v]; }
  const std::vector<double>& distances() const { return dist_; }
  std::span<const index_t> settled() const { return settled_; }

  /// The vertices of the path from the nearest source to `v`, source first.
  std::vector<index_t> path_to(index_t v) const {
    std::vector<index_t> p;
    if (dist_[v] == unreached) return p;
    for (index_t w = v; w != -1; w = pred_[w]) p.push_back(w);
    return {p.rbegin(), p.rend()};
  }

 private:
  void reset(index_t v) {
    dist_[v] = unreached;
    pred_[v] = -1;
    src_[v] = -1;
  }

  using entry = std::pair<double, index_t>;
  const topology* topo_;
  Cost cost_;
  std::vector<double> dist_;
  std::vector<index_t> pred_, src_;
  std::vector<index_t> settled_, touched_;
  std::priority_queue<entry, std::vector<entry>, std::greater<>> heap_;
};

/// One-shot: distances from `sources` to every vertex (`unreached` beyond `radius`).
template <edge_cost Cost = edge_length>
std::vector<double> geodesic_distances(const topology& t, std::span<const index_t> sources,
                                       Cost cost = {}, double radius = unreached) {
  dijkstra_search<Cost> search(t, std::move(cost));
  search.run(sources, radius);
  return search.distances();
}

}  // namespace arges
