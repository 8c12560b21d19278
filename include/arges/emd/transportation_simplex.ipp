// arges/emd/transportation_simplex.ipp: the definitions of transportation_simplex.hpp. Included by
// transportation_simplex.hpp when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <algorithm>
#include <cmath>

#include "arges/error.hpp"
#include "arges/emd/transportation_simplex.hpp"

namespace arges {

ARGES_INLINE void transportation_simplex::solve(const transport_problem& p, workspace& w,
                                                emd_result& r) const {
  using detail::lex_cost;
  const std::size_t n = p.n, m = p.m;
  // Exact equality decides the dummy line: a difference of rounding size gets a dummy that
  // carries that much, which changes nothing measurable.
  const bool dummy_col = p.total_a > p.total_b, dummy_row = p.total_b > p.total_a;
  const std::size_t N = n + (dummy_row ? 1 : 0), M = m + (dummy_col ? 1 : 0);
  const double tol = 1e-11 * p.max_cost;  // rounding of potentials: sums of <= N + M costs

  w.c.assign(N * M, lex_cost{});
  w.is_basic.assign(N * M, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j) {
      const double x = p.at(i, j);
      w.c[i * M + j] = std::isinf(x) ? lex_cost{1, 0} : lex_cost{0, x};
    }
  w.supply.assign(p.a.begin(), p.a.end());
  w.demand.assign(p.b.begin(), p.b.end());
  if (dummy_row) w.supply.push_back(p.total_b - p.total_a);
  if (dummy_col) w.demand.push_back(p.total_a - p.total_b);

  russell(w, N, M);
  const std::size_t nodes = N + M;
  std::size_t degenerate_run = 0;
  const std::size_t bland_limit =
      bland_after < 0 ? nodes + 1 : static_cast<std::size_t>(bland_after);
  const std::size_t max_pivots = 50 * nodes * nodes + 1000;
  for (std::size_t pivot = 0;; ++pivot) {
    if (pivot > max_pivots)
      throw numerical_error("transportation_simplex: no convergence (numerical trouble)");
    build_tree(w, N, M);
    potentials(w, N, M);
    // Entering cell: most negative reduced cost, or Bland's first improving one.
    const bool bland = degenerate_run >= bland_limit;
    std::size_t enter = N * M;
    lex_cost best{};
    for (std::size_t i = 0; i < N && !(bland && enter < N * M); ++i)
      for (std::size_t j = 0; j < M; ++j) {
        const std::size_t k = i * M + j;
        if (w.is_basic[k]) continue;
        const lex_cost rc = w.c[k] - w.u[i] - w.v[j];
        const bool improving = rc.big < 0 || (rc.big == 0 && rc.small < -tol);
        if (improving && (enter == N * M || rc < best)) {
          enter = k;
          best = rc;
          if (bland) break;
        }
      }
    if (enter == N * M) break;
    const double moved = pivot_on(w, N, M, enter);
    degenerate_run = moved > 0 ? 0 : degenerate_run + 1;
  }
  finish(p, w, N, M, dummy_row, dummy_col, r);
}

ARGES_INLINE void transportation_simplex::russell(workspace& w, std::size_t N, std::size_t M) {
  using detail::lex_cost;
  w.basis.clear();
  w.row_active.assign(N, 1);
  w.col_active.assign(M, 1);
  std::size_t rows_left = N, cols_left = M;
  while (rows_left > 0 && cols_left > 0) {
    w.row_max.assign(N, lex_cost{-1, 0});
    w.col_max.assign(M, lex_cost{-1, 0});
    for (std::size_t i = 0; i < N; ++i) {
      if (!w.row_active[i]) continue;
      for (std::size_t j = 0; j < M; ++j) {
        if (!w.col_active[j]) continue;
        const lex_cost c = w.c[i * M + j];
        if (w.row_max[i] < c) w.row_max[i] = c;
        if (w.col_max[j] < c) w.col_max[j] = c;
      }
    }
    std::size_t bi = 0, bj = 0;
    lex_cost best{};
    bool found = false;
    for (std::size_t i = 0; i < N; ++i) {
      if (!w.row_active[i]) continue;
      for (std::size_t j = 0; j < M; ++j) {
        if (!w.col_active[j]) continue;
        const lex_cost delta = w.c[i * M + j] - w.row_max[i] - w.col_max[j];
        if (!found || delta < best) {
          best = delta;
          bi = i;
          bj = j;
          found = true;
        }
      }
    }
    const double x = std::min(w.supply[bi], w.demand[bj]);
    w.basis.push_back({static_cast<index_t>(bi), static_cast<index_t>(bj), x});
    w.is_basic[bi * M + bj] = 1;
    const bool row_done = w.supply[bi] <= w.demand[bj];
    w.supply[bi] -= x;
    w.demand[bj] -= x;
    if (rows_left == 1 && cols_left == 1) {
      rows_left = cols_left = 0;
    } else if (cols_left == 1 || (rows_left > 1 && row_done)) {
      w.row_active[bi] = 0;
      --rows_left;
    } else {
      w.col_active[bj] = 0;
      --cols_left;
    }
  }
}

ARGES_INLINE void transportation_simplex::build_tree(workspace& w, std::size_t N, std::size_t M) {
  const std::size_t nodes = N + M;
  w.adj_start.assign(nodes + 1, 0);
  for (const auto& c : w.basis) {
    ++w.adj_start[static_cast<std::size_t>(c.i) + 1];
    ++w.adj_start[N + static_cast<std::size_t>(c.j) + 1];
  }
  for (std::size_t k = 0; k < nodes; ++k) w.adj_start[k + 1] += w.adj_start[k];
  w.adj.resize(2 * w.basis.size());
  w.parent.assign(w.adj_start.begin(), w.adj_start.end() - 1);  // fill cursors
  for (std::size_t k = 0; k < w.basis.size(); ++k) {
    w.adj[w.parent[w.basis[k].i]++] = static_cast<index_t>(k);
    w.adj[w.parent[N + w.basis[k].j]++] = static_cast<index_t>(k);
  }
}

ARGES_INLINE void transportation_simplex::potentials(workspace& w, std::size_t N, std::size_t M) {
  w.u.assign(N, {});
  w.v.assign(M, {});
  w.known.assign(N + M, 0);
  w.queue.assign(1, 0);
  w.known[0] = 1;
  for (std::size_t q = 0; q < w.queue.size(); ++q) {
    const auto x = static_cast<std::size_t>(w.queue[q]);
    for (index_t s = w.adj_start[x]; s < w.adj_start[x + 1]; ++s) {
      const auto& c = w.basis[w.adj[s]];
      const std::size_t i = c.i, j = c.j, y = x < N ? N + j : i;
      if (w.known[y]) continue;
      w.known[y] = 1;
      if (x < N)
        w.v[j] = w.c[i * M + j] - w.u[i];
      else
        w.u[i] = w.c[i * M + j] - w.v[j];
      w.queue.push_back(static_cast<index_t>(y));
    }
  }
}

ARGES_INLINE double transportation_simplex::pivot_on(workspace& w, std::size_t N, std::size_t M,
                                                     std::size_t enter) {
  const std::size_t ei = enter / M, ej = enter % M, target = N + ej;
  w.parent.assign(N + M, -1);  // cell through which a node was reached
  w.known.assign(N + M, 0);
  w.queue.assign(1, static_cast<index_t>(ei));
  w.known[ei] = 1;
  for (std::size_t q = 0; q < w.queue.size() && !w.known[target]; ++q) {
    const auto x = static_cast<std::size_t>(w.queue[q]);
    for (index_t s = w.adj_start[x]; s < w.adj_start[x + 1]; ++s) {
      const auto& c = w.basis[w.adj[s]];
      const std::size_t y = x < N ? N + static_cast<std::size_t>(c.j) : c.i;
      if (w.known[y]) continue;
      w.known[y] = 1;
      w.parent[y] = w.adj[s];
      w.queue.push_back(static_cast<index_t>(y));
    }
  }
  // Walk back from the column: cells at even positions lose theta, odd ones gain it.
  w.path.clear();
  for (std::size_t y = target; y != ei;) {
    const auto& c = w.basis[w.parent[y]];
    w.path.push_back(w.parent[y]);
    y = y < N ? N + static_cast<std::size_t>(c.j) : c.i;
  }
  std::size_t leave = 0;
  double theta = 0;
  for (std::size_t t = 0; t < w.path.size(); t += 2) {
    const auto& c = w.basis[w.path[t]];
    const std::size_t key = c.i * M + c.j;
    const auto& l = w.basis[w.path[leave]];
    if (t == 0 || c.x < theta || (c.x == theta && key < l.i * M + l.j)) {
      theta = c.x;
      leave = t;
    }
  }
  for (std::size_t t = 0; t < w.path.size(); ++t) {
    auto& c = w.basis[w.path[t]];
    c.x = t % 2 == 0 ? c.x - theta : c.x + theta;
  }
  auto& out = w.basis[w.path[leave]];
  w.is_basic[out.i * M + out.j] = 0;
  out = {static_cast<index_t>(ei), static_cast<index_t>(ej), theta};
  w.is_basic[enter] = 1;
  return theta;
}

ARGES_INLINE void transportation_simplex::finish(const transport_problem& p, workspace& w,
                                                 std::size_t N, std::size_t M, bool dummy_row,
                                                 bool dummy_col, emd_result& r) {
  const std::size_t n = p.n, m = p.m;
  // Rounding leaves crumbs of this size on cells whose exact flow is 0.
  const double crumb = 1e-12 * std::max(p.total_a, p.total_b) * static_cast<double>(N + M);
  r.flows.clear();
  r.potentials_a.clear();
  r.potentials_b.clear();
  for (const auto& c : w.basis) {
    if (static_cast<std::size_t>(c.i) >= n || static_cast<std::size_t>(c.j) >= m) continue;
    if (w.c[c.i * M + c.j].big > 0) {
      if (c.x > crumb) {
        r.flows.clear();
        r.status = emd_status::infeasible;
        return;
      }
      continue;
    }
    if (c.x > 0) r.flows.push_back({c.i, c.j, c.x});
  }
  r.status = emd_status::optimal;
  // Real potentials: u = u.small + K u.big with K large enough that every allowed cell whose
  // reduced cost is positive in its big part stays dual feasible.
  double K = 0;
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < M; ++j) {
      const auto c = w.c[i * M + j];
      if (c.big > 0) continue;
      const auto rc = c - w.u[i] - w.v[j];
      if (rc.big > 0) K = std::max(K, -rc.small / rc.big);
    }
  double shift_u = 0, shift_v = 0;  // make the dummy's potential 0 (see emd_result)
  if (dummy_col) {
    const double vd = w.v[m].small + K * w.v[m].big;
    shift_u = vd;
    shift_v = -vd;
  } else if (dummy_row) {
    const double ud = w.u[n].small + K * w.u[n].big;
    shift_u = -ud;
    shift_v = ud;
  }
  for (std::size_t i = 0; i < n; ++i)
    r.potentials_a.push_back(w.u[i].small + K * w.u[i].big + shift_u);
  for (std::size_t j = 0; j < m; ++j)
    r.potentials_b.push_back(w.v[j].small + K * w.v[j].big + shift_v);
}

}  // namespace arges
