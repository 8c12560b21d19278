// tests/transport.hpp: a transportation problem as plain data and the optimality certificate
// of a solver's answer, shared by the tests of the EMD and of the ARG matching.
#pragma once

#include <doctest/doctest.h>

#include <arges/emd/emd.hpp>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace arges::test {

inline constexpr double inf = std::numeric_limits<double>::infinity();

// A transportation problem as plain data.
struct instance {
  std::size_t n = 0, m = 0;
  std::vector<double> cost, a, b;
  double at(std::size_t i, std::size_t j) const { return cost[i * m + j]; }
};
// The optimality certificate: primal feasible, dual feasible, complementary slackness, dual
// objective = primal objective. Returns the first violation, empty if none.
inline std::string certificate_violation(const instance& p, const emd_result& r) {
  const double A = std::accumulate(p.a.begin(), p.a.end(), 0.0);
  const double B = std::accumulate(p.b.begin(), p.b.end(), 0.0);
  const double F = std::min(A, B);
  double scale = 1;
  for (double x : r.potentials_a) scale = std::max(scale, std::abs(x));
  for (double x : r.potentials_b) scale = std::max(scale, std::abs(x));
  const double tol = 1e-9 * scale, ftol = 1e-9 * std::max(A, B);
  if (r.potentials_a.size() != p.n || r.potentials_b.size() != p.m) return "no potentials";
  // Finite, or the tolerances below, scaled by the potentials, would pass anything.
  for (const auto* pot : {&r.potentials_a, &r.potentials_b})
    for (double x : *pot)
      if (!std::isfinite(x)) return "a potential is not finite";
  std::vector<double> out(p.n, 0), in(p.m, 0);
  double cost = 0;
  for (const auto& f : r.flows) {
    if (!(f.amount > 0)) return "non-positive flow";
    const auto i = static_cast<std::size_t>(f.from), j = static_cast<std::size_t>(f.to);
    if (std::isinf(p.at(i, j))) return "flow on a forbidden arc";
    out[i] += f.amount;
    in[j] += f.amount;
    cost += f.amount * p.at(i, j);
    const double slack = p.at(i, j) - r.potentials_a[i] - r.potentials_b[j];
    if (std::abs(slack) > tol) return "complementary slackness at a flow";
  }
  for (std::size_t i = 0; i < p.n; ++i)
    if (out[i] > p.a[i] + ftol) return "row over its weight";
  for (std::size_t j = 0; j < p.m; ++j)
    if (in[j] > p.b[j] + ftol) return "column over its weight";
  if (std::abs(std::accumulate(out.begin(), out.end(), 0.0) - F) > ftol) return "total flow";
  for (std::size_t i = 0; i < p.n; ++i)
    for (std::size_t j = 0; j < p.m; ++j)
      if (!std::isinf(p.at(i, j)) && r.potentials_a[i] + r.potentials_b[j] > p.at(i, j) + tol)
        return "dual infeasible";
  // The larger side: potentials <= 0, and 0 where weight is left over.
  if (A != B) {
    const bool rows = A > B;
    const auto& pot = rows ? r.potentials_a : r.potentials_b;
    const auto& w = rows ? p.a : p.b;
    const auto& used = rows ? out : in;
    for (std::size_t k = 0; k < pot.size(); ++k) {
      if (pot[k] > tol) return "positive potential on the larger side";
      if (used[k] < w[k] - ftol && std::abs(pot[k]) > tol) return "slack node with potential";
    }
  }
  double dual = 0;
  for (std::size_t i = 0; i < p.n; ++i) dual += p.a[i] * r.potentials_a[i];
  for (std::size_t j = 0; j < p.m; ++j) dual += p.b[j] * r.potentials_b[j];
  if (std::abs(dual - cost) > tol * std::max(A, B) * 4) return "duality gap";
  if (std::abs(r.total_cost - cost) > 1e-12 * (1 + cost)) return "total_cost";
  return {};
}

}  // namespace arges::test
