// arges/matching/arg_ground_distance.hpp: the paper's ground distance between ARG nodes and the EMD
// of two ARGs (paper, 3.2, eqs. 3-5).
//
// The graph with fewer nodes (m) is padded with n - m delete nodes; every node weighs 1/n.
//   d(v, v') = A(D_fixed)   = A(|u - u'|)                          both fixed (cores)
//              A(D_normal)  = A(sqrt(|u - u'|^2 + |b - b'|^2))     both normal (protrusions)
//              B(D_delete)  = B(|u - u_delete|)                    normal against delete
//              +infinity                                           otherwise
// with u the unary attributes, b the binary attributes of the node's edge to the core, |.| the
// norm policy (L2 for MPEG-7, L1 for spherical harmonics), u_delete the unary attributes given
// to delete nodes (MPEG-7: [0, 1, 1, 1]; CRSP: the zero vector, the default).
//
// A and B, the amplifiers: the extracted text of eq. 4 is garbled where they are written
// (docs/method.md, section 7). Two readings, both provided as policies:
//   amplify::coefficient  A(x) = 3x / (1 + x),     B(x) = 5x / (0.1 + x)
//   amplify::power        A(x) = (x / (1 + x))^3,  B(x) = (x / (0.1 + x))^5
// `power` is the default: in the extraction the 5 of the delete row sits between the numerator
// and its subscripts, as an exponent would (both readings measured: docs/results.md, "Eq. 4's
// two readings").
//
// With this ground distance the cores match each other and nothing else, and with uniform
// weights and equal (padded) sizes the EMD is an assignment problem: the `assignment` solver is
// exact on it and the fastest.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "arges/emd/emd.hpp"
#include "arges/emd/ground_distance.hpp"
#include "arges/graph/arg.hpp"
#include "arges/matching/column_distances.hpp"

namespace arges {

namespace amplify {

/// The coefficient reading of eq. 4: A(x) = 3x / (1 + x), B(x) = 5x / (0.1 + x).
struct coefficient {
  double matched(double x) const { return 3 * x / (1 + x); }
  double deleted(double x) const { return 5 * x / (0.1 + x); }
};

/// The power reading of eq. 4 (the default): A(x) = (x / (1 + x))^3, B(x) = (x / (0.1 + x))^5.
struct power {
  double matched(double x) const {
    const double r = x / (1 + x);
    return r * r * r;
  }
  double deleted(double x) const {
    const double r = x / (0.1 + x);
    const double r2 = r * r;
    return r2 * r2 * r;
  }
};

}  // namespace amplify

/// An amplifier policy: `matched` (A, for fixed-fixed and normal-normal pairs) and `deleted`
/// (B, for normal-delete pairs), monotone maps of [0, inf) to [0, inf).
template <class A>
concept amplifier = requires(const A& a, double x) {
  { a.matched(x) } -> std::convertible_to<double>;
  { a.deleted(x) } -> std::convertible_to<double>;
};

namespace detail {

// `size` zeros: u_delete of long attributes (CRSP) when none is given. Out of line and kept per
// thread, so a delete cost allocates at most once.
[[gnu::noinline]] inline std::span<const double> zeros(std::size_t size) {
  thread_local std::vector<double> z;
  if (z.size() < size) z.resize(size, 0.0);
  return {z.data(), size};
}

}  // namespace detail

/// A node of an ARG as a feature of its signature: its kind and attributes (null for delete
/// nodes). Refers into the ARG, which must outlive it.
template <class Unary, class Binary>
struct arg_node {
  node_kind kind;
  const Unary* unary;
  const Binary* binary;
};

/// The ground distance of eqs. 4-5 on `arg_node`s. `Amplifier`: `amplifier`; `Norm`:
/// `attribute_norm`. Symmetric: a delete node may be on either side.
template <amplifier Amplifier = amplify::power, attribute_norm Norm = norm::l2>
struct arg_ground_distance {
  std::vector<double> delete_unary{};  // u_delete; empty: the zero vector (CRSP)
  Amplifier amplify{};
  Norm norm{};

  template <class U, class B>
  double operator()(const arg_node<U, B>& x, const arg_node<U, B>& y) const {
    constexpr double forbidden = std::numeric_limits<double>::infinity();
    if (x.kind == node_kind::fixed && y.kind == node_kind::fixed)
      return amplify.matched(fixed(*x.unary, *y.unary));
    if (x.kind == node_kind::normal && y.kind == node_kind::normal)
      return amplify.matched(std::sqrt(normal_squared(*x.unary, *x.binary, *y.unary, *y.binary)));
    if (x.kind == node_kind::normal && y.kind == node_kind::deleted) return deleted(*x.unary);
    if (x.kind == node_kind::deleted && y.kind == node_kind::normal) return deleted(*y.unary);
    return forbidden;
  }

  /// D_fixed of two cores (eq. 5), before amplification.
  template <attribute_vector U>
  double fixed(const U& u, const U& v) const {
    return norm(detail::attribute_values(u), detail::attribute_values(v));
  }

  /// D_normal^2 of two protrusions with unary `u`, `v` and binary `bu`, `bv` (eq. 5), before
  /// the root and the amplification.
  template <attribute_vector U, attribute_vector B>
  double normal_squared(const U& u, const B& bu, const U& v, const B& bv) const {
    return norm.squared(detail::attribute_values(u), detail::attribute_values(v)) +
           norm.squared(detail::attribute_values(bu), detail::attribute_values(bv));
  }

  /// B(D_delete) of a normal node with unary attributes `u`.
  template <attribute_vector U>
  double deleted(const U& u) const {
    const auto values = detail::attribute_values(u);
    return amplify.deleted(norm(values, delete_values(values.size())));
  }

  /// The costs `arg_node_distance` asks for: A(D_fixed) of two cores, A(D_normal) of two
  /// protrusions, B(D_delete) of a protrusion; the bits of operator() on the same nodes.
  template <attribute_vector U>
  double core_cost(const U& u, const U& v) const {
    return amplify.matched(fixed(u, v));
  }
  template <attribute_vector U, attribute_vector B>
  double protrusion_cost(const U& u, const B& bu, const U& v, const B& bv) const {
    return amplify.matched(std::sqrt(normal_squared(u, bu, v, bv)));
  }
  template <attribute_vector U>
  double delete_cost(const U& u) const {
    return deleted(u);
  }

  /// u_delete for unary attributes of `size` values: `delete_unary`, or that many zeros.
  std::span<const double> delete_values(std::size_t size) const {
    if (!delete_unary.empty()) return delete_unary;
    constexpr std::size_t small = 64;
    static constexpr std::array<double, small> zeros{};
    if (size <= small) return {zeros.data(), size};
    return detail::zeros(size);
  }
};

/// What `arg_distance` asks of a ground distance between the nodes of two ARGs with unary
/// attributes U and binary attributes B: the cost of matching two cores (`core_cost(u, v)`),
/// two protrusions (`protrusion_cost(u, b, v, c)`: unary and binary attributes of each, the
/// first graph's node first) and of deleting a protrusion (`delete_cost(u)`), each finite and
/// >= 0 for the fastest solve. A core never matches a protrusion or a delete node (eq. 4's
/// infinite costs): the star shape of the ARG, which `arg_distance`'s solve relies on. Models:
/// `arg_ground_distance` (the paper's eqs. 4-5, whose costs are vectorised), a user's own
/// (examples/02_custom_ground_distance.cpp). For a ground distance that lets cores match other
/// nodes, `emd` on `arg_signature`s takes any functor of two `arg_node`s.
template <class D, class U, class B>
concept arg_node_distance = requires(const D& d, const U& u, const B& b) {
  { d.core_cost(u, u) } -> std::convertible_to<double>;
  { d.protrusion_cost(u, b, u, b) } -> std::convertible_to<double>;
  { d.delete_cost(u) } -> std::convertible_to<double>;
};

/// The signature of `g` padded to `n` >= g.node_count() nodes: node i of g, then n - size delete
/// nodes, all of weight 1/n (paper, 3.2).
template <class U, class B>
signature<arg_node<U, B>> arg_signature(const arg<U, B>& g, std::size_t n) {
  if (g.node_count() == 0 || g.unary.size() != g.binary.size() || n < g.node_count())
    throw invalid_argument("arg_signature: an ARG of " + std::to_string(g.node_count()) +
                           " nodes (" + std::to_string(g.binary.size()) +
                           " binary attributes) padded to " + std::to_string(n));
  signature<arg_node<U, B>> s;
  for (std::size_t i = 0; i < g.node_count(); ++i)
    s.features.push_back({g.kind(i), &g.unary[i], &g.binary[i]});
  s.features.resize(n, {node_kind::deleted, nullptr, nullptr});
  s.weights.assign(n, 1.0 / static_cast<double>(n));
  return s;
}

namespace detail {

// The costs of two ARGs, for both paths of arg_distance: A(D_normal) of protrusion i + 1 of s
// against j + 1 of l into matched[i * q + j] (p x q), B(D_delete) of l's protrusion j + 1 into
// deleted[j] (q), A(D_fixed) of the cores into *core, the three contiguous; s_is_g: s is the
// first argument of the ground distance. The star shape of the ARG makes these all the costs
// of the padded problem (padding on s's side only, and a delete node costs the same against
// every row). Both ways give the bits of `d` called pair by pair. The columns' way pays from 8
// columns (a vector of AVX-512) and 4 rows (a block of the kernel), or from 4 columns with long
// attributes (bench_emd: arg_part_costs, arg_uneven_assignment, arg_part_costs_crsp): a vector
// of fewer columns waits on its chain of additions, root and division, where pair by pair the
// chains of different pairs overlap, and a block of fewer rows computes some twice.
template <class U, class B, class Amplifier, class Norm>
void arg_costs(const arg<U, B>& s, const arg<U, B>& l, bool s_is_g,
               const arg_ground_distance<Amplifier, Norm>& d, double* matched, double* deleted,
               double* core) {
  bool by_columns = false;
  if constexpr (std::same_as<Norm, norm::l2> || std::same_as<Norm, norm::l1>) {
    const std::size_t p = s.node_count() - 1, q = l.node_count() - 1;
    const std::size_t values =
        q == 0 ? 0 : attribute_values(l.unary[1]).size() + attribute_values(l.binary[1]).size();
    by_columns = (q >= 8 && p >= 4) || (q >= 4 && values >= 32);
  }
  if (by_columns)
    arg_costs_by_columns(s, l, d, matched, deleted);  // L1 and L2: either order, the same bits
  else
    arg_costs_by_pairs(s, l, s_is_g, d, matched, deleted);
  const U& gu = s_is_g ? s.unary[0] : l.unary[0];
  const U& hu = s_is_g ? l.unary[0] : s.unary[0];
  *core = d.amplify.matched(d.fixed(gu, hu));
}

// arg_costs for any `arg_node_distance` (a user's own): its three costs pair by pair.
template <class U, class B, class D>
  requires arg_node_distance<D, U, B>
void arg_costs(const arg<U, B>& s, const arg<U, B>& l, bool s_is_g, const D& d, double* matched,
               double* deleted, double* core) {
  const std::size_t p = s.node_count() - 1, q = l.node_count() - 1;
  for (std::size_t i = 0; i < p; ++i) {
    double* row = matched + i * q;
    const U& su = s.unary[i + 1];
    const B& sb = s.binary[i + 1];
    for (std::size_t j = 0; j < q; ++j)
      row[j] = s_is_g ? d.protrusion_cost(su, sb, l.unary[j + 1], l.binary[j + 1])
                      : d.protrusion_cost(l.unary[j + 1], l.binary[j + 1], su, sb);
  }
  for (std::size_t j = 0; j < q; ++j) deleted[j] = d.delete_cost(l.unary[j + 1]);
  *core = s_is_g ? d.core_cost(s.unary[0], l.unary[0]) : d.core_cost(l.unary[0], s.unary[0]);
}

// arg_distance on the n x n padded problem, n the larger node count: any solver. The costs are
// arg_costs', laid out with g's nodes as rows.
template <class U, class B, class D, emd_solver Solver>
const emd_result& arg_padded(const arg<U, B>& g, const arg<U, B>& h, const D& d,
                             emd_workspace<Solver>& ws) {
  constexpr double forbidden = std::numeric_limits<double>::infinity();
  const std::size_t ng = g.node_count(), nh = h.node_count(), n = std::max(ng, nh);
  const bool g_smaller = ng <= nh;
  const arg<U, B>& s = g_smaller ? g : h;
  const arg<U, B>& l = g_smaller ? h : g;
  const std::size_t p = s.node_count() - 1, q = l.node_count() - 1;
  thread_local std::vector<double> costs;
  costs.resize(p * q + q + 1);
  double* matched = costs.data();
  double* deleted = matched + p * q;
  arg_costs(s, l, g_smaller, d, matched, deleted, deleted + q);
  const auto weights = ws.uniform_weights(n);
  return ws.solve_with(
      n, n,
      [&](std::span<double> cost) {
        std::fill(cost.begin(), cost.end(), forbidden);
        cost[0] = deleted[q];
        for (std::size_t i = 1; i < n; ++i) {
          double* row = cost.data() + i * n;
          for (std::size_t j = 1; j < n; ++j)
            if (g_smaller)  // rows: s's protrusions, then its delete nodes
              row[j] = i <= p ? matched[(i - 1) * q + j - 1] : deleted[j - 1];
            else  // columns: s's protrusions, then its delete nodes
              row[j] = j <= p ? matched[(j - 1) * q + i - 1] : deleted[i - 1];
        }
      },
      weights, weights);
}

// Whether x[0..n) are all finite and >= +0 (-0 counts as negative: arg_assignment then hands
// the problem to the generic path, which solves it the same). On the bits, a branch-free OR
// that vectorises where comparisons of doubles do not: the sign bit is set in x, or in x +
// 2^52 when the exponent is all ones (infinity, NaN).
inline bool finite_non_negative(const double* x, std::size_t n) {
  std::uint64_t flags = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto bits = std::bit_cast<std::uint64_t>(x[k]);
    flags |= bits | (bits + (std::uint64_t{1} << 52));
  }
  return (flags >> 63) == 0;
}

// arg_distance with `assignment`, on the structure of the padded problem: s, the graph with
// fewer nodes (g when equal), has p protrusions, l has q >= p, n = q + 1. The cores can only
// match each other, so that pair is forced; the n - 1 - p delete nodes padding s are identical,
// so the rest is a p x q rectangular assignment of s's protrusions to l's, where a protrusion
// of l left free is matched to a delete node at its delete cost (assignment::
// solve_rectangular). Its potentials, with 0 for the delete nodes, 0 for g's core and the core
// cost for h's, are optimal potentials of the padded problem. False, with `w` and `r`
// untouched, if a cost is negative, NaN or infinite: the generic path then throws or solves it.
template <class U, class B, class D>
bool arg_assignment(const arg<U, B>& g, const arg<U, B>& h, const D& d,
                    std::vector<double>& buffer, assignment::workspace& w, emd_result& r) {
  const bool g_smaller = g.node_count() <= h.node_count();
  const arg<U, B>& s = g_smaller ? g : h;
  const arg<U, B>& l = g_smaller ? h : g;
  const std::size_t p = s.node_count() - 1, q = l.node_count() - 1, n = q + 1, cells = p * q;
  if (buffer.size() < cells + q + 1) buffer.resize(cells + q + 1);  // grows only: no clearing
  double* matched = buffer.data();         // p x q: A(D_normal) of s's protrusion i, l's j
  double* deleted = matched + cells;       // q: B(D_delete) of l's protrusion j
  const double& core = deleted[q];         // A(D_fixed) of the cores
  arg_costs(s, l, g_smaller, d, matched, deleted, deleted + q);
  if (!finite_non_negative(matched, cells + q + 1)) return false;
  assignment::solve_rectangular(p, q, {matched, cells}, {deleted, q}, w);

  const double amount = 1.0 / static_cast<double>(n);
  // resize only on a change of size: the call is not inlined, the comparison is.
  if (r.potentials_a.size() != n) r.potentials_a.resize(n);
  if (r.potentials_b.size() != n) r.potentials_b.resize(n);
  if (r.flows.size() != n) r.flows.resize(n);
  double* pot_s = (g_smaller ? r.potentials_a : r.potentials_b).data();
  double* pot_l = (g_smaller ? r.potentials_b : r.potentials_a).data();
  // One loop rather than copies and fills: at these sizes the library calls cost more.
  for (std::size_t k = 0; k < q; ++k) {
    pot_s[k + 1] = k < p ? w.u[k] : 0.0;  // the delete nodes' potentials are 0
    pot_l[k + 1] = w.v[k];
  }
  r.potentials_a[0] = 0;  // the cores' pair is tight whatever the split
  r.potentials_b[0] = core;
  // Flows in the order of g's nodes, as the generic path; the delete nodes in index order.
  flow* out = r.flows.data();
  *out++ = {0, 0, amount};
  r.total_cost = amount * core;
  const auto node = [](std::size_t k) { return static_cast<index_t>(k + 1); };
  if (g_smaller) {
    for (std::size_t i = 0; i < p; ++i) {
      const auto j = static_cast<std::size_t>(w.col_of[i]);
      *out++ = {node(i), node(j), amount};
      r.total_cost += amount * matched[i * q + j];
    }
    std::size_t pad = p;  // delete node p + 1 + k is the k-th padding node of g
    for (std::size_t j = 0; j < q; ++j)
      if (w.row_of[j] < 0) {
        *out++ = {node(pad++), node(j), amount};
        r.total_cost += amount * deleted[j];
      }
  } else {
    std::size_t pad = p;
    for (std::size_t j = 0; j < q; ++j) {
      if (w.row_of[j] >= 0) {
        const auto i = static_cast<std::size_t>(w.row_of[j]);
        *out++ = {node(j), node(i), amount};
        r.total_cost += amount * matched[i * q + j];
      } else {
        *out++ = {node(j), node(pad++), amount};
        r.total_cost += amount * deleted[j];
      }
    }
  }
  r.total_flow = 0;
  for (std::size_t k = 0; k < n; ++k) r.total_flow += amount;
  r.status = emd_status::optimal;
  r.distance = r.total_cost / r.total_flow;
  return true;
}

}  // namespace detail

/// The EMD of two ARGs (eq. 3) under ground distance `d` (an `arg_node_distance`: the paper's
/// `arg_ground_distance` or a user's own), with workspace `ws` (no allocation once warm). Flows
/// go from the nodes of `g` (rows; padding indices >= g.node_count()) to those of `h`. Same
/// result as `emd(arg_signature(g, n), arg_signature(h, n), d)`, n the larger node count (the
/// same distance, an optimal flow among the optimal ones).
/// With `assignment` the solve uses the structure of the padded problem (detail::
/// arg_assignment: the cores' pair forced, the smaller graph's protrusions assigned into the
/// larger one's, O(p q) costs instead of n^2); it returns optimal potentials of the padded
/// problem: 0 for g's core, the core cost for h's, 0 for every delete node. Other solvers get
/// the n x n padded problem, laid out from the same O(p q) costs. Those come from a kernel
/// vectorised at run time for `arg_ground_distance` with the L2 and L1 norms
/// (column_distances.hpp; the bits of `d` called pair by pair), when the graphs are large
/// enough for it to pay; a user's distance gives them pair by pair.
template <class U, class B, class D, emd_solver Solver>
  requires arg_node_distance<D, U, B>
const emd_result& arg_distance(const arg<U, B>& g, const arg<U, B>& h, const D& d,
                               emd_workspace<Solver>& ws) {
  const std::size_t ng = g.node_count(), nh = h.node_count();
  if (ng == 0 || nh == 0 || g.binary.size() != ng || h.binary.size() != nh)
    throw invalid_argument("arg_distance: ARGs of " + std::to_string(ng) + " and " +
                           std::to_string(nh) + " nodes, or unary and binary sizes differ");
  if constexpr (std::same_as<Solver, assignment>) {
    bool solved = false;
    const emd_result& r = ws.solve_structured(
        [&](std::vector<double>& buffer, assignment::workspace& w, emd_result& result) {
          solved = detail::arg_assignment(g, h, d, buffer, w, result);
        });
    if (solved) return r;
  }
  return detail::arg_padded(g, h, d, ws);
}

/// One-shot EMD of two ARGs (see the workspace overload).
template <class U, class B, class D = arg_ground_distance<>, emd_solver Solver = assignment>
  requires arg_node_distance<D, U, B>
emd_result arg_distance(const arg<U, B>& g, const arg<U, B>& h, const D& d = {},
                        Solver solver = {}) {
  emd_workspace<Solver> ws(std::move(solver));
  return arg_distance(g, h, d, ws);
}

}  // namespace arges
