// arges/retrieval/object_arg.hpp: the ARG of one object as a database builds it: its
// segmentation's `arg_labels` described by an attribute policy, with the attributes of the
// whole mesh when the database fuses them (retrieval/fusion.hpp).
#pragma once

#include "arges/graph/build_arg.hpp"
#include "arges/mesh/topology.hpp"
#include "arges/segmentation/segment.hpp"
#include "arges/segmentation/segmenter.hpp"
#include "arges/segmentation/whole_object.hpp"

namespace arges {

/// The attributes of the whole mesh unsegmented, one part (`arg::whole`): the policy's
/// `whole_unary` when it has one (`whole_attribute_policy`), else its `unary`.
/// `signature`: the object's `object_signature(t, policy)`, computed already.
template <attribute_policy P>
typename P::unary_type whole_attributes(const topology& t, const P& policy,
                                        Eigen::MatrixXd signature) {
  const std::vector<int> labels = whole_object{}(t).labels;
  if constexpr (whole_attribute_policy<P>) {
    detail::check_signature(t, signature);
    segmented_geometry s = make_part_geometry(t, labels);
    s.object.vertex_signature = std::move(signature);
    return policy.whole_unary(s.parts[0], s.object);
  } else {
    return build_arg(t, labels, policy, std::move(signature)).unary[0];
  }
}
template <attribute_policy P>
typename P::unary_type whole_attributes(const topology& t, const P& policy) {
  return whole_attributes(t, policy, object_signature(t, policy));
}

/// The ARG of mesh `t` segmented as `s`, as the database builds it: `build_arg` on the
/// segmentation's `arg_labels` (a body cut at a neck is part of the core); with `whole`, also
/// its `whole_attributes`, which a database that fuses needs (retrieval/fusion.hpp).
template <attribute_policy P>
arg<typename P::unary_type, typename P::binary_type> object_arg(const topology& t,
                                                                const segmentation& s,
                                                                const P& policy,
                                                                bool whole = false) {
  // The signature once for the parts and the whole (an eigenproblem for crsp+profile's).
  Eigen::MatrixXd signature = object_signature(t, policy);
  auto g = build_arg(t, arg_labels(s), policy, signature);
  if (whole) g.whole.push_back(whole_attributes(t, policy, std::move(signature)));
  return g;
}

/// The ARG of a mesh as the database builds it: segmented by `segmenter`, then as above.
template <segmentation_policy S, attribute_policy P>
arg<typename P::unary_type, typename P::binary_type> object_arg(const topology& t,
                                                                const S& segmenter,
                                                                const P& policy,
                                                                bool whole = false) {
  return object_arg(t, segmenter(t), policy, whole);
}

/// The ARG of a mesh with the default segmentation (segmentation/segment.hpp).
template <attribute_policy P>
arg<typename P::unary_type, typename P::binary_type> object_arg(const topology& t,
                                                                const P& policy) {
  return object_arg(t, default_segmentation{}, policy);
}

}  // namespace arges
