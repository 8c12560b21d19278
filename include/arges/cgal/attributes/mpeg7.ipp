// arges/cgal/attributes/mpeg7.ipp: the convex hull volume of the MPEG-7 convexity
// (cgal/attributes/mpeg7.hpp). Included by mpeg7.hpp when header-only, by src/cgal_compiled.cpp
// otherwise.
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>

#include "arges/cgal/attributes/mpeg7.hpp"

namespace arges::attributes::detail {

// Volume of the convex hull of `points`; 0 when they span no volume.
ARGES_CGAL_INLINE double convex_hull_volume(const std::vector<Eigen::Vector3d>& points) {
  using kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using point = kernel::Point_3;
  std::vector<point> p;
  p.reserve(points.size());
  for (const auto& x : points) p.emplace_back(x.x(), x.y(), x.z());
  if (p.size() < 4) return 0;
  CGAL::Surface_mesh<point> hull;
  CGAL::convex_hull_3(p.begin(), p.end(), hull);
  // CGAL's hull lists its faces, and may split a planar facet into triangles, in an order that
  // depends on memory addresses: the signed volumes are summed exactly (rational arithmetic on
  // the double coordinates) and rounded once, so the volume is the same bit for bit on every
  // run whatever the order and the triangulation of the facets.
  CGAL::Exact_rational sum = 0;
  for (auto f : hull.faces()) {
    // convex_hull_3 outputs triangles.
    std::array<std::array<CGAL::Exact_rational, 3>, 3> q;
    auto h = hull.halfedge(f);
    for (auto& x : q) {
      const point& y = hull.point(hull.target(h));
      x = {y.x(), y.y(), y.z()};
      h = hull.next(h);
    }
    // det[a; b; c] = a . (b x c)
    sum += q[0][0] * (q[1][1] * q[2][2] - q[1][2] * q[2][1]) -
           q[0][1] * (q[1][0] * q[2][2] - q[1][2] * q[2][0]) +
           q[0][2] * (q[1][0] * q[2][1] - q[1][1] * q[2][0]);
  }
  const double v = CGAL::to_double(sum) / 6.0;
  return std::max(0.0, v);
}

}  // namespace arges::attributes::detail
