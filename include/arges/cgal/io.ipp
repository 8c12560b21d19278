// arges/cgal/io.ipp: the definitions of cgal/io.hpp (arges's readers, arges/io/, to CGAL's
// point type; the triangulation of polygons). Included by io.hpp when header-only, by
// src/cgal_compiled.cpp otherwise.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>

#include "arges/cgal/io.hpp"
#include "arges/io/mesh_file.hpp"

namespace arges {

namespace detail {

// A polygon's fan from its first vertex when the polygon is convex (every corner turns the
// same way as the polygon's Newell normal); an empty result otherwise.
ARGES_CGAL_INLINE std::vector<std::array<std::size_t, 3>> convex_fan(
    const std::vector<cgal_point>& points, const std::vector<std::size_t>& p) {
  const std::size_t n = p.size();
  auto at = [&](std::size_t k) {
    const auto& q = points[p[k % n]];
    return Eigen::Vector3d(q.x(), q.y(), q.z());
  };
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < n; ++k) normal += at(k).cross(at(k + 1));
  for (std::size_t k = 0; k < n; ++k)
    if (!((at(k + 1) - at(k)).cross(at(k + 2) - at(k + 1)).dot(normal) > 0)) return {};
  std::vector<std::array<std::size_t, 3>> fan;
  for (std::size_t k = 1; k + 1 < n; ++k) fan.push_back({p[0], p[k], p[k + 1]});
  return fan;
}

}  // namespace detail

namespace detail {

// The soup of `m` with CGAL's points.
ARGES_CGAL_INLINE polygon_soup cgal_soup(io::mesh_soup m) {
  polygon_soup s;
  s.points.reserve(m.points.size());
  for (const auto& p : m.points) s.points.emplace_back(p[0], p[1], p[2]);
  s.polygons = std::move(m.polygons);
  return s;
}

}  // namespace detail

ARGES_CGAL_INLINE polygon_soup read_polygon_soup(const std::filesystem::path& path) {
  io::mesh_soup m = io::read_mesh_soup(path);
  return io::reading(path, [&] { return detail::cgal_soup(std::move(m)); });
}

ARGES_CGAL_INLINE eigen_mesh triangulate(const polygon_soup& soup,
                                         const std::filesystem::path& path) {
  std::vector<std::array<std::size_t, 3>> triangles;
  triangles.reserve(soup.polygons.size());
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const auto& p = soup.polygons[f];
    if (p.size() < 3)
      io::read_error(
          path.string(), mesh_defect::degenerate_face,
          "face " + std::to_string(f) + " has " + std::to_string(p.size()) + " vertices");
    if (p.size() == 3) {
      triangles.push_back({p[0], p[1], p[2]});
      continue;
    }
    const auto fan = detail::convex_fan(soup.points, p);
    if (fan.empty())
      io::read_error(path.string(), mesh_defect::unreadable,
                         "face " + std::to_string(f) + " is a polygon of " +
                             std::to_string(p.size()) +
                             " vertices that is not convex (arges triangulates convex ones)");
    triangles.insert(triangles.end(), fan.begin(), fan.end());
  }
  eigen_mesh m;
  m.V.resize(static_cast<Eigen::Index>(soup.points.size()), 3);
  for (std::size_t v = 0; v < soup.points.size(); ++v) {
    const auto& p = soup.points[v];
    m.V.row(static_cast<Eigen::Index>(v)) << p.x(), p.y(), p.z();
  }
  m.F.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t f = 0; f < triangles.size(); ++f)
    for (int k = 0; k < 3; ++k)
      m.F(static_cast<Eigen::Index>(f), k) = static_cast<int>(triangles[f][k]);
  return m;
}

namespace detail {

ARGES_CGAL_INLINE std::variant<eigen_mesh, polygon_soup> read_mesh_or_soup(
    const std::filesystem::path& path) {
  const std::string bytes = io::read_mesh_bytes(path);
  const std::string ext = io::extension_of(path);
  return io::reading(path, [&]() -> std::variant<eigen_mesh, polygon_soup> {
    if (ext == ".off")
      if (auto m = io::parse_triangle_off(bytes)) return std::move(*m);
    return cgal_soup(io::parse_mesh(bytes, ext, path.string()));
  });
}

}  // namespace detail

ARGES_CGAL_INLINE eigen_mesh read_mesh(const std::filesystem::path& path) {
  auto read = detail::read_mesh_or_soup(path);
  if (auto* m = std::get_if<eigen_mesh>(&read)) return std::move(*m);
  const polygon_soup& soup = std::get<polygon_soup>(read);
  return io::reading(path, [&] { return triangulate(soup, path); });
}

ARGES_CGAL_INLINE topology read_topology(const std::filesystem::path& path) {
  const eigen_mesh m = read_mesh(path);
  try {
    return make_topology(m);
  } catch (const invalid_mesh& e) {
    throw invalid_mesh(e.defect(), path.string() + ": " + e.what());
  }
}

}  // namespace arges
