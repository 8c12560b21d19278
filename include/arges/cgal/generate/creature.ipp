// arges/cgal/generate/creature.ipp: the definition of make_creature (cgal/generate/creature.hpp):
// the implicit surface and CGAL's surface mesher. Included by creature.hpp when header-only, by
// src/cgal_compiled.cpp otherwise.
#pragma once

#include <CGAL/Complex_2_in_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_with_circumcenter_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/facets_in_complex_2_to_triangle_mesh.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Robust_circumcenter_traits_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_cell_base_3.h>
#include <CGAL/Surface_mesh_default_criteria_3.h>
#include <CGAL/Surface_mesh_vertex_base_3.h>
#include <CGAL/make_surface_mesh.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "arges/cgal/generate/creature.hpp"

namespace arges {

namespace detail {

// The implicit function of a creature: negative inside, close to a signed distance.
struct creature_field {
  Eigen::Vector3d axes;                               // body semi-axes
  std::vector<std::array<Eigen::Vector3d, 3>> limbs;  // start, knee, tip (capsule axes)
  std::vector<double> radii;                          // capsule radius of each limb
  // A limb's fin: its centre, the frame of its axes (rows) and its semi-axes (0: no fin).
  struct fin_ellipsoid {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
    Eigen::Vector3d axes = Eigen::Vector3d::Zero();
  };
  std::vector<fin_ellipsoid> fins;
  double blend = 0;

  // Approximate distance to the ellipsoid (exact for a sphere), Quilez's bound k0 (k0-1) / k1.
  static double ellipsoid(const Eigen::Vector3d& p, const Eigen::Vector3d& axes) {
    const double k0 = p.cwiseQuotient(axes).norm();
    const double k1 = p.cwiseQuotient(axes.cwiseProduct(axes)).norm();
    if (k1 == 0) return -axes.minCoeff();
    return k0 * (k0 - 1) / k1;
  }
  double body(const Eigen::Vector3d& p) const { return ellipsoid(p, axes); }
  static double segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b) {
    const Eigen::Vector3d ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    return (p - a - t * ab).norm();
  }
  // The two capsules of a limb meet in a shared sphere: a plain minimum, no blend, so a
  // straight limb is exactly a capsule. A fin is blended into its limb, so that its neck has
  // a concave fold as a limb's base does.
  double limb(const Eigen::Vector3d& p, std::size_t i) const {
    const auto& l = limbs[i];
    const double d = std::min(segment(p, l[0], l[1]), segment(p, l[1], l[2])) - radii[i];
    const auto& f = fins[i];
    if (!(f.axes.minCoeff() > 0)) return d;
    return smooth_min(d, ellipsoid(f.frame * (p - f.centre), f.axes));
  }
  // Polynomial smooth minimum (Quilez): equal to min(a, b) when |a - b| >= blend.
  double smooth_min(double a, double b) const {
    if (blend <= 0) return std::min(a, b);
    const double h = std::max(blend - std::abs(a - b), 0.0) / blend;
    return std::min(a, b) - 0.25 * h * h * blend;
  }
  double operator()(const Eigen::Vector3d& p) const {
    double f = body(p);
    for (std::size_t i = 0; i < limbs.size(); ++i) f = smooth_min(f, limb(p, i));
    return f;
  }
  // The part nearest p: 0 for the body, i + 1 for limb i; ties to the smaller part.
  int part(const Eigen::Vector3d& p) const {
    int best = 0;
    double d = body(p);
    for (std::size_t i = 0; i < limbs.size(); ++i) {
      const double e = limb(p, i);
      if (e < d) {
        d = e;
        best = static_cast<int>(i) + 1;
      }
    }
    return best;
  }
  // The surface point on the ray from `from` (inside) along unit `dir`, by bisection.
  Eigen::Vector3d surface_point(const Eigen::Vector3d& from, const Eigen::Vector3d& dir,
                                double reach) const {
    double lo = 0, hi = reach;
    for (int i = 0; i < 80; ++i) {
      const double mid = 0.5 * (lo + hi);
      ((*this)(from + mid * dir) < 0 ? lo : hi) = mid;
    }
    return from + lo * dir;
  }
};

// A vertex or cell base of CGAL's triangulation with a creation time stamp. CGAL then orders
// and hashes handles by creation time instead of by address, which makes the refinement order
// of the surface mesher (its sets of bad facets, edges and vertices) independent of the heap.
template <class Base>
struct time_stamped : Base {
  template <class Tds>
  struct Rebind_TDS {
    using Other = time_stamped<typename Base::template Rebind_TDS<Tds>::Other>;
  };
  using Base::Base;
  using Has_timestamp = CGAL::Tag_true;
  std::size_t time_stamp() const { return stamp; }
  void set_time_stamp(const std::size_t& s) { stamp = s; }
  std::size_t stamp = std::size_t(-1);  // "not stamped yet" for CGAL::Time_stamper
};

// CGAL's default surface-mesher triangulation (Surface_mesh_default_triangulation_3.h), with
// time-stamped vertices and cells.
using creature_kernel =
    CGAL::Robust_circumcenter_traits_3<CGAL::Exact_predicates_inexact_constructions_kernel>;
using creature_triangulation = CGAL::Delaunay_triangulation_3<
    creature_kernel, CGAL::Triangulation_data_structure_3<
                         time_stamped<CGAL::Surface_mesh_vertex_base_3<creature_kernel>>,
                         time_stamped<CGAL::Delaunay_triangulation_cell_base_with_circumcenter_3<
                             creature_kernel, CGAL::Surface_mesh_cell_base_3<creature_kernel>>>>>;

// A unit vector orthogonal to unit d, fixed for each d.
ARGES_CGAL_INLINE Eigen::Vector3d orthogonal(const Eigen::Vector3d& d) {
  const Eigen::Vector3d up =
      std::abs(d.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  return d.cross(up).normalized();
}

// A uniform real in [-1, 1) from the generator, independent of the standard library's
// distributions (which differ between implementations).
ARGES_CGAL_INLINE double symmetric_unit(std::mt19937& g) {
  return static_cast<double>(g()) / 2147483648.0 - 1.0;
}

}  // namespace detail

ARGES_CGAL_INLINE creature make_creature(const creature_options& opt) {
  check_options(opt, "make_creature");
  if (!(opt.body_axes.minCoeff() > 0) || !(opt.body_axes.maxCoeff() <= 10) ||
      std::any_of(opt.placed.begin(), opt.placed.end(), [](const creature_limb& l) {
        return !(l.length >= 0 && l.length <= 5) || !(l.radius >= 0 && l.radius <= 1) ||
               !(l.direction.norm() > 0) || !(l.fin >= 0 && l.fin <= 10) ||
               (l.fin > 0 && !(l.fin_thickness > 0 && l.fin_thickness <= 10)) ||
               !(std::isnan(l.bend) || std::abs(l.bend) <= 2);
      }))
    throw invalid_argument(
        "make_creature: body axes must be in (0, 10], placed limbs of length in [0, 5], "
        "radius in [0, 1], bend in [-2, 2], fin in [0, 10] and fin thickness in (0, 10]");

  detail::creature_field field;
  field.axes = opt.body_radius * opt.body_axes;
  field.blend = opt.blend;
  const double pi = std::numbers::pi;
  const int k = opt.placed.empty() ? opt.limbs : static_cast<int>(opt.placed.size());
  std::mt19937 rng(opt.seed);
  double reach = field.axes.maxCoeff();
  double limb_area = 0;
  for (int i = 0; i < k; ++i) {
    // Fibonacci sphere: evenly spread directions, z from near +1 to near -1.
    const double z = 1.0 - (2.0 * i + 1.0) / k;
    const double phi = i * pi * (3.0 - std::sqrt(5.0));
    Eigen::Vector3d d(std::sqrt(1 - z * z) * std::cos(phi), std::sqrt(1 - z * z) * std::sin(phi),
                      z);
    double base_length = opt.limb_length, radius = opt.limb_radius, bend = opt.bend;
    double fin = 0, fin_thickness = 0;
    if (!opt.placed.empty()) {
      const creature_limb& l = opt.placed[static_cast<std::size_t>(i)];
      d = l.direction.normalized();
      if (l.length > 0) base_length = l.length;
      if (l.radius > 0) radius = l.radius;
      if (!std::isnan(l.bend)) bend = l.bend;
      fin = l.fin;
      fin_thickness = l.fin_thickness;
    }
    const double length = base_length * (1 + opt.jitter * detail::symmetric_unit(rng));
    const double tilt = opt.jitter * detail::symmetric_unit(rng);
    d = (d + tilt * detail::orthogonal(d)).normalized();
    // Where the ray along d leaves the ellipsoid.
    const double exit = 1.0 / d.cwiseQuotient(field.axes).norm();
    const Eigen::Vector3d start = 0.5 * exit * d;
    const Eigen::Vector3d knee = (exit + 0.5 * length) * d;
    const Eigen::Vector3d shin = Eigen::AngleAxisd(bend, detail::orthogonal(d)) * d;
    const Eigen::Vector3d tip = knee + 0.5 * length * shin;
    field.limbs.push_back({start, knee, tip});
    field.radii.push_back(radius);
    reach = std::max(reach, tip.norm() + radius);
    limb_area += 2 * pi * radius * length + 2 * pi * radius * radius;
    detail::creature_field::fin_ellipsoid f;
    if (fin > 0) {
      f.centre = tip + 0.6 * fin * shin;
      const Eigen::Vector3d across = detail::orthogonal(shin);
      f.frame.row(0) = shin;
      f.frame.row(1) = across;
      f.frame.row(2) = shin.cross(across);
      f.axes = {fin, fin, fin_thickness};
      reach = std::max(reach, f.centre.norm() + fin);
      limb_area += 2 * pi * fin * fin;
    }
    field.fins.push_back(f);
  }
  reach += opt.blend;

  // Radius bound of the mesher from the expected area: Delaunay refinement with a radius bound
  // r gives about one vertex per 1.5 r^2 of surface (measured on these shapes, 2k to 50k vertices).
  const Eigen::Vector3d& a = field.axes;
  const double p = 1.6075;  // Thomsen's approximation of the ellipsoid area
  const double body_area = 4 * pi *
                           std::pow((std::pow(a.x() * a.y(), p) + std::pow(a.x() * a.z(), p) +
                                     std::pow(a.y() * a.z(), p)) /
                                        3,
                                    1 / p);
  const double r_bound = std::sqrt((body_area + limb_area) / (1.5 * opt.vertices));

  using tr = detail::creature_triangulation;
  using c2t3 = CGAL::Complex_2_in_triangulation_3<tr>;
  using gt = tr::Geom_traits;
  using point = gt::Point_3;
  auto function = [&field](const point& q) { return field(Eigen::Vector3d(q.x(), q.y(), q.z())); };
  using surface = CGAL::Implicit_surface_3<gt, decltype(function)>;

  // Seeds: surface points along fixed rays from the centre and from each limb's axis, so the
  // mesher finds every part without random shooting.
  tr triangulation;
  std::vector<Eigen::Vector3d> seeds;
  const int rays = 24;
  for (int i = 0; i < rays; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / rays;
    const double phi = i * pi * (3.0 - std::sqrt(5.0));
    const Eigen::Vector3d d(std::sqrt(1 - z * z) * std::cos(phi),
                            std::sqrt(1 - z * z) * std::sin(phi), z);
    seeds.push_back(field.surface_point(Eigen::Vector3d::Zero(), d, 2 * reach));
  }
  for (const auto& l : field.limbs) {
    const Eigen::Vector3d shin = (l[2] - l[1]).normalized();
    seeds.push_back(field.surface_point(l[1], shin, 2 * reach));
    const std::array<Eigen::Vector3d, 3> centres = {0.5 * (l[0] + l[1]), l[1], 0.5 * (l[1] + l[2])};
    for (const auto& centre : centres) {
      const Eigen::Vector3d u = detail::orthogonal(shin);
      const Eigen::Vector3d v = shin.cross(u);
      for (int j = 0; j < 3; ++j) {
        const double angle = 2 * pi * j / 3;
        seeds.push_back(
            field.surface_point(centre, std::cos(angle) * u + std::sin(angle) * v, 2 * reach));
      }
    }
  }
  for (const auto& s : seeds) triangulation.insert(point(s.x(), s.y(), s.z()));

  c2t3 complex(triangulation);
  const surface implicit(function, gt::Sphere_3(CGAL::ORIGIN, 1.21 * reach * reach), 1e-6);
  const CGAL::Surface_mesh_default_criteria_3<tr> criteria(30.0, r_bound, 0.25 * r_bound);
  CGAL::make_surface_mesh(complex, implicit, criteria, CGAL::Manifold_tag(), 0);

  CGAL::Surface_mesh<point> sm;
  CGAL::facets_in_complex_2_to_triangle_mesh(complex, sm);
  creature c;
  c.mesh.V.resize(static_cast<Eigen::Index>(sm.number_of_vertices()), 3);
  for (auto v : sm.vertices()) {
    const point& q = sm.point(v);
    c.mesh.V.row(static_cast<Eigen::Index>(v.idx())) << q.x(), q.y(), q.z();
  }
  c.mesh.F.resize(static_cast<Eigen::Index>(sm.number_of_faces()), 3);
  double volume = 0;  // six times the enclosed volume: its sign is the orientation
  for (auto f : sm.faces()) {
    const auto row = static_cast<Eigen::Index>(f.idx());
    int j = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm))
      c.mesh.F(row, j++) = static_cast<int>(v.idx());
    const Eigen::Vector3d x = c.mesh.V.row(c.mesh.F(row, 0));
    const Eigen::Vector3d y = c.mesh.V.row(c.mesh.F(row, 1));
    const Eigen::Vector3d w = c.mesh.V.row(c.mesh.F(row, 2));
    volume += x.dot(y.cross(w));
  }
  if (volume < 0) c.mesh.F.col(1).swap(c.mesh.F.col(2));

  c.labels.resize(static_cast<std::size_t>(c.mesh.F.rows()));
  for (Eigen::Index f = 0; f < c.mesh.F.rows(); ++f) {
    const Eigen::Vector3d centroid = (c.mesh.V.row(c.mesh.F(f, 0)) + c.mesh.V.row(c.mesh.F(f, 1)) +
                                      c.mesh.V.row(c.mesh.F(f, 2))) /
                                     3.0;
    c.labels[static_cast<std::size_t>(f)] = field.part(centroid);
  }
  for (std::size_t i = 0; i < field.limbs.size(); ++i) {
    const auto& l = field.limbs[i];
    const Eigen::Vector3d shin = (l[2] - l[1]).normalized();
    const auto& f = field.fins[i];
    c.tips.push_back(f.axes.minCoeff() > 0 ? Eigen::Vector3d(f.centre + f.axes.x() * shin)
                                           : Eigen::Vector3d(l[2] + field.radii[i] * shin));
  }
  return c;
}

}  // namespace arges
