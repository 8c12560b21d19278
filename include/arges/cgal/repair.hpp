// arges/cgal/repair.hpp: turning the defective meshes of real collections into valid closed
// manifolds with CGAL's Polygon Mesh Processing, and saying what changed (issue 7).
//
// About 2 to 3 % of the files of public articulated-shape collections are not closed
// manifolds although each is meant to be one: a few faces or a whole region with flipped
// orientation, duplicated faces, non-manifold edges (an edge with four faces), non-manifold
// vertices (two sheets touching at a point). The paper's authors closed every object before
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
//   7. validate with `make_topology`.
// A mesh that is still invalid after that, or whose defect no repair can address (no face,
// an index out of range, a non-finite coordinate), keeps the `invalid_mesh` of the validation
// of the input, its message followed by what stopped the repair.
//
// Holes (issue 18). Scans and cut-outs leave 1 to 4 boundary loops of 6 to about 60 edges on
// surfaces that are otherwise one closed manifold. Whether a hole is small is measured against
// the object, not counted in edges (a 60-edge hole is a pinprick on a 50k-face scan and half a
// limb on a 3k-face mesh), by two limits, both free of the object's scale and pose:
//   - each hole's boundary length L <= `max_hole_perimeter` * sqrt(A), A the surface area of
//     the open mesh (default 1.5). sqrt(A), not the bounding-box diagonal: the diagonal changes
//     when a figure stretches its arms, the area does not (the method's invariance, section 3).
//     A round flat disc of perimeter L covers L^2 / (4 pi): 2 % of A at L = 0.5 sqrt(A). But a
//     hole's boundary runs along the mesh's edges and zigzags: a disc of 2.4 % of the area cut
//     from whole faces of PSB mesh 125 (2.7k faces) has L = 1.13 sqrt(A), twice a round one's;
//     1.5 leaves room for that. Above it: a sphere without its southern hemisphere
//     (L = 2.5 sqrt(A)), a mesh missing a side (two triangles: L = 4 sqrt(A));
//   - the patches together add an area <= `max_patch_area` * A (default 0.10): the faired patch
//     bulges, and this bounds how much of the object is made up, whatever the holes' shapes.
// A hole above either limit is a larger opening: the mesh is refused, never filled silently,
// with a message naming the opening (its edges, its length against sqrt(A), the patch area
// against A) and the limit; raising the limits (the tool's --max-hole-perimeter,
// --max-hole-area) fills it, reported as any repair. The report gives the holes filled, the
// faces, vertices and area added and the largest hole's boundary (edges, length).
#pragma once

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_sparse_matrix.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "arges/cgal/io.hpp"
#include "arges/error.hpp"
#include "arges/mesh/eigen_mesh.hpp"
#include "arges/mesh/topology.hpp"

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

  /// "max_hole_perimeter=1,max_patch_area=0.1": what a database records (`from_parameters`
  /// reads it back).
  std::string parameters() const {
    // The shortest text that reads back as the same double ("0.1", not "0.10000000000000001").
    auto shortest = [](double x) {
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof buf, x);
      return std::string(buf, r.ptr);
    };
    return "max_hole_perimeter=" + shortest(max_hole_perimeter) +
           ",max_patch_area=" + shortest(max_patch_area) +
           ",keep_largest_component=" + (keep_largest_component ? "1" : "0") +
           ",min_kept_fraction=" + shortest(min_kept_fraction);
  }
  /// The options `parameters()` wrote; throws `invalid_argument` on anything else.
  static repair_options from_parameters(const std::string& text) {
    repair_options r;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, ',');) {
      const auto eq = item.find('=');
      const std::string key = item.substr(0, eq);
      double v = 0;
      std::size_t used = 0;
      try {
        v = eq == std::string::npos ? 0 : std::stod(item.substr(eq + 1), &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (eq == std::string::npos || used != item.size() - eq - 1)
        throw invalid_argument("repair parameters: cannot read \"" + item + "\"");
      if (key == "max_hole_perimeter") r.max_hole_perimeter = v;
      else if (key == "max_patch_area") r.max_patch_area = v;
      else if (key == "keep_largest_component") r.keep_largest_component = v != 0;
      else if (key == "min_kept_fraction") r.min_kept_fraction = v;
      else throw invalid_argument("repair parameters: unknown \"" + key + "\"");
    }
    return r;
  }
};

/// What `repair` changed in one mesh; all zero and `changed == false` for a valid input.
struct repair_report {
  bool changed = false;
  mesh_defect input_defect = mesh_defect::empty;  ///< the input's defect, when changed
  std::string input_error;                        ///< the input's validation message
  std::size_t points_merged = 0;              ///< points equal to an earlier one, merged
  std::size_t degenerate_faces_removed = 0;   ///< a repeated point, or zero area (removed,
                                              ///< or made non-flat by an edge flip)
  std::size_t duplicate_faces_removed = 0;    ///< a face on the same points as another
  std::size_t isolated_vertices_removed = 0;  ///< points no face uses
  std::size_t faces_flipped = 0;    ///< input faces whose orientation was reversed
  std::size_t vertices_split = 0;   ///< copies made at non-manifold vertices and edges
  std::size_t edges_stitched = 0;   ///< pairs of border edges glued together
  std::size_t components_dropped = 0;
  std::size_t faces_dropped = 0;    ///< faces of the dropped components
  std::size_t holes_filled = 0;
  std::size_t hole_faces_added = 0;
  std::size_t hole_vertices_added = 0;  ///< inside the patches (refinement)
  std::size_t holes_not_faired = 0;     ///< patches whose fairing failed (kept refined, flat)
  std::size_t largest_hole_edges = 0;   ///< the boundary edges of the longest hole
  double largest_hole_boundary = 0;     ///< the longest hole's boundary length
  double hole_area_added = 0;           ///< the patches' area
  double surface_area = 0;              ///< the open mesh's area, when it had holes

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
           "\", \"input_error\": \"" + escaped(input_error) + "\"";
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
      << ", \"hole_area_fraction\": " << area_fraction();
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
  static std::string escaped(const std::string& in) {
    std::string out;
    for (char c : in) {
      if (c == '"' || c == '\\') out += '\\';
      if (static_cast<unsigned char>(c) < 0x20) continue;  // messages have no control chars
      out += c;
    }
    return out;
  }
};

/// A valid closed manifold, its topology (already built: validation is the last step of
/// repair) and what was changed to get it.
struct repaired_mesh {
  eigen_mesh mesh;
  topology topo;
  repair_report report;
};

namespace detail {

namespace pmp = CGAL::Polygon_mesh_processing;

// True when polygon `b` runs through the same points as `a` in the opposite direction.
inline bool reversed(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) {
  const std::size_t n = a.size();
  for (std::size_t k = 0; k < n; ++k)
    if (b[k] == a[0]) return b[(k + 1) % n] != a[1 % n];
  return false;
}

[[noreturn]] inline void repair_failed(const invalid_mesh& input, const std::string& why) {
  throw invalid_mesh(input.defect(), std::string(input.what()) + " (repair failed: " + why + ")");
}

// Whether a face of `mesh` has zero area for validation: below 1e-14 diag^2, rounding noise
// (mesh/topology.hpp).
template <class SM>
auto flat_face_test(const SM& mesh) {
  CGAL::Bbox_3 box;
  for (auto v : mesh.vertices()) box += mesh.point(v).bbox();
  const double diag = std::sqrt(CGAL::square(box.xmax() - box.xmin()) +
                                CGAL::square(box.ymax() - box.ymin()) +
                                CGAL::square(box.zmax() - box.zmin()));
  return [&mesh, diag](typename SM::Face_index f) {
    const auto h = mesh.halfedge(f);
    const auto& a = mesh.point(mesh.source(h));
    const auto& b = mesh.point(mesh.target(h));
    const auto& c = mesh.point(mesh.target(mesh.next(h)));
    return !(std::sqrt(CGAL::cross_product(b - a, c - a).squared_length()) >
             1e-14 * diag * diag);
  };
}

// CGAL's `remove_degenerate_faces` tests exact collinearity and cannot flip an edge that
// already exists; each face validation still finds flat loses its shortest edge that can be
// collapsed without breaking the manifold (link condition).
template <class SM>
void collapse_flat_faces(SM& mesh) {
  const auto flat = flat_face_test(mesh);
  for (bool progress = true; progress;) {
    progress = false;
    std::vector<typename SM::Face_index> faces;
    for (auto f : mesh.faces())
      if (flat(f)) faces.push_back(f);
    for (auto f : faces) {
      if (mesh.is_removed(f) || !flat(f)) continue;
      std::vector<typename SM::Halfedge_index> hs;
      for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) hs.push_back(h);
      auto length = [&](auto h) {
        return CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)));
      };
      std::sort(hs.begin(), hs.end(), [&](auto x, auto y) { return length(x) < length(y); });
      for (auto h : hs)
        if (CGAL::Euler::does_satisfy_link_condition(mesh.edge(h), mesh)) {
          CGAL::Euler::collapse_edge(mesh.edge(h), mesh);
          progress = true;
          break;
        }
    }
  }
}

inline repaired_mesh repair_invalid(const eigen_mesh& m, const invalid_mesh& input,
                                    const repair_options& options) {
  using sm = CGAL::Surface_mesh<cgal_point>;
  repair_report r;
  r.changed = true;
  r.input_defect = input.defect();
  r.input_error = input.what();
  if (input.defect() == mesh_defect::empty || input.defect() == mesh_defect::index_out_of_range ||
      input.defect() == mesh_defect::non_finite_coordinate)
    throw input;

  // 1. The soup.
  std::vector<cgal_point> points;
  points.reserve(static_cast<std::size_t>(m.V.rows()));
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
    points.emplace_back(m.V(v, 0), m.V(v, 1), m.V(v, 2));
  std::vector<std::vector<std::size_t>> polygons(static_cast<std::size_t>(m.F.rows()));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      polygons[static_cast<std::size_t>(f)].push_back(static_cast<std::size_t>(m.F(f, k)));
  r.points_merged = pmp::merge_duplicate_points_in_polygon_soup(points, polygons);
  pmp::internal::simplify_polygons_in_polygon_soup(points, polygons, CGAL::Epick());
  r.degenerate_faces_removed =
      pmp::internal::remove_invalid_polygons_in_polygon_soup(points, polygons);
  r.duplicate_faces_removed = pmp::merge_duplicate_polygons_in_polygon_soup(points, polygons);
  r.isolated_vertices_removed = pmp::remove_isolated_points_in_polygon_soup(points, polygons);
  if (polygons.empty()) repair_failed(input, "no face left");

  // 2. Orientation of the soup; the copies of split points are appended, so a point's
  // original is found by its position among the points before.
  const auto before = polygons;
  const std::size_t unsplit = points.size();
  pmp::orient_polygon_soup(points, polygons);
  r.vertices_split = points.size() - unsplit;
  std::vector<char> soup_flipped(polygons.size(), 0);
  {
    std::map<cgal_point, std::size_t> original;
    for (std::size_t v = unsplit; v < points.size(); ++v) original.emplace(points[v], 0);
    for (std::size_t v = 0; v < unsplit; ++v)
      if (auto it = original.find(points[v]); it != original.end()) it->second = v;
    for (std::size_t f = 0; f < polygons.size(); ++f) {
      auto p = polygons[f];
      for (auto& v : p)
        if (v >= unsplit) v = original[points[v]];
      soup_flipped[f] = reversed(before[f], p);
    }
  }
  if (!pmp::is_polygon_soup_a_polygon_mesh(polygons))
    repair_failed(input, "the oriented soup is not a polygon mesh");
  sm mesh;
  pmp::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  // Face f of the mesh is polygon f: remember which input faces the soup orientation flipped.
  auto [origin, created] = mesh.add_property_map<sm::Face_index, std::ptrdiff_t>("f:origin", -1);
  for (sm::Face_index f : mesh.faces())
    origin[f] = soup_flipped[f.idx()] ? 1 : 0;

  // 3. Stitching, non-manifold vertices, zero-area faces.
  r.edges_stitched = pmp::stitch_borders(mesh);
  r.vertices_split += pmp::duplicate_non_manifold_vertices(mesh);
  {
    const auto flat = flat_face_test(mesh);
    for (sm::Face_index f : mesh.faces()) r.degenerate_faces_removed += flat(f) ? 1 : 0;
  }
  pmp::remove_degenerate_faces(mesh);
  collapse_flat_faces(mesh);

  // 4. The largest component.
  auto [component, created_cc] = mesh.add_property_map<sm::Face_index, std::size_t>("f:cc", 0);
  const std::size_t components = pmp::connected_components(mesh, component);
  if (components > 1) {
    if (!options.keep_largest_component) repair_failed(input, std::to_string(components) +
                                                                  " connected components");
    std::vector<std::size_t> size(components, 0);
    for (sm::Face_index f : mesh.faces()) ++size[component[f]];
    std::size_t best = 0;
    for (std::size_t c = 1; c < components; ++c)
      if (size[c] > size[best]) best = c;
    const std::size_t total = mesh.number_of_faces();
    if (static_cast<double>(size[best]) < options.min_kept_fraction * static_cast<double>(total))
      repair_failed(input, "the largest of " + std::to_string(components) +
                               " connected components has " + std::to_string(size[best]) +
                               " of " + std::to_string(total) + " faces");
    pmp::keep_connected_components(mesh, std::vector<std::size_t>{best}, component);
    r.components_dropped = components - 1;
    r.faces_dropped = total - size[best];
  }
  mesh.remove_property_map(component);

  // 5. Holes small against the object (the header comment's rule).
  std::vector<sm::Halfedge_index> borders;
  pmp::extract_boundary_cycles(mesh, std::back_inserter(borders));
  if (!borders.empty()) {
    const double area = pmp::area(mesh);
    r.surface_area = area;
    struct hole {
      sm::Halfedge_index h;
      std::size_t edges = 0;
      double length = 0;
    };
    std::vector<hole> holes;
    for (sm::Halfedge_index h : borders) {
      hole x{h};
      for (auto g : CGAL::halfedges_around_face(h, mesh)) {
        ++x.edges;
        x.length += std::sqrt(
            CGAL::squared_distance(mesh.point(mesh.source(g)), mesh.point(mesh.target(g))));
      }
      holes.push_back(x);
      if (x.length > r.largest_hole_boundary) {
        r.largest_hole_boundary = x.length;
        r.largest_hole_edges = x.edges;
      }
    }
    const double limit = options.max_hole_perimeter * std::sqrt(area);
    std::ostringstream why;
    why.precision(3);
    if (r.largest_hole_boundary > limit) {
      why << "an opening of " << r.largest_hole_edges << " edges, boundary length "
          << r.largest_hole_boundary << " = " << r.largest_hole_boundary / std::sqrt(area)
          << " sqrt(area), above the limit of " << options.max_hole_perimeter
          << " sqrt(area) for a hole (max_hole_perimeter; " << holes.size() << " boundary "
          << (holes.size() == 1 ? "loop" : "loops") << ")";
      repair_failed(input, why.str());
    }
    using solver = CGAL::Eigen_solver_traits<
        Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType, Eigen::COLAMDOrdering<int>>>;
    for (const hole& x : holes) {
      std::vector<sm::Face_index> patch;
      std::vector<sm::Vertex_index> inner;
      const auto [faired, f_out, v_out] = pmp::triangulate_refine_and_fair_hole(
          mesh, x.h, std::back_inserter(patch), std::back_inserter(inner),
          pmp::parameters::sparse_linear_solver(solver()).fairing_continuity(1));
      (void)f_out;
      (void)v_out;
      if (patch.empty()) continue;  // no triangulation: validation names the boundary
      ++r.holes_filled;
      r.holes_not_faired += faired ? 0 : 1;
      r.hole_faces_added += patch.size();
      r.hole_vertices_added += inner.size();
      for (sm::Face_index f : patch) {
        origin[f] = -1;
        r.hole_area_added += pmp::face_area(f, mesh);
      }
    }
    if (r.hole_area_added > options.max_patch_area * area) {
      why << "the patches of " << holes.size() << (holes.size() == 1 ? " hole" : " holes")
          << " add an area of " << 100 * r.area_fraction()
          << " % of the surface, above the limit of " << 100 * options.max_patch_area
          << " % (max_patch_area; the largest opening has " << r.largest_hole_edges
          << " edges, boundary " << r.perimeter_ratio() << " sqrt(area))";
      repair_failed(input, why.str());
    }
  }

  // 6. Outward orientation of a closed result.
  // By the sign of the enclosed volume, a sum over all faces: CGAL's `is_outward_oriented`
  // looks at the faces around the extreme vertex only and turned PSB mesh 351 inside out.
  bool all_reversed = false;
  double volume = 0;
  for (sm::Face_index f : mesh.faces()) {
    const auto h = mesh.halfedge(f);
    const auto a = mesh.point(mesh.source(h)) - CGAL::ORIGIN;
    const auto b = mesh.point(mesh.target(h)) - CGAL::ORIGIN;
    const auto c = mesh.point(mesh.target(mesh.next(h))) - CGAL::ORIGIN;
    volume += a * CGAL::cross_product(b, c);
  }
  if (CGAL::is_closed(mesh) && volume < 0) {
    pmp::reverse_face_orientations(mesh);
    all_reversed = true;
  }
  for (sm::Face_index f : mesh.faces())
    if (origin[f] >= 0 && (origin[f] == 1) != all_reversed) ++r.faces_flipped;

  // 7. Back to an eigen_mesh, validated.
  mesh.collect_garbage();
  repaired_mesh out;
  out.mesh.V.resize(static_cast<Eigen::Index>(mesh.number_of_vertices()), 3);
  for (sm::Vertex_index v : mesh.vertices()) {
    const cgal_point& p = mesh.point(v);
    out.mesh.V.row(static_cast<Eigen::Index>(v.idx())) << p.x(), p.y(), p.z();
  }
  out.mesh.F.resize(static_cast<Eigen::Index>(mesh.number_of_faces()), 3);
  for (sm::Face_index f : mesh.faces()) {
    int k = 0;
    for (sm::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      if (k < 3) out.mesh.F(static_cast<Eigen::Index>(f.idx()), k++) = static_cast<int>(v.idx());
    if (k != 3) repair_failed(input, "a face of " + std::to_string(k) + " vertices");
  }
  try {
    out.topo = make_topology(out.mesh);
  } catch (const invalid_mesh& e) {
    repair_failed(input, e.what());
  }
  out.report = std::move(r);
  return out;
}

}  // namespace detail

/// Repairs `mesh` into a valid closed manifold (see the header comment for the steps) and
/// reports what changed. A valid `mesh` is returned unchanged, with `report.changed == false`.
/// Throws the `invalid_mesh` of validating `mesh` when it cannot be repaired.
inline repaired_mesh repair(const eigen_mesh& mesh, const repair_options& options = {}) {
  try {
    topology t = make_topology(mesh);
    return {mesh, std::move(t), {}};
  } catch (const invalid_mesh& e) {
    return detail::repair_invalid(mesh, e, options);
  }
}

/// Repairs a polygon soup as read from a file: polygons of fewer than 3 points are dropped
/// (counted as degenerate faces), larger ones triangulated as `triangulate` does, then as
/// `repair(eigen_mesh)`.
inline repaired_mesh repair(const polygon_soup& soup, const repair_options& options = {}) {
  polygon_soup s{soup.points, {}};
  std::size_t dropped = 0;
  for (const auto& p : soup.polygons)
    if (p.size() >= 3)
      s.polygons.push_back(p);
    else
      ++dropped;
  repaired_mesh r = repair(triangulate(s), options);
  if (dropped > 0 && !r.report.changed) {
    r.report.changed = true;
    r.report.input_defect = mesh_defect::degenerate_face;
    r.report.input_error = std::to_string(dropped) + " faces of fewer than 3 vertices";
  }
  r.report.degenerate_faces_removed += dropped;
  return r;
}

/// Reads a mesh file (cgal/io.hpp) and repairs it; every `invalid_mesh` has its message
/// prefixed by the path and keeps its defect.
inline repaired_mesh read_repaired(const std::filesystem::path& path,
                                   const repair_options& options = {}) {
  try {
    // A common OFF file of triangles: one parse, one validation (that of `repair`).
    if (auto m = detail::read_common_off(path)) return repair(*m, options);
  } catch (const invalid_mesh& e) {
    throw invalid_mesh(e.defect(), path.string() + ": " + e.what());
  }
  const polygon_soup soup = read_polygon_soup(path);
  try {
    return repair(soup, options);
  } catch (const invalid_mesh& e) {
    throw invalid_mesh(e.defect(), path.string() + ": " + e.what());
  }
}

}  // namespace arges
