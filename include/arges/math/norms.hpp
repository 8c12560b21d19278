// arges/math/norms.hpp: the norms between attribute vectors (as spans of doubles).
//
// L2 for MPEG-7 attributes, L1 for the spherical-harmonic (CRSP) ones (paper, 3.2): policies
// of the ARG ground distance (matching/arg_ground_distance.hpp), of the plain unary one
// (emd/ground_distance.hpp) and the `norm_type` of the attribute policies (graph/,
// cgal/attributes/), which reach them here without depending on the EMD.
#pragma once

#include <cmath>
#include <concepts>
#include <cstddef>
#include <span>
#include <string>

#include "arges/error.hpp"

namespace arges {

namespace detail {

[[noreturn, gnu::cold, gnu::noinline]] inline void throw_length_mismatch(std::size_t x,
                                                                          std::size_t y) {
  throw invalid_argument("ground distance: attribute vectors of lengths " + std::to_string(x) +
                         " and " + std::to_string(y));
}

// Inline and cheap: for std::array attributes the sizes are constants and the test vanishes.
inline void check_same_length(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) [[unlikely]]
    throw_length_mismatch(x.size(), y.size());
}

}  // namespace detail

namespace norm {

/// Euclidean distance between attribute vectors of equal length (throws `invalid_argument`
/// otherwise); MPEG-7 attributes.
struct l2 {
  double operator()(std::span<const double> x, std::span<const double> y) const {
    return std::sqrt(squared(x, y));
  }
  // The square, without the root: eq. 5 adds two of them under one root.
  double squared(std::span<const double> x, std::span<const double> y) const {
    detail::check_same_length(x, y);
    double s = 0;
    for (std::size_t k = 0; k < x.size(); ++k) s += (x[k] - y[k]) * (x[k] - y[k]);
    return s;
  }
};

/// Manhattan distance between attribute vectors of equal length; spherical-harmonic (CRSP)
/// attributes.
struct l1 {
  double operator()(std::span<const double> x, std::span<const double> y) const {
    detail::check_same_length(x, y);
    double s = 0;
    for (std::size_t k = 0; k < x.size(); ++k) s += std::abs(x[k] - y[k]);
    return s;
  }
  double squared(std::span<const double> x, std::span<const double> y) const {
    const double d = (*this)(x, y);
    return d * d;
  }
};

}  // namespace norm

/// A norm policy: the distance between two attribute vectors as spans, and its square
/// (`squared`, which L2 computes without a root).
template <class N>
concept attribute_norm = requires(const N& nm, std::span<const double> x) {
  { nm(x, x) } -> std::convertible_to<double>;
  { nm.squared(x, x) } -> std::convertible_to<double>;
};

}  // namespace arges
