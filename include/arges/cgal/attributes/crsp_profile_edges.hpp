// arges/cgal/attributes/crsp_profile_edges.hpp: crsp+profile (cgal/attributes/crsp_profile.hpp)
// with binary attributes on the edges from the core to each part: MPEG-7's
// (cgal/attributes/mpeg7.hpp), the distance of the two centroids over the object's diameter and the
// angles of their first two principal axes, times `edge_weight`. What the paper's eq. 5 compares
// beside the unary attributes (its EMD-MPEG7 has them; CRSP has none): where a part sits on the
// core, and how it is turned. Compared, as the unary values, with the L1 norm:
// D_normal = sqrt(|u - u'|^2 + |b - b'|^2). Not from the paper;
// measured in docs/experiments/attributes.md, "Binary attributes".
#pragma once

#include "arges/cgal/component.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "arges/cgal/attributes/crsp_profile.hpp"
#include "arges/cgal/attributes/mpeg7.hpp"
#include "arges/error.hpp"
#include "arges/graph/part_geometry.hpp"
#include "arges/math/norms.hpp"
#include "arges/parameters.hpp"

namespace arges::attributes {

/// crsp+profile's unary attributes and MPEG-7's binary ones times `edge_weight` (an
/// `attribute_policy`, L1).
struct crsp_profile_edges {
  using unary_type = std::vector<double>;
  using binary_type = std::array<double, 3>;
  using norm_type = norm::l1;
  static constexpr std::string_view name = "crsp+profile+edges";

  struct options {
    // The binary values' share: they lie in [0, 1], far below the L1 differences of two parts'
    // crsp+profile values (docs/performance.md, "Measured choices cited by the code").
    double edge_weight = 100;
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("edge_weight", o.edge_weight,
            option_spec{.range = {0, 1e6},
                        .help = "the binary attributes' weight against the unary ones"});
    }
  };
  crsp_profile parts{};
  options opt{};

  /// crsp+profile's parameters, then edge_weight.
  std::string parameters() const { return parts.parameters() + ' ' + parameters_of(opt); }
  /// The policy whose `parameters()` are `text` (keys absent keep their defaults). Throws
  /// `invalid_argument` naming a key that is not an option or a value that does not read.
  static crsp_profile_edges from_parameters(std::string_view text) {
    parameter_text p(text);
    crsp_profile_edges c;
    p.read(c.parts.shape.opt);
    p.read(c.parts.profile.opt);
    p.read(c.parts.intrinsic.opt);
    p.read(c.parts.opt);
    p.read(c.opt);
    p.expect_all_read("crsp+profile+edges");
    c.parts.shape.check();
    c.parts.intrinsic.check();
    return c;
  }

  unary_type delete_unary() const { return parts.delete_unary(); }
  std::vector<std::uint32_t> sketch_blocks() const { return parts.sketch_blocks(); }
  unary_type unary(const part_geometry& part, const object_geometry& object) const {
    return parts.unary(part, object);
  }
  Eigen::MatrixXd vertex_signature(const topology& t) const { return parts.vertex_signature(t); }
  unary_type whole_unary(const part_geometry& whole, const object_geometry& object) const {
    return parts.whole_unary(whole, object);
  }
  std::vector<std::uint32_t> whole_sketch_blocks() const { return parts.whole_sketch_blocks(); }
  binary_type binary(const part_geometry& core, const part_geometry& part,
                     const object_geometry& object) const {
    check_options(opt, "crsp+profile+edges");
    binary_type b = mpeg7{}.binary(core, part, object);
    for (double& x : b) x *= opt.edge_weight;
    return b;
  }
};

}  // namespace arges::attributes
