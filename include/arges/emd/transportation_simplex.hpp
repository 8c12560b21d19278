// arges/emd/transportation_simplex.hpp: the transportation simplex EMD solver.
//
// The method of Rubner, Tomasi and Guibas (IJCV 2000, section 4.1 and appendix), itself the
// transportation simplex of Hillier and Lieberman: a basis of n + m - 1 cells forming a
// spanning tree of the bipartite graph, potentials solved along the tree, the entering cell of
// most negative reduced cost (Dantzig), the leaving cell by the ratio test along the tree
// cycle. Written here for any sizes and weights:
// - Russell's approximation gives the initial basis (as Rubner et al.).
// - Unequal totals get a dummy row or column of cost 0 holding the difference, so only the
//   smaller total moves (partial matching).
// - Forbidden (infinite) costs enter as the lexicographic big-M method: every cost is the pair
//   (number of forbidden arcs, real cost) compared lexicographically, which is big-M with M
//   infinitely large and exact in floating point; an optimum that still moves weight along a
//   forbidden arc proves the problem infeasible.
// - Degeneracy: the initial basis keeps zero-flow cells so that it is always a tree; after
//   n + m + 1 degenerate pivots in a row the entering rule switches to Bland's (the first
//   improving cell), which cannot cycle, until a pivot moves weight again.
// Cost: O((n + m) n m) for the initial basis, O(n m) per pivot. It is exact up to rounding,
// and returns an optimal dual solution (see emd_result).
// Definitions: transportation_simplex.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <vector>

#include "arges/compiled.hpp"
#include "arges/emd/signature.hpp"

namespace arges {

namespace detail {

// A cost of the lexicographic big-M method: `big` counts forbidden arcs (an integer, exact in
// a double), `small` is the real cost.
struct lex_cost {
  double big = 0;
  double small = 0;
};
inline lex_cost operator+(lex_cost x, lex_cost y) { return {x.big + y.big, x.small + y.small}; }
inline lex_cost operator-(lex_cost x, lex_cost y) { return {x.big - y.big, x.small - y.small}; }
inline bool operator<(lex_cost x, lex_cost y) {
  return x.big < y.big || (x.big == y.big && x.small < y.small);
}

}  // namespace detail

/// The transportation simplex of Rubner et al. (IJCV 2000): any sizes, any weights, forbidden
/// arcs; returns the dual potentials. Satisfies `emd_solver`.
struct transportation_simplex {
  /// Consecutive degenerate pivots before Bland's rule takes over; -1: n + m + 1 (the rule is
  /// a guard against cycling, which the random tests never reach; 0 uses it throughout).
  int bland_after = -1;

  /// Buffers kept between solves (no allocation once they are large enough).
  struct workspace {
    struct cell {
      index_t i;
      index_t j;
      double x;  // flow
    };
    std::vector<detail::lex_cost> c;  // N x M with the dummy line, row-major
    std::vector<char> is_basic;       // N x M
    std::vector<cell> basis;          // N + M - 1 cells: a spanning tree
    std::vector<double> supply, demand;
    std::vector<detail::lex_cost> u, v, row_max, col_max;
    std::vector<char> row_active, col_active, known;
    std::vector<index_t> adj_start, adj, parent, queue, path;
  };

  void solve(const transport_problem& p, workspace& w, emd_result& r) const;

 private:
  // Russell's approximation: repeatedly fill the active cell of least c_ij - u_i - v_j, where
  // u_i, v_j are the largest active costs of its row and column. Each step retires one line (both
  // at the last), so the n + m - 1 cells form a spanning tree even when degenerate.
  static void russell(workspace& w, std::size_t N, std::size_t M);

  // Adjacency of the basis tree: rows are nodes 0..N-1, columns N..N+M-1; adj lists cells.
  static void build_tree(workspace& w, std::size_t N, std::size_t M);

  // u_0 = 0, then u_i + v_j = c_ij along the tree.
  static void potentials(workspace& w, std::size_t N, std::size_t M);

  // Brings cell `enter` into the basis: the tree path from its row to its column closes a cycle
  // whose cells alternately lose and gain theta; the losing cell of least flow leaves (ties:
  // lowest cell index, as Bland's rule wants). Returns theta.
  static double pivot_on(workspace& w, std::size_t N, std::size_t M, std::size_t enter);

  static void finish(const transport_problem& p, workspace& w, std::size_t N, std::size_t M,
                     bool dummy_row, bool dummy_col, emd_result& r);
};

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/emd/transportation_simplex.ipp"
#endif
