// arges/emd/lemon_network_simplex.ipp: the definitions of lemon_network_simplex.hpp. Included by
// lemon_network_simplex.hpp when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <lemon/network_simplex.h>
#include <lemon/smart_graph.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "arges/emd/lemon_network_simplex.hpp"

namespace arges {

namespace detail {

struct lemon_state {
  using graph = lemon::SmartDigraph;
  using solver = lemon::NetworkSimplex<graph, std::int64_t, double>;
  graph g;
  graph::ArcMap<double> cost{g};
  graph::NodeMap<std::int64_t> supply{g};
  std::vector<graph::Node> nodes;
  std::vector<graph::Arc> arcs;       // in row-major order of the allowed pairs
  std::vector<std::size_t> arc_cell;  // i * m + j of each arc, or npos for the dummy's arcs
  std::optional<solver> ns;
  // The arc pattern the graph was built for.
  std::size_t n = 0, m = 0;
  int dummy = 0;  // 0: none, 1: dummy column, 2: dummy row
  std::vector<char> allowed;
};

}  // namespace detail

ARGES_INLINE lemon_network_simplex::workspace::workspace()
    : state(std::make_unique<detail::lemon_state>()) {}
ARGES_INLINE lemon_network_simplex::workspace::workspace(workspace&&) noexcept = default;
ARGES_INLINE lemon_network_simplex::workspace& lemon_network_simplex::workspace::operator=(
    workspace&&) noexcept = default;
ARGES_INLINE lemon_network_simplex::workspace::~workspace() = default;

ARGES_INLINE void lemon_network_simplex::solve(const transport_problem& p, workspace& w,
                                               emd_result& r) const {
  auto& s = *w.state;
  const std::size_t n = p.n, m = p.m;
  const double weight_scale = std::ldexp(1.0, weight_bits) / std::max(p.total_a, p.total_b);
  const double cost_scale = p.max_cost > 0 ? std::ldexp(1.0, cost_bits) / p.max_cost : 1.0;
  std::int64_t total_a = 0, total_b = 0;
  for (double x : p.a) total_a += std::llround(x * weight_scale);
  for (double x : p.b) total_b += std::llround(x * weight_scale);
  const int dummy = total_a > total_b ? 1 : total_b > total_a ? 2 : 0;

  bool same = s.ns.has_value() && s.n == n && s.m == m && s.dummy == dummy;
  for (std::size_t k = 0; same && k < n * m; ++k) same = s.allowed[k] == !std::isinf(p.cost[k]);
  if (!same) rebuild(p, dummy, s);

  for (std::size_t i = 0; i < n; ++i) s.supply[s.nodes[i]] = std::llround(p.a[i] * weight_scale);
  for (std::size_t j = 0; j < m; ++j)
    s.supply[s.nodes[n + j]] = -std::llround(p.b[j] * weight_scale);
  if (dummy == 1) s.supply[s.nodes[n + m]] = -(total_a - total_b);
  if (dummy == 2) s.supply[s.nodes[n + m]] = total_b - total_a;
  for (std::size_t k = 0; k < s.arcs.size(); ++k)
    s.cost[s.arcs[k]] =
        s.arc_cell[k] == npos ? 0.0 : std::nearbyint(p.cost[s.arc_cell[k]] * cost_scale);

  s.ns->resetParams();
  s.ns->supplyMap(s.supply).costMap(s.cost);
  r.flows.clear();
  r.potentials_a.clear();
  r.potentials_b.clear();
  if (s.ns->run() != detail::lemon_state::solver::OPTIMAL) {
    r.status = emd_status::infeasible;
    return;
  }
  r.status = emd_status::optimal;
  for (std::size_t k = 0; k < s.arcs.size(); ++k) {
    if (s.arc_cell[k] == npos) continue;
    const std::int64_t f = s.ns->flow(s.arcs[k]);
    if (f > 0)
      r.flows.push_back({static_cast<index_t>(s.arc_cell[k] / m),
                         static_cast<index_t>(s.arc_cell[k] % m),
                         static_cast<double>(f) / weight_scale});
  }
}

ARGES_INLINE void lemon_network_simplex::rebuild(const transport_problem& p, int dummy,
                                                 detail::lemon_state& s) {
  const std::size_t n = p.n, m = p.m;
  s.ns.reset();
  s.g.clear();
  s.nodes.clear();
  s.arcs.clear();
  s.arc_cell.clear();
  s.allowed.assign(n * m, 0);
  for (std::size_t k = 0; k < n + m + (dummy ? 1 : 0); ++k) s.nodes.push_back(s.g.addNode());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j) {
      if (std::isinf(p.at(i, j))) continue;
      s.allowed[i * m + j] = 1;
      s.arcs.push_back(s.g.addArc(s.nodes[i], s.nodes[n + j]));
      s.arc_cell.push_back(i * m + j);
    }
  // The dummy takes the excess: from every row (dummy column) or to every column (dummy row).
  for (std::size_t k = 0; dummy == 1 && k < n; ++k) {
    s.arcs.push_back(s.g.addArc(s.nodes[k], s.nodes[n + m]));
    s.arc_cell.push_back(npos);
  }
  for (std::size_t k = 0; dummy == 2 && k < m; ++k) {
    s.arcs.push_back(s.g.addArc(s.nodes[n + m], s.nodes[n + k]));
    s.arc_cell.push_back(npos);
  }
  s.n = n;
  s.m = m;
  s.dummy = dummy;
  s.ns.emplace(s.g);
}

}  // namespace arges
