// arges/cgal/repair.ipp: the definitions of cgal/repair.hpp, on CGAL's Polygon Mesh
// Processing. Included by repair.hpp when header-only, by src/cgal_compiled.cpp otherwise.
#pragma once

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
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

#include <array>
#include <numeric>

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

// The face of `m` nearest to each of `points` (an AABB tree of its triangles). Coordinates are
// scaled by a power of two into [-1, 1] first: near the largest double, CGAL's exact fallback
// would meet infinities (and GMP raise SIGFPE).
ARGES_CGAL_INLINE std::vector<std::size_t> nearest_faces(const eigen_mesh& m,
                                                         const std::vector<cgal_point>& points) {
  if (points.empty()) return {};
  double largest = m.V.cwiseAbs().maxCoeff();
  for (const cgal_point& p : points)
    largest = std::max({largest, std::abs(p.x()), std::abs(p.y()), std::abs(p.z())});
  const double scale =
      largest > 0 && std::isfinite(largest) ? std::ldexp(1.0, -std::ilogb(largest) - 1) : 1.0;
  using triangle = CGAL::Epick::Triangle_3;
  std::vector<triangle> triangles;
  triangles.reserve(static_cast<std::size_t>(m.F.rows()));
  const auto point = [&](Eigen::Index f, int k) {
    const Eigen::Index v = m.F(f, k);
    return cgal_point(scale * m.V(v, 0), scale * m.V(v, 1), scale * m.V(v, 2));
  };
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    triangles.emplace_back(point(f, 0), point(f, 1), point(f, 2));
  using primitive =
      CGAL::AABB_triangle_primitive<CGAL::Epick, std::vector<triangle>::const_iterator>;
  const CGAL::AABB_tree<CGAL::AABB_traits<CGAL::Epick, primitive>> tree(triangles.cbegin(),
                                                                         triangles.cend());
  std::vector<std::size_t> out;
  out.reserve(points.size());
  for (const cgal_point& p : points)
    out.push_back(static_cast<std::size_t>(
        tree.closest_point_and_primitive({scale * p.x(), scale * p.y(), scale * p.z()}).second -
        triangles.cbegin()));
  return out;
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

// The centroid of face f of `m`.
inline cgal_point centroid(const eigen_mesh& m, Eigen::Index f) {
  const Eigen::Vector3d c =
      (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))).transpose() / 3;
  return {c.x(), c.y(), c.z()};
}

// Sets `out.face_of_input`, `out.input_of_face` and the loss in `out.report` from the input
// `m`, refusing a loss above `options.max_loss` (check_loss): an input face is kept when an
// output face is on its three points (in any order; the first of duplicates stands for it);
// every other input face was removed or reshaped and stands for its nearest output face. An
// output face on no input face's points (a hole's patch, a flipped edge) stands for the input
// face of the nearest output face that has one.
ARGES_CGAL_INLINE void trace_input_faces(const eigen_mesh& m, repaired_mesh& out,
                                         const invalid_mesh& input,
                                         const repair_options& options) {
  using key = std::array<std::array<double, 3>, 3>;
  const auto key_of = [](const eigen_mesh& mesh, Eigen::Index f) {
    key k;
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t d = 0; d < 3; ++d)
        k[c][d] = mesh.V(mesh.F(f, static_cast<Eigen::Index>(c)), static_cast<Eigen::Index>(d));
    std::sort(k.begin(), k.end());
    return k;
  };
  constexpr std::size_t none = static_cast<std::size_t>(-1);
  std::map<key, std::size_t> output;
  for (Eigen::Index f = 0; f < out.mesh.F.rows(); ++f)
    output.emplace(key_of(out.mesh, f), static_cast<std::size_t>(f));
  const auto faces = static_cast<std::size_t>(m.F.rows());
  const auto outputs = static_cast<std::size_t>(out.mesh.F.rows());
  out.face_of_input.assign(faces, none);
  out.input_of_face.assign(outputs, none);
  std::vector<cgal_point> lost_centroids;
  std::vector<std::size_t> lost;
  double area = 0, lost_area = 0;
  repair_report& r = out.report;
  for (std::size_t f = 0; f < faces; ++f) {
    const auto i = static_cast<Eigen::Index>(f);
    const Eigen::Vector3d a = m.V.row(m.F(i, 0)), b = m.V.row(m.F(i, 1)), c = m.V.row(m.F(i, 2));
    const double face_area = 0.5 * (b - a).cross(c - a).norm();
    area += face_area;
    if (const auto it = output.find(key_of(m, i)); it != output.end()) {
      out.face_of_input[f] = it->second;
      if (out.input_of_face[it->second] == none) out.input_of_face[it->second] = f;
      continue;  // kept, or a duplicate of a kept face: nothing of the surface is lost
    }
    ++r.faces_changed;
    lost_area += face_area;
    lost.push_back(f);
    lost_centroids.push_back(centroid(m, i));
  }
  r.input_faces = faces;
  r.faces_removed = faces - std::min(faces, outputs - r.hole_faces_added);
  // A non-finite area (coordinates near the largest double) cannot bound a loss: all of it.
  r.area_changed = lost_area == 0 ? 0 : std::isfinite(area) && area > 0 ? lost_area / area : 1;
  check_loss(r, input, options);
  const std::vector<std::size_t> nearest = nearest_faces(out.mesh, lost_centroids);
  for (std::size_t k = 0; k < lost.size(); ++k) out.face_of_input[lost[k]] = nearest[k];

  eigen_mesh kept{out.mesh.V, {}};  // the output faces on an input face's points
  std::vector<std::size_t> kept_faces, made;
  std::vector<cgal_point> made_centroids;
  for (std::size_t f = 0; f < outputs; ++f)
    if (out.input_of_face[f] != none) {
      kept_faces.push_back(f);
    } else {
      made.push_back(f);
      made_centroids.push_back(centroid(out.mesh, static_cast<Eigen::Index>(f)));
    }
  if (kept_faces.empty()) {  // no input face survived (a loss the bound refuses by default)
    std::fill(out.input_of_face.begin(), out.input_of_face.end(), 0);
    return;
  }
  kept.F.resize(static_cast<Eigen::Index>(kept_faces.size()), 3);
  for (std::size_t k = 0; k < kept_faces.size(); ++k)
    kept.F.row(static_cast<Eigen::Index>(k)) =
        out.mesh.F.row(static_cast<Eigen::Index>(kept_faces[k]));
  const std::vector<std::size_t> near = nearest_faces(kept, made_centroids);
  for (std::size_t k = 0; k < made.size(); ++k)
    out.input_of_face[made[k]] = out.input_of_face[kept_faces[near[k]]];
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

  // 8. What became of each input face; a repair that removed much is refused.
  trace_input_faces(m, out, input, options);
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
  const auto triangles = static_cast<std::size_t>(r.mesh.F.rows());
  std::vector<std::size_t> by_triangle(triangles), triangle_of(triangles);
  std::iota(by_triangle.begin(), by_triangle.end(), std::size_t{0});
  std::iota(triangle_of.begin(), triangle_of.end(), std::size_t{0});
  if (!r.face_of_input.empty()) by_triangle = r.face_of_input;
  if (!r.input_of_face.empty()) triangle_of = r.input_of_face;
  std::vector<cgal_point> centroids;
  for (const auto& p : soup.polygons)
    if (p.size() < 3) {
      CGAL::Epick::Vector_3 sum(0, 0, 0);
      for (const std::size_t v : p) sum = sum + (soup.points.at(v) - CGAL::ORIGIN);
      centroids.push_back(CGAL::ORIGIN +
                          sum / static_cast<double>(std::max<std::size_t>(1, p.size())));
    }
  const std::vector<std::size_t> nearest = detail::nearest_faces(r.mesh, centroids);
  std::vector<std::size_t> polygon_of;  // of each triangle of `s`
  r.face_of_input.clear();
  for (std::size_t f = 0, k = 0; f < soup.polygons.size(); ++f) {
    const std::size_t n = soup.polygons[f].size();
    if (n < 3) {
      r.face_of_input.push_back(nearest[k++]);
      continue;
    }
    r.face_of_input.push_back(by_triangle[polygon_of.size()]);
    polygon_of.insert(polygon_of.end(), n - 2, f);
  }
  r.input_of_face.resize(triangles);
  for (std::size_t f = 0; f < triangles; ++f) r.input_of_face[f] = polygon_of.at(triangle_of[f]);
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
