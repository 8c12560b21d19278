// arges/cgal/attributes/crsp.ipp: the ray casting of the CRSP descriptor
// (cgal/attributes/crsp.hpp), on CGAL's AABB tree. Included by crsp.hpp when header-only, by
// src/cgal_compiled.cpp otherwise.
#pragma once

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "arges/cgal/attributes/crsp.hpp"

namespace arges::attributes {

ARGES_CGAL_INLINE crsp::unary_type crsp::describe(const part_geometry& part,
                                                  const detail::sh_grid& grid) const {
  using kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using triangle = kernel::Triangle_3;
  using primitive = CGAL::AABB_triangle_primitive<kernel, std::vector<triangle>::const_iterator>;
  using tree_type = CGAL::AABB_tree<CGAL::AABB_traits<kernel, primitive>>;

  const auto& p = part.positions;
  // Centroid, CPCA and NPCA covariances, mean distance, over the closed surface.
  double area = 0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& t : part.triangles) {
    const double a = 0.5 * (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).norm();
    area += a;
    c += a * (p[t[0]] + p[t[1]] + p[t[2]]) / 3.0;
  }
  unary_type out(descriptor_size(), 0.0);
  if (!(area > 0)) return out;
  c /= area;
  Eigen::Matrix3d cpca = Eigen::Matrix3d::Zero(), npca = Eigen::Matrix3d::Zero();
  double mean_distance = 0;
  std::vector<triangle> tris;
  tris.reserve(part.triangles.size());
  std::vector<Eigen::Vector3d> normals;  // unnormalised: a n, twice the area
  normals.reserve(part.triangles.size());
  for (const auto& t : part.triangles) {
    const Eigen::Vector3d a = p[t[0]] - c, b = p[t[1]] - c, d = p[t[2]] - c;
    const Eigen::Vector3d n = (b - a).cross(d - a);
    const double A = 0.5 * n.norm();
    const Eigen::Vector3d g = (a + b + d) / 3.0;
    cpca += A / 12.0 *
            (9 * g * g.transpose() + a * a.transpose() + b * b.transpose() + d * d.transpose());
    if (A > 0) npca += A * (n / (2 * A)) * (n / (2 * A)).transpose();
    mean_distance += A * g.norm();
    tris.emplace_back(kernel::Point_3(a.x(), a.y(), a.z()), kernel::Point_3(b.x(), b.y(), b.z()),
                      kernel::Point_3(d.x(), d.y(), d.z()));
    normals.push_back(n);
  }
  mean_distance /= area;
  const tree_type tree(tris.begin(), tris.end());

  const double shell = opt.outer_radius * mean_distance / opt.spheres;
  const auto rays = static_cast<Eigen::Index>(grid.directions.size());
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(opt.spheres, rays);
  std::vector<primitive::Id> hit_ids;
  std::vector<double> hits;
  const std::size_t block = out.size() / 2;
  const std::array<Eigen::Matrix3d, 2> frames{detail::principal_frame(cpca),
                                              detail::principal_frame(npca)};
  for (std::size_t frame = 0; frame < 2; ++frame) {
    f.setZero();
    for (Eigen::Index r = 0; r < rays; ++r) {
      const Eigen::Vector3d d = frames[frame] * grid.directions[static_cast<std::size_t>(r)];
      hit_ids.clear();
      tree.all_intersected_primitives(
          kernel::Ray_3(kernel::Point_3(0, 0, 0), kernel::Vector_3(d.x(), d.y(), d.z())),
          std::back_inserter(hit_ids));
      hits.clear();
      for (const auto& id : hit_ids) {
        const auto i = static_cast<std::size_t>(id - tris.cbegin());
        const double nd = normals[i].dot(d);
        if (nd == 0) continue;  // the ray lies in the triangle's plane: it enters nothing
        const auto& q = part.triangles[i];
        const double t = normals[i].dot(p[q[0]] - c) / nd;
        if (t > 0) hits.push_back(t);
      }
      std::sort(hits.begin(), hits.end());
      // A ray through an edge or a vertex hits every triangle there at one distance. The
      // tree's predicates are exact, so such a ray never misses both sides of an edge.
      const double eps = 1e-9 * mean_distance;
      hits.erase(
          std::unique(hits.begin(), hits.end(), [eps](double x, double y) { return y - x < eps; }),
          hits.end());
      // Odd count: the centre is inside, the first stretch [0, t1] is solid.
      const bool inside_first = hits.size() % 2 == 1;
      for (std::size_t h = 0; h + (inside_first ? 0 : 1) < hits.size(); h += 2) {
        const double from = inside_first ? (h == 0 ? 0.0 : hits[h - 1]) : hits[h];
        const double to = inside_first ? hits[h] : hits[h + 1];
        add_interval(f, r, from / shell, to / shell);
      }
    }
    const Eigen::MatrixXd a = f * grid.weighted;  // spheres x bandwidth^2
    keep(a, out.data() + frame * block);
  }
  return out;
}

}  // namespace arges::attributes
