// arges/segmentation/whole_object.hpp: the segmentation that makes no parts, so that a
// retrieval database compares whole objects by one global descriptor.
//
//   arges::database<arges::attributes::crsp, arges::whole_object> global;   // global CRSP
//
// Every face gets label 0: the ARG has one node, the core (fixed), holding the attributes of
// the whole closed surface. The EMD of two such ARGs is the amplified distance of their two
// descriptors (eqs. 3-5 with one fixed node each, weight 1), a monotone function of
// |u - u'|, so the ranking is exactly that of the descriptor under its norm (L1 for CRSP): the
// global half of the paper's "Hybrid" row (section 4), run through the same database, file
// and evaluation as the part-based methods.
#pragma once

#include <string>
#include <string_view>

#include "arges/mesh/topology.hpp"
#include "arges/segmentation/segmenter.hpp"

namespace arges {

/// One part, the whole object (see the header comment).
struct whole_object {
  static constexpr std::string_view name = "whole";
  std::string parameters() const { return {}; }
  /// It has no options: throws `invalid_argument` unless `text` is empty.
  static whole_object from_parameters(std::string_view text) {
    parameter_text(text).expect_all_read("whole_object");
    return {};
  }

  segmentation operator()(const topology& t) const {
    segmentation s;
    s.labels.assign(t.face_count(), 0);
    s.parts.push_back({.label = 0, .faces = t.face_count(), .area_fraction = 1.0});
    return s;
  }
};

static_assert(segmentation_policy<whole_object>);

}  // namespace arges
