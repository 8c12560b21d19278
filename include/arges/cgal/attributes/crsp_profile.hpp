// arges/cgal/attributes/crsp_profile.hpp: a part described by its shape and by its intrinsic
// profile at once: the CRSP descriptor (cgal/attributes/crsp.hpp, extrinsic, the paper's EMD-PPPT
// attributes) followed by `profile_weight` times the geodesic profile (graph/geodesic_profile.hpp,
// which does not change with pose).
//
// Both are compared with the L1 norm, so the L1 norm of the concatenation is the CRSP
// distance plus profile_weight times the profile distance: the ground distance of eq. 4 sees
// one distance that grows with either difference. Delete nodes are the zero vector of both, no
// binary attributes. Needs CGAL (CRSP's ray casting). Not from the paper.
//
// profile_weight scales the profile so that both distances have the same say in the sum
// (its choice: docs/experiments/attributes.md, "Part attributes that do not change with pose").
//
// The whole object (`whole_unary`, the global descriptor a fused database compares,
// retrieval/fusion.hpp) is described as a part is, followed by `hks_weight` times its
// heat-kernel histogram (spectral/heat_kernel_signature.hpp), which sees the shape and not the
// pose (its choice: docs/experiments/intrinsic.md). hks_weight 0 leaves the whole as a part.
#pragma once

#include "arges/cgal/component.hpp"

#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "arges/cgal/attributes/crsp.hpp"
#include "arges/error.hpp"
#include "arges/graph/arg.hpp"
#include "arges/graph/geodesic_profile.hpp"
#include "arges/graph/part_geometry.hpp"
#include "arges/math/norms.hpp"
#include "arges/parameters.hpp"
#include "arges/spectral/heat_kernel_signature.hpp"

namespace arges::attributes {

/// CRSP and the geodesic profile side by side (an `attribute_policy`): unary a
/// `std::vector<double>` of crsp's values then the profile's, no binary attributes, L1.
struct crsp_profile {
  using unary_type = std::vector<double>;
  using binary_type = no_binary;
  using norm_type = norm::l1;
  static constexpr std::string_view name = "crsp+profile";

  struct options {
    double profile_weight = 120;  // the profile's share against CRSP's
    double hks_weight = 8;        // the whole object's heat-kernel histogram's share
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("profile_weight", o.profile_weight,
            option_spec{.range = {0, 1e6}, .help = "the profile's weight against CRSP's"});
      visit("hks_weight", o.hks_weight,
            option_spec{.range = {0, 1e6},
                        .help = "the whole object's heat-kernel histogram's weight in its "
                                "global descriptor (0: none)"});
    }
  };
  crsp shape{};
  geodesic_profile profile{};
  heat_kernel_histogram intrinsic{};
  options opt{};

  /// crsp's parameters, the profile's, the heat-kernel histogram's, then profile_weight and
  /// hks_weight (their keys differ).
  std::string parameters() const {
    return shape.parameters() + ' ' + profile.parameters() + ' ' + parameters_of(intrinsic.opt) +
           ' ' + parameters_of(opt);
  }
  /// The policy whose `parameters()` are `text` (keys absent keep their defaults). Throws
  /// `invalid_argument` naming a key that is not an option or a value that does not read.
  static crsp_profile from_parameters(std::string_view text) {
    parameter_text p(text);
    crsp_profile c;
    p.read(c.shape.opt);
    p.read(c.profile.opt);
    p.read(c.intrinsic.opt);
    p.read(c.opt);
    p.expect_all_read("crsp+profile");
    c.shape.check();
    c.intrinsic.check();
    return c;
  }

  unary_type delete_unary() const {
    return unary_type(shape.descriptor_size() + profile.descriptor_size(), 0.0);
  }

  /// crsp's blocks of a query's lower bound (retrieval/block_sketch.hpp), then one block per value
  /// of the profile: there are few of them, and weighted they count as much as CRSP's.
  std::vector<std::uint32_t> sketch_blocks() const {
    std::vector<std::uint32_t> out = shape.sketch_blocks();
    std::uint32_t next = 0;
    for (auto b : out) next = std::max(next, b + 1);
    for (std::size_t i = 0; i < profile.descriptor_size(); ++i) out.push_back(next++);
    return out;
  }

  unary_type unary(const part_geometry& part, const object_geometry& object) const {
    check_options(opt, "crsp+profile");
    unary_type u = shape.unary(part, object);
    for (const double x : profile.unary(part, object)) u.push_back(opt.profile_weight * x);
    return u;
  }

  binary_type binary(const part_geometry&, const part_geometry&, const object_geometry&) const {
    return {};
  }

  /// The whole object's attributes (`whole`, the surface of one part without caps): its
  /// `unary`, then hks_weight times its heat-kernel histogram when hks_weight > 0.
  unary_type whole_unary(const part_geometry& whole, const object_geometry& object) const {
    unary_type u = unary(whole, object);
    if (opt.hks_weight > 0)
      for (const double x : intrinsic(whole.positions, whole.triangles)) u.push_back(opt.hks_weight * x);
    return u;
  }
  /// The blocks of `whole_unary`'s values: `sketch_blocks`, then the histogram's.
  std::vector<std::uint32_t> whole_sketch_blocks() const {
    std::vector<std::uint32_t> out = sketch_blocks();
    if (opt.hks_weight > 0) {
      const std::uint32_t next = *std::max_element(out.begin(), out.end()) + 1;
      for (const auto b : intrinsic.sketch_blocks(next)) out.push_back(b);
    }
    return out;
  }
};

}  // namespace arges::attributes
