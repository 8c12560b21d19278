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
// Definitions: salient.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <concepts>
#include <span>
#include <string_view>
#include <vector>

#include "arges/compiled.hpp"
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
      visit("radius_area_factor", o.radius_area_factor,
            option_spec{
                .range = {0, 1},
                .unit = "share of the surface area",
                .help = "r = sqrt(this * area), the neighbourhood of a salient point (3.1.1)"});
      visit("min_relative_pf", o.min_relative_pf,
            option_spec{.range = {0, 1},
                        .unit = "share of pf's range",
                        .help = "salient points need (pf - min) / (max - min) at least this"});
      visit("group_factor", o.group_factor,
            option_spec{.range = {0, 10},
                        .unit = "share of the mean distance",
                        .help = "group salient points closer than this (3.1.1)"});
      visit("linkage", o.linkage,
            option_spec{.help = "transitive: chains of close salient points are one group; "
                                "representative: a point joins the nearest representative"});
    }
  };
  options opt{};

  salient_points operator()(const topology& t, std::span<const double> pf) const;
};

}  // namespace salient

static_assert(salient_policy<salient::paper>);

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/segmentation/salient.ipp"
#endif
