// arges/emd/lemon_network_simplex.hpp: LEMON's network simplex as an EMD solver (a reference).
//
// The bipartite problem goes to `lemon::NetworkSimplex` (Dezso, Juttner and Kovacs 2011) on a
// `SmartDigraph`: one arc per allowed pair (infinite costs get no arc), a dummy node of cost 0
// absorbing the difference of the totals. The graph and the solver are kept between solves and
// rebuilt only when the arc pattern changes; a reused solver is `resetParams()`-ed, as LEMON
// requires. LEMON's pivots want exact arithmetic, so the data are scaled and rounded:
// - weights to integers: w -> round(w 2^40 / T), T the larger total (int64 flows);
// - costs to integer-valued doubles: c -> round(c 2^32 / C), C the largest finite cost (doubles
//   keep LEMON's artificial costs, about 2^32 (n + m), and its potentials exact).
// The cost and the distance are then computed from LEMON's flows (unscaled) and the original
// costs. Error bound, when both the original and the rounded problem are feasible, with
// rho = max(total_a, total_b) / min(total_a, total_b):
//   |distance - exact| <= C (2^-32 + 3 rho (n + m + 1)^2 2^-40)            (`error_bound`)
// The cost rounding moves each unit of flow by at most C 2^-33 (so an optimum of the rounded
// costs is within 2 C 2^-33 per unit of the true one); the weight rounding moves the supplies by
// at most (n + m) T 2^-40 in all, and the optimal cost is Lipschitz in the supplies with the
// largest dual potential, at most (n + m + 1) C (a path of the basis tree). For n + m = 80 and
// rho = 1 the bound is 2e-8 C; the largest difference seen in tests/test_emd.cpp is 5e-11 C.
// No dual potentials are returned (LEMON's are in scaled units).
// Definitions: lemon_network_simplex.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/emd/signature.hpp"

namespace arges {

namespace detail {

// LEMON keeps references into its graph: the state lives behind a pointer so that the
// workspace holding it can move (defined in the .ipp, so that only it includes LEMON).
struct lemon_state;

}  // namespace detail

/// LEMON's `NetworkSimplex` on scaled integer data (see the header comment for the error
/// bound). Any sizes and weights. Satisfies `emd_solver`.
struct lemon_network_simplex {
  static constexpr int weight_bits = 40;
  static constexpr int cost_bits = 32;

  /// The bound on |distance - exact distance| stated above.
  static double error_bound(std::size_t n, std::size_t m, double max_cost, double rho) {
    const double s = static_cast<double>(n + m + 1);
    return max_cost *
           (std::ldexp(1.0, -cost_bits) + 3 * rho * s * s * std::ldexp(1.0, -weight_bits));
  }

  /// The graph and the LEMON solver, kept between solves.
  struct workspace {
    workspace();
    workspace(workspace&&) noexcept;
    workspace& operator=(workspace&&) noexcept;
    ~workspace();
    std::unique_ptr<detail::lemon_state> state;
  };

  void solve(const transport_problem& p, workspace& w, emd_result& r) const;

 private:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  static void rebuild(const transport_problem& p, int dummy, detail::lemon_state& s);
};

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/emd/lemon_network_simplex.ipp"
#endif
