// arges/cgal/repair.hpp: turning the defective meshes of real collections into valid closed
// manifolds with CGAL's Polygon Mesh Processing, and saying what changed (docs/safety.md).
//
// Some files of public articulated-shape collections are not closed manifolds although each
// is meant to be one (docs/performance.md, "Measured choices cited by the code"): a few faces
// or a whole region with flipped orientation, duplicated faces, non-manifold edges (an edge
// with four faces), non-manifold vertices (two sheets touching at a point). The paper's authors closed every object before
// indexing (section 4); `repair` does it for the user.
//
// A mesh that `make_topology` accepts comes out untouched: same vertices, same faces, same
// order, so valid inputs give exactly the results they gave without repair. Otherwise, on the
// triangles as a soup:
//   1. merge duplicate points, drop faces with a repeated point, merge duplicate faces
//      (whatever their orientation), drop points no face uses;
//   2. orient the soup (`orient_polygon_soup`): points are split where the faces around them
//      cannot form one consistently oriented disk (non-manifold vertices and edges, Moebius
//      bands), then build a Surface_mesh;
//   3. stitch border edges that match, split the remaining non-manifold vertices, remove
//      zero-area faces (CGAL's exact collinearity test, by edge collapses and flips; then
//      validation's area threshold, by collapsing their shortest collapsible edge);
//   4. keep the largest connected component (by face count; ties to the component of the
//      lowest face), provided it holds at least `min_kept_fraction` of the faces;
//   5. fill the holes that are small against the object (the rule below) with CGAL's
//      `triangulate_refine_and_fair_hole`: a patch of triangles like their neighbours, faired
//      (C1) so that it follows the surface around it, not a flat fan;
//   6. orient the closed result outward (positive enclosed volume, else reverse all faces);
//   7. validate with `make_topology`;
//   8. trace each input face to the face on its three points (`repaired_mesh::face_of_input`;
//      a removed one to the face nearest to it: face_tracing.hpp) and refuse a repair that
//      removed more than `max_loss` of the input's faces or area: one vertex sent to 1e7 makes
//      every face of normal size flat against the bounding box, and the repair would keep a
//      remnant.
// A mesh that is still invalid after that, or whose defect no repair can address (no face,
// an index out of range, a non-finite coordinate), keeps the `invalid_mesh` of the validation
// of the input, its message followed by what stopped the repair.
//
// Holes. Scans and cut-outs leave 1 to 4 boundary loops of 6 to about 60 edges on
// surfaces that are otherwise one closed manifold. Whether a hole is small is measured against
// the object, not counted in edges (a 60-edge hole is a pinprick on a 50k-face scan and half a
// limb on a 3k-face mesh), by two limits, both free of the object's scale and pose:
//   - each hole's boundary length L <= `max_hole_perimeter` * sqrt(A), A the surface area of
//     the open mesh (default 1.5). sqrt(A), not the bounding-box diagonal: the diagonal changes
//     when a figure stretches its arms, the area does not (the method's invariance, section 3).
//     A round flat disc of perimeter L covers L^2 / (4 pi). But a hole's boundary runs along
//     the mesh's edges and zigzags, about twice a round one's for a small disc cut from whole
//     faces (docs/performance.md, "Measured choices cited by the code"); 1.5 leaves room for
//     that. Above it: a sphere without its southern hemisphere
//     (L = 2.5 sqrt(A)), a mesh missing a side (two triangles: L = 4 sqrt(A));
//   - the patches together add an area <= `max_patch_area` * A (default 0.10): the faired patch
//     bulges, and this bounds how much of the object is made up, whatever the holes' shapes.
// A hole above either limit is a larger opening: the mesh is refused, never filled silently,
// with a message naming the opening (its edges, its length against sqrt(A), the patch area
// against A) and the limit; raising the limits (the tool's --max-hole-perimeter,
// --max-hole-area) fills it, reported as any repair. The report gives the holes filled, the
// faces, vertices and area added and the largest hole's boundary (edges, length).
//
// repair and read_repaired are defined in repair.ipp (cgal/compiled.hpp: header-only, or
// compiled once into libarges_cgal_compiled).
#pragma once

#include "arges/cgal/component.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "arges/cgal/compiled.hpp"
#include "arges/cgal/io.hpp"
#include "arges/error.hpp"
#include "arges/json_string.hpp"
#include "arges/mesh/eigen_mesh.hpp"
#include "arges/mesh/topology.hpp"
#include "arges/parameters.hpp"

namespace arges {

/// What `repair` may do. Not from the paper (which assumes closed manifolds, section 3.1):
/// bounds on how far the repaired mesh may be from the file.
struct repair_options {
  /// Keep the largest connected component and drop the others (reported); `false` rejects a
  /// mesh with several components instead.
  bool keep_largest_component = true;
  /// The largest component must hold at least this fraction of the faces: below, no component
  /// is clearly "the object" (a triangle soup, an assembly of equal parts) and the mesh is
  /// rejected rather than reduced to an arbitrary piece.
  double min_kept_fraction = 0.5;
  /// A hole is filled when its boundary length is at most this times sqrt(surface area) (the
  /// header comment says why); a longer one refuses the mesh, naming the opening.
  double max_hole_perimeter = 1.5;
  /// The patches together add at most this fraction of the surface area; more refuses the
  /// mesh (two triangles would otherwise become a tetrahedron).
  double max_patch_area = 0.10;
  /// At most this share of the input's faces, and of its area, may be lost: removed or
  /// reshaped by the repair (degenerate faces, dropped components, edge collapses and flips;
  /// not a duplicate of a kept face); more refuses the mesh, saying how much would be lost.
  /// The default's choice: docs/safety.md.
  double max_loss = 0.05;

  /// The fields by name with their ranges (parameters.hpp), in the order they are recorded.
  template <class Self, class Visit>
  static void fields(Self& o, Visit&& visit) {
    visit("max_hole_perimeter", o.max_hole_perimeter,
          option_spec{.range = {0, 1e6},
                      .unit = "sqrt(surface area)",
                      .help = "fill a hole whose boundary is at most this long; a longer opening "
                              "refuses the mesh"});
    visit("max_patch_area", o.max_patch_area,
          option_spec{
              .range = {0, 1e6},
              .unit = "share of the surface area",
              .help = "the patches that fill holes add at most this much; more refuses the mesh"});
    visit("keep_largest_component", o.keep_largest_component,
          option_spec{.help = "keep the component of the largest area and drop the others"});
    visit(
        "min_kept_fraction", o.min_kept_fraction,
        option_spec{.range = {0, 1},
                    .unit = "share of the surface area",
                    .help = "the kept component holds at least this much, or the mesh is refused"});
    visit("max_loss", o.max_loss,
          option_spec{
              .range = {0, 1},
              .unit = "share of the mesh's faces and area",
              .help = "a repair removes or reshapes at most this much; more refuses the mesh"});
  }

  /// "max_hole_perimeter=1,max_patch_area=0.1,...": what a database records, its fields
  /// separated by commas (`from_parameters` reads it back).
  std::string parameters() const {
    std::string text = parameters_of(*this);
    std::replace(text.begin(), text.end(), ' ', ',');
    return text;
  }
  /// The options `parameters()` wrote (absent keys keep their defaults); throws
  /// `invalid_argument` naming a key that is not an option or a value that does not read or
  /// is out of its range.
  static repair_options from_parameters(std::string text) {
    std::replace(text.begin(), text.end(), ',', ' ');
    return options_from<repair_options>(text, "repair parameters");
  }
};

/// What `repair` changed in one mesh; all zero and `changed == false` for a valid input.
struct repair_report {
  bool changed = false;
  mesh_defect input_defect = mesh_defect::empty;  ///< the input's defect, when changed
  std::string input_error;                        ///< the input's validation message
  std::size_t points_merged = 0;                  ///< points equal to an earlier one, merged
  std::size_t degenerate_faces_removed = 0;       ///< a repeated point, or zero area (removed,
                                                  ///< or made non-flat by an edge flip)
  std::size_t duplicate_faces_removed = 0;        ///< a face on the same points as another
  std::size_t isolated_vertices_removed = 0;      ///< points no face uses
  std::size_t faces_flipped = 0;                  ///< input faces whose orientation was reversed
  std::size_t vertices_split = 0;  ///< copies made at non-manifold vertices and edges
  std::size_t edges_stitched = 0;  ///< pairs of border edges glued together
  std::size_t components_dropped = 0;
  std::size_t faces_dropped = 0;  ///< faces of the dropped components
  std::size_t holes_filled = 0;
  std::size_t hole_faces_added = 0;
  std::size_t hole_vertices_added = 0;  ///< inside the patches (refinement)
  std::size_t holes_not_faired = 0;     ///< patches whose fairing failed (kept refined, flat)
  std::size_t largest_hole_edges = 0;   ///< the boundary edges of the longest hole
  double largest_hole_boundary = 0;     ///< the longest hole's boundary length
  double hole_area_added = 0;           ///< the patches' area
  double surface_area = 0;              ///< the open mesh's area, when it had holes
  std::size_t input_faces = 0;          ///< the faces of the input, when changed
  std::size_t faces_removed = 0;  ///< input faces less the result's faces that are not patches
  std::size_t faces_changed = 0;  ///< input faces not kept as they were (no face on their three
                                  ///< points in the result): removed or reshaped
  double area_changed = 0;        ///< the share of the input's area on those faces

  /// One line: "repaired (inconsistent_orientation): 1 face flipped" or "unchanged".
  std::string to_string() const {
    if (!changed) return "unchanged";
    std::string s = "repaired (" + std::string(arges::to_string(input_defect)) + "):";
    bool first = true;
    for (const auto& [name, value] : fields()) {
      if (value == 0) continue;
      s += (first ? " " : ", ") + std::to_string(value) + " " + name;
      first = false;
    }
    if (faces_changed > 0) {
      std::ostringstream o;
      o.precision(3);
      o << "; of the " << input_faces << " input faces " << faces_removed << " removed in all, "
        << faces_changed << " not kept as they were (" << 100 * face_loss() << " % of the faces, "
        << 100 * area_changed << " % of the area)";
      s += o.str();
    }
    if (holes_filled > 0) {
      std::ostringstream o;
      o.precision(3);
      o << "; hole area added " << hole_area_added << " (" << 100 * area_fraction()
        << " % of the surface), largest hole " << largest_hole_edges << " edges, boundary "
        << largest_hole_boundary << " (" << perimeter_ratio() << " sqrt(area))";
      s += o.str();
    }
    return s;
  }

  /// The share of the input's faces not kept as they were (0 when unchanged).
  double face_loss() const {
    return input_faces > 0 ? static_cast<double>(faces_changed) / static_cast<double>(input_faces)
                           : 0;
  }
  /// The patches' area over the open mesh's area (0 without holes).
  double area_fraction() const { return surface_area > 0 ? hole_area_added / surface_area : 0; }
  /// The largest hole's boundary length over sqrt(surface area) (0 without holes).
  double perimeter_ratio() const {
    return surface_area > 0 ? largest_hole_boundary / std::sqrt(surface_area) : 0;
  }

  /// A JSON object with every field: {"changed": true, "input_defect": "...", ...}.
  std::string to_json() const {
    std::string s = "{\"changed\": " + std::string(changed ? "true" : "false");
    if (changed)
      s += ", \"input_defect\": \"" + std::string(arges::to_string(input_defect)) +
           "\", \"input_error\": " + json_string(input_error);
    for (const auto& [name, value] : fields()) {
      std::string key = name;
      for (char& c : key)
        if (c == ' ') c = '_';
      s += ", \"" + key + "\": " + std::to_string(value);
    }
    std::ostringstream o;
    o.precision(9);
    o << ", \"largest_hole_edges\": " << largest_hole_edges
      << ", \"largest_hole_boundary\": " << largest_hole_boundary
      << ", \"largest_hole_boundary_sqrt_area\": " << perimeter_ratio()
      << ", \"hole_area_added\": " << hole_area_added
      << ", \"hole_area_fraction\": " << area_fraction() << ", \"input_faces\": " << input_faces
      << ", \"faces_removed_in_all\": " << faces_removed
      << ", \"faces_changed\": " << faces_changed
      << ", \"changed_face_fraction\": " << face_loss()
      << ", \"changed_area_fraction\": " << area_changed;
    return s + o.str() + "}";
  }

 private:
  std::vector<std::pair<const char*, std::size_t>> fields() const {
    return {{"points merged", points_merged},
            {"degenerate faces removed", degenerate_faces_removed},
            {"duplicate faces removed", duplicate_faces_removed},
            {"isolated vertices removed", isolated_vertices_removed},
            {"faces flipped", faces_flipped},
            {"vertices split", vertices_split},
            {"edges stitched", edges_stitched},
            {"components dropped", components_dropped},
            {"faces dropped", faces_dropped},
            {"holes filled", holes_filled},
            {"hole faces added", hole_faces_added},
            {"hole vertices added", hole_vertices_added},
            {"holes not faired", holes_not_faired}};
  }
};

/// A valid closed manifold, its topology (already built: validation is the last step of
/// repair) and what was changed to get it.
struct repaired_mesh {
  eigen_mesh mesh;
  topology topo;
  repair_report report;
  /// For each face of the input (a file's faces, in its order), the face of `mesh` that stands
  /// for it: the face on the same three points when there is one, else, for a removed face,
  /// the face of `mesh` nearest to its centroid. Empty when face i of the input is face i of
  /// `mesh` (a valid mesh of triangles).
  std::vector<std::size_t> face_of_input;
  /// For each face of `mesh`, the input face it stands for: the first on its three points, else
  /// (a hole's patch, a flipped edge's faces) that of the nearest face that has one; a
  /// triangle of a polygon's fan, the polygon. Empty when `face_of_input` is.
  std::vector<std::size_t> input_of_face;
};

/// Per-face `labels` of the input (a file's faces: a human segmentation of it) carried to the
/// faces of `r.mesh` (`input_of_face`). Throws `invalid_argument` when there are not as many
/// labels as input faces.
inline std::vector<int> repaired_face_labels(const repaired_mesh& r,
                                             const std::vector<int>& labels) {
  if (r.input_of_face.empty()) return labels;
  if (labels.size() != r.face_of_input.size())
    throw invalid_argument(std::to_string(labels.size()) + " labels for an input of " +
                           std::to_string(r.face_of_input.size()) + " faces");
  std::vector<int> out;
  out.reserve(r.input_of_face.size());
  for (const std::size_t f : r.input_of_face) out.push_back(labels[f]);
  return out;
}

/// Per-face `labels` of `r.mesh` carried to the faces of the input (`face_of_input`): one label
/// per input face, a removed face taking the label of the face nearest to its centroid.
inline std::vector<int> input_face_labels(const repaired_mesh& r, const std::vector<int>& labels) {
  if (r.face_of_input.empty()) return labels;
  std::vector<int> out;
  out.reserve(r.face_of_input.size());
  for (const std::size_t f : r.face_of_input) out.push_back(labels.at(f));
  return out;
}

/// Repairs `mesh` into a valid closed manifold (see the header comment for the steps) and
/// reports what changed. A valid `mesh` is returned unchanged, with `report.changed == false`.
/// Throws the `invalid_mesh` of validating `mesh` when it cannot be repaired.
ARGES_CGAL_INLINE repaired_mesh repair(const eigen_mesh& mesh,
                                       const repair_options& options = {});

/// Repairs a polygon soup as read from a file: polygons of fewer than 3 points are dropped
/// (counted as degenerate faces), larger ones triangulated as `triangulate` does, then as
/// `repair(eigen_mesh)`.
ARGES_CGAL_INLINE repaired_mesh repair(const polygon_soup& soup,
                                       const repair_options& options = {});

/// Reads a mesh file (cgal/io.hpp) and repairs it; every `invalid_mesh` has its message
/// prefixed by the path and keeps its defect.
ARGES_CGAL_INLINE repaired_mesh read_repaired(const std::filesystem::path& path,
                                              const repair_options& options = {});

}  // namespace arges

#ifndef ARGES_CGAL_COMPILED
#include "arges/cgal/repair.ipp"
#endif
