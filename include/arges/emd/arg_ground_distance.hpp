// arges/emd/arg_ground_distance.hpp: the paper's ground distance between ARG nodes and the EMD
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
// (paper/NOTES.md, section 7). Two readings, both provided as policies:
//   amplify::coefficient  A(x) = 3x / (1 + x),     B(x) = 5x / (0.1 + x)
//   amplify::power        A(x) = (x / (1 + x))^3,  B(x) = (x / (0.1 + x))^5
// `power` is the provisional default: in the extraction the 5 of the delete row sits between
// the numerator and its subscripts, as an exponent would. The PSB retrieval scores of the two
// readings decide; until they are measured this default is a guess.
//
// With this ground distance the cores match each other and nothing else, and with uniform
// weights and equal (padded) sizes the EMD is an assignment problem: the `assignment` solver is
// exact on it and the fastest.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#if defined(__x86_64__) && defined(__ELF__) && defined(__GNUC__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "arges/emd/emd.hpp"
#include "arges/emd/ground_distance.hpp"
#include "arges/graph/arg.hpp"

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
    if (!delete_unary.empty()) return amplify.deleted(norm(values, delete_unary));
    constexpr std::size_t small = 64;
    if (values.size() <= small) {
      static constexpr std::array<double, small> zeros{};
      return amplify.deleted(norm(values, std::span<const double>(zeros.data(), values.size())));
    }
    return amplify.deleted(norm(values, detail::zeros(values.size())));
  }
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

// arg_distance on the n x n padded problem, n the larger node count: any solver.
template <class U, class B, class Amplifier, class Norm, emd_solver Solver>
const emd_result& arg_padded(const arg<U, B>& g, const arg<U, B>& h,
                             const arg_ground_distance<Amplifier, Norm>& d,
                             emd_workspace<Solver>& ws) {
  constexpr double forbidden = std::numeric_limits<double>::infinity();
  const std::size_t ng = g.node_count(), nh = h.node_count(), n = std::max(ng, nh);
  const auto weights = ws.uniform_weights(n);
  return ws.solve_with(
      n, n,
      [&](std::span<double> cost) {
        // The ARG is a star: node 0 is the core (fixed), the others are protrusions (normal).
        double* row = cost.data();
        row[0] = d.amplify.matched(d.fixed(g.unary[0], h.unary[0]));
        std::fill(row + 1, row + n, forbidden);
        for (std::size_t i = 1; i < ng; ++i) {
          row = cost.data() + i * n;
          row[0] = forbidden;
          // Roots first, amplifier in a second loop: the divisions then pipeline (or vectorise).
          for (std::size_t j = 1; j < nh; ++j)
            row[j] = std::sqrt(d.normal_squared(g.unary[i], g.binary[i], h.unary[j], h.binary[j]));
          for (std::size_t j = 1; j < nh; ++j) row[j] = d.amplify.matched(row[j]);
          // Padding is on one side only, and a delete column costs the same all along a row.
          if (nh < n) std::fill(row + nh, row + n, d.deleted(g.unary[i]));
        }
        for (std::size_t i = ng; i < n; ++i) {
          row = cost.data() + i * n;
          if (i > ng) {
            std::copy(row - n, row, row);
            continue;
          }
          row[0] = forbidden;
          for (std::size_t j = 1; j < n; ++j) row[j] = d.deleted(h.unary[j]);
        }
      },
      weights, weights);
}

#if defined(__x86_64__) && defined(__ELF__) && defined(__GNUC__)
#define ARGES_DETAIL_MULTIVERSION 1
// Compiled for AVX2 and for the baseline, the version picked at load time (ifunc). AVX2
// without FMA: no contraction, so both versions give the same bits as the scalar code.
#define ARGES_DETAIL_CLONES gnu::target_clones("avx2", "default")
#else
#define ARGES_DETAIL_CLONES
#endif

// Square roots of x[0..n) in place, n a multiple of 4: std::sqrt's errno handling keeps the
// compiler from vectorising the loop. Correctly rounded either way, so the same values.
#if defined(ARGES_DETAIL_MULTIVERSION)
[[gnu::target("avx2")]] inline void sqrt_in_place(double* x, std::size_t n) {
  for (std::size_t k = 0; k < n; k += 4)
    _mm256_storeu_pd(x + k, _mm256_sqrt_pd(_mm256_loadu_pd(x + k)));
}
[[gnu::target("default")]]
#endif
inline void sqrt_in_place(double* x, std::size_t n) {
  std::size_t k = 0;
#if defined(__SSE2__)
  for (; k + 2 <= n; k += 2) _mm_storeu_pd(x + k, _mm_sqrt_pd(_mm_loadu_pd(x + k)));
#endif
  for (; k < n; ++k) x[k] = std::sqrt(x[k]);
}

// x[k] = f(x[k]) for k < n: the amplifier, vectorised in the AVX2 version.
template <class F>
[[ARGES_DETAIL_CLONES]] void map_in_place(double* x, std::size_t n, F f) {
  for (std::size_t k = 0; k < n; ++k) x[k] = f(x[k]);
}

// D_normal^2 (eq. 5) of p protrusions against `stride` columns (a multiple of 4), for the L2
// norm (`l1` false) or L1: rows[i * (du + db) + k] holds the attributes of row i (du unary,
// then db binary), cols[k * stride + j] those of column j (transposed), out[i * stride + j]
// the result. Four columns at a time, the sums in registers. They run in the order of
// norm::l2 / norm::l1 over the attributes, so each value has the bits of
// arg_ground_distance::normal_squared.
template <bool l1>
[[ARGES_DETAIL_CLONES]] void normal_squared_block(const double* rows, std::size_t p,
                                                  std::size_t du, std::size_t db,
                                                  const double* cols, std::size_t stride,
                                                  double* out) {
  const auto term = [](double e) { return l1 ? std::abs(e) : e * e; };
  for (std::size_t i = 0; i < p; ++i) {
    const double* x = rows + i * (du + db);
    for (std::size_t j = 0; j < stride; j += 4) {
      const double* c = cols + j;
      double su[4] = {0, 0, 0, 0}, sb[4] = {0, 0, 0, 0};
      for (std::size_t k = 0; k < du; ++k)
        for (std::size_t t = 0; t < 4; ++t) su[t] += term(x[k] - c[k * stride + t]);
      for (std::size_t k = du; k < du + db; ++k)
        for (std::size_t t = 0; t < 4; ++t) sb[t] += term(x[k] - c[k * stride + t]);
      for (std::size_t t = 0; t < 4; ++t)
        out[i * stride + j + t] = l1 ? su[t] * su[t] + sb[t] * sb[t] : su[t] + sb[t];
    }
  }
}

// Whether every c[k], k < n, is finite and >= +0 (not -0, NaN, infinite or negative), on the
// bits, which vectorises: the sign bit is set in a negative (or -0, or -NaN) double, and in a
// positive one plus 2^52 (one unit of the exponent) when its exponent is all ones.
[[ARGES_DETAIL_CLONES]] inline bool all_allowed(const double* c, std::size_t n) {
  std::uint64_t bad = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto b = std::bit_cast<std::uint64_t>(c[k]);
    bad |= b | (b + (std::uint64_t{1} << 52));
  }
  return (bad >> 63) == 0;
}

template <class Norm>
inline constexpr bool packed_norm = std::same_as<Norm, norm::l2> || std::same_as<Norm, norm::l1>;

// The costs of arg_assignment into `buffer`: A(D_normal) of s's protrusion i against l's j at
// matched[i * stride + j] (p x stride, stride = q rounded up to 4, padding columns finite),
// then B(D_delete) of l's protrusion j at deleted[j] = matched[p * stride + j]. Bit-identical
// to the ground distance's operator() on the pair in g, h order (s is g if `s_is_g`). Returns
// the stride.
template <class U, class B, class Amplifier, class Norm>
std::size_t protrusion_costs(const arg<U, B>& s, const arg<U, B>& l, bool s_is_g,
                             const arg_ground_distance<Amplifier, Norm>& d,
                             std::vector<double>& buffer) {
  const std::size_t p = s.node_count() - 1, q = l.node_count() - 1, stride = (q + 3) / 4 * 4;
  if constexpr (packed_norm<Norm>) {
    // Attributes packed: s's rows one after the other, l's columns transposed, so that the
    // sums run over 4 columns at a time. Every vector is checked against the first one's
    // length, as the norms check each pair. L1 and L2 are symmetric to the bit: the order of
    // the pair does not matter.
    (void)s_is_g;
    const auto u0 = attribute_values(l.unary[q > 0 ? 1 : 0]);
    const auto b0 = attribute_values(l.binary[q > 0 ? 1 : 0]);
    const std::size_t du = u0.size(), db = b0.size(), dims = du + db;
    const std::size_t need = (p + 1) * stride + dims * (stride + p);
    if (buffer.size() < need) buffer.resize(need);
    double* matched = buffer.data();
    double* deleted = matched + p * stride;
    double* cols = deleted + stride;
    double* rows = cols + dims * stride;
    // Padding columns repeat column 0: their costs are then as allowed as that column's.
    for (std::size_t j = 0; j < stride; ++j) {
      const std::size_t c = j < q ? j + 1 : 1;
      const auto u = attribute_values(l.unary[c]), b = attribute_values(l.binary[c]);
      check_same_length(u, u0);
      check_same_length(b, b0);
      for (std::size_t k = 0; k < du; ++k) cols[k * stride + j] = u[k];
      for (std::size_t k = 0; k < db; ++k) cols[(du + k) * stride + j] = b[k];
    }
    for (std::size_t i = 0; i < p; ++i) {
      const auto u = attribute_values(s.unary[i + 1]), b = attribute_values(s.binary[i + 1]);
      check_same_length(u, u0);
      check_same_length(b, b0);
      for (std::size_t k = 0; k < du; ++k) rows[i * dims + k] = u[k];  // loops: no memmove call
      for (std::size_t k = 0; k < db; ++k) rows[i * dims + du + k] = b[k];
    }
    normal_squared_block<std::same_as<Norm, norm::l1>>(rows, p, du, db, cols, stride, matched);
    if constexpr (std::same_as<Norm, norm::l2>) {
      // D_delete^2 beside the D_normal^2, one pass of roots for both.
      const std::span<const double> del =
          d.delete_unary.empty() ? zeros(du) : std::span<const double>(d.delete_unary);
      for (std::size_t j = 0; j < stride; ++j)
        deleted[j] = d.norm.squared(attribute_values(l.unary[j < q ? j + 1 : 1]), del);
      sqrt_in_place(matched, (p + 1) * stride);
      map_in_place(deleted, stride, [&](double x) { return d.amplify.deleted(x); });
    } else {
      sqrt_in_place(matched, p * stride);
      for (std::size_t j = 0; j < stride; ++j) deleted[j] = d.deleted(l.unary[j < q ? j + 1 : 1]);
    }
    map_in_place(matched, p * stride, [&](double x) { return d.amplify.matched(x); });
    return stride;
  } else {
    if (buffer.size() < (p + 1) * stride) buffer.resize((p + 1) * stride);
    double* matched = buffer.data();
    double* deleted = matched + p * stride;
    for (std::size_t i = 0; i < p; ++i) {
      double* row = matched + i * stride;
      const U& su = s.unary[i + 1];
      const B& sb = s.binary[i + 1];
      for (std::size_t j = 0; j < q; ++j)
        row[j] = s_is_g ? d.normal_squared(su, sb, l.unary[j + 1], l.binary[j + 1])
                        : d.normal_squared(l.unary[j + 1], l.binary[j + 1], su, sb);
      std::fill(row + q, row + stride, row[0]);  // padding: as allowed as column 0
    }
    sqrt_in_place(matched, p * stride);
    for (std::size_t k = 0; k < p * stride; ++k) matched[k] = d.amplify.matched(matched[k]);
    for (std::size_t j = 0; j < q; ++j) deleted[j] = d.deleted(l.unary[j + 1]);
    std::fill(deleted + q, deleted + stride, q > 0 ? deleted[0] : 0.0);
    return stride;
  }
}

// arg_distance with `assignment`, on the structure of the padded problem: s, the graph with
// fewer nodes (g when equal), has p protrusions, l has q >= p, n = q + 1. The cores can only
// match each other, so that pair is forced; the n - 1 - p delete nodes padding s are identical,
// so the rest is a p x q rectangular assignment of s's protrusions to l's, where a protrusion
// of l left free is matched to a delete node at its delete cost (assignment::
// solve_rectangular). Its potentials, with 0 for the delete nodes, 0 for g's core and the core
// cost for h's, are optimal potentials of the padded problem. False, with `w` and `r`
// untouched, if a cost is negative (or -0), NaN or infinite: the generic path then throws or
// solves it.
template <class U, class B, class Amplifier, class Norm>
bool arg_assignment(const arg<U, B>& g, const arg<U, B>& h,
                    const arg_ground_distance<Amplifier, Norm>& d, std::vector<double>& buffer,
                    assignment::workspace& w, emd_result& r) {
  const bool g_smaller = g.node_count() <= h.node_count();
  const arg<U, B>& s = g_smaller ? g : h;
  const arg<U, B>& l = g_smaller ? h : g;
  const std::size_t p = s.node_count() - 1, q = l.node_count() - 1, n = q + 1;
  const double core = d.amplify.matched(d.fixed(g.unary[0], h.unary[0]));
  const std::size_t stride = protrusion_costs(s, l, g_smaller, d, buffer);
  const double* matched = buffer.data();              // p x stride: A(D_normal) of (i, j)
  const double* deleted = buffer.data() + p * stride;  // q: B(D_delete) of l's protrusion j
  // Costs >= 0 and finite, else the generic path (the padding columns repeat column 0; -0
  // goes there too).
  if (!(core >= 0 && core < std::numeric_limits<double>::infinity()) ||
      !all_allowed(matched, (p + 1) * stride))
    return false;
  assignment::solve_rectangular(p, q, stride, {matched, p * stride}, {deleted, q}, w);

  const double amount = 1.0 / static_cast<double>(n);
  auto& pot_s = g_smaller ? r.potentials_a : r.potentials_b;
  auto& pot_l = g_smaller ? r.potentials_b : r.potentials_a;
  pot_s.resize(n);
  pot_l.resize(n);
  for (std::size_t i = 0; i < p; ++i) pot_s[i + 1] = w.u[i];  // loops: no memmove call
  for (std::size_t i = p + 1; i < n; ++i) pot_s[i] = 0;      // the delete nodes
  for (std::size_t j = 0; j < q; ++j) pot_l[j + 1] = w.v[j];
  r.potentials_a[0] = 0;  // the cores' pair is tight whatever the split
  r.potentials_b[0] = core;
  // Flows in the order of g's nodes, as the generic path; the delete nodes in index order.
  r.flows.resize(n);
  flow* out = r.flows.data();
  *out++ = {0, 0, amount};
  double total = amount * core;
  const auto node = [](std::size_t k) { return static_cast<index_t>(k + 1); };
  if (g_smaller) {
    for (std::size_t i = 0; i < p; ++i) {
      const auto j = static_cast<std::size_t>(w.col_of[i]);
      *out++ = {node(i), node(j), amount};
      total += amount * matched[i * stride + j];
    }
    std::size_t pad = p;  // delete node p + 1 + k is the k-th padding node of g
    for (std::size_t j = 0; j < q; ++j)
      if (w.row_of[j] < 0) {
        *out++ = {node(pad++), node(j), amount};
        total += amount * deleted[j];
      }
  } else {
    std::size_t pad = p;
    for (std::size_t j = 0; j < q; ++j) {
      if (w.row_of[j] >= 0) {
        const auto i = static_cast<std::size_t>(w.row_of[j]);
        *out++ = {node(j), node(i), amount};
        total += amount * matched[i * stride + j];
      } else {
        *out++ = {node(j), node(pad++), amount};
        total += amount * deleted[j];
      }
    }
  }
  r.total_cost = total;
  r.total_flow = 0;
  for (std::size_t k = 0; k < n; ++k) r.total_flow += amount;
  r.status = emd_status::optimal;
  r.distance = r.total_cost / r.total_flow;
  return true;
}

}  // namespace detail

/// The EMD of two ARGs (eq. 3) under ground distance `d`, with workspace `ws` (no allocation
/// once warm). Flows go from the nodes of `g` (rows; padding indices >= g.node_count()) to those
/// of `h`. Same result as `emd(arg_signature(g, n), arg_signature(h, n), d)`, n the larger node
/// count (the same distance, an optimal flow among the optimal ones).
/// With `assignment` the solve uses the structure of the padded problem (detail::
/// arg_assignment: the cores' pair forced, the smaller graph's protrusions assigned into the
/// larger one's, O(p q) costs instead of n^2); it returns optimal potentials of the padded
/// problem: 0 for g's core, the core cost for h's, 0 for every delete node. Other solvers get
/// the n x n padded problem, each row's delete cost computed once.
template <class U, class B, class Amplifier, class Norm, emd_solver Solver>
const emd_result& arg_distance(const arg<U, B>& g, const arg<U, B>& h,
                               const arg_ground_distance<Amplifier, Norm>& d,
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
template <class U, class B, class Amplifier = amplify::power, class Norm = norm::l2,
          emd_solver Solver = assignment>
emd_result arg_distance(const arg<U, B>& g, const arg<U, B>& h,
                        const arg_ground_distance<Amplifier, Norm>& d = {}, Solver solver = {}) {
  emd_workspace<Solver> ws(std::move(solver));
  return arg_distance(g, h, d, ws);
}

}  // namespace arges
