// arges/graph/build_arg.hpp: the ARG of a segmented mesh (paper, section 3.2), its attributes
// computed by an attribute policy.
//
//   arges::attributes::mpeg7 mpeg7;                        // cgal/attributes/mpeg7.hpp (needs
// CGAL)
//   auto g = arges::build_arg(topo, labels, mpeg7);        // arg<array<double,4>, array<double,3>>
//
// The parts are first closed into solids (graph/part_geometry.hpp); the policy then sees each
// part's closed surface and volume moments, and the object's.
#pragma once

#include <Eigen/Core>
#include <concepts>
#include <span>
#include <string>
#include <string_view>

#include "arges/graph/arg.hpp"
#include "arges/graph/part_geometry.hpp"
#include "arges/mesh/topology.hpp"

namespace arges {

/// What `build_arg` asks of an attribute policy P (docs/design.md, "customisation points"):
///   - `P::unary_type`, `P::binary_type`: attribute types `arg` can store (arg.hpp:
///     `unary_attributes`, and `no_binary` for binary attributes);
///   - `P::name`: a `std::string_view` constant naming it in database file headers ("mpeg7");
///   - `p.parameters()`: its options as a string ("spheres=24 bandwidth=16"), so that a
///     database records how its attributes were computed;
///   - `p.delete_unary()`: the unary attributes of the delete nodes EMD pads with (eqs. 4-5);
///   - `p.unary(part, object)`: the attributes of one part (the core is part 0);
///   - `p.binary(core, part, object)`: the attributes of the edge core - part.
template <class P>
concept attribute_policy = requires(const P& p, const part_geometry& part,
                                    const object_geometry& object) {
  requires unary_attributes<typename P::unary_type>;
  requires binary_attributes<typename P::binary_type>;
  { P::name } -> std::convertible_to<std::string_view>;
  { p.parameters() } -> std::convertible_to<std::string>;
  { p.delete_unary() } -> std::same_as<typename P::unary_type>;
  { p.unary(part, object) } -> std::same_as<typename P::unary_type>;
  { p.binary(part, part, object) } -> std::same_as<typename P::binary_type>;
};

/// An attribute policy that describes a whole object otherwise than its parts: `whole_unary`
/// (for example with a global descriptor appended, cgal/attributes/crsp_profile.hpp). A
/// database that fuses compares the whole objects' (retrieval/object_arg.hpp).
template <class P>
concept whole_attribute_policy =
    attribute_policy<P> && requires(const P& p, const part_geometry& part,
                                    const object_geometry& object) {
      { p.whole_unary(part, object) } -> std::same_as<typename P::unary_type>;
    };

/// The values per vertex of `t` that `policy` computes once per object for all its parts
/// (`object_geometry::vertex_signature`: a policy's `vertex_signature(t)`, for example the
/// heat-kernel signature of cgal/attributes/crsp_profile.hpp), or none.
template <attribute_policy P>
Eigen::MatrixXd object_signature(const topology& t, const P& policy) {
  if constexpr (requires {
                  { policy.vertex_signature(t) } -> std::same_as<Eigen::MatrixXd>;
                }) {
    return policy.vertex_signature(t);
  } else {
    return {};
  }
}

namespace detail {
// `invalid_argument` unless `signature` is empty or has a row per vertex of `t`.
inline void check_signature(const topology& t, const Eigen::MatrixXd& signature) {
  if (signature.size() != 0 && signature.rows() != static_cast<Eigen::Index>(t.vertex_count()))
    throw invalid_argument("build_arg: a vertex signature of " + std::to_string(signature.rows()) +
                           " rows for a mesh of " + std::to_string(t.vertex_count()) + " vertices");
}
}  // namespace detail

/// `build_arg` below with the object's `signature` computed already (`object_signature`).
template <attribute_policy P>
auto build_arg(const topology& t, std::span<const int> labels, const P& policy,
               Eigen::MatrixXd signature) {
  detail::check_signature(t, signature);
  segmented_geometry s = make_part_geometry(t, labels);
  s.object.vertex_signature = std::move(signature);
  arg<typename P::unary_type, typename P::binary_type> g;
  g.unary.reserve(s.parts.size());
  g.binary.reserve(s.parts.size());
  g.area.reserve(s.parts.size());
  for (std::size_t i = 0; i < s.parts.size(); ++i) {
    g.unary.push_back(policy.unary(s.parts[i], s.object));
    g.binary.push_back(i == 0 ? typename P::binary_type{}
                              : policy.binary(s.parts[0], s.parts[i], s.object));
    g.area.push_back(s.parts[i].area / s.object.area);
  }
  return g;
}

/// The ARG of `t` segmented by `labels` (one per face: 0 = core, 1..k = protrusions, every
/// label of 0..k used): node i is label i, `binary[i]` the edge core - i, `binary[0]`
/// value-initialised, `area[i]` the share of the object's surface area of part i's faces (the
/// segmentation's `segment_part::area_fraction`; node weights may follow it,
/// matching/weighted_arg_distance.hpp). Throws `invalid_argument` on bad labels.
/// (The return type is deduced, so that a policy that is not an `attribute_policy` is rejected
/// by that concept rather than by `arg`'s.)
template <attribute_policy P>
auto build_arg(const topology& t, std::span<const int> labels, const P& policy) {
  return build_arg(t, labels, policy, object_signature(t, policy));
}

}  // namespace arges
