// arges/segmentation/salient.hpp: salient points, their groups and representatives
// (paper, section 3.1.1).
//
// A vertex is salient when its protrusion value exceeds that of every vertex within the
// geodesic radius r = sqrt(5e-3 * area(S)) (the radius of Lin, Liao and Lin 2007), and when it
// lies far from the centre of the object. The paper filters "according to the protrusion
// function" without a threshold; here a salient point must have a normalised protrusion value
// (pf - min pf) / (max pf - min pf) of at least `min_relative_pf` = 0.25: on the PSB the
// centre's bumps (chests, bellies, shoulders) stay under it, while short protrusions such as a
// teddy's ears or a hand's thumb stay above. Salient points closer than half the mean geodesic
// distance between all salient points are grouped (transitively); a group's representative is
// its point of largest pf.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <numeric>
#include <span>
#include <string_view>
#include <vector>

#include "arges/geodesic/dijkstra.hpp"
#include "arges/mesh/topology.hpp"
#include "arges/parameters.hpp"

namespace arges {

/// The salient points of a mesh, grouped. `group[i]` is the group of `points[i]`;
/// `representatives[g]` the vertex of largest pf in group g. Groups are numbered by decreasing
/// pf of their representatives; points by decreasing pf.
struct salient_points {
  std::vector<index_t> points;
  std::vector<int> group;
  std::vector<index_t> representatives;
  double radius = 0;          // the neighbourhood radius used
  double group_distance = 0;  // the grouping threshold used

  std::size_t group_count() const { return representatives.size(); }
};

/// A stage that finds salient points from the topology and the protrusion function.
template <class S>
concept salient_policy = requires(const S& s, const topology& t, std::span<const double> pf) {
  { s(t, pf) } -> std::convertible_to<salient_points>;
};

namespace salient {

/// How salient points closer than the threshold form groups (3.1.1). `transitive`: single
/// linkage, a chain of close points is one group (docs/method.md's reading). `representative`: by
/// decreasing pf, a point joins the group of the nearest representative closer than the
/// threshold, or else becomes a new group's representative, so that no chain of intermediate
/// points (a shoulder between a head and a hand) merges two protrusions.
enum class grouping { transitive, representative };

inline const char* to_string(grouping g) {
  return g == grouping::transitive ? "transitive" : "representative";
}
/// Sets `g` from its name; false when `text` names none.
inline bool from_string(std::string_view text, grouping& g) {
  return enum_from_string(text, g, {grouping::transitive, grouping::representative});
}

/// The paper's salient points (3.1.1).
struct paper {
  struct options {
    double radius_area_factor = 5e-3;  // r = sqrt(factor * area(S)), 3.1.1 after [LLL07]
    double min_relative_pf = 0.25;     // far from the centre: not in the paper, see above
    double group_factor = 0.5;         // group below factor * mean distance, 3.1.1
    /// How points join groups (the paper: "close to each other", see the header comment).
    grouping linkage = grouping::transitive;
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("radius_area_factor", o.radius_area_factor);
      visit("min_relative_pf", o.min_relative_pf);
      visit("group_factor", o.group_factor);
      visit("grouping", o.linkage);
    }
  };
  options opt{};

  salient_points operator()(const topology& t, std::span<const double> pf) const {
    const auto n = static_cast<index_t>(t.vertex_count());
    salient_points out;
    out.radius = std::sqrt(opt.radius_area_factor * t.area);
    const auto [lo, hi] = std::minmax_element(pf.begin(), pf.end());
    const double floor = *lo + opt.min_relative_pf * (*hi - *lo);
    // (pf, vertex) ordering: a plateau of equal values yields one maximum, the smallest index.
    const auto above = [&](index_t a, index_t b) {
      return pf[a] > pf[b] || (pf[a] == pf[b] && a < b);
    };

    dijkstra_search<> search(t);
    for (index_t v = 0; v < n; ++v) {
      if (pf[v] < floor) continue;
      bool is_max = true;
      // The 1-ring rejects almost every vertex before a radius search is paid for.
      for (index_t s = t.vertex_offsets[v]; s < t.vertex_offsets[v + 1] && is_max; ++s)
        is_max = above(v, t.neighbors[s]);
      if (!is_max) continue;
      search.run(v, out.radius);
      for (index_t w : search.settled())
        if (w != v && !above(v, w)) {
          is_max = false;
          break;
        }
      if (is_max) out.points.push_back(v);
    }
    std::sort(out.points.begin(), out.points.end(), above);

    const std::size_t k = out.points.size();
    std::vector<std::vector<double>> d(k);
    double sum = 0;
    for (std::size_t i = 0; i < k; ++i) {
      search.run(out.points[i]);
      d[i].resize(k);
      for (std::size_t j = 0; j < k; ++j) d[i][j] = search.distance(out.points[j]);
      for (std::size_t j = 0; j < i; ++j) sum += d[i][j];
    }
    const double pairs = static_cast<double>(k * (k - 1) / 2);
    out.group_distance = k > 1 ? opt.group_factor * sum / pairs : 0;

    out.group.assign(k, -1);
    if (opt.linkage == grouping::representative) {
      // Points are sorted by decreasing pf: each representative precedes its members.
      std::vector<std::size_t> reps;
      for (std::size_t i = 0; i < k; ++i) {
        std::size_t best = k;
        for (std::size_t r : reps)
          if (d[i][r] < out.group_distance && (best == k || d[i][r] < d[i][best])) best = r;
        if (best == k) {
          out.group[i] = static_cast<int>(reps.size());
          reps.push_back(i);
          out.representatives.push_back(out.points[i]);
        } else {
          out.group[i] = out.group[best];
        }
      }
      return out;
    }
    // Union-find; the root of a group is its point of largest pf (the smallest position).
    std::vector<std::size_t> parent(k);
    std::iota(parent.begin(), parent.end(), 0);
    const auto root = [&](std::size_t i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    for (std::size_t i = 0; i < k; ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (d[i][j] < out.group_distance) {
          const auto a = root(i), b = root(j);
          parent[std::max(a, b)] = std::min(a, b);
        }
    std::vector<int> group_of_root(k, -1);
    for (std::size_t i = 0; i < k; ++i) {
      const auto r = root(i);
      if (group_of_root[r] < 0) {
        group_of_root[r] = static_cast<int>(out.representatives.size());
        out.representatives.push_back(out.points[r]);
      }
      out.group[i] = group_of_root[r];
    }
    return out;
  }
};

}  // namespace salient

static_assert(salient_policy<salient::paper>);

}  // namespace arges
