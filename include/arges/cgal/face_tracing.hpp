// arges/cgal/face_tracing.hpp: what became of each input face in a repair (repair.hpp, step 8),
// the maps `repaired_mesh::face_of_input` and `repaired_mesh::input_of_face`, so that a human
// segmentation of the file's faces carries over to the repaired mesh and back.
//
// An input face is kept when an output face lies on its three points (in any order; the first
// of duplicates stands for it). Every other input face was removed or reshaped and stands for
// the output face nearest to its centroid; an output face on no input face's points (a hole's
// patch, a flipped edge) stands for the input face of the nearest output face that has one.
// The tracing runs in two steps so that the repair can refuse a loss above its bound
// (repair.ipp's check_loss) between them, before any nearest face is searched for. A polygon
// of a file stands for the first triangle of its fan and each triangle for its polygon
// (`trace_polygons`).
//
// Used by repair.ipp only; defined in face_tracing.ipp (cgal/compiled.hpp).
#pragma once

#include "arges/cgal/component.hpp"

#include <cstddef>
#include <vector>

#include "arges/cgal/compiled.hpp"
#include "arges/cgal/io.hpp"
#include "arges/cgal/repair.hpp"
#include "arges/mesh/eigen_mesh.hpp"

namespace arges::detail {

/// The input faces that no output face lies on, with their centroids.
struct unmatched_faces {
  std::vector<std::size_t> faces;
  std::vector<cgal_point> centroids;
};

/// The face of `m` nearest to each of `points` (an AABB tree of its triangles).
ARGES_CGAL_INLINE std::vector<std::size_t> nearest_faces(const eigen_mesh& m,
                                                         const std::vector<cgal_point>& points);

/// Step 1: sets `out.face_of_input` and `out.input_of_face` of the input faces `m` that an output
/// face lies on (`none`, -1, elsewhere) and the loss in `out.report` (faces changed and removed,
/// the area changed); returns the other input faces.
ARGES_CGAL_INLINE unmatched_faces match_input_faces(const eigen_mesh& m, repaired_mesh& out);

/// Step 2: each of the `lost` input faces to its nearest output face, each output face on no
/// input face's points to the input face of the nearest output face that has one.
ARGES_CGAL_INLINE void trace_unmatched_faces(repaired_mesh& out, const unmatched_faces& lost);

/// The maps of `r`, repaired from the triangles of `soup`'s polygons of 3 points or more
/// (`triangulate`'s fans), turned into maps to and from `soup`'s polygons: a polygon of fewer
/// than 3 points stands for the face nearest to the centroid of its points.
ARGES_CGAL_INLINE void trace_polygons(const polygon_soup& soup, repaired_mesh& r);

}  // namespace arges::detail

#ifndef ARGES_CGAL_COMPILED
#include "arges/cgal/face_tracing.ipp"
#endif
