// arges/cgal/repair.ipp: the definitions of cgal/repair.hpp, on CGAL's Polygon Mesh
// Processing. Included by repair.hpp when header-only, by src/cgal_compiled.cpp otherwise.
#pragma once

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_sparse_matrix.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include "arges/cgal/face_tracing.ipp"
#include "arges/cgal/io.ipp"
#include "arges/cgal/repair.hpp"

namespace arges {

namespace detail {

namespace pmp = CGAL::Polygon_mesh_processing;

// True when polygon `b` runs through the same points as `a` in the opposite direction.
ARGES_CGAL_INLINE bool reversed(const std::vector<std::size_t>& a,
                                const std::vector<std::size_t>& b) {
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
  const double diag =
      std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                CGAL::square(box.zmax() - box.zmin()));
  return [&mesh, diag](typename SM::Face_index f) {
    const auto h = mesh.halfedge(f);
    const auto& a = mesh.point(mesh.source(h));
    const auto& b = mesh.point(mesh.target(h));
    const auto& c = mesh.point(mesh.target(mesh.next(h)));
    return !(std::sqrt(CGAL::cross_product(b - a, c - a).squared_length()) > 1e-14 * diag * diag);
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

// Refuses (the `invalid_mesh` of `input`) a repair reported by `r` that removed or reshaped
// more than `options.max_loss` of the input's faces or area.
ARGES_CGAL_INLINE void check_loss(const repair_report& r, const invalid_mesh& input,
                                  const repair_options& options) {
  const double faces = r.face_loss();
  if (faces <= options.max_loss && r.area_changed <= options.max_loss) return;
  std::ostringstream why;
  why.precision(3);
  why << "it would remove or reshape " << r.faces_changed << " of the " << r.input_faces
      << " faces (" << 100 * faces << " % of the faces, " << 100 * r.area_changed
      << " % of the area; " << r.faces_removed << " faces removed in all), above the limit of "
      << 100 * options.max_loss << " % (max_loss; the tool's --repair-max-loss)";
  repair_failed(input, why.str());
}

ARGES_CGAL_INLINE repaired_mesh repair_invalid(const eigen_mesh& m, const invalid_mesh& input,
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
  for (sm::Face_index f : mesh.faces()) origin[f] = soup_flipped[f.idx()] ? 1 : 0;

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
    if (!options.keep_largest_component)
      repair_failed(input, std::to_string(components) + " connected components");
    std::vector<std::size_t> size(components, 0);
    for (sm::Face_index f : mesh.faces()) ++size[component[f]];
    std::size_t best = 0;
    for (std::size_t c = 1; c < components; ++c)
      if (size[c] > size[best]) best = c;
    const std::size_t total = mesh.number_of_faces();
    if (static_cast<double>(size[best]) < options.min_kept_fraction * static_cast<double>(total))
      repair_failed(input, "the largest of " + std::to_string(components) +
                               " connected components has " + std::to_string(size[best]) + " of " +
                               std::to_string(total) + " faces");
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

  // 8. What became of each input face (face_tracing.hpp); a repair that removed much is
  // refused before the faces it removed are traced.
  const unmatched_faces lost = match_input_faces(m, out);
  check_loss(out.report, input, options);
  trace_unmatched_faces(out, lost);
  return out;
}

}  // namespace detail

ARGES_CGAL_INLINE repaired_mesh repair(const eigen_mesh& mesh, const repair_options& options) {
  try {
    topology t = make_topology(mesh);
    return {mesh, std::move(t), {}, {}, {}};
  } catch (const invalid_mesh& e) {
    return detail::repair_invalid(mesh, e, options);
  }
}

ARGES_CGAL_INLINE repaired_mesh repair(const polygon_soup& soup, const repair_options& options) {
  polygon_soup s{soup.points, {}};
  std::size_t dropped = 0;
  for (const auto& p : soup.polygons)
    if (p.size() >= 3)
      s.polygons.push_back(p);
    else
      ++dropped;
  repaired_mesh r = repair(triangulate(s), options);
  if (dropped == 0 && s.polygons.size() == static_cast<std::size_t>(r.mesh.F.rows()) &&
      !r.report.changed)
    return r;  // a valid mesh of triangles
  // The file's faces: a polygon stands for the first triangle of its fan (triangulate's order)
  // and each triangle for its polygon; a dropped polygon for the face nearest to the centroid
  // of its points.
  detail::trace_polygons(soup, r);
  if (dropped > 0) {
    if (!r.report.changed) {
      r.report.changed = true;
      r.report.input_defect = mesh_defect::degenerate_face;
      r.report.input_error = std::to_string(dropped) + " faces of fewer than 3 vertices";
      r.report.input_faces = s.polygons.size();
    }
    r.report.degenerate_faces_removed += dropped;
    r.report.faces_removed += dropped;
    r.report.faces_changed += dropped;
    r.report.input_faces += dropped;
    detail::check_loss(r.report, invalid_mesh(r.report.input_defect, r.report.input_error),
                       options);
  }
  return r;
}

ARGES_CGAL_INLINE repaired_mesh read_repaired(const std::filesystem::path& path,
                                              const repair_options& options) {
  // Read once; a common OFF file of triangles: one parse, one validation (that of `repair`).
  const auto read = detail::read_mesh_or_soup(path);
  try {
    return std::visit([&](const auto& m) { return repair(m, options); }, read);
  } catch (const invalid_mesh& e) {
    throw invalid_mesh(e.defect(), path.string() + ": " + e.what());
  }
}

}  // namespace arges
