// arges/matching/weighted_arg_distance.hpp: the EMD of two ARGs with node weights other than the
// paper's uniform ones: the protrusions weigh by their share of the object's surface area (not
// from the paper).
//
// The paper (3.2) gives every node of the padded graphs the weight 1/n, n the larger node count.
// A tiny part then weighs as much as a limb: an object cut into many slivers matches another's
// parts with slivers, or deletes its slivers (attributes near u_delete, so B(D_delete) near 0),
// and is near every object. Weighing the protrusions by their area makes a sliver move little
// mass, and a large part has to find a large counterpart or pay B(D_delete) for what is left.
//
// Formulation, for ARGs g (p protrusions, area shares a_i) and h (q protrusions, b_j), n the
// larger node count:
//   - each core weighs 1/n, as in the paper: the cores match only each other (eq. 4);
//   - g's protrusions weigh p/n in all, as in the paper, shared in proportion to area^e
//     (`node_weights::area_exponent` e: 1 the area, 0.5 its square root):
//     w_i = (p/n) a_i^e / sum_k a_k^e; h's likewise, q/n in all. Keeping the paper's totals
//     keeps what uniform weights tell by the count of parts: the larger graph's surplus mass
//     pays B(D_delete), where shares normalised to one total per graph match a graph of 3
//     parts to one of 9 without a deletion, and the count of parts would tell nothing
//     (docs/performance.md, "Measured choices cited by the code");
//   - each graph gets one delete node carrying the other's protrusion mass (S_h = sum w_j for
//     g's, S_g for h's), so that both sides total 1/n + S_g + S_h: a balanced problem, in which
//     a protrusion of mass w matched to one of mass v < w moves v at A(D_normal) and pays
//     B(D_delete) for w - v, which the other graph's delete node takes;
//   - costs: A(D_fixed) core-core, A(D_normal) protrusion-protrusion, B(D_delete) protrusion-
//     delete on either side, 0 delete-delete (the mass both delete nodes keep where
//     protrusions matched protrusions), +infinity otherwise.
// With e = 0 every node weighs 1/n, the paper's weights; the problem differs from the paper's
// padding only in that a protrusion of the smaller graph may also be deleted, which an optimum
// does only where deleting both of two parts costs less than matching them.
// The cores' flow 1/n is forced (their only finite arc on either side), so the solve is the
// (p + 1) x (q + 1) transportation problem of the protrusions and the delete nodes, by an exact
// solver of the workspace's type (`transportation_simplex` by default). Distance = total cost /
// mass moved, the delete nodes' exchange left out (no matching, only the balance): eq. 3's cost
// per unit of flow. The mass moved is 1, as the paper's, unless parts of both graphs are
// deleted (then the mean cost per unit moved, so that a distance stays within the range of the
// ground costs, whatever the mass moved; the choice against the total cost: docs/performance.md,
// "Measured choices cited by the code").
//
// Uniform weights (`node_weights{}`, the default) are the paper's: `arg_distance` with
// `assignment`, to the bit.
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "arges/emd/emd.hpp"
#include "arges/error.hpp"
#include "arges/graph/arg.hpp"
#include "arges/matching/arg_ground_distance.hpp"
#include "arges/parameters.hpp"

namespace arges {

/// How the nodes of an ARG weigh in its EMD: the paper's uniform weights (`area_exponent`
/// empty, the default), or protrusions weighing in proportion to area^area_exponent (see the
/// header comment), which needs the ARGs' `arg::area`.
struct node_weights {
  std::optional<double> area_exponent{};

  bool uniform() const { return !area_exponent; }

  /// "uniform", "area" (exponent 1), "sqrt_area" (0.5), or "area^E".
  std::string name() const {
    if (!area_exponent) return "uniform";
    if (*area_exponent == 1) return "area";
    if (*area_exponent == 0.5) return "sqrt_area";
    return "area^" + shortest_text(*area_exponent);
  }
  /// The weights `name()` writes as `text`; throws `invalid_argument` naming it otherwise (an
  /// exponent must be a finite number >= 0).
  static node_weights from_name(std::string_view text) {
    if (text == "uniform") return {};
    if (text == "area") return {1.0};
    if (text == "sqrt_area") return {0.5};
    const std::string_view prefix = "area^";
    if (text.starts_with(prefix)) {
      const std::string_view e = text.substr(prefix.size());
      double x = -1;
      const auto [end, ec] = std::from_chars(e.data(), e.data() + e.size(), x);
      if (ec == std::errc{} && end == e.data() + e.size() && x >= 0 && std::isfinite(x))
        return {x};
    }
    throw invalid_argument("node weights \"" + std::string(text) +
                           "\": uniform, area, sqrt_area or area^E (E a number >= 0)");
  }

  bool operator==(const node_weights&) const = default;
};

/// The buffers of `weighted_arg_distance`: the paper's structured solve for uniform weights,
/// an `emd_workspace` of `Solver` (an exact `emd_solver`) for the others. No allocation once
/// warm. Not thread-safe: one per thread.
template <emd_solver Solver = transportation_simplex>
struct weighted_arg_workspace {
  emd_workspace<assignment> uniform;
  emd_workspace<Solver> weighted;
  std::vector<double> costs, mass_g, mass_h;
  emd_result result;
};

namespace detail {

// The masses of g's protrusions under area exponent e into `mass` (p values, total p c, c the
// weight of a node under uniform weights); their sum, added in order, is the returned value.
template <class U, class B>
double protrusion_masses(const arg<U, B>& g, double e, double c, std::vector<double>& mass) {
  const std::size_t p = g.protrusion_count();
  mass.resize(p);
  double total = 0;
  for (std::size_t i = 0; i < p; ++i) total += mass[i] = std::pow(g.area[i + 1], e);
  if (p > 0 && !(total > 0 && std::isfinite(total)))
    throw invalid_argument("weighted_arg_distance: protrusions of total area^" +
                           shortest_text(e) + " " + std::to_string(total) +
                           " (their area shares are all 0?)");
  const double share = static_cast<double>(p) * c;
  double sum = 0;
  for (double& m : mass) sum += m = share * m / total;
  return sum;
}

}  // namespace detail

/// The EMD of two ARGs (eq. 3) under ground distance `d` (an `arg_node_distance`) with node
/// weights `w` (see the header comment), using workspace `ws`. Uniform weights: `arg_distance`
/// with `assignment` (the paper). Others need both ARGs' `arg::area` (one share per node):
/// otherwise `invalid_argument`. The result's flows go from g's nodes (rows; g's delete node
/// is row g.node_count()) to h's (columns; h's delete node is h.node_count()), the delete
/// nodes' exchange left out, as it is of total_flow; no potentials. The reference stays valid
/// until the next call with `ws`.
template <class U, class B, class D, emd_solver Solver>
  requires arg_node_distance<D, U, B>
const emd_result& weighted_arg_distance(const arg<U, B>& g, const arg<U, B>& h, const D& d,
                                        const node_weights& w,
                                        weighted_arg_workspace<Solver>& ws) {
  if (w.uniform()) return arg_distance(g, h, d, ws.uniform);
  const std::size_t ng = g.node_count(), nh = h.node_count();
  if (ng == 0 || nh == 0 || g.binary.size() != ng || h.binary.size() != nh)
    throw invalid_argument("weighted_arg_distance: ARGs of " + std::to_string(ng) + " and " +
                           std::to_string(nh) + " nodes, or unary and binary sizes differ");
  if (g.area.size() != ng || h.area.size() != nh)
    throw invalid_argument("weighted_arg_distance: node weights \"" + w.name() +
                           "\" need the area share of every node (arg::area), and an ARG of " +
                           std::to_string(g.area.size() == ng ? nh : ng) + " nodes has " +
                           std::to_string(g.area.size() == ng ? h.area.size() : g.area.size()));
  const std::size_t p = ng - 1, q = nh - 1;
  const double c = 1.0 / static_cast<double>(std::max(ng, nh));
  const double sg = detail::protrusion_masses(g, *w.area_exponent, c, ws.mass_g);
  const double sh = detail::protrusion_masses(h, *w.area_exponent, c, ws.mass_h);
  emd_result& r = ws.result;
  r.flows.clear();
  r.potentials_a.clear();
  r.potentials_b.clear();
  // The costs of the (p + 1) x (q + 1) problem: protrusions of g then its delete node (rows),
  // those of h then its delete node (columns). arg_costs lays out A(D_normal) p x q, then
  // B(D_delete) of h's protrusions, then the core cost; g's delete costs after them.
  ws.costs.resize(p * q + q + 1 + p);
  double* matched = ws.costs.data();
  double* deleted_h = matched + p * q;
  detail::arg_costs(g, h, true, d, matched, deleted_h, deleted_h + q);
  const double core = deleted_h[q];
  double* deleted_g = deleted_h + q + 1;
  for (std::size_t i = 0; i < p; ++i) deleted_g[i] = d.delete_cost(g.unary[i + 1]);
  r.flows.push_back({0, 0, c});
  r.total_cost = c * core;
  r.total_flow = c;
  r.status = emd_status::optimal;
  if (p > 0 || q > 0) {
    ws.mass_g.push_back(sh);  // g's delete node takes h's protrusion mass, and the other way
    ws.mass_h.push_back(sg);
    const emd_result& t = ws.weighted.solve_with(
        p + 1, q + 1,
        [&](std::span<double> cost) {
          for (std::size_t i = 0; i <= p; ++i)
            for (std::size_t j = 0; j <= q; ++j)
              cost[i * (q + 1) + j] = i < p && j < q ? matched[i * q + j]
                                      : i < p        ? deleted_g[i]
                                      : j < q        ? deleted_h[j]
                                                     : 0.0;
        },
        ws.mass_g, ws.mass_h);
    r.status = t.status;
    for (const flow& f : t.flows) {
      const bool both_deleted = f.from == static_cast<index_t>(p) && f.to == static_cast<index_t>(q);
      if (both_deleted || !(f.amount > 0)) continue;
      r.flows.push_back({f.from + 1, f.to + 1, f.amount});
      r.total_flow += f.amount;
    }
    r.total_cost += t.total_cost;  // the delete nodes' exchange costs 0
  }
  r.distance = r.status == emd_status::optimal ? r.total_cost / r.total_flow
                                               : std::numeric_limits<double>::infinity();
  return r;
}

/// One-shot `weighted_arg_distance` (allocates its workspace).
template <class U, class B, class D>
  requires arg_node_distance<D, U, B>
emd_result weighted_arg_distance(const arg<U, B>& g, const arg<U, B>& h, const D& d,
                                 const node_weights& w) {
  weighted_arg_workspace<> ws;
  return weighted_arg_distance(g, h, d, w, ws);
}

}  // namespace arges
