// arges/retrieval/fusion.hpp: the part distance of two objects fused with the distance of a
// global descriptor of each (not from the paper).
//
//   arges::database<arges::attributes::crsp_profile> db({}, {}, {.weight = 0.2});
//   db.add_meshes(items, arges::read_topology);   // each ARG with its `whole` attributes
//   auto best = db.query(db.describe(t), 10);     // ranked by the fused distance
//
//   const Eigen::MatrixXd d = arges::fuse_distances(parts, global, 0.2);   // two matrices
//
// d = p / mean(p) + w g / mean(g), each mean over the pairs of different objects: both in
// units of their own mean, so that w is the global distance's share whatever the scales of
// the attributes (the EMD of eqs. 3-5 lies in [0, 1] and crowds near its top; CRSP's L1
// distance of whole objects is in the tens). The parts tell articulated objects apart, where
// a global descriptor sees the pose; a global descriptor tells apart the rigid objects whose
// parts are not the ones a person sees (a cup's rim, a vase, a table). How the weight was
// chosen: docs/experiments/fusion.md.
//
// A database that fuses (`global_fusion`, its third policy) keeps the means it measured over
// its own objects (`database::calibrate_fusion`, with the default ground distance), so that the
// distance of two objects does not depend on the query or on a sub-collection being evaluated;
// another amplifier of eq. 4 keeps them (the weight's meaning then shifts with its scale).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <string_view>

#include "arges/error.hpp"
#include "arges/parameters.hpp"

namespace arges {

/// The fusion of a database's part distance p with the distance g of its objects' whole
/// attributes (`arg::whole`): p / part_scale + weight g / whole_scale (see the header
/// comment). Weight 0, the default, is the paper's distance, the parts alone.
struct global_fusion {
  double weight = 0;       // the global distance's share
  double part_scale = 1;   // the mean part distance between different objects
  double whole_scale = 1;  // the mean global distance between different objects

  template <class Self, class Visit>
  static void fields(Self& o, Visit&& visit) {
    const value_range positive{std::numeric_limits<double>::min()};
    visit("weight", o.weight,
          option_spec{
              .range = {0, 1e6},
              .help = "the global distance's weight against the part distance (0: no fusion)"});
    visit(
        "part_scale", o.part_scale,
        option_spec{.range = positive, .help = "the mean part distance between different objects"});
    visit("whole_scale", o.whole_scale,
          option_spec{.range = positive,
                      .help = "the mean global distance between different objects"});
  }

  bool fuses() const { return weight > 0; }
  double operator()(double parts, double whole) const {
    return parts / part_scale + weight * whole / whole_scale;
  }

  std::string parameters() const { return parameters_of(*this); }
  /// The fusion whose `parameters()` are `text`; throws `invalid_argument` for an unknown key,
  /// a negative weight or a scale that is not positive.
  static global_fusion from_parameters(std::string_view text) {
    return checked(options_from<global_fusion>(text, "global_fusion"));
  }
  /// `f`, or `invalid_argument` naming the value when the weight is out of its range or a
  /// scale is not positive (or any is not finite).
  static global_fusion checked(const global_fusion& f) {
    check_options(f, "global_fusion");
    return f;
  }
};

namespace detail {
// The mean of the off-diagonal entries of the square matrix m (at least 2 x 2).
inline double off_diagonal_mean(const Eigen::MatrixXd& m) {
  const double n = static_cast<double>(m.rows());
  return (m.sum() - m.diagonal().sum()) / (n * (n - 1));
}
}  // namespace detail

/// parts / mean(parts) + weight * global / mean(global), the means over the off-diagonal
/// entries (see the header comment): `global_fusion` with the matrices' own means. Throws
/// `invalid_argument` when the matrices are not square of one size (at least 2), the weight is
/// negative or a mean is not positive.
inline Eigen::MatrixXd fuse_distances(const Eigen::MatrixXd& parts, const Eigen::MatrixXd& global,
                                      double weight) {
  if (parts.rows() != parts.cols() || global.rows() != global.cols() ||
      parts.rows() != global.rows() || parts.rows() < 2)
    throw invalid_argument("fuse_distances: matrices of " + std::to_string(parts.rows()) + " x " +
                           std::to_string(parts.cols()) + " and " +
                           std::to_string(global.rows()) + " x " +
                           std::to_string(global.cols()) + ", not square of one size >= 2");
  if (!(weight >= 0))
    throw invalid_argument("fuse_distances: the weight must be >= 0; got " +
                           std::to_string(weight));
  const double mp = detail::off_diagonal_mean(parts), mg = detail::off_diagonal_mean(global);
  if (!(mp > 0) || !(mg > 0))
    throw invalid_argument("fuse_distances: a matrix whose mean distance is not positive");
  const global_fusion f{weight, mp, mg};
  return parts.binaryExpr(global, [&](double p, double g) { return f(p, g); });
}

}  // namespace arges
