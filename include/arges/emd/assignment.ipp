// arges/emd/assignment.ipp: the definitions of assignment.hpp. Included by assignment.hpp when
// header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "arges/error.hpp"
#include "arges/emd/assignment.hpp"

namespace arges {

ARGES_INLINE bool assignment::applies(const transport_problem& p) {
  if (p.n != p.m) return false;
  const double w = p.a[0], tol = 1e-12 * w;
  for (double x : p.a)
    if (std::abs(x - w) > tol) return false;
  for (double x : p.b)
    if (std::abs(x - w) > tol) return false;
  return true;
}

ARGES_INLINE void assignment::solve(const transport_problem& p, workspace& w, emd_result& r) const {
  if (!applies(p))
    throw invalid_argument("assignment: needs equal sizes and equal weights (got " +
                           std::to_string(p.n) + " x " + std::to_string(p.m) +
                           " with unequal weights or sizes); use transportation_simplex");
  const std::size_t n = p.n;
  r.flows.clear();
  const bool feasible = p.has_forbidden
                            ? reduce_and_augment<true>(n, n, p.cost.data(), nullptr, w)
                            : reduce_and_augment<false>(n, n, p.cost.data(), nullptr, w);
  if (!feasible) {
    r.status = emd_status::infeasible;
    r.potentials_a.clear();
    r.potentials_b.clear();
    return;
  }
  const index_t* col_of = w.col_of.data();
  const double amount = p.a[0];
  r.status = emd_status::optimal;
  for (std::size_t i = 0; i < n; ++i)
    r.flows.push_back({static_cast<index_t>(i), col_of[i], amount});
  r.potentials_a.assign(w.u.begin(), w.u.begin() + static_cast<std::ptrdiff_t>(n));
  r.potentials_b.assign(w.v.begin(), w.v.begin() + static_cast<std::ptrdiff_t>(n));
}

ARGES_INLINE void assignment::solve_rectangular(std::size_t rows, std::size_t cols,
                                                std::span<const double> cost,
                                                std::span<const double> free_cost, workspace& w) {
  if (rows == 1 || rows == 2) {
    reserve(rows, cols, w);
    return solve_two_rows(rows, cols, cost.data(), free_cost.data(), w);
  }
  reduce_and_augment<false>(rows, cols, cost.data(), free_cost.data(), w);
}

template <bool forbids>
bool assignment::reduce_and_augment(std::size_t rows, std::size_t cols, const double* cost,
                                    const double* free_cost, workspace& w) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  // Two starts, by shape. With few padding rows (cols - rows <= rows / 2), the square problem
  // with the padding rows implicit, from Jonker and Volgenant's column reduction. With many,
  // their identical rows make the row reduction a long war over ties (3 rows x 12 columns:
  // 3x slower than the other start), so then the rows alone, from v = free_cost: feasible for
  // the padding rows and tight on each, as augmentations only lower the potentials of the
  // columns they match (bench_emd, arg_uneven_assignment).
  const bool padded = 2 * (cols - rows) <= rows;
  const std::size_t n = padded ? cols : rows;  // rows real rows, then n - rows padding rows
  prepare(n, cols, w);
  double* u = w.u.data();
  double* v = w.v.data();
  index_t* row_of = w.row_of.data();
  index_t* col_of = w.col_of.data();
  const rows_of rows_at{cost, free_cost, rows, cols};
  if (!padded) {
    for (std::size_t j = 0; j < cols; ++j) v[j] = free_cost[j];
  } else {
    // Column reduction (Jonker and Volgenant 1987): v_j = least cost of column j, the
    // padding rows' included, and the column goes to that row if it is free (to the next
    // free padding row for a padding minimum). With u = 0 the potentials are feasible and the
    // matching tight. From v = free_cost instead, every row wants the columns dearest to
    // delete, and the price war that follows made the solve of near-square problems slower
    // (docs/performance.md, "Measured choices cited by the code"). The minima row by row, with selects: contiguous, and
    // no branch on which row wins.
    index_t* least_row = w.remaining.data();  // scratch until augment
    for (std::size_t j = 0; j < cols; ++j) {
      v[j] = inf;
      least_row[j] = static_cast<index_t>(n);
    }
    for (std::size_t i = 0; i < rows; ++i) {
      const double* row = cost + i * cols;
      for (std::size_t j = 0; j < cols; ++j) {
        const bool less = row[j] < v[j];  // ties keep the first row
        v[j] = less ? row[j] : v[j];
        least_row[j] = less ? static_cast<index_t>(i) : least_row[j];
      }
    }
    std::size_t next_padding = rows;
    for (std::size_t j = 0; j < cols; ++j) {
      auto bi = static_cast<std::size_t>(least_row[j]);
      if (rows < n && free_cost[j] < v[j]) {
        v[j] = free_cost[j];
        bi = next_padding;  // n once every padding row is taken
      }
      if (forbids && v[j] == inf) return false;  // a column with no allowed arc
      if (bi < n && col_of[bi] < 0) {
        col_of[bi] = static_cast<index_t>(j);
        row_of[j] = static_cast<index_t>(bi);
        next_padding += bi >= rows;
      }
    }
  }
  // Augmenting row reduction (Jonker and Volgenant 1987): a free row takes the column of its
  // least reduced cost u1 and, if its second least u2 is higher, lowers that column's potential
  // by u2 - u1, evicting the column's row, which is served again. Assigned rows stay at their
  // least reduced cost (feasible potentials with u = that cost). Bounded at 2 n steps, past
  // which evicted rows are left to the augmentations.
  index_t* queue = w.path.data();  // free rows; path is scratch until augment
  std::size_t free_rows = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (col_of[i] < 0) queue[free_rows++] = static_cast<index_t>(i);
  std::size_t current = 0, steps = 0;
  while (!forbids && cols >= 2 && current < free_rows) {  // one column: nothing to reduce
    const auto i = static_cast<std::size_t>(queue[current++]);
    const least_two l = least_reduced(rows_at(i), v, cols);
    const double u1 = l.first, u2 = l.second;
    std::size_t j1 = l.at;
    index_t evicted = row_of[j1];
    const double lowered = v[j1] - (u2 - u1);
    const bool lowers = lowered < v[j1];
    if (++steps < 2 * n) {
      if (lowers)
        v[j1] = lowered;
      else if (evicted >= 0) {
        j1 = l.second_at;
        evicted = row_of[j1];
      }
      if (evicted >= 0 && lowers) queue[--current] = evicted;  // served next
    }
    if (evicted >= 0) col_of[static_cast<std::size_t>(evicted)] = -1;
    col_of[i] = static_cast<index_t>(j1);
    row_of[j1] = static_cast<index_t>(i);
  }
  // u from the reduced costs: assigned rows at their column, free rows at their least. With
  // no row reduction (forbids), u = 0 from prepare is that already: v holds column minima.
  for (std::size_t i = 0; !forbids && i < n; ++i) {
    const double* row = rows_at(i);
    if (col_of[i] >= 0) {
      const auto j = static_cast<std::size_t>(col_of[i]);
      u[i] = row[j] - v[j];
      continue;
    }
    double best = row[0] - v[0];
    for (std::size_t j = 1; j < cols; ++j) best = std::min(best, row[j] - v[j]);
    u[i] = best;
  }
  for (std::size_t start = 0; start < n; ++start)
    if (col_of[start] < 0 && !augment(start, cols, rows_at, w) && forbids) return false;
  // The padding rows' potential to 0: the same shift down for the rows, up for the columns.
  // Columns of padding rows are the free ones.
  if (rows == n) return true;
  const double shift = u[rows];
  for (std::size_t i = 0; i < rows; ++i) u[i] -= shift;
  for (std::size_t j = 0; j < cols; ++j) {
    v[j] += shift;
    if (static_cast<std::size_t>(row_of[j]) >= rows) row_of[j] = -1;
  }
  return true;
}

ARGES_INLINE assignment::least_two assignment::least_reduced(const double* row, const double* v,
                                                             std::size_t cols) {
  least_two b{row[0] - v[0], std::numeric_limits<double>::infinity(), 0, cols};
  for (std::size_t j = 1; j < cols; ++j) {
    const double h = row[j] - v[j];
    if (h < b.second) {
      if (h < b.first) {
        b.second = b.first;
        b.second_at = b.at;
        b.first = h;
        b.at = j;
      } else {
        b.second = h;
        b.second_at = j;
      }
    }
  }
  return b;
}

ARGES_INLINE void assignment::reserve(std::size_t rows, std::size_t cols, workspace& w) {
  if (w.u.size() < rows) {
    w.u.resize(rows);
    w.col_of.resize(rows);
  }
  if (w.v.size() < cols) {
    w.v.resize(cols);
    w.path_cost.resize(cols);
    w.row_of.resize(cols);
    w.path.resize(cols);
    w.remaining.resize(cols);
  }
}

ARGES_INLINE void assignment::prepare(std::size_t rows, std::size_t cols, workspace& w) {
  reserve(rows, cols, w);
  std::fill(w.u.begin(), w.u.begin() + static_cast<std::ptrdiff_t>(rows), 0.0);
  std::fill(w.col_of.begin(), w.col_of.begin() + static_cast<std::ptrdiff_t>(rows), -1);
  std::fill(w.row_of.begin(), w.row_of.begin() + static_cast<std::ptrdiff_t>(cols), -1);
}

ARGES_INLINE void assignment::solve_two_rows(std::size_t rows, std::size_t cols, const double* cost,
                                             const double* free_cost, workspace& w) {
  double* u = w.u.data();
  double* v = w.v.data();
  for (std::size_t j = 0; j < cols; ++j) {  // one loop, not two calls: sizes are tiny here
    v[j] = free_cost[j];
    w.row_of[j] = -1;
  }
  const auto match = [&](std::size_t i, std::size_t j) {
    w.col_of[i] = static_cast<index_t>(j);
    w.row_of[j] = static_cast<index_t>(i);
  };
  const least_two a = least_reduced(cost, v, cols);
  if (rows == 1) {
    u[0] = a.first;
    return match(0, a.at);
  }
  const least_two b = least_reduced(cost + cols, v, cols);
  if (a.at != b.at) {
    u[0] = a.first;
    u[1] = b.first;
    match(0, a.at);
    return match(1, b.at);
  }
  const bool first_keeps = a.first + b.second <= a.second + b.first;
  const std::size_t keeper = first_keeps ? 0 : 1;
  const least_two& k = first_keeps ? a : b;
  const least_two& o = first_keeps ? b : a;
  const double loss = o.second - o.first;
  v[k.at] -= loss;
  u[keeper] = k.first + loss;
  u[1 - keeper] = o.second;
  match(keeper, k.at);
  match(1 - keeper, o.second_at);
}

ARGES_INLINE bool assignment::augment(std::size_t start, std::size_t cols, const rows_of& rows_at,
                                      workspace& w) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double* u = w.u.data();
  double* v = w.v.data();
  double* path_cost = w.path_cost.data();
  index_t* row_of = w.row_of.data();
  index_t* col_of = w.col_of.data();
  index_t* path = w.path.data();
  index_t* remaining = w.remaining.data();
  std::size_t left = cols;
  for (std::size_t j = 0; j < cols; ++j) {
    remaining[j] = static_cast<index_t>(cols - 1 - j);
    path_cost[j] = inf;
  }
  double settled = 0;  // length of the path to the last settled column
  std::size_t i = start, sink = cols;
  while (sink == cols) {
    const double* row = rows_at(i);
    const double base = settled - u[i];
    std::size_t index = cols;
    double lowest = inf;
    // Selects rather than branches: which arc wins is data, and mispredictions cost more than
    // the stores (`&`, `|` instead of `&&`, `||` for the same reason).
    for (std::size_t it = 0; it < left; ++it) {
      const auto j = static_cast<std::size_t>(remaining[it]);
      const double rc = base + row[j] - v[j], old = path_cost[j];
      const bool shorter = rc < old;
      const double length = shorter ? rc : old;
      path_cost[j] = length;
      path[j] = shorter ? static_cast<index_t>(i) : path[j];
      // Ties prefer a free column: the path ends sooner.
      const bool take = (length < lowest) | ((length == lowest) & (row_of[j] < 0));
      lowest = take ? length : lowest;
      index = take ? it : index;
    }
    if (lowest == inf) return false;
    settled = lowest;
    const auto j = static_cast<std::size_t>(remaining[index]);
    remaining[index] = remaining[--left];
    remaining[left] = static_cast<index_t>(j);
    if (row_of[j] < 0)
      sink = j;
    else
      i = static_cast<std::size_t>(row_of[j]);
  }
  // Potentials from the path lengths, then flip the path.
  u[start] += settled;
  for (std::size_t k = left + 1; k < cols; ++k) {  // remaining[left] is the sink
    const auto j = static_cast<std::size_t>(remaining[k]);
    const double gain = settled - path_cost[j];
    u[row_of[j]] += gain;
    v[j] -= gain;
  }
  for (std::size_t j = sink;;) {
    const auto ri = static_cast<std::size_t>(path[j]);
    row_of[j] = static_cast<index_t>(ri);
    const auto next = static_cast<std::size_t>(col_of[ri]);
    col_of[ri] = static_cast<index_t>(j);
    if (ri == start) break;
    j = next;
  }
  return true;
}

}  // namespace arges
