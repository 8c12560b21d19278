// arges/emd/ground_distance.hpp: attribute vectors and the plain unary ground distance.
//
// An attribute vector is `std::array<double, N>`, `std::vector<double>` (graph/arg.hpp), or
// `no_binary`, which has no values and is at distance 0 from itself. The norms are in
// math/norms.hpp, policies of the ARG ground distance (matching/arg_ground_distance.hpp): L2
// for MPEG-7 attributes, L1 for the spherical-harmonic (CRSP) ones (paper, 3.2).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "arges/error.hpp"
#include "arges/graph/arg.hpp"
#include "arges/math/norms.hpp"

namespace arges {

namespace detail {

inline std::span<const double> attribute_values(const std::vector<double>& x) { return x; }
template <std::size_t N>
std::span<const double> attribute_values(const std::array<double, N>& x) {
  return x;
}
inline std::span<const double> attribute_values(const no_binary&) { return {}; }

}  // namespace detail

/// An attribute vector: `std::array<double, N>`, `std::vector<double>` or `no_binary`.
template <class T>
concept attribute_vector = requires(const T& x) {
  { detail::attribute_values(x) } -> std::same_as<std::span<const double>>;
};

/// The plain ground distance on feature vectors: d(x, y) = Norm(x, y), no kinds, every pair
/// allowed. For signatures of `std::array<double, N>` or `std::vector<double>` features
/// (colour histograms, point sets, ARG nodes stripped of their roles).
template <attribute_norm Norm = norm::l2>
struct unary_distance {
  Norm norm{};
  template <attribute_vector T>
  double operator()(const T& x, const T& y) const {
    return norm(detail::attribute_values(x), detail::attribute_values(y));
  }
};

}  // namespace arges
