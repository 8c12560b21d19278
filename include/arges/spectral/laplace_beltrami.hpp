// arges/spectral/laplace_beltrami.hpp: the Laplace-Beltrami operator of a closed triangle mesh
// and its first eigenpairs, the ground of the intrinsic (pose-invariant) descriptors.
//
// The operator is the cotangent stiffness matrix L (w_ij = (cot a_ij + cot b_ij) / 2 over the
// two angles facing edge ij, the diagonal their negated sum) with the lumped (barycentric) mass
// M, both from edge lengths only, so they depend on the intrinsic geometry alone. The
// generalized problem L phi = lambda M phi is solved for its smallest eigenvalues by Spectra's
// shift-invert Lanczos (SymGEigsShiftSolver, Debian's libspectra-dev): one sparse LDL^T
// factorisation of L - sigma M (Eigen's SimplicialLDLT), then a few solves per iteration. The start vector is
// Spectra's fixed one (SimpleRandom seeded 0): the same eigenpairs on every run.
// Eigenvalues are returned multiplied by the surface area, so that they do not depend on scale.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <span>
#include <string>
#include <vector>

#include "arges/error.hpp"
#include "arges/mesh/topology.hpp"

namespace arges {

/// The cotangent weights of a face's corners from its side lengths, each clamped to
/// [-max_cot, max_cot]: a sliver's near-zero angle would otherwise give a weight that swamps
/// its neighbours'.
inline std::array<double, 3> corner_cotangents(double a, double b, double c, double max_cot) {
  // Sides a, b, c opposite corners 0, 1, 2; cot of the corner opposite a is
  // (b^2 + c^2 - a^2) / (4 area).
  const double s = (a + b + c) / 2;
  const double area = std::sqrt(std::max(0.0, s * (s - a) * (s - b) * (s - c)));
  std::array<double, 3> cot{};
  const double sides[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    const double x = sides[k], y = sides[(k + 1) % 3], z = sides[(k + 2) % 3];
    const double num = y * y + z * z - x * x;
    cot[static_cast<std::size_t>(k)] =
        area > 0 ? std::clamp(num / (4 * area), -max_cot, max_cot) : (num >= 0 ? max_cot : -max_cot);
  }
  return cot;
}

/// The lumped mass of each of `n` vertices: a third of the area of each face of `triangles`
/// at each of its corners.
inline Eigen::VectorXd vertex_masses(std::span<const Eigen::Vector3d> positions,
                                     std::span<const std::array<index_t, 3>> triangles) {
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(positions.size()));
  for (const auto& f : triangles) {
    const Eigen::Vector3d& p0 = positions[static_cast<std::size_t>(f[0])];
    const double third = (positions[static_cast<std::size_t>(f[1])] - p0)
                             .cross(positions[static_cast<std::size_t>(f[2])] - p0)
                             .norm() /
                         6;
    for (const index_t v : f) mass[v] += third;
  }
  return mass;
}

struct laplace_beltrami {
  Eigen::SparseMatrix<double> stiffness;  // L, symmetric positive semi-definite
  Eigen::VectorXd mass;                   // the lumped mass, per vertex
};

/// L and M of the closed triangle surface with vertices `positions` and faces `triangles`
/// (see the header comment), the mass a third of each face's area at each of its corners;
/// `max_cot` bounds each corner's cotangent.
inline laplace_beltrami make_laplace_beltrami(std::span<const Eigen::Vector3d> positions,
                                              std::span<const std::array<index_t, 3>> triangles,
                                              double max_cot = 1e4) {
  const auto n = static_cast<Eigen::Index>(positions.size());
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(triangles.size() * 12);
  laplace_beltrami lb;
  lb.mass = vertex_masses(positions, triangles);
  for (const auto& f : triangles) {
    const Eigen::Vector3d& p0 = positions[static_cast<std::size_t>(f[0])];
    const Eigen::Vector3d& p1 = positions[static_cast<std::size_t>(f[1])];
    const Eigen::Vector3d& p2 = positions[static_cast<std::size_t>(f[2])];
    // Side k is opposite corner k.
    const auto cot = corner_cotangents((p1 - p2).norm(), (p2 - p0).norm(), (p0 - p1).norm(), max_cot);
    for (int k = 0; k < 3; ++k) {
      const index_t i = f[static_cast<std::size_t>((k + 1) % 3)], j = f[static_cast<std::size_t>((k + 2) % 3)];
      const double w = cot[static_cast<std::size_t>(k)] / 2;
      entries.emplace_back(i, j, -w);
      entries.emplace_back(j, i, -w);
      entries.emplace_back(i, i, w);
      entries.emplace_back(j, j, w);
    }
  }
  lb.stiffness.resize(n, n);
  lb.stiffness.setFromTriplets(entries.begin(), entries.end());
  return lb;
}

/// L and M of a mesh's `topology`.
inline laplace_beltrami make_laplace_beltrami(const topology& t, double max_cot = 1e4) {
  return make_laplace_beltrami(t.positions, t.faces, max_cot);
}

/// The first `count` eigenpairs of L phi = lambda M phi, lambda ascending and multiplied by the
/// surface area (scale-free); each phi M-orthonormal, its sign fixed so that its largest
/// entry in magnitude is positive. Throws `numerical_error` when the solver does not converge.
struct spectrum {
  Eigen::VectorXd values;   // count
  Eigen::MatrixXd vectors;  // vertices x count
};

namespace detail {
// (L - sigma M)^-1 x for Spectra's shift-invert mode, by a sparse LDL^T factorisation: L - sigma M
// is symmetric positive definite for sigma < 0, where Spectra's own operator factorises by LU
// (slower: docs/performance.md, "Measured choices cited by the code").
struct shift_invert_ldlt {
  using Scalar = double;
  const Eigen::SparseMatrix<double>& a;
  const Eigen::SparseMatrix<double>& b;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver{};

  Eigen::Index rows() const { return a.rows(); }
  Eigen::Index cols() const { return a.cols(); }
  void set_shift(double sigma) {
    solver.compute(a - sigma * b);
    if (solver.info() != Eigen::Success)
      throw numerical_error("laplace_beltrami_spectrum: L - sigma M did not factorise");
  }
  void perform_op(const double* x, double* y) const {
    Eigen::Map<Eigen::VectorXd>(y, a.rows()) = solver.solve(Eigen::Map<const Eigen::VectorXd>(x, a.rows()));
  }
};

// The generalized problem's eigenpairs, ascending, sign-fixed and M-orthonormal; values times
// `area`. Below `dense_below` vertices a dense solver (exact, and Spectra needs more Krylov
// vectors than a small mesh has vertices); above, Spectra's shift-invert Lanczos.
inline spectrum solve_spectrum(const laplace_beltrami& lb, int count, double area) {
  constexpr Eigen::Index dense_below = 400;
  const Eigen::Index n = lb.mass.size();
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  if (n < dense_below) {
    const Eigen::MatrixXd L(lb.stiffness);
    const Eigen::MatrixXd M = lb.mass.asDiagonal();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(L, M);
    if (dense.info() != Eigen::Success)
      throw numerical_error("laplace_beltrami_spectrum: the dense eigensolver failed");
    values = dense.eigenvalues().head(count);
    vectors = dense.eigenvectors().leftCols(count);
  } else {
    Eigen::SparseMatrix<double> M(n, n);
    std::vector<Eigen::Triplet<double>> d;
    for (Eigen::Index v = 0; v < n; ++v) d.emplace_back(v, v, lb.mass[v]);
    M.setFromTriplets(d.begin(), d.end());
    using op_type = shift_invert_ldlt;
    using b_op_type = Spectra::SparseSymMatProd<double>;
    op_type op{lb.stiffness, M};
    b_op_type b_op(M);
    // A shift below 0, the smallest eigenvalue, keeps L - sigma M positive definite.
    const double sigma = -1e-3 / area;
    const auto ncv = std::min<Eigen::Index>(n, std::max(4 * count, count + 40));
    Spectra::SymGEigsShiftSolver<op_type, b_op_type, Spectra::GEigsMode::ShiftInvert> eigs(
        op, b_op, count, ncv, sigma);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10);
    if (eigs.info() != Spectra::CompInfo::Successful)
      throw numerical_error("laplace_beltrami_spectrum: the eigensolver did not converge");
    values = eigs.eigenvalues();
    vectors = eigs.eigenvectors();
  }
  std::vector<Eigen::Index> order(static_cast<std::size_t>(values.size()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return values[a] < values[b]; });
  spectrum s;
  s.values.resize(count);
  s.vectors.resize(n, count);
  for (int k = 0; k < count; ++k) {
    const Eigen::Index from = order[static_cast<std::size_t>(k)];
    s.values[k] = values[from] * area;
    Eigen::VectorXd phi = vectors.col(from);
    Eigen::Index at = 0;
    phi.cwiseAbs().maxCoeff(&at);
    if (phi[at] < 0) phi = -phi;
    s.vectors.col(k) = phi;
  }
  return s;
}
}  // namespace detail

/// The first `count` eigenpairs of the closed surface `positions`, `triangles` (as above).
/// Throws `invalid_argument` when `count` is not in [1, vertices - 2] or the surface has no
/// area, `numerical_error` when the solver does not converge.
inline spectrum laplace_beltrami_spectrum(std::span<const Eigen::Vector3d> positions,
                                          std::span<const std::array<index_t, 3>> triangles,
                                          int count, double max_cot = 1e4) {
  const auto n = static_cast<Eigen::Index>(positions.size());
  if (count < 1 || count >= n - 1)
    throw invalid_argument("laplace_beltrami_spectrum: " + std::to_string(count) +
                           " eigenpairs of a mesh of " + std::to_string(n) + " vertices");
  const laplace_beltrami lb = make_laplace_beltrami(positions, triangles, max_cot);
  const double area = lb.mass.sum();
  if (!(area > 0) || !std::isfinite(area) || !(lb.mass.minCoeff() > 0))
    throw invalid_argument("laplace_beltrami_spectrum: a surface with a vertex of no area");
  return detail::solve_spectrum(lb, count, area);
}

/// The same of a mesh's `topology`.
inline spectrum laplace_beltrami_spectrum(const topology& t, int count, double max_cot = 1e4) {
  return laplace_beltrami_spectrum(t.positions, t.faces, count, max_cot);
}

}  // namespace arges
