// arges/cgal/attributes/mpeg7.hpp: the MPEG-7 perceptual 3D shape attributes of Kim, Park, Yun and
// Lee (PCM 2004), as the paper assigns them to its ARG (section 3.2). Needs CGAL (arges::cgal) for
// the convex hull.
//
// Unary, per part, all in [0, 1]:
//   rs = V_part / V_object                       relative size (parts closed by their caps,
//                                                graph/part_geometry.hpp)
//   c  = V_part / V_hull(part)                   convexity; the hull of the part's vertices
//                                                (CGAL convex_hull_3; cap centroids lie inside it)
//   e1 = sqrt(1 - l2 / l1),  e2 = sqrt(1 - l3 / l1)
// with l1 >= l2 >= l3 the principal values of the part's volume covariance. The solid ellipsoid
// with semi-axes a >= b >= c has l = (a^2, b^2, c^2) / 5, so e1 = sqrt(1 - b^2/a^2) and
// e2 = sqrt(1 - c^2/a^2) are the eccentricities of its two principal sections through the major
// axis: 0 for a ball, e2 -> 1 for a disc, both -> 1 for a needle.
// Binary, per edge core - part, in [0, 1]:
//   l  = |centroid_core - centroid_part| / (2 R)  R the radius of the ball about the object's
//        centroid holding every vertex: both centroids lie in that ball, so l <= 1; R is
//        invariant under rotation (a bounding box diagonal would not be).
//   a1 = acos(|u1 . v1|) / (pi / 2),  a2 = acos(|u2 . v2|) / (pi / 2)
//        u_k, v_k the k-th principal axes of core and part; axes have no sign, hence |cos|.
// Delete nodes: [0, 1, 1, 1] (paper, section 3.2). Compared with the L2 norm (eq. 5).
//
// Where two principal values coincide (a ball, a cube, a cylinder's cross-section) the axes
// in that eigenspace are arbitrary and a1, a2 with them; no descriptor of axes avoids that.
#pragma once

#include "arges/cgal/component.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "arges/cgal/compiled.hpp"
#include "arges/error.hpp"
#include "arges/graph/part_geometry.hpp"

namespace arges::attributes {

namespace detail {

// Volume of the convex hull of `points`; 0 when they span no volume (mpeg7.ipp: CGAL's
// convex_hull_3, header-only or compiled once as cgal/compiled.hpp says).
ARGES_CGAL_INLINE double convex_hull_volume(const std::vector<Eigen::Vector3d>& points);

inline double unit_clamp(double x) { return std::clamp(x, 0.0, 1.0); }

}  // namespace detail

/// The MPEG-7 attribute policy (an `attribute_policy`, graph/build_arg.hpp):
/// unary [rs, c, e1, e2], binary [l, a1, a2].
struct mpeg7 {
  using unary_type = std::array<double, 4>;
  using binary_type = std::array<double, 3>;
  static constexpr std::string_view name = "mpeg7";

  struct options {};  // the attributes of Kim et al. have no parameter
  options opt{};

  std::string parameters() const { return "e=sqrt(1-l2/l1),sqrt(1-l3/l1) l=d/(2R)"; }
  /// It has no options: throws `invalid_argument` unless `text` is its `parameters()`.
  static mpeg7 from_parameters(std::string_view text) {
    if (text != mpeg7{}.parameters())
      throw invalid_argument("mpeg7: the parameters \"" + std::string(text) + "\" are not \"" +
                             mpeg7{}.parameters() + "\"");
    return {};
  }

  unary_type delete_unary() const { return {0, 1, 1, 1}; }  // section 3.2

  unary_type unary(const part_geometry& part, const object_geometry& object) const {
    const auto& m = part.moments;
    const double rs = detail::unit_clamp(m.volume / object.moments.volume);
    // Only the part's own vertices: the cap centroids lie in the hull of the loop vertices.
    std::vector<Eigen::Vector3d> own(
        part.positions.begin(),
        part.positions.end() - static_cast<std::ptrdiff_t>(part.loop_count));
    const double hull = detail::convex_hull_volume(own);
    const double c = hull > 0 ? detail::unit_clamp(m.volume / hull) : 1.0;
    const double l1 = m.principal_values[0];
    const double e1 = l1 > 0 ? std::sqrt(detail::unit_clamp(1 - m.principal_values[1] / l1)) : 0.0;
    const double e2 = l1 > 0 ? std::sqrt(detail::unit_clamp(1 - m.principal_values[2] / l1)) : 0.0;
    return {rs, c, e1, e2};
  }

  binary_type binary(const part_geometry& core, const part_geometry& part,
                     const object_geometry& object) const {
    const auto& u = core.moments;
    const auto& v = part.moments;
    const double l = detail::unit_clamp((u.centroid - v.centroid).norm() / (2 * object.radius));
    auto angle = [&](int k) {
      const double cosine =
          std::min(1.0, std::abs(u.principal_axes.col(k).dot(v.principal_axes.col(k))));
      return std::acos(cosine) / (std::numbers::pi / 2);
    };
    return {l, angle(0), angle(1)};
  }
};

}  // namespace arges::attributes

#ifndef ARGES_CGAL_COMPILED
#include "arges/cgal/attributes/mpeg7.ipp"
#endif
