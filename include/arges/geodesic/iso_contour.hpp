// arges/geodesic/iso_contour.hpp: closed iso-contours of a vertex function, interpolated on
// the edges (the "closed boundaries" of the paper, section 3.1.3).
//
// A vertex is inside when f(v) < level. Each edge with one endpoint inside and one outside
// carries a contour point, linearly interpolated; each face with such edges has exactly two,
// so the points chain into disjoint closed loops.
// Definitions: iso_contour.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/mesh/topology.hpp"

namespace arges {

/// One closed loop of an iso-contour: the crossed edges in loop order, their points and the
/// loop's length.
struct contour_loop {
  std::vector<index_t> edges;
  std::vector<Eigen::Vector3d> points;
  double perimeter = 0;
};

/// The length of the iso-contour f = level inside face `q` (a vertex is inside when
/// f(v) < level, as above): the segment between its two crossed edges, or 0.
double iso_segment_length(const topology& t, const std::array<index_t, 3>& q,
                          std::span<const double> f, double level);

/// How round a loop is: sqrt(l2 / l1), l1 >= l2 the two largest eigenvalues of the second
/// moments of its points weighted by length, the ratio of its two principal widths: 1 for a
/// circle, near b / a for an ellipse of axes a >= b (0.27 for 1 and 0.2), near 0 around a
/// thin blade; 0 for a loop of no length. Noise along the surface's normals, which makes a
/// loop jagged and longer, moves it little (unlike 4 pi area / perimeter^2).
double loop_aspect(const contour_loop& loop);

/// The loops of the iso-contour f = level, in a deterministic order (by their smallest edge).
std::vector<contour_loop> iso_contours(const topology& t, std::span<const double> f, double level);

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/geodesic/iso_contour.ipp"
#endif
