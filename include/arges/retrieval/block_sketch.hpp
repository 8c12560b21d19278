// arges/retrieval/block_sketch.hpp: a lower bound of the ARG distance from a few sums of each
// node's attributes, which lets a query skip most full matches and still rank exactly.
//
//   const arges::block_sketch<arges::norm::l1> s(policy.sketch_blocks());
//   std::vector<double> x = s(u);    // one value per block of the attributes u
//
// The sketch of an attribute vector x is one value per block B of its coordinates (the
// policy's `sketch_blocks()`: the block of each value): sum_{i in B} x_i for the L1 norm,
// sum_{i in B} x_i / sqrt(|B|) for L2. For any x, y:
//   L1: sum_B |sum_{i in B} (x_i - y_i)| <= sum_i |x_i - y_i|          (triangle inequality)
//   L2: sum_B (sum_{i in B} (x_i - y_i))^2 / |B| <= sum_i (x_i - y_i)^2  (Cauchy-Schwarz)
// so the norm of the sketches' difference is at most the norm of the difference. The
// amplifiers of eq. 4 are increasing, so every cost of the sketches' problem (cores, two
// protrusions, binary attributes kept as they are, a protrusion against the sketch of
// u_delete) is at most the cost of the full problem, and the EMD, a minimum over the same
// flows of the costs, is at most the full EMD (retrieval/sketch_index.hpp computes it). The
// bound is tight where the values of a block differ with one sign: CRSP's energies of one
// degree over neighbouring shells grow and shrink together (cgal/attributes/crsp.hpp
// `sketch_blocks`).
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "arges/emd/ground_distance.hpp"
#include "arges/error.hpp"

namespace arges {

/// An attribute policy whose unary values fall into blocks that a lower bound may sum
/// (`block_sketch`): `sketch_blocks()` gives the block of each unary value, 0 .. blocks - 1.
template <class P>
concept sketched_policy = requires(const P& p) {
  { p.sketch_blocks() } -> std::same_as<std::vector<std::uint32_t>>;
};

/// Whether P declares `sketch_blocks` at all (the database asks a policy that does to model
/// `sketched_policy`, rather than scan in full without a word).
template <class P>
concept declares_sketch_blocks = requires { &P::sketch_blocks; };

/// The block sums of unary attributes, for the norms L1 and L2 (see the header comment).
template <class Norm>
  requires std::same_as<Norm, norm::l1> || std::same_as<Norm, norm::l2>
class block_sketch {
 public:
  block_sketch() = default;
  /// `block_of[i]`: the block of value i; every block from 0 to the largest must hold a value.
  explicit block_sketch(std::vector<std::uint32_t> block_of, Norm = {})
      : block_of_(std::move(block_of)) {
    std::uint32_t blocks = 0;
    for (auto b : block_of_) blocks = std::max(blocks, b + 1);
    std::vector<double> size(blocks, 0.0);
    for (auto b : block_of_) size[b] += 1;
    scale_.resize(blocks);
    for (std::uint32_t b = 0; b < blocks; ++b) {
      if (size[b] == 0)
        throw invalid_argument("block_sketch: block " + std::to_string(b) + " of " +
                               std::to_string(blocks) + " holds no value");
      scale_[b] = std::is_same_v<Norm, norm::l2> ? 1 / std::sqrt(size[b]) : 1.0;
    }
  }

  /// The values it sums (the length of the unary attributes it takes).
  std::size_t values() const { return block_of_.size(); }
  /// The values of a sketch.
  std::size_t blocks() const { return scale_.size(); }

  /// The sketch of unary attributes `u` (`values()` of them).
  template <attribute_vector U>
  std::vector<double> operator()(const U& u) const {
    const auto x = detail::attribute_values(u);
    if (x.size() != block_of_.size())
      throw invalid_argument("block_sketch: attributes of " + std::to_string(x.size()) +
                             " values, blocks for " + std::to_string(block_of_.size()));
    std::vector<double> s(scale_.size(), 0.0);
    for (std::size_t i = 0; i < x.size(); ++i) s[block_of_[i]] += x[i];
    for (std::size_t b = 0; b < s.size(); ++b) s[b] *= scale_[b];
    return s;
  }

 private:
  std::vector<std::uint32_t> block_of_;
  std::vector<double> scale_;
};

}  // namespace arges
