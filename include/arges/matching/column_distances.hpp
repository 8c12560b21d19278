// arges/matching/column_distances.hpp: the attribute distances of many pairs at once, vectorised
// across columns, and the two ways of the ARG costs on them (`arg_costs_by_columns`,
// `arg_costs_by_pairs`), between which arg_ground_distance.hpp's `arg_costs` picks.
//
// For rows r (each a unary and a binary attribute vector) against columns j stored transposed
// (value k of column j at values[k * stride + j]), every lane of a SIMD register takes one
// column: per component k it adds f(x_r[k] - y_j[k]), f the square (L2) or the magnitude (L1),
// in the order k = 0, 1, ... of the norms of math/norms.hpp, from 0, and with correctly
// rounded operations only (sub, mul, add, sqrt; products kept out of fused multiply-adds), so
// each lane's value is the scalar norm's bit for bit, on any instruction set. (Unless the
// build lets the compiler fuse the norms' products into multiply-adds: -mfma or an -march
// that has them, with GCC's default -ffp-contract=fast; the two may then differ in the last
// bit. The default x86-64 build has none. Keeping the norms unfused too would cost them a
// quarter of their speed: the compiler then no longer pairs their products.) Rows go four at
// a time, which reuses each loaded column and hides the latency of the additions. Beside it,
// `map_in_place`: the roots and amplifiers of costs summed pair by pair, a vector at a time.
//
// Instruction sets: AVX-512F (8 lanes) or AVX2 (4), picked at run time from the CPU (GCC and
// Clang on x86-64; the functions carry their own target attribute, so no build flag is
// needed), else SSE2 (2) on x86-64 and one lane elsewhere. The vectors are the compilers'
// vector extensions, with their x86 builtins for the square roots and the partial loads and
// stores, so that no translation unit needs <immintrin.h> (half a second of every one that
// includes arges.hpp, docs/compile-times.md; the kernels run as fast as with the intrinsics).
// Measured in benchmarks/bench_emd.cpp (arg_part_costs, arg_part_costs_crsp).
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <span>
#include <vector>

#include "arges/emd/ground_distance.hpp"
#include "arges/graph/arg.hpp"
#include "arges/math/norms.hpp"

#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__)
#define ARGES_X86_LANES 1
#endif

namespace arges::detail {

/// The instruction sets of the kernel, narrowest first.
enum class lane_set { scalar, sse2, avx2, avx512 };

/// The widest lane set this CPU runs, detected once. Tests lower it (`lane_set_in_use`) to
/// check that every set computes the same bits.
inline lane_set widest_lane_set() {
#ifdef ARGES_X86_LANES
  static const lane_set widest = [] {
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f")) return lane_set::avx512;
    if (__builtin_cpu_supports("avx2")) return lane_set::avx2;
    return lane_set::sse2;
  }();
  return widest;
#else
  return lane_set::scalar;
#endif
}

/// The lane set the kernel uses: the widest one unless lowered (tests, comparisons).
inline lane_set& lane_set_in_use() {
  static lane_set in_use = widest_lane_set();
  return in_use;
}

/// What a lane adds per component: d * d (L2) or |d| (L1).
enum class component_sum { squares, magnitudes };

/// What a lane writes from its unary sum su and binary sum sb:
///   root_of_sum      sqrt(su + sb)          L2: D_normal of eq. 5; with no binary, |u - v|
///   root_of_squares  sqrt(su^2 + sb^2)      L1: D_normal of eq. 5
///   unary_sum        su                     L1: |u - v| itself
enum class lane_result { root_of_sum, root_of_squares, unary_sum };

/// Columns stored transposed: unary value k of column j at unary[k * stride + j], binary value k
/// at binary[k * stride + j]; stride >= the column count, rounded up to 8, the padding zeros
/// (its lanes compute finite values that are never stored).
struct attribute_columns {
  std::vector<double> unary, binary;
  std::size_t count = 0, stride = 0, unary_size = 0, binary_size = 0;

  /// The columns whose unary values are at unary_of[j] (`unary_values` of them) and binary ones
  /// at binary_of[j]. Component by component, so the stores are contiguous and the loads run
  /// along each column: of the two orders, the one that keeps the transposition of long
  /// attributes (CRSP's 768 values) from costing more than the distances.
  void assign(std::span<const double* const> unary_of, std::span<const double* const> binary_of,
              std::size_t unary_values, std::size_t binary_values) {
    count = unary_of.size();
    stride = (count + 7) / 8 * 8;
    unary_size = unary_values;
    binary_size = binary_values;
    const auto transpose = [&](std::vector<double>& out, std::span<const double* const> of,
                               std::size_t values) {
      out.resize(stride * values);
      for (std::size_t k = 0; k < values; ++k) {
        double* row = out.data() + k * stride;
        for (std::size_t j = 0; j < count; ++j) row[j] = of[j][k];
        std::fill(row + count, row + stride, 0.0);
      }
    };
    transpose(unary, unary_of, unary_values);
    transpose(binary, binary_of, binary_values);
  }
};

/// Rows of attributes against `attribute_columns`: unary[r] with as many values as the
/// columns' unary ones, binary[r] likewise; no binary rows: the binary sums are 0.
struct attribute_rows {
  std::span<const double* const> unary, binary;
};

// A product the compiler may not fuse with the addition that follows (the asm hides it), so
// that no instruction set's multiply-add enters the kernel. Costs no instruction.
template <class T>
T unfused(T product) {
#ifdef ARGES_X86_LANES
  asm("" : "+v"(product));
#endif
  return product;
}

// The lane sets: the same few operations at each width. Every function carries its target, and
// the entry points of each set inline them all (flatten); `mul` is unfused.
#ifdef ARGES_X86_LANES
// The vectors of the lane sets (the compilers' vector extensions: see the header comment).
using v2d = double __attribute__((vector_size(16)));
using v2i = long long __attribute__((vector_size(16)));
using v4d = double __attribute__((vector_size(32)));
using v4i = long long __attribute__((vector_size(32)));
using v8d = double __attribute__((vector_size(64)));
using v8i = long long __attribute__((vector_size(64)));

struct sse2_lanes {
  static constexpr std::size_t width = 2;
  using vec = v2d;
  static vec zero() { return vec{}; }
  static vec broadcast(double x) { return vec{x, x}; }
  static vec load(const double* p) {
    vec v;
    __builtin_memcpy(&v, p, sizeof v);
    return v;
  }
  static vec load(const double* p, std::size_t n) { return n == 2 ? load(p) : vec{p[0], 0.0}; }
  static vec sub(vec a, vec b) { return a - b; }
  static vec add(vec a, vec b) { return a + b; }
  static vec mul(vec a, vec b) { return unfused(a * b); }
  static vec abs(vec a) { return (vec)((v2i)a & ~(v2i)broadcast(-0.0)); }
  static vec sqrt(vec a) { return __builtin_ia32_sqrtpd(a); }
  static void store(double* p, vec a, std::size_t n) {
    if (n == 2)
      __builtin_memcpy(p, &a, sizeof a);
    else
      p[0] = a[0];
  }
};

struct avx2_lanes {
  static constexpr std::size_t width = 4;
  using vec = v4d;
  [[gnu::target("avx2")]] static vec zero() { return vec{}; }
  [[gnu::target("avx2")]] static vec broadcast(double x) { return vec{x, x, x, x}; }
  [[gnu::target("avx2")]] static vec load(const double* p) {
    vec v;
    __builtin_memcpy(&v, p, sizeof v);
    return v;
  }
  // The first n lanes: the mask of the partial loads and stores.
  [[gnu::target("avx2")]] static v4i first(std::size_t n) {
    const auto m = static_cast<long long>(n);
    return v4i{m, m, m, m} > v4i{0, 1, 2, 3};
  }
  [[gnu::target("avx2")]] static vec load(const double* p, std::size_t n) {
    return __builtin_ia32_maskloadpd256(reinterpret_cast<const v4d*>(p), first(n));
  }
  [[gnu::target("avx2")]] static vec sub(vec a, vec b) { return a - b; }
  [[gnu::target("avx2")]] static vec add(vec a, vec b) { return a + b; }
  [[gnu::target("avx2")]] static vec mul(vec a, vec b) {
    vec p = a * b;
    asm("" : "+x"(p));  // as unfused, which would pass a vector without the target
    return p;
  }
  [[gnu::target("avx2")]] static vec abs(vec a) { return (vec)((v4i)a & ~(v4i)broadcast(-0.0)); }
  [[gnu::target("avx2")]] static vec sqrt(vec a) { return __builtin_ia32_sqrtpd256(a); }
  [[gnu::target("avx2")]] static void store(double* p, vec a, std::size_t n) {
    __builtin_ia32_maskstorepd256(reinterpret_cast<v4d*>(p), first(n), a);
  }
};

struct avx512_lanes {
  static constexpr std::size_t width = 8;
  using vec = v8d;
  [[gnu::target("avx512f")]] static vec zero() { return vec{}; }
  [[gnu::target("avx512f")]] static vec broadcast(double x) { return vec{x, x, x, x, x, x, x, x}; }
  [[gnu::target("avx512f")]] static vec load(const double* p) {
    vec v;
    __builtin_memcpy(&v, p, sizeof v);
    return v;
  }
  [[gnu::target("avx512f")]] static vec load(const double* p, std::size_t n) {
    return __builtin_ia32_loadupd512_mask(p, vec{}, static_cast<unsigned char>((1u << n) - 1));
  }
  [[gnu::target("avx512f")]] static vec sub(vec a, vec b) { return a - b; }
  [[gnu::target("avx512f")]] static vec add(vec a, vec b) { return a + b; }
  [[gnu::target("avx512f")]] static vec mul(vec a, vec b) {
    vec p = a * b;
    asm("" : "+v"(p));  // as unfused, which would pass a vector without the target
    return p;
  }
  [[gnu::target("avx512f")]] static vec abs(vec a) { return (vec)((v8i)a & ~(v8i)broadcast(-0.0)); }
  // 4: the current rounding direction (_MM_FROUND_CUR_DIRECTION). GCC's builtin is the masked
  // one, with a as the source (the plain form reads an undefined register, which GCC 12 warns
  // of); Clang's the plain one.
  [[gnu::target("avx512f")]] static vec sqrt(vec a) {
#ifdef __clang__
    return __builtin_ia32_sqrtpd512(a, 4);
#else
    return __builtin_ia32_sqrtpd512_mask(a, a, static_cast<char>(-1), 4);  // every lane
#endif
  }
  [[gnu::target("avx512f")]] static void store(double* p, vec a, std::size_t n) {
    __builtin_ia32_storeupd512_mask(p, a, static_cast<unsigned char>((1u << n) - 1));
  }
};
#endif

struct scalar_lanes {
  static constexpr std::size_t width = 1;
  using vec = double;
  static vec zero() { return 0.0; }
  static vec broadcast(double x) { return x; }
  static vec load(const double* p) { return *p; }
  static vec load(const double* p, std::size_t) { return *p; }
  static vec sub(vec a, vec b) { return a - b; }
  static vec add(vec a, vec b) { return a + b; }
  static vec mul(vec a, vec b) { return unfused(a * b); }
  static vec abs(vec a) { return std::abs(a); }
  static vec sqrt(vec a) { return std::sqrt(a); }
  static void store(double* p, vec a, std::size_t) { *p = a; }
};

// The kernels, once per instruction set (column_kernels.inl): kernels_of<L> is the struct of
// those compiled for L's target. Scalar and SSE2 are the baseline of x86-64, without a target.
#define ARGES_KERNELS baseline_kernels
#include "arges/matching/column_kernels.inl"
#undef ARGES_KERNELS

#ifdef ARGES_X86_LANES
#if defined(__clang__)
#define ARGES_PUSH_TARGET(set) \
  _Pragma(ARGES_STRINGIFY(clang attribute push(__attribute__((target(set))), apply_to = function)))
#define ARGES_POP_TARGET() _Pragma("clang attribute pop")
#else
#define ARGES_PUSH_TARGET(set) _Pragma("GCC push_options") _Pragma(ARGES_STRINGIFY(GCC target(set)))
#define ARGES_POP_TARGET() _Pragma("GCC pop_options")
#endif
#define ARGES_STRINGIFY(...) #__VA_ARGS__

ARGES_PUSH_TARGET("avx2")
#define ARGES_KERNELS avx2_kernels
#include "arges/matching/column_kernels.inl"
#undef ARGES_KERNELS
ARGES_POP_TARGET()

ARGES_PUSH_TARGET("avx512f")
#define ARGES_KERNELS avx512_kernels
#include "arges/matching/column_kernels.inl"
#undef ARGES_KERNELS
ARGES_POP_TARGET()
#undef ARGES_PUSH_TARGET
#undef ARGES_POP_TARGET
#undef ARGES_STRINGIFY
#endif

template <class L>
struct kernels_of {
  using type = baseline_kernels;
};
#ifdef ARGES_X86_LANES
template <>
struct kernels_of<avx2_lanes> {
  using type = avx2_kernels;
};
template <>
struct kernels_of<avx512_lanes> {
  using type = avx512_kernels;
};
#endif

#ifdef ARGES_X86_LANES
template <class Kernel>
[[gnu::target("avx512f"), gnu::flatten]] void run_avx512(const Kernel& kernel) {
  kernel.template operator()<avx512_lanes>();
}
template <class Kernel>
[[gnu::target("avx2"), gnu::flatten]] void run_avx2(const Kernel& kernel) {
  kernel.template operator()<avx2_lanes>();
}
#endif

// Runs kernel.operator()<L>() at L, the lane set in use (`lane_set_in_use()`).
template <class Kernel>
void with_lane_set(const Kernel& kernel) {
  switch (lane_set_in_use()) {
#ifdef ARGES_X86_LANES
    case lane_set::avx512:
      return run_avx512(kernel);
    case lane_set::avx2:
      return run_avx2(kernel);
    case lane_set::sse2:
      return kernel.template operator()<sse2_lanes>();
#endif
    default:
      return kernel.template operator()<scalar_lanes>();
  }
}

/// out[r * out_stride + j] = map(x), for each row r and column j < c.count, x the lane result R
/// of the component sums S of row r against column j; rows go `block` at a time (4 for many
/// rows; 1 for one). The lane set is `lane_set_in_use()`. `map` (double -> double) runs at the
/// lane set's width: a product and sum of its may fuse there where it does not in scalar code.
template <component_sum S, lane_result R, std::size_t block = 4, class Map>
void column_distances(attribute_rows rows, const attribute_columns& c, double* out,
                      std::size_t out_stride, const Map& map) {
  with_lane_set(
      [&]<class L>() {
        kernels_of<L>::type::template column_distances<L, S, R, block>(rows, c, out, out_stride,
                                                                        map);
      });
}

/// x[k] = map(sqrt(x[k])) (`root`) or map(x[k]) for k < n, a vector of the lane set in use at a
/// time: the roots and divisions of the costs computed pair by pair (arg_costs_by_pairs below),
/// which a vector of AVX-512 computes 8 at a time in the time of one. The same bits as in
/// scalar code, with column_distances' caveat on `map`. Fewer than 8 values go one by one (the
/// scalar lanes): a vector load of values just stored one by one waits for the stores to
/// retire, which made the 3-node costs of bench_emd slower (docs/performance.md, "Measured
/// choices cited by the code").
template <bool root, class Map>
void map_in_place(double* x, std::size_t n, const Map& map) {
  if (n < 8)
    return kernels_of<scalar_lanes>::type::template map_in_place<scalar_lanes, root>(x, n, map);
  with_lane_set(
      [&]<class L>() { kernels_of<L>::type::template map_in_place<L, root>(x, n, map); });
}

/// arg_costs' matched and deleted costs (arg_ground_distance.hpp) pair by pair, for an
/// `arg_ground_distance` `d` of any norm; s_is_g: s is the first argument of `d`. The sums pair
/// by pair, then the roots and amplifiers in a pass of vectors (map_in_place): they were the
/// bulk of the time, and a vector of AVX-512 computes 8 roots or divisions in the time of one.
template <class U, class B, class D>
void arg_costs_by_pairs(const arg<U, B>& s, const arg<U, B>& l, bool s_is_g, const D& d,
                        double* matched, double* deleted) {
  using Norm = decltype(D::norm);
  const std::size_t p = s.node_count() - 1, q = l.node_count() - 1, cells = p * q;
  for (std::size_t i = 0; i < p; ++i) {
    double* row = matched + i * q;
    const U& su = s.unary[i + 1];
    const B& sb = s.binary[i + 1];
    if (s_is_g)
      for (std::size_t j = 0; j < q; ++j)
        row[j] = d.normal_squared(su, sb, l.unary[j + 1], l.binary[j + 1]);
    else
      for (std::size_t j = 0; j < q; ++j)
        row[j] = d.normal_squared(l.unary[j + 1], l.binary[j + 1], su, sb);
  }
  const auto matched_map = [&](double x) { return d.amplify.matched(x); };
  const auto deleted_map = [&](double x) { return d.amplify.deleted(x); };
  map_in_place<true>(matched, cells, matched_map);
  // l2's distance is std::sqrt of its square: the root in the pass gives d.deleted's bits.
  constexpr bool l2 = std::same_as<Norm, norm::l2>;
  for (std::size_t j = 0; j < q; ++j) {
    const auto values = attribute_values(l.unary[j + 1]);
    const auto to = d.delete_values(values.size());
    deleted[j] = l2 ? d.norm.squared(values, to) : d.norm(values, to);
  }
  map_in_place<l2>(deleted, q, deleted_map);
}

/// arg_costs' matched and deleted costs (arg_ground_distance.hpp) with the kernel above, for an
/// `arg_ground_distance` `d` with the L2 or L1 norm: A(D_normal) of protrusion i + 1 of s against
/// j + 1 of l into matched[i * q + j], B(D_delete) of l's protrusion j + 1 into deleted[j]. l's
/// protrusions are the columns, s's the rows, u_delete one more row; the kernel applies the
/// amplifiers. Out of line: inlined, it made the small matches of a database scan, which take
/// the pairs' way, slower (docs/performance.md; bench_retrieval).
template <class U, class B, class D>
[[gnu::noinline]] void arg_costs_by_columns(const arg<U, B>& s, const arg<U, B>& l, const D& d,
                                            double* matched, double* deleted) {
  using Norm = decltype(D::norm);
  static_assert(std::same_as<Norm, norm::l2> || std::same_as<Norm, norm::l1>);
  constexpr bool l2 = std::same_as<Norm, norm::l2>;
  constexpr auto sums = l2 ? component_sum::squares : component_sum::magnitudes;
  const std::size_t p = s.node_count() - 1, q = l.node_count() - 1;
  const std::size_t unary_size = attribute_values(l.unary[1]).size();
  const std::size_t binary_size = attribute_values(l.binary[1]).size();
  const auto checked = [](std::span<const double> x, std::size_t size) {
    if (x.size() != size) throw_length_mismatch(x.size(), size);  // the norms' error
    return x;
  };
  thread_local attribute_columns columns;
  thread_local std::vector<const double*> pointers;  // l's unary, l's binary, s's, s's
  pointers.resize(2 * (q + p));
  const auto l_unary = std::span(pointers).first(q), l_binary = std::span(pointers).subspan(q, q);
  const auto s_unary = std::span(pointers).subspan(2 * q, p);
  const auto s_binary = std::span(pointers).subspan(2 * q + p, p);
  for (std::size_t j = 0; j < q; ++j) {
    l_unary[j] = checked(attribute_values(l.unary[j + 1]), unary_size).data();
    l_binary[j] = checked(attribute_values(l.binary[j + 1]), binary_size).data();
  }
  for (std::size_t i = 0; i < p; ++i) {
    s_unary[i] = checked(attribute_values(s.unary[i + 1]), unary_size).data();
    s_binary[i] = checked(attribute_values(s.binary[i + 1]), binary_size).data();
  }
  columns.assign(l_unary, l_binary, unary_size, binary_size);
  column_distances<sums, l2 ? lane_result::root_of_sum : lane_result::root_of_squares>(
      {s_unary, binary_size > 0 ? s_binary : s_binary.first(0)}, columns, matched, q,
      [&](double x) { return d.amplify.matched(x); });
  const double* deleting[] = {checked(d.delete_values(unary_size), unary_size).data()};
  column_distances<sums, l2 ? lane_result::root_of_sum : lane_result::unary_sum, 1>(
      {deleting, {}}, columns, deleted, q, [&](double x) { return d.amplify.deleted(x); });
}

}  // namespace arges::detail
