// arges/retrieval/fusion.hpp: the part distance of two objects fused with the distance of a
// global descriptor of each (not from the paper).
//
//   const Eigen::MatrixXd p = parts.distance_matrix();     // database<crsp_profile>
//   const Eigen::MatrixXd g = global.distance_matrix();    // database<crsp, whole_object>
//   const Eigen::MatrixXd d = arges::fuse_distances(p, g, 0.3);
//
// d = p / mean(p) + w g / mean(g), each mean over the pairs of different objects: both in
// units of their own mean, so that w is the global distance's share whatever the scales of
// the attributes (the EMD of eqs. 3-5 lies in [0, 1] and crowds near its top; CRSP's L1
// distance of whole objects is in the tens). The parts tell articulated objects apart, where
// a global descriptor sees the pose; a global descriptor tells apart the rigid objects whose
// parts are not the ones a person sees (a cup's rim, a vase, a table). README, "Fusion with a
// global descriptor": the weight chosen by two-fold cross-validation on the PSB.
#pragma once

#include <Eigen/Core>
#include <string>

#include "arges/error.hpp"

namespace arges {

namespace detail {
// The mean of the off-diagonal entries of the square matrix m (at least 2 x 2).
inline double off_diagonal_mean(const Eigen::MatrixXd& m) {
  const double n = static_cast<double>(m.rows());
  return (m.sum() - m.diagonal().sum()) / (n * (n - 1));
}
}  // namespace detail

/// parts / mean(parts) + weight * global / mean(global), the means over the off-diagonal
/// entries (see the header comment). Throws `invalid_argument` when the matrices are not square
/// of one size (at least 2), the weight is negative or a mean is not positive.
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
  return parts / mp + (weight / mg) * global;
}

}  // namespace arges
