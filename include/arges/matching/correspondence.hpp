// arges/matching/correspondence.hpp: why two objects match: the part pairs of an ARG distance,
// read from the EMD's flows (docs/matching.md).
//
// `arg_distance(g, h, d)` moves the nodes' weight of g onto h's (padding the smaller graph
// with delete nodes, paper 3.2); each flow says which part of g went where:
//   - to a node of h: the two parts correspond (the cores always do: no other arc is finite);
//   - to a delete node: the part of g has no counterpart in h, and the other way round.
// `correspond` groups the flows by pair (a solver may split a node's weight over several
// arcs where optima tie), gives each pair its ground distance and its share of the distance:
// share = flow x cost / total cost, so the shares of all pairs sum to 1 (or are all 0 when the
// distance is 0). It needs only the graphs, the ground distance (any `arg_node_distance`) and
// the result, so it serves every attribute and segmentation policy and every solver.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "arges/emd/signature.hpp"
#include "arges/error.hpp"
#include "arges/graph/arg.hpp"
#include "arges/matching/arg_ground_distance.hpp"

namespace arges {

/// One pair of an ARG match: node `a` of the first graph and node `b` of the second (0 = the
/// core), or `unmatched` on the side of a delete node.
struct part_pair {
  static constexpr index_t unmatched = -1;
  index_t a = unmatched;
  index_t b = unmatched;
  double flow = 0;   // the weight moved between them (1/n per node, n the larger node count)
  double cost = 0;   // their ground distance (eq. 4)
  double share = 0;  // flow x cost over the match's total cost
};

/// How a table or a picture names node `n` of a pair: "core", its number, or `none` for a
/// delete node (`part_pair::unmatched`).
inline std::string part_name(index_t n, std::string_view none) {
  return n == part_pair::unmatched ? std::string(none) : n == 0 ? "core" : std::to_string(n);
}

/// The pairs of a match: `matched` (a part of each graph, the cores first, then by `a`),
/// `deleted` (a part of one graph matched to a delete node of the other: `a` or `b` is
/// `part_pair::unmatched`; by `a`, then by `b`), and the distance they make up.
struct correspondence {
  std::vector<part_pair> matched;
  std::vector<part_pair> deleted;
  double distance = 0;
};

/// The correspondence of the match `r` = arg_distance(g, h, d) (its flows, rows g's nodes and
/// padding, columns h's). Throws `invalid_argument` when a flow names a node outside the padded
/// graphs or joins two delete nodes.
template <class U, class B, class D>
requires arg_node_distance<D, U, B> correspondence correspond(const arg<U, B>& g,
                                                              const arg<U, B>& h, const D& d,
                                                              const emd_result& r) {
  const auto ng = static_cast<index_t>(g.node_count()), nh = static_cast<index_t>(h.node_count());
  const index_t n = std::max(ng, nh);
  correspondence c;
  c.distance = r.distance;
  auto add = [](std::vector<part_pair>& to, index_t a, index_t b, double flow, double cost) {
    const auto same = [&](const part_pair& p) { return p.a == a && p.b == b; };
    if (const auto it = std::find_if(to.begin(), to.end(), same); it != to.end())
      it->flow += flow;
    else
      to.push_back({a, b, flow, cost, 0});
  };
  for (const flow& f : r.flows) {
    if (f.from < 0 || f.from >= n || f.to < 0 || f.to >= n)
      throw invalid_argument("correspond: a flow from node " + std::to_string(f.from) + " to " +
                             std::to_string(f.to) + " of graphs padded to " + std::to_string(n));
    if (!(f.amount > 0)) continue;
    const bool in_g = f.from < ng, in_h = f.to < nh;
    const auto i = static_cast<std::size_t>(f.from), j = static_cast<std::size_t>(f.to);
    if (in_g && in_h)
      add(c.matched, f.from, f.to, f.amount,
          i == 0 && j == 0 ? d.core_cost(g.unary[0], h.unary[0])
                           : d.protrusion_cost(g.unary[i], g.binary[i], h.unary[j], h.binary[j]));
    else if (in_g)
      add(c.deleted, f.from, part_pair::unmatched, f.amount, d.delete_cost(g.unary[i]));
    else if (in_h)
      add(c.deleted, part_pair::unmatched, f.to, f.amount, d.delete_cost(h.unary[j]));
    else
      throw invalid_argument("correspond: a flow joins two delete nodes (" +
                             std::to_string(f.from) + ", " + std::to_string(f.to) + ")");
  }
  double total = 0;
  for (const auto* v : {&c.matched, &c.deleted})
    for (const part_pair& p : *v) total += p.flow * p.cost;
  for (auto* v : {&c.matched, &c.deleted})
    for (part_pair& p : *v) p.share = total > 0 ? p.flow * p.cost / total : 0.0;
  const auto by_nodes = [](const part_pair& x, const part_pair& y) {
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  };
  std::sort(c.matched.begin(), c.matched.end(), by_nodes);
  // Unmatched parts of g first (a >= 0), then those of h.
  std::sort(c.deleted.begin(), c.deleted.end(), [&](const part_pair& x, const part_pair& y) {
    const bool xg = x.a != part_pair::unmatched, yg = y.a != part_pair::unmatched;
    return xg != yg ? xg : by_nodes(x, y);
  });
  return c;
}

}  // namespace arges
