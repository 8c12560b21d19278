// arges/graph/part_geometry.hpp: the parts of a segmented mesh as closed solids, with their
// volume moments; what every attribute policy (cgal/attributes/mpeg7.hpp, cgal/attributes/crsp.hpp)
// starts from.
//
// A part (the faces of one label) is an open surface: its boundary loops are where the cut
// ran. Each loop is capped by a fan from the loop's centroid (the length-weighted mean of its
// edge midpoints, so that uneven sampling along the cut does not pull it), the fan triangles
// oriented against the loop so that the part with its caps is a closed, outward oriented
// surface. Why a fan: it needs no triangulation of a possibly non-planar, non-convex loop,
// it is exact for a planar loop that is star-shaped from its centroid, and the two parts on
// either side of a loop build the same fan with opposite orientations, so their caps cancel
// in any sum over parts.
//
// Capping error. Where every boundary loop separates exactly two parts (the star segmentations
// of the paper: protrusions touch the core only) the caps cancel pairwise and the part volumes
// sum to the object's volume up to rounding: `capping_error` is ~1e-15. Where three parts meet
// along a loop, the loop of each part differs from its neighbours' and the caps no longer
// cancel; `capping_error` = |sum of part volumes - object volume| / object volume measures it
// (tests/test_cgal_graph.cpp reports it on a sphere cut into three sectors).
//
// Volume moments of a closed oriented triangle surface, by signed tetrahedra from a reference
// point r (the centre of the object's bounding box, so that rounding does not grow with the
// distance to the origin): for a triangle (a, b, c), positions relative to r, s = a + b + c,
//   v  = a . (b x c) / 6                          (signed volume of tetrahedron r, a, b, c)
//   m1 = v s / 4                                  (first moment)
//   m2 = v / 20 (a a^T + b b^T + c c^T + s s^T)   (second moment, integral of x x^T)
// summed over the triangles: V = sum v, centroid = r + M1 / V, and the covariance
// C = M2 / V - (M1 / V)(M1 / V)^T. A solid ellipsoid with semi-axes a >= b >= c has
// C = diag(a^2, b^2, c^2) / 5 in its frame.
// Definitions: part_geometry.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/mesh/topology.hpp"

namespace arges {

/// Volume moments of a closed solid: volume, centroid, covariance (second central moment over
/// volume, units length^2) and its eigen-decomposition, largest first.
struct volume_moments {
  double volume = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  Eigen::Vector3d principal_values = Eigen::Vector3d::Zero();    // descending, >= 0
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();  // columns, unit, unsigned
};

/// One part closed by its caps. `positions` holds the part's vertices then one centroid per
/// boundary loop; `triangles[0 .. surface_triangles)` are the part's faces (in face order),
/// the rest the cap fans; all outward oriented.
struct part_geometry {
  int label = 0;
  std::vector<Eigen::Vector3d> positions;
  std::vector<index_t> mesh_vertices;  // the mesh's vertex of each positions[i], i < its size
  std::vector<std::array<index_t, 3>> triangles;
  std::size_t surface_triangles = 0;
  std::size_t loop_count = 0;
  double area = 0;  // of the part's own faces, caps excluded
  volume_moments moments;
};

/// The whole object: its volume moments, area, and the radius of the smallest ball about its
/// (volume) centroid that holds every vertex.
struct object_geometry {
  volume_moments moments;
  double area = 0;
  double radius = 0;
  /// Values per mesh vertex (a row each) that the attribute policy computes once per object,
  /// its `vertex_signature(t)` (graph/build_arg.hpp); empty when it has none.
  Eigen::MatrixXd vertex_signature;
};

/// The parts of a segmented object as closed solids. `parts[i]` is label i (0 = core).
struct segmented_geometry {
  object_geometry object;
  std::vector<part_geometry> parts;
  double capping_error = 0;  // |sum of part volumes - object volume| / object volume
};

/// Closes every part of a segmented mesh and computes its volume moments.
/// `labels`: one per face of `t`, 0 = core, 1..k = protrusions, each of 0..k used at least
/// once. Throws `invalid_argument` naming the face or the label otherwise. Cost: O(F log F).
segmented_geometry make_part_geometry(const topology& t, std::span<const int> labels);

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/graph/part_geometry.ipp"
#endif
