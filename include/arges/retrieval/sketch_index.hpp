// arges/retrieval/sketch_index.hpp: the sketches of a database's objects
// (retrieval/block_sketch.hpp) in a compact form, and the lower bound of a query's distance to each
// of them.
//
//   arges::sketch_index<arges::norm::l1> index(arges::block_sketch<arges::norm::l1>(blocks),
//                                              policy.delete_unary());
//   index.insert(index.size(), g);                     // in the database's order
//   std::vector<double> lb(index.size());
//   index.bounds(query, d, lb);                        // lb[i] <= arg_distance(query, object i, d)
//
// Per object, one array of floats: per node its sketch (padded with zeros to a multiple of 8
// values, so the norms run on whole vectors of 8 lanes), its binary attributes, the sum of
// their magnitudes, and the norm of its sketch against u_delete's: with the default's
// attributes 34 floats (136 bytes) a node against 778 doubles (6,224 bytes): what a query
// streams for every object. Every bound is then taken as the paper's ground distance takes the
// full one (matching/arg_ground_distance.hpp: cores with cores, protrusions with protrusions or
// deleted, bounds of the rectangular assignment), each norm lowered by the largest error its
// float sums can make: (values / 8 + 4) 2^-24 of the magnitudes it sums (8 lanes of float
// sums, the roundings of the values and of their differences), so the bound stays a bound of
// the exact distance.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <type_traits>
#include <vector>

#include "arges/emd/ground_distance.hpp"
#include "arges/graph/arg.hpp"
#include "arges/matching/arg_ground_distance.hpp"
#include "arges/retrieval/block_sketch.hpp"
#include "arges/retrieval/prefetch.hpp"

namespace arges {

/// The sketches of objects in a compact form (see the header comment).
template <class Norm>
class sketch_index {
  static constexpr bool is_l2 = std::is_same_v<Norm, norm::l2>;
  static constexpr std::size_t lanes = 8;

 public:
  sketch_index() = default;
  /// `delete_unary`: u_delete of the ground distances it will bound (empty: the zero vector);
  /// `binary_values`: the binary attributes a node holds that the bound compares (those
  /// beyond are left out, which lowers the bound and keeps it one).
  explicit sketch_index(block_sketch<Norm> sketch, std::span<const double> delete_unary = {},
                        std::size_t binary_values = 0)
      : sketch_(std::move(sketch)),
        delete_(sketch_(delete_unary.empty()
                            ? std::vector<double>(sketch_.values(), 0.0)
                            : std::vector<double>(delete_unary.begin(), delete_unary.end()))),
        width_((sketch_.blocks() + lanes - 1) / lanes * lanes),
        binary_(binary_values),
        slack_((static_cast<double>(width_ + binary_) / lanes + 4) * 0x1p-24) {}

  const block_sketch<Norm>& sketch() const { return sketch_; }
  std::size_t size() const { return objects_.size(); }

  /// Stores the sketch of `g` as object `at` (0 <= at <= size()).
  template <class U, class B>
  void insert(std::size_t at, const arg<U, B>& g) {
    objects_.insert(objects_.begin() + static_cast<std::ptrdiff_t>(at), pack(g));
  }

  /// lb[i] <= arg_distance(g, object i, d) for every object, in parallel. `d` must have the
  /// u_delete the index was made with.
  template <class U, class B, class Amplifier>
  void bounds(const arg<U, B>& g, const arg_ground_distance<Amplifier, Norm>& d,
              std::span<double> lb) const {
    const packed q = pack(g);
    tbb::enumerable_thread_specific<std::vector<double>> scratches;  // the costs
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, objects_.size(), 256),
                      [&](const auto& r) {
                        auto& costs = scratches.local();
                        for (std::size_t i = r.begin(); i != r.end(); ++i) {
                          // Each object's floats are an allocation of their own (prefetch.hpp).
                          if (i + detail::prefetch_ahead < r.end())
                            detail::prefetch(std::span<const float>(
                                objects_[i + detail::prefetch_ahead].values));
                          lb[i] = bound(q, objects_[i], d, costs);
                        }
                      });
  }

 private:
  struct packed {
    std::vector<float> values;  // per node: width_ sketch values, binary, sum, delete norm
    std::size_t nodes = 0;
  };

  std::size_t stride() const { return width_ + binary_ + 2; }

  template <class U, class B>
  packed pack(const arg<U, B>& g) const {
    const std::vector<double>& del = delete_;
    packed p;
    p.nodes = g.node_count();
    p.values.assign(p.nodes * stride(), 0.0f);
    for (std::size_t k = 0; k < p.nodes; ++k) {
      float* node = p.values.data() + k * stride();
      const std::vector<double> s = sketch_(g.unary[k]);
      double sum = 0, off = 0;
      for (std::size_t b = 0; b < s.size(); ++b) {
        node[b] = static_cast<float>(s[b]);
        sum += std::abs(node[b]);
        off += is_l2 ? (s[b] - del[b]) * (s[b] - del[b]) : std::abs(s[b] - del[b]);
      }
      const auto bin = detail::attribute_values(g.binary[k]);
      for (std::size_t b = 0; b < std::min(bin.size(), binary_); ++b) {
        node[width_ + b] = static_cast<float>(bin[b]);
        sum += std::abs(node[width_ + b]);
      }
      node[width_ + binary_] = static_cast<float>(sum);
      // The delete norm in doubles, lowered below its float's rounding.
      node[width_ + binary_ + 1] =
          static_cast<float>((is_l2 ? std::sqrt(off) : off) * (1 - 1e-6));
    }
    return p;
  }

  // A lower bound of the norm of x - y over n values, and its square.
  double norm_bound(const float* x, const float* y, std::size_t n, float magnitude) const {
    std::array<float, lanes> acc{};
    for (std::size_t k = 0; k < n; k += lanes)
      for (std::size_t l = 0; l < lanes; ++l) {
        const float e = x[k + l] - y[k + l];
        acc[l] += is_l2 ? e * e : std::abs(e);
      }
    double s = 0;
    for (float a : acc) s += a;
    const double slack = slack_ * magnitude;
    if constexpr (is_l2) return std::max(0.0, std::sqrt(s) - slack);
    return std::max(0.0, s - slack);
  }
  double binary_bound(const float* x, const float* y, float magnitude) const {
    double s = 0;
    for (std::size_t k = 0; k < binary_; ++k) {
      const double e = static_cast<double>(x[k]) - y[k];
      s += is_l2 ? e * e : std::abs(e);
    }
    const double slack = slack_ * magnitude;
    return std::max(0.0, (is_l2 ? std::sqrt(s) : s) - slack);
  }

  template <class Amplifier>
  double bound(const packed& g, const packed& h, const arg_ground_distance<Amplifier, Norm>& d,
               std::vector<double>& costs) const {
    const bool g_smaller = g.nodes <= h.nodes;
    const packed& s = g_smaller ? g : h;
    const packed& l = g_smaller ? h : g;
    const std::size_t p = s.nodes - 1, q = l.nodes - 1, st = stride();
    const auto node = [&](const packed& x, std::size_t k) { return x.values.data() + k * st; };
    const auto magnitude = [&](const float* a, const float* b) {
      return a[width_ + binary_] + b[width_ + binary_];
    };
    const float* gc = node(g, 0);
    const float* hc = node(h, 0);
    const double core = d.amplify.matched(norm_bound(gc, hc, width_, magnitude(gc, hc)));
    // The assignment (matching/arg_ground_distance.hpp) gives each of l's protrusions j a
    // cost, its row's or its delete cost, and each of s's protrusions i its own column c(i),
    // so its cost is at least both of:
    //   by columns: sum_j min(deleted_j, min_i matched_ij);
    //   by rows: sum_j deleted_j + sum_i min_j (matched_ij - deleted_j).
    // Bounds that need no solve; with the amplified costs near their saturation, as the PSB's
    // are, the solve's own bound ruled out no more objects and took a fifth of the time.
    const double n = static_cast<double>(q + 1);
    costs.resize(p * q + q);
    double* matched = costs.data();  // (i, j) at j p + i
    double* deleted = matched + p * q;
    double by_columns = core, by_rows = core;
    for (std::size_t j = 0; j < q; ++j) {
      const float* b = node(l, j + 1);
      deleted[j] = d.amplify.deleted(b[width_ + binary_ + 1]);
      double least = deleted[j];
      for (std::size_t i = 0; i < p; ++i) {
        const float* a = node(s, i + 1);
        double x = norm_bound(a, b, width_, magnitude(a, b));
        if (binary_ > 0) {
          const double v = binary_bound(a + width_, b + width_, magnitude(a, b));
          x = std::sqrt(x * x + v * v);
        }
        matched[j * p + i] = d.amplify.matched(x);
        least = std::min(least, matched[j * p + i]);
      }
      by_columns += least;
      by_rows += deleted[j];
    }
    for (std::size_t i = 0; i < p; ++i) {
      double least = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < q; ++j) least = std::min(least, matched[j * p + i] - deleted[j]);
      by_rows += least;
    }
    return std::max(by_columns, by_rows) / n;
  }

  block_sketch<Norm> sketch_;
  std::vector<double> delete_;  // the sketch of u_delete
  std::size_t width_ = 0;   // sketch values a node, padded to whole vectors
  std::size_t binary_ = 0;  // binary values a node
  double slack_ = 0;        // the float sums' largest relative error (header comment)
  std::vector<packed> objects_;
};

}  // namespace arges
