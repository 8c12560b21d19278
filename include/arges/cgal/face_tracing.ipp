// arges/cgal/face_tracing.ipp: the definitions of cgal/face_tracing.hpp, on CGAL's AABB tree.
// Included by face_tracing.hpp when header-only, by repair.ipp (src/cgal_compiled.cpp)
// otherwise.
#pragma once

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>

#include "arges/cgal/face_tracing.hpp"

namespace arges::detail {

// Coordinates are scaled by a power of two into [-1, 1] first: near the largest double, CGAL's
// exact fallback would meet infinities (and GMP raise SIGFPE).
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

// The centroid of face f of `m`.
inline cgal_point centroid(const eigen_mesh& m, Eigen::Index f) {
  const Eigen::Vector3d c =
      (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))).transpose() / 3;
  return {c.x(), c.y(), c.z()};
}

// A face is found by its three points, sorted: the same key whatever the order of its corners.
ARGES_CGAL_INLINE unmatched_faces match_input_faces(const eigen_mesh& m, repaired_mesh& out) {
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
  unmatched_faces lost;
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
    lost.faces.push_back(f);
    lost.centroids.push_back(centroid(m, i));
  }
  r.input_faces = faces;
  r.faces_removed = faces - std::min(faces, outputs - r.hole_faces_added);
  // A non-finite area (coordinates near the largest double) cannot bound a loss: all of it.
  r.area_changed = lost_area == 0 ? 0 : std::isfinite(area) && area > 0 ? lost_area / area : 1;
  return lost;
}

ARGES_CGAL_INLINE void trace_unmatched_faces(repaired_mesh& out, const unmatched_faces& lost) {
  constexpr std::size_t none = static_cast<std::size_t>(-1);
  const std::vector<std::size_t> nearest = nearest_faces(out.mesh, lost.centroids);
  for (std::size_t k = 0; k < lost.faces.size(); ++k) out.face_of_input[lost.faces[k]] = nearest[k];

  const auto outputs = static_cast<std::size_t>(out.mesh.F.rows());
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

ARGES_CGAL_INLINE void trace_polygons(const polygon_soup& soup, repaired_mesh& r) {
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
  const std::vector<std::size_t> nearest = nearest_faces(r.mesh, centroids);
  std::vector<std::size_t> polygon_of;  // of each triangle of the polygons of 3 points or more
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
}

}  // namespace arges::detail
