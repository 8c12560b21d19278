// arges/emd/emd.hpp: the Earth Mover's Distance between two signatures (paper, 3.2, eq. 3).
//
//   EMD(a, b) = sum_ij f_ij d(i, j) / sum_ij f_ij
//
// over the least-cost flow f that moves min(sum a, sum b) of weight, no more than a_i out of
// feature i of `a` and b_j into feature j of `b` (Rubner, Tomasi and Guibas, IJCV 2000,
// eq. 1-2: unequal totals give a partial matching). Two tiers: the one-shot `emd(a, b, d)` and
// `emd_workspace`, which keeps every buffer between calls for repeated matching (a database
// scan). The solver is a policy (signature.hpp, `emd_solver`): `transportation_simplex`
// (default: any problem), `assignment` (equal sizes and weights: the paper's case, fastest),
// `lemon_network_simplex` (LEMON, integer-scaled; a reference).
#pragma once

#include <cmath>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "arges/emd/assignment.hpp"
#include "arges/emd/lemon_network_simplex.hpp"
#include "arges/emd/signature.hpp"
#include "arges/emd/transportation_simplex.hpp"
#include "arges/error.hpp"

namespace arges {

/// Repeated EMD solves with solver `Solver` (`emd_solver`) without allocation once the buffers
/// have grown to the largest problem seen. The returned reference stays valid until the next
/// call. Not thread-safe: one workspace per thread.
template <emd_solver Solver = transportation_simplex>
class emd_workspace {
 public:
  emd_workspace() = default;
  explicit emd_workspace(Solver solver) : solver_(std::move(solver)) {}

  /// The EMD between `a` and `b` under ground distance `d` (`ground_distance<D, Fa, Fb>`:
  /// called on features, or on indices (i, j) if it cannot be or is wrapped in `by_index`).
  /// Throws `invalid_argument` naming the entry for empty or mismatched signatures, NaN, infinite
  /// or negative weights, zero totals, NaN or negative costs.
  template <class Fa, class Fb, class D>
  requires ground_distance<D, Fa, Fb>
  const emd_result& operator()(const signature<Fa>& a, const signature<Fb>& b, const D& d) {
    if (a.features.size() != a.weights.size() || b.features.size() != b.weights.size())
      throw invalid_argument("emd: a signature has " + std::to_string(a.features.size()) + " or " +
                             std::to_string(b.features.size()) +
                             " features but a different number of weights");
    return solve_with(
        a.size(), b.size(),
        [&](std::span<double> cost) {
          const std::size_t m = b.size();
          for (std::size_t i = 0; i < a.size(); ++i)
            for (std::size_t j = 0; j < m; ++j) {
              if constexpr (!detail::is_by_index<D> && feature_ground_distance<D, Fa, Fb>)
                cost[i * m + j] = static_cast<double>(d(a.features[i], b.features[j]));
              else
                cost[i * m + j] = static_cast<double>(d(i, j));
            }
        },
        a.weights, b.weights);
  }

  /// Low level: `fill(std::span<double>)` writes the n x m row-major cost matrix (the
  /// workspace's buffer, so no allocation), then the problem is checked and solved with
  /// weights `a` (size n) and `b` (size m).
  template <class Fill>
  const emd_result& solve_with(std::size_t n, std::size_t m, Fill&& fill, std::span<const double> a,
                               std::span<const double> b) {
    cost_.resize(n * m);
    fill(std::span<double>(cost_));
    return solve(n, m, cost_, a, b);
  }

  /// Low level: solves on a given n x m row-major cost matrix (>= 0, +infinity = forbidden).
  const emd_result& solve(std::size_t n, std::size_t m, std::span<const double> cost,
                          std::span<const double> a, std::span<const double> b) {
    transport_problem p{.n = n, .m = m, .cost = cost, .a = a, .b = b};
    p.total_a = check_weights("a", a, n);
    p.total_b = check_weights("b", b, m);
    if (cost.size() != n * m)
      throw invalid_argument("emd: cost matrix has " + std::to_string(cost.size()) +
                             " entries, not " + std::to_string(n) + " x " + std::to_string(m));
    for (std::size_t k = 0; k < n * m; ++k) {
      const double c = cost[k];
      if (!(c >= 0))  // NaN fails every comparison
        throw invalid_argument("emd: ground distance d(" + std::to_string(k / m) + ", " +
                               std::to_string(k % m) + ") = " + std::to_string(c) +
                               " (must be >= 0 or +infinity)");
      if (std::isinf(c))
        p.has_forbidden = true;
      else if (c > p.max_cost)
        p.max_cost = c;
    }
    solver_.solve(p, state_, result_);
    result_.total_cost = 0;
    result_.total_flow = 0;
    if (result_.status != emd_status::optimal) {
      result_.flows.clear();
      result_.distance = std::numeric_limits<double>::infinity();
      return result_;
    }
    // The cost comes from the original costs and the solver's flows, whatever the solver's
    // own arithmetic (LEMON's is scaled).
    for (const auto& f : result_.flows) {
      result_.total_cost +=
          f.amount * p.at(static_cast<std::size_t>(f.from), static_cast<std::size_t>(f.to));
      result_.total_flow += f.amount;
    }
    result_.distance = result_.total_cost / result_.total_flow;
    return result_;
  }

  /// Low level, for an algorithm that solves a structured problem itself (`arg_distance` with
  /// `assignment`): calls `f(cost_buffer, solver_workspace, result)`, where `cost_buffer` is a
  /// `std::vector<double>&` to use as scratch and `f` must set every field of the result.
  template <class F>
  const emd_result& solve_structured(F&& f) {
    f(cost_, state_, result_);
    return result_;
  }

  /// n weights of 1/n from a buffer of the workspace (valid until the next call with another n).
  std::span<const double> uniform_weights(std::size_t n) {
    if (uniform_.size() != n) uniform_.assign(n, 1.0 / static_cast<double>(n));
    return uniform_;
  }

  const Solver& solver() const { return solver_; }

 private:
  static double check_weights(const char* name, std::span<const double> w, std::size_t n) {
    if (n == 0) throw invalid_argument(std::string("emd: signature ") + name + " is empty");
    if (w.size() != n)
      throw invalid_argument(std::string("emd: signature ") + name + " has " +
                             std::to_string(w.size()) + " weights for " + std::to_string(n) +
                             " features");
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!(w[i] >= 0) || std::isinf(w[i]))
        throw invalid_argument(std::string("emd: weight ") + name + "[" + std::to_string(i) +
                               "] = " + std::to_string(w[i]) + " (must be finite and >= 0)");
      total += w[i];
    }
    if (!(total > 0))
      throw invalid_argument(std::string("emd: signature ") + name + " has total weight 0");
    return total;
  }

  Solver solver_{};
  typename Solver::workspace state_{};
  std::vector<double> cost_, uniform_;
  emd_result result_;
};

/// The EMD between signatures `a` and `b` under ground distance `d`, solved by `solver`
/// (see emd_workspace for the checks and exceptions). One-shot: allocates its buffers.
template <class Fa, class Fb, class D, emd_solver Solver = transportation_simplex>
requires ground_distance<D, Fa, Fb> emd_result emd(const signature<Fa>& a, const signature<Fb>& b,
                                                   const D& d, Solver solver = {}) {
  emd_workspace<Solver> w(std::move(solver));
  return w(a, b, d);
}

}  // namespace arges
