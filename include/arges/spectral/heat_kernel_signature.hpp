// arges/spectral/heat_kernel_signature.hpp: the heat-kernel signature (HKS) of a surface's
// points and its histogram over the surface, a descriptor of a whole shape that neither pose
// nor scale changes.
//
// HKS(x, t) = sum_k exp(-lambda_k t) phi_k(x)^2 (Sun, Ovsjanikov and Guibas 2009,
// https://doi.org/10.1111/j.1467-8659.2009.01515.x): the heat left at x after time t by a
// unit of heat put there. It is a function of the Laplace-Beltrami eigenpairs
// (spectral/laplace_beltrami.hpp), so bending the surface without stretching it leaves it
// alone. Scaled by the area A (lambda_k A, phi_k^2 A, t in units of A), it does not change
// with scale either. Small t sees the curvature about x, large t the shape about it (the
// tip of a limb keeps its heat longer than its base).
//
// The histogram: for each of `times` log-spaced times in [t_min, t_max], the distribution over
// the surface (by area) of log HKS less its area-weighted mean, in `bins` bins over
// [-log_range, log_range] (values outside fall into the end bins), each value shared linearly
// between the two bins nearest it. Each time's histogram sums
// to 1; the L1 distance of two histograms compares two shapes. The first eigenpairs suffice:
// exp(-lambda_k t_min) is below 2 % from k = 20 on a shape's surface (Weyl: lambda_k A ~ 4 pi k).
// Why these values: docs/experiments/intrinsic.md.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "arges/error.hpp"
#include "arges/parameters.hpp"
#include "arges/spectral/laplace_beltrami.hpp"

namespace arges {

/// The HKS of every vertex at each time of `times` (units of the area), scale-free as in the
/// header comment: vertices x times. `s` from `laplace_beltrami_spectrum` (values already
/// times the area); `area` the surface's.
inline Eigen::MatrixXd heat_kernel_signature(const spectrum& s, double area,
                                             std::span<const double> times) {
  Eigen::MatrixXd decay(s.values.size(), static_cast<Eigen::Index>(times.size()));
  for (Eigen::Index k = 0; k < s.values.size(); ++k)
    for (std::size_t j = 0; j < times.size(); ++j)
      decay(k, static_cast<Eigen::Index>(j)) = std::exp(-s.values[k] * times[j]);
  return (s.vectors.array().square() * area).matrix() * decay;
}

/// The histogram of a surface's HKS (see the header comment), with its options.
struct heat_kernel_histogram {
  struct options {
    int eigenpairs = 20;  // the eigenpairs the HKS sums
    double t_min = 0.02;  // the first time, in units of the area
    double t_max = 2;     // the last
    int times = 12;       // log-spaced in [t_min, t_max]
    int bins = 24;        // per time
    double log_range = 3;  // the bins span [-log_range, log_range] about the mean log HKS

    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("eigenpairs", o.eigenpairs,
            option_spec{.range = {2, 200}, .help = "the Laplace-Beltrami eigenpairs the HKS sums"});
      visit("t_min", o.t_min,
            option_spec{.range = {1e-4, 100},
                        .unit = "surface area",
                        .help = "the first time of the HKS (below t_max)"});
      visit("t_max", o.t_max,
            option_spec{.range = {1e-4, 100},
                        .unit = "surface area",
                        .help = "the last time of the HKS"});
      visit("times", o.times,
            option_spec{.range = {1, 64}, .help = "the HKS times, log-spaced in [t_min, t_max]"});
      visit("bins", o.bins, option_spec{.range = {2, 256}, .help = "histogram bins per time"});
      visit("log_range", o.log_range,
            option_spec{.range = {0.1, 100},
                        .help = "the bins span this either side of the mean log HKS"});
    }
  };
  options opt{};

  /// `invalid_argument` naming the option out of its range, or t_min not below t_max.
  void check() const {
    check_options(opt, "heat_kernel_histogram");
    if (!(opt.t_min < opt.t_max) && opt.times > 1)
      throw invalid_argument("heat_kernel_histogram: t_min (" + std::to_string(opt.t_min) +
                             ") must be below t_max (" + std::to_string(opt.t_max) + ")");
  }

  std::size_t descriptor_size() const {
    return static_cast<std::size_t>(opt.times) * static_cast<std::size_t>(opt.bins);
  }

  /// The `times` times, log-spaced from t_min to t_max.
  std::vector<double> time_samples() const {
    std::vector<double> t(static_cast<std::size_t>(opt.times));
    for (std::size_t j = 0; j < t.size(); ++j) {
      const double f = t.size() == 1 ? 0 : static_cast<double>(j) / static_cast<double>(t.size() - 1);
      t[j] = opt.t_min * std::pow(opt.t_max / opt.t_min, f);
    }
    return t;
  }

  /// log HKS less its area-weighted mean over the closed surface `positions`, `triangles`, per
  /// vertex (rows) and time (columns). A surface of fewer vertices than eigenpairs + 2 uses
  /// the eigenpairs it has (the heat of the others, which decays fastest, is left out). Throws
  /// as `laplace_beltrami_spectrum` does, `invalid_argument` for a surface of under 4 vertices
  /// and `numerical_error` for a signature that is not finite.
  Eigen::MatrixXd centred_log_signature(std::span<const Eigen::Vector3d> positions,
                                        std::span<const std::array<index_t, 3>> triangles) const {
    check();
    const auto n = static_cast<int>(std::min<std::size_t>(positions.size(), 1u << 30));
    if (n < 4)
      throw invalid_argument("heat_kernel_histogram: a surface of " + std::to_string(n) +
                             " vertices");
    const spectrum s = laplace_beltrami_spectrum(positions, triangles, std::min(opt.eigenpairs, n - 2));
    const Eigen::VectorXd mass = vertex_masses(positions, triangles);
    const double area = mass.sum();
    Eigen::MatrixXd out = heat_kernel_signature(s, area, time_samples()).array().max(1e-300).log().matrix();
    const Eigen::RowVectorXd mean = (mass.transpose() * out) / area;
    out.rowwise() -= mean;
    if (!out.allFinite())
      throw numerical_error("heat_kernel_histogram: a heat-kernel signature that is not finite");
    return out;
  }

  /// The histogram (times x bins values, time by time) of the values `centred` (one row per
  /// vertex, one column per time, as `centred_log_signature`), vertex v weighing `mass[v]`.
  std::vector<double> histogram(const Eigen::MatrixXd& centred, const Eigen::VectorXd& mass) const {
    check();
    const double total = mass.sum();
    const auto bins = static_cast<std::size_t>(opt.bins);
    std::vector<double> out(descriptor_size(), 0.0);
    if (!centred.allFinite())
      throw invalid_argument("heat_kernel_histogram: values that are not finite");
    if (centred.cols() != opt.times || centred.rows() != mass.size() || !(total > 0))
      throw invalid_argument("heat_kernel_histogram: " + std::to_string(centred.rows()) + " x " +
                             std::to_string(centred.cols()) + " values for " +
                             std::to_string(mass.size()) + " vertices of mass " +
                             std::to_string(total) + " and " + std::to_string(opt.times) + " times");
    for (std::size_t j = 0; j < static_cast<std::size_t>(opt.times); ++j) {
      const auto column = centred.col(static_cast<Eigen::Index>(j));
      for (Eigen::Index v = 0; v < column.size(); ++v) {
        // Linear binning: the value's mass shared between the two bins whose centres enclose
        // it, so that the histogram moves continuously with the values (no jump where a value
        // crosses a bin's edge). Bin b's centre is at b + 0.5 in units of bins.
        const double x = std::clamp((column[v] + opt.log_range) / (2 * opt.log_range) *
                                            static_cast<double>(bins) - 0.5,
                                        0.0, static_cast<double>(bins - 1));
        const auto b = std::min(static_cast<std::size_t>(x), bins - 2);
        const double upper = x - static_cast<double>(b), share = mass[v] / total;
        out[j * bins + b] += (1 - upper) * share;
        out[j * bins + b + 1] += upper * share;
      }
    }
    return out;
  }

  /// The histogram of the closed surface `positions`, `triangles` (see the header comment);
  /// throws as `centred_log_signature` does.
  std::vector<double> operator()(std::span<const Eigen::Vector3d> positions,
                                 std::span<const std::array<index_t, 3>> triangles) const {
    return histogram(centred_log_signature(positions, triangles), vertex_masses(positions, triangles));
  }

  /// The block of each value for a lower bound that sums blocks (retrieval/block_sketch.hpp):
  /// four neighbouring bins of one time, whose shares move together as a shape changes.
  std::vector<std::uint32_t> sketch_blocks(std::uint32_t first = 0) const {
    std::vector<std::uint32_t> out(descriptor_size());
    const auto bins = static_cast<std::size_t>(opt.bins), per_time = (bins + 3) / 4;
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] = first + static_cast<std::uint32_t>((i / bins) * per_time + (i % bins) / 4);
    return out;
  }
};

}  // namespace arges
