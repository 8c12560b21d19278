// arges/cgal/attributes/crsp.hpp: the spherical-harmonic part descriptor of the paper's best method
// (EMD-PPPT, section 3.2): the concrete radialized spherical projection (CRSP) of Papadakis,
// Pratikakis, Perantonis and Theoharis (Pattern Recognition 40(9), 2007), one vector per part,
// compared with the L1 norm; delete nodes are the zero vector; no binary attributes. Needs CGAL
// (arges::cgal) for the AABB tree.
//
// Per part, closed by its caps (graph/part_geometry.hpp):
//  1. Translation: the area centroid c of the closed surface.
//  2. Rotation: two frames, the continuous PCA (CPCA, Vranic 2004: the covariance of the surface
//     as a continuum, sum over triangles of A/12 (9 g g^T + sum of v v^T), g the triangle's
//     centroid, v its vertices, relative to c) and the normals PCA (NPCA: sum of A n n^T).
//     The descriptor is computed in both frames and the two are concatenated, CPCA first, as the
//     CRSP paper pairs them; the L1 norm of the concatenation sums the two distances.
//  3. Scale: lengths in units of the mean distance d of the surface from c (area-weighted over
//     triangle centroids), which a few outlying vertices cannot dominate, unlike the maximum.
//  4. Rays from c along a Gauss-Legendre grid: `grid` rings in cos(theta) by 2 `grid` meridians,
//     cast against the closed part (CGAL AABB tree); along each ray the parity of the sorted
//     hits gives the intervals inside the solid ("concrete": the model as a solid, not its
//     surface). Sphere k of `spheres` is the shell [k, k + 1) r / spheres, r = `outer_radius` d;
//     its spherical function is the fraction of the ray's stretch in the shell that lies inside.
//  5. Each function is expanded in real orthonormal spherical harmonics of degree < `bandwidth`
//     by quadrature on the grid (exact for band-limited functions when grid >= bandwidth).
//  6. Kept per sphere: `per_degree` (default) the energy of each degree l, sqrt(sum_m a_lm^2),
//     invariant under every rotation (Kazhdan, Funkhouser, Rusinkiewicz 2003); or `per_order`
//     the magnitudes |a_lm| of the complex coefficients for 0 <= m <= l, invariant only under
//     rotations about the frame's z axis and reflections of its axes, which is what the CRSP
//     paper keeps after PCA alignment.
//
// Choices (all options). Why `per_degree` by default: PCA frames are unstable where principal
// values coincide (a cube, a ball, a limb's round cross-section), and per-order magnitudes then
// change with the object's rotation; per-degree energies do not. The frames still matter: the
// ray grid is fixed in the part's frame, so a rotated copy is sampled by the same rays and its
// descriptor equals the original's to rounding wherever the frame is well defined; both grid
// axes' reflections map the grid onto itself, so the sign ambiguity of PCA axes costs nothing.
// 24 spheres: a shell is a tenth of the mean distance (2.5 / 24), finer than a limb's
// thickness; 16 degrees: the low-order harmonics carry the shape of a part (a limb, a head) and
// the rest is mostly the aliasing of the inside/outside steps; grid 24 (1152 rays per frame)
// samples 1.5 times the bandwidth, which keeps the aliasing of those steps into the kept
// degrees small while the ARG of an object stays fast (docs/performance.md, "Measured choices
// cited by the code"; benchmarks/bench_cgal_arg.cpp). outer_radius 2.5: a limb of aspect ratio up to about 8 fits
// inside the outermost sphere; beyond it is clipped. (The CRSP paper itself was not at hand:
// these are choices made here, not its values.)
// Size: 2 frames x spheres x bandwidth values (per_degree), or x bandwidth (bandwidth + 1) / 2.
#pragma once

#include "arges/cgal/component.hpp"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "arges/cgal/compiled.hpp"
#include "arges/error.hpp"
#include "arges/graph/arg.hpp"
#include "arges/graph/part_geometry.hpp"
#include "arges/parameters.hpp"

namespace arges::attributes {

namespace detail {

// Gauss-Legendre nodes and weights on [-1, 1], by Newton's iteration from Tricomi's estimate.
inline void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(static_cast<std::size_t>(n), 0);
  w.assign(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 1;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1);
      const double step = p1 / dp;
      z -= step;
      if (std::abs(step) < 1e-15) break;
    }
    x[static_cast<std::size_t>(i)] = z;
    w[static_cast<std::size_t>(i)] = 2 / ((1 - z * z) * dp * dp);
  }
}

// Real orthonormal spherical harmonics of degree < L at (cos theta = x, phi), written to
// y[l * l + l + m] for -l <= m <= l: Y_l0 = P_l0, Y_lm = sqrt2 P_lm cos(m phi),
// Y_l(-m) = sqrt2 P_lm sin(m phi), P_lm the normalised associated Legendre functions
// (sqrt((2l+1)/(4 pi) (l-m)!/(l+m)!) P_l^m) by the stable three-term recurrence in l.
inline void real_spherical_harmonics(int L, double x, double phi, double* y) {
  const double s = std::sqrt(std::max(0.0, 1 - x * x));
  double pmm = std::sqrt(1 / (4 * std::numbers::pi));
  for (int m = 0; m < L; ++m) {
    if (m > 0) pmm *= std::sqrt((2.0 * m + 1) / (2.0 * m)) * s;
    const double c = m == 0 ? 1.0 : std::numbers::sqrt2 * std::cos(m * phi);
    const double sn = m == 0 ? 0.0 : std::numbers::sqrt2 * std::sin(m * phi);
    double p2 = 0, p1 = pmm;  // P_(l-2)m, P_(l-1)m
    for (int l = m; l < L; ++l) {
      double p = pmm;
      if (l == m + 1) p = std::sqrt(2.0 * m + 3) * x * pmm;
      if (l > m + 1) {
        const double a = std::sqrt((4.0 * l * l - 1) / (double(l) * l - double(m) * m));
        const double b =
            std::sqrt(((l - 1.0) * (l - 1.0) - double(m) * m) / (4.0 * (l - 1.0) * (l - 1.0) - 1));
        p = a * (x * p1 - b * p2);
      }
      if (l > m) p2 = p1, p1 = p;
      y[l * l + l + m] = p * c;
      if (m > 0) y[l * l + l - m] = p * sn;
    }
  }
}

// The ray grid and its quadrature-weighted harmonics: weighted(r, j) = w_r Y_j(u_r).
struct sh_grid {
  int bandwidth = 0, rings = 0;
  std::vector<Eigen::Vector3d> directions;
  Eigen::MatrixXd weighted;  // rays x bandwidth^2

  sh_grid(int bandwidth_, int grid) : bandwidth(bandwidth_), rings(grid) {
    std::vector<double> x, w;
    gauss_legendre(grid, x, w);
    const int meridians = 2 * grid;
    const auto rays = static_cast<Eigen::Index>(grid) * meridians;
    weighted.resize(rays, bandwidth * bandwidth);
    std::vector<double> y(static_cast<std::size_t>(bandwidth * bandwidth));
    Eigen::Index r = 0;
    for (int i = 0; i < grid; ++i)
      for (int j = 0; j < meridians; ++j, ++r) {
        // Half a step off the meridian phi = 0: no ray lies in a plane of the frame, where
        // symmetric meshes have edges; both reflections of the axes still map the grid onto
        // itself (the number of meridians is even).
        const double phi = 2 * std::numbers::pi * (j + 0.5) / meridians;
        const double z = x[static_cast<std::size_t>(i)], s = std::sqrt(1 - z * z);
        directions.emplace_back(s * std::cos(phi), s * std::sin(phi), z);
        real_spherical_harmonics(bandwidth, z, phi, y.data());
        const double weight = w[static_cast<std::size_t>(i)] * 2 * std::numbers::pi / meridians;
        for (int k = 0; k < bandwidth * bandwidth; ++k)
          weighted(r, k) = weight * y[static_cast<std::size_t>(k)];
      }
  }
};

// The eigenvectors of a symmetric 3 x 3 matrix, largest eigenvalue first, right-handed.
inline Eigen::Matrix3d principal_frame(const Eigen::Matrix3d& c) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c);
  Eigen::Matrix3d r;
  for (int k = 0; k < 3; ++k) r.col(k) = eig.eigenvectors().col(2 - k);
  if (r.determinant() < 0) r.col(2) = -r.col(2);
  return r;
}

}  // namespace detail

/// The CRSP attribute policy (an `attribute_policy`, graph/build_arg.hpp): unary a
/// `std::vector<double>` of `descriptor_size()` values, no binary attributes.
struct crsp {
  using unary_type = std::vector<double>;
  using binary_type = no_binary;
  static constexpr std::string_view name = "crsp";

  enum class coefficients { per_degree, per_order };
  friend const char* to_string(coefficients c) {
    return c == coefficients::per_degree ? "per_degree" : "per_order";
  }
  /// Sets `c` from its name; false when `text` names none.
  friend bool from_string(std::string_view text, coefficients& c) {
    return enum_from_string(text, c, {coefficients::per_degree, coefficients::per_order});
  }
  /// The header comment says why each default was chosen.
  struct options {
    int spheres = 24;           // concentric shells; see the header for each choice
    int bandwidth = 16;         // degrees 0 .. bandwidth - 1 kept
    int grid = 24;              // Gauss-Legendre rings; 2 grid meridians; grid >= bandwidth
    double outer_radius = 2.5;  // outermost sphere, in mean distances of the surface
    coefficients kept = coefficients::per_degree;
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("spheres", o.spheres, option_spec{.range = {1, 64}, .help = "concentric spheres"});
      visit("bandwidth", o.bandwidth,
            option_spec{.range = {1, 32},
                        .help = "spherical harmonic degrees kept, 0 .. bandwidth - 1"});
      visit("grid", o.grid,
            option_spec{.range = {1, 64},
                        .help = "Gauss-Legendre rings (2 grid meridians; at least bandwidth)"});
      visit("outer_radius", o.outer_radius,
            option_spec{.range = {0.01, 100},
                        .unit = "mean distances of the surface",
                        .help = "the outermost sphere"});
      visit("kept", o.kept,
            option_spec{.help =
                            "per_degree: the energy of each degree; per_order: of each order too"});
    }
  };
  options opt{};

  std::string parameters() const { return parameters_of(opt); }
  /// The policy whose `parameters()` are `text` (keys absent keep their defaults). Throws
  /// `invalid_argument` naming a key that is not an option or a value that does not read.
  static crsp from_parameters(std::string_view text) {
    crsp c{options_from<options>(text, "crsp")};
    c.check();
    return c;
  }

  std::size_t descriptor_size() const {
    const auto per_sphere = opt.kept == coefficients::per_degree
                                ? opt.bandwidth
                                : opt.bandwidth * (opt.bandwidth + 1) / 2;
    return static_cast<std::size_t>(2 * opt.spheres * per_sphere);
  }

  unary_type delete_unary() const { return unary_type(descriptor_size(), 0.0); }

  /// The blocks of a query's lower bound (retrieval/block_sketch.hpp): one per kept coefficient and
  /// group of `sketch_shell_groups` consecutive shells, over both frames. A coefficient's
  /// energies on neighbouring shells of one part rise and fall together, so their sum loses
  /// little of the L1 distance. One group (16 values a node, 26 with the profile's) answers
  /// faster than two, which match fewer objects in full but take longer to bound
  /// (docs/performance.md, "A query against a large database").
  static constexpr int sketch_shell_groups = 1;
  std::vector<std::uint32_t> sketch_blocks() const {
    check();
    const std::size_t per_sphere = descriptor_size() / (2 * static_cast<std::size_t>(opt.spheres));
    const auto groups = static_cast<std::size_t>(std::min(sketch_shell_groups, opt.spheres));
    std::vector<std::uint32_t> out;
    out.reserve(descriptor_size());
    for (int frame = 0; frame < 2; ++frame)
      for (std::size_t s = 0; s < static_cast<std::size_t>(opt.spheres); ++s)
        for (std::size_t c = 0; c < per_sphere; ++c)
          out.push_back(static_cast<std::uint32_t>(
              (s * groups / static_cast<std::size_t>(opt.spheres)) * per_sphere + c));
    return out;
  }

  /// Throws `invalid_argument` naming the option when one is out of its range or the grid has
  /// fewer rings than `bandwidth` (too few to resolve the degrees kept).
  void check() const {
    check_options(opt, "crsp");
    if (opt.grid < opt.bandwidth)
      throw invalid_argument("crsp: grid=" + std::to_string(opt.grid) +
                             " is below bandwidth=" + std::to_string(opt.bandwidth) +
                             " (grid >= bandwidth)");
  }

  unary_type unary(const part_geometry& part, const object_geometry&) const {
    check();
    // The grid depends on the options only: keep the last one per thread (no lock, and the
    // same values on every thread), since build_arg calls this once per part.
    thread_local std::unique_ptr<const detail::sh_grid> cache;
    if (!cache || cache->bandwidth != opt.bandwidth || cache->rings != opt.grid)
      cache = std::make_unique<const detail::sh_grid>(opt.bandwidth, opt.grid);
    return describe(part, *cache);
  }

  binary_type binary(const part_geometry&, const part_geometry&, const object_geometry&) const {
    return {};
  }

  /// The descriptor of `part` on a precomputed grid (`detail::sh_grid(bandwidth, grid)`), for
  /// callers describing many parts with the same options.
  unary_type describe(const part_geometry& part, const detail::sh_grid& grid) const;

 private:

  // Adds the stretch [from, to) (in shell widths) of ray r to the shells it overlaps.
  void add_interval(Eigen::MatrixXd& f, Eigen::Index r, double from, double to) const {
    const double end = std::min(to, static_cast<double>(opt.spheres));
    for (int k = static_cast<int>(from); k < opt.spheres && k < end; ++k)
      f(k, r) += std::min(end, k + 1.0) - std::max(from, static_cast<double>(k));
  }

  void keep(const Eigen::MatrixXd& a, double* out) const {
    const int L = opt.bandwidth;
    std::size_t o = 0;
    for (Eigen::Index k = 0; k < a.rows(); ++k)
      for (int l = 0; l < L; ++l) {
        if (opt.kept == coefficients::per_degree) {
          double e = 0;
          for (int m = -l; m <= l; ++m) e += a(k, l * l + l + m) * a(k, l * l + l + m);
          out[o++] = std::sqrt(e);
        } else {
          // |complex a_lm| = sqrt(a_lm^2 + a_l(-m)^2) / sqrt2 for m > 0, |a_l0| for m = 0.
          out[o++] = std::abs(a(k, l * l + l));
          for (int m = 1; m <= l; ++m)
            out[o++] = std::hypot(a(k, l * l + l + m), a(k, l * l + l - m)) / std::numbers::sqrt2;
        }
      }
  }
};

}  // namespace arges::attributes

#ifndef ARGES_CGAL_COMPILED
#include "arges/cgal/attributes/crsp.ipp"
#endif
