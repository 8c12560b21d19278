// arges/matching/policy_ground_distance.hpp: the paper's ground distance (eqs. 4-5) made from an
// attribute policy, so that its delete-node attributes and its norm come with the attributes
// and cannot be forgotten.
//
//   const arges::attributes::mpeg7 mpeg7;
//   const auto d = arges::policy_ground_distance(mpeg7);   // u_delete = [0, 1, 1, 1], L2
//   arges::arg_distance(ga, gb, d);
//
// Written by hand, `arg_ground_distance<>{}` has the zero vector for u_delete, which is CRSP's
// but not MPEG-7's: an MPEG-7 distance made so is another distance, without any diagnostic.
#pragma once

#include <string_view>
#include <type_traits>

#include "arges/emd/ground_distance.hpp"
#include "arges/graph/build_arg.hpp"
#include "arges/matching/arg_ground_distance.hpp"

namespace arges {

namespace detail {

template <class P>
struct policy_norm {
  // Section 3.2: L1 for the spherical-harmonic (CRSP) attributes, L2 for MPEG-7.
  using type = std::conditional_t<P::name == std::string_view("crsp"), norm::l1, norm::l2>;
};
template <class P>
  requires requires { typename P::norm_type; }
struct policy_norm<P> {
  using type = typename P::norm_type;
};

}  // namespace detail

/// The norm the ground distance uses on the attributes of policy P.
template <class P>
using policy_norm_t = typename detail::policy_norm<P>::type;

/// The ground distance of eqs. 4-5 for the attributes of `policy`, amplified by `Amplifier`.
template <class Amplifier = amplify::power, attribute_policy P>
arg_ground_distance<Amplifier, policy_norm_t<P>> policy_ground_distance(const P& policy) {
  arg_ground_distance<Amplifier, policy_norm_t<P>> d;
  const auto u = policy.delete_unary();
  const auto values = detail::attribute_values(u);
  d.delete_unary.assign(values.begin(), values.end());
  return d;
}

}  // namespace arges
