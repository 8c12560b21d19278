// arges/emd/assignment.hpp: the assignment EMD solver, the fast path of the paper's case.
//
// With n = m and every weight equal (the paper after padding: all weights 1/n, section 3.2),
// the vertices of the transportation polytope are permutation matrices scaled by the weight
// (Birkhoff), so the EMD is an assignment problem. Solved as Jonker and Volgenant (1987) do:
// column reduction gives feasible potentials and a partial matching for free, their augmenting
// row reduction (where no arc is forbidden) matches more rows cheaply, then each row left free
// gets the cheapest augmenting path by a Dijkstra on reduced costs, with the potentials updated
// once per path from the path lengths (Crouse 2016, IEEE TAES 52(4), as in SciPy's
// linear_sum_assignment). O(n^3) worst case, no allocation once the workspace is warm.
// Infinite costs are arcs nothing uses: a column or row with no allowed arc, or a row that
// reaches no free column, proves the problem infeasible. The potentials are an optimal dual
// solution.
// `solve_rectangular` solves a rows x cols problem (rows <= cols, each row to its own column, a
// price for each column left free) the same way: near square, as the square problem with
// cols - rows implicit rows of those prices; with many free columns, on the rows alone with the
// prices as the columns' starting potentials; one or two rows in closed form. It is
// arg_distance's structured path.
// Definitions: assignment.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/emd/signature.hpp"

namespace arges {

/// Shortest-augmenting-path assignment (Jonker-Volgenant): exact when n = m and all weights of
/// both signatures are equal (to 1e-12 relative); throws `invalid_argument` otherwise.
/// Satisfies `emd_solver`.
struct assignment {
  /// Buffers kept between solves (no allocation once they are large enough). After a solve,
  /// col_of[i] is the column of row i, row_of[j] the row of column j (-1: unmatched), u and v
  /// the row and column potentials.
  struct workspace {
    std::vector<double> u, v, path_cost;
    std::vector<index_t> row_of, col_of, path, remaining;  // -1: unmatched
  };

  /// Whether `p` is an assignment problem: equal sizes, all weights equal.
  static bool applies(const transport_problem& p);

  void solve(const transport_problem& p, workspace& w, emd_result& r) const;

  /// Rectangular assignment with a price for leaving a column free: each of `rows` <= `cols`
  /// rows to its own column, column j either taken by one row i at `cost`(i, j) (rows x cols,
  /// row-major) or left free at `free_cost`[j] (size cols), at the least total. All finite, any
  /// sign: always feasible. Afterwards `w` holds the matching (col_of, row_of) and optimal
  /// potentials of this problem: u_i + v_j <= cost(i, j) with equality on the matching and, if
  /// rows < cols, v_j <= free_cost[j] with equality at the free columns (to rounding). It is the
  /// square assignment padded with cols - rows identical rows of costs `free_cost` (arg_distance's
  /// delete nodes). Near square, it is solved as such with the padding rows implicit, and their
  /// potentials, equal at any optimum, are then shifted to 0.
  static void solve_rectangular(std::size_t rows, std::size_t cols, std::span<const double> cost,
                                std::span<const double> free_cost, workspace& w);

 private:
  // solve_rectangular past its closed forms, and the square solve (free_cost null, rows =
  // cols). With `forbids`, +infinity forbids an arc: false if no assignment of every row exists
  // (a column or row with no allowed arc, or a row that reaches no free column), and no row
  // reduction: on the padded ARG problems, whose forbidden core arcs come with identical delete
  // rows, its branches mispredicted the square solve 1.3x slower (bench_emd,
  // arg_solve_assignment/13), and an infinite second least would need guards in it.
  template <bool forbids>
  static bool reduce_and_augment(std::size_t rows, std::size_t cols, const double* cost,
                                 const double* free_cost, workspace& w);

  // The least and second least reduced costs row[j] - v[j] of a row and their columns (with
  // one column the second is +inf at `cols`); ties keep the first. For the row reduction and
  // solve_two_rows.
  struct least_two {
    double first, second;
    std::size_t at, second_at;
  };
  static least_two least_reduced(const double* row, const double* v, std::size_t cols);

  // Row i of the cost matrix: real rows from `cost`, rows from `rows` on (padding) `free_cost`.
  struct rows_of {
    const double* cost;
    const double* free_cost;
    std::size_t rows, cols;
    const double* operator()(std::size_t i) const {
      return i < rows ? cost + i * cols : free_cost;
    }
  };

  // Sizes the buffers: they only grow, so a warm workspace allocates and clears nothing.
  static void reserve(std::size_t rows, std::size_t cols, workspace& w);

  // reserve, then an empty matching with u = 0.
  static void prepare(std::size_t rows, std::size_t cols, workspace& w);

  // solve_rectangular for 1 or 2 rows in closed form. With h_ij = cost(i, j) -
  // free_cost[j] (what matching row i to column j saves over leaving j free), one row takes its
  // least h; two rows take theirs if the columns differ, else one of them its second least,
  // whichever sum is lower (the first row's best at ties). Potentials: v = free_cost, u_i the
  // matched h, except on a shared best column a, which row r keeps: v_a is lowered by what the
  // other row loses by its second choice, and u_r raised by as much (feasible because that
  // loss is at most what r would lose).
  static void solve_two_rows(std::size_t rows, std::size_t cols, const double* cost,
                             const double* free_cost, workspace& w);

  // Augments the matching along the cheapest path from the free row `start` to a free column:
  // a Dijkstra on the reduced costs (>= 0 while the potentials are feasible), then the
  // potentials are updated from the path lengths, which keeps them feasible and the matched arcs
  // tight. False if no free column is in reach (no matching of every row exists). The settled
  // columns collect at the end of `remaining`, so the update visits only them and their rows.
  static bool augment(std::size_t start, std::size_t cols, const rows_of& rows_at, workspace& w);
};

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/emd/assignment.ipp"
#endif
