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
// A part's attributes end with `part_hks_weight` times its area-weighted mean log HKS at each
// time, less the whole surface's: how much longer than the object's average its surface keeps
// its heat (a thin limb's tip more, a thick body less). Both read the heat-kernel signature
// of the whole mesh, computed once per object (`vertex_signature`): the parts' boundaries do
// not change it.
#pragma once

#include "arges/cgal/component.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "arges/cgal/attributes/crsp.hpp"
#include "arges/error.hpp"
#include "arges/graph/arg.hpp"
#include "arges/graph/geodesic_profile.hpp"
#include "arges/graph/part_geometry.hpp"
#include "arges/math/norms.hpp"
#include "arges/mesh/topology.hpp"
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
    double part_hks_weight = 0;   // the parts' mean heat-kernel signatures' share
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("profile_weight", o.profile_weight,
            option_spec{.range = {0, 1e6}, .help = "the profile's weight against CRSP's"});
      visit("hks_weight", o.hks_weight,
            option_spec{.range = {0, 1e6},
                        .help = "the whole object's heat-kernel histogram's weight in its "
                                "global descriptor (0: none)"});
      visit("part_hks_weight", o.part_hks_weight,
            option_spec{.range = {0, 1e6},
                        .help = "the weight of a part's mean heat-kernel signature against its "
                                "CRSP (0: none)"});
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
    return unary_type(shape.descriptor_size() + profile.descriptor_size() + part_hks_size(), 0.0);
  }

  /// crsp's blocks of a query's lower bound (retrieval/block_sketch.hpp), then one block per value
  /// of the profile: there are few of them, and weighted they count as much as CRSP's.
  std::vector<std::uint32_t> sketch_blocks() const {
    std::vector<std::uint32_t> out = shape.sketch_blocks();
    std::uint32_t next = 0;
    for (auto b : out) next = std::max(next, b + 1);
    for (std::size_t i = 0; i < profile.descriptor_size() + part_hks_size(); ++i)
      out.push_back(next++);
    return out;
  }

  /// The centred log heat-kernel signature of every vertex of `t` at the histogram's times
  /// (`heat_kernel_histogram::centred_log_signature`), when a weight asks for it; else none.
  Eigen::MatrixXd vertex_signature(const topology& t) const {
    if (!(opt.hks_weight > 0) && !(opt.part_hks_weight > 0)) return {};
    return intrinsic.centred_log_signature(t.positions, t.faces);
  }

  unary_type unary(const part_geometry& part, const object_geometry& object) const {
    check_options(opt, "crsp+profile");
    unary_type u = shape.unary(part, object);
    for (const double x : profile.unary(part, object)) u.push_back(opt.profile_weight * x);
    if (opt.part_hks_weight > 0) {
      // The mean over the part's own faces (caps left out) of the object's centred log HKS.
      const Eigen::MatrixXd& hks = signature_of(object);
      const Eigen::VectorXd mass = vertex_masses(
          part.positions, std::span(part.triangles).first(part.surface_triangles));
      Eigen::RowVectorXd mean = Eigen::RowVectorXd::Zero(hks.cols());
      for (std::size_t i = 0; i < part.mesh_vertices.size(); ++i)
        mean += mass[static_cast<Eigen::Index>(i)] * hks.row(part.mesh_vertices[i]);
      mean /= mass.head(static_cast<Eigen::Index>(part.mesh_vertices.size())).sum();
      for (const double x : mean) u.push_back(opt.part_hks_weight * x);
    }
    return u;
  }

  binary_type binary(const part_geometry&, const part_geometry&, const object_geometry&) const {
    return {};
  }

  /// The whole object's attributes (`whole`, the surface of one part without caps): its
  /// `unary`, then hks_weight times its heat-kernel histogram when hks_weight > 0.
  unary_type whole_unary(const part_geometry& whole, const object_geometry& object) const {
    unary_type u = unary(whole, object);
    if (opt.hks_weight > 0) {
      const Eigen::MatrixXd& hks = signature_of(object);
      Eigen::MatrixXd rows(static_cast<Eigen::Index>(whole.mesh_vertices.size()), hks.cols());
      for (std::size_t i = 0; i < whole.mesh_vertices.size(); ++i)
        rows.row(static_cast<Eigen::Index>(i)) = hks.row(whole.mesh_vertices[i]);
      const Eigen::VectorXd mass = vertex_masses(whole.positions, whole.triangles)
                                       .head(static_cast<Eigen::Index>(whole.mesh_vertices.size()));
      for (const double x : intrinsic.histogram(rows, mass)) u.push_back(opt.hks_weight * x);
    }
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

 private:
  std::size_t part_hks_size() const {
    return opt.part_hks_weight > 0 ? static_cast<std::size_t>(intrinsic.opt.times) : 0;
  }
  // The object's `vertex_signature`, or `invalid_argument` when it was not computed (a part
  // geometry built without `object_signature`, graph/build_arg.hpp).
  const Eigen::MatrixXd& signature_of(const object_geometry& object) const {
    if (object.vertex_signature.cols() != intrinsic.opt.times)
      throw invalid_argument("crsp+profile: the object's heat-kernel signature is missing "
                             "(build_arg computes it: object_signature)");
    return object.vertex_signature;
  }
};

}  // namespace arges::attributes
