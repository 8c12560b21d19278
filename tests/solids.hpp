// tests/solids.hpp: solids with known parts (an ellipsoid and its two end caps, unions of grid
// cells such as a cube and an L-solid) and the checks of a part's CRSP descriptor against its
// definition, shared by the tests of the ARG (test_cgal_graph) and of the attributes
// (test_cgal_attributes).
#pragma once

#include <doctest/doctest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/squared_distance_3.h>

#include <arges/cgal/attributes/crsp.hpp>
#include <arges/graph/build_arg.hpp>
#include <arges/graph/part_geometry.hpp>
#include <arges/mesh/topology.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include "shapes.hpp"

namespace arges::test {

// `m` with every vertex mapped by `f`.
inline eigen_mesh mapped(const eigen_mesh& m, const std::function<Eigen::Vector3d(Eigen::Vector3d)>& f) {
  eigen_mesh r = m;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) r.V.row(v) = f(m.V.row(v).transpose()).transpose();
  return r;
}

inline eigen_mesh ellipsoid(double a, double b, double c, int levels = 4) {
  return mapped(arges::test::icosphere(levels), [=](Eigen::Vector3d p) {
    return Eigen::Vector3d(a * p.x(), b * p.y(), c * p.z());
  });
}

// The boundary of a union of grid cells (cells of side 1 / n in [0, nx/n] x ...), two
// triangles per exposed cell face, outward. A closed 2-manifold when no two cells touch along
// an edge or a vertex only.
inline eigen_mesh voxels(int nx, int ny, int nz, int n, const std::function<bool(int, int, int)>& filled) {
  auto in = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && filled(i, j, k);
  };
  std::vector<int> index(static_cast<std::size_t>((nx + 1) * (ny + 1) * (nz + 1)), -1);
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> tris;
  auto vertex = [&](std::array<int, 3> g) {
    int& id = index[static_cast<std::size_t>((g[0] * (ny + 1) + g[1]) * (nz + 1) + g[2])];
    if (id < 0) {
      id = static_cast<int>(points.size());
      points.emplace_back(g[0] / double(n), g[1] / double(n), g[2] / double(n));
    }
    return id;
  };
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        if (!in(i, j, k)) continue;
        for (int axis = 0; axis < 3; ++axis)
          for (int s : {-1, 1}) {
            std::array<int, 3> nb{i, j, k};
            nb[static_cast<std::size_t>(axis)] += s;
            if (in(nb[0], nb[1], nb[2])) continue;
            const auto b = static_cast<std::size_t>((axis + 1) % 3);
            const auto c = static_cast<std::size_t>((axis + 2) % 3);
            std::array<int, 4> q{};
            const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            for (int t = 0; t < 4; ++t) {
              std::array<int, 3> g{i, j, k};
              g[static_cast<std::size_t>(axis)] += s > 0 ? 1 : 0;
              g[b] += corner[t][0];
              g[c] += corner[t][1];
              q[static_cast<std::size_t>(t)] = vertex(g);
            }
            if (s < 0) std::swap(q[1], q[3]);
            tris.push_back({q[0], q[1], q[2]});
            tris.push_back({q[0], q[2], q[3]});
          }
      }
  return arges::test::mesh_of(points, tris);
}

inline eigen_mesh cube(int n = 4) {
  return voxels(n, n, n, n, [](int, int, int) { return true; });
}

// Three unit cubes: the 2 x 2 x 1 slab without the cell (1, 1).
inline eigen_mesh l_solid(int n = 4) {
  return voxels(2 * n, 2 * n, n, n, [n](int i, int j, int) { return i < n || j < n; });
}

// One label per face from its centroid.
inline std::vector<int> label_faces(const eigen_mesh& m, const std::function<int(Eigen::Vector3d)>& f) {
  std::vector<int> labels(static_cast<std::size_t>(m.F.rows()));
  for (Eigen::Index i = 0; i < m.F.rows(); ++i) {
    const Eigen::Vector3d c =
        (m.V.row(m.F(i, 0)) + m.V.row(m.F(i, 1)) + m.V.row(m.F(i, 2))).transpose() / 3.0;
    labels[static_cast<std::size_t>(i)] = f(c);
  }
  return labels;
}

// The ellipsoid (3, 2, 1) with two protrusions: x > 1.8 and x < -2.2 (asymmetric, so that the
// core's principal axes are well defined and distinct from the protrusions').
struct segmented {
  eigen_mesh mesh;
  std::vector<int> labels;
};
inline segmented segmented_ellipsoid() {
  segmented s{ellipsoid(3, 2, 1), {}};
  s.labels = label_faces(s.mesh, [](Eigen::Vector3d c) {
    return c.x() > 1.8 ? 1 : c.x() < -2.2 ? 2 : 0;
  });
  return s;
}

template <std::size_t N>
inline double max_difference(const std::array<double, N>& a, const std::array<double, N>& b) {
  double d = 0;
  for (std::size_t i = 0; i < N; ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}


inline double l1(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d += std::abs(a[i] - b[i]);
  return d;
}

inline double l1(const std::vector<double>& a) { return l1(a, std::vector<double>(a.size(), 0.0)); }

inline std::vector<double> crsp_of(const eigen_mesh& m, const arges::attributes::crsp& c = {}) {
  const std::vector<int> labels(static_cast<std::size_t>(m.F.rows()), 0);
  return arges::build_arg(arges::make_topology(m), labels, c).unary[0];
}

// Checks the CRSP descriptor `d` (default options: 24 shells, 16 degrees, two frames) of the
// closed part `p` against what its definition implies, computed here without the descriptor:
// from the part's area centroid c and the mean distance r of its surface from c (area-weighted
// over triangle centroids), the shells are [k, k + 1) 2.5 r / 24. A shell inside the largest
// ball about c in the solid (its radius: the distance from c to the nearest triangle) is all
// inside along every ray: its function is 1, whose expansion is sqrt(4 pi) Y_00, so degree 0
// is sqrt(4 pi) and every other degree 0 in both frames. A shell beyond the farthest vertex is
// all outside: every value 0. Returns the number of full shells (> 0 for a useful check).
inline int check_crsp_shells(const std::vector<double>& d, const arges::part_geometry& p) {
  using kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  constexpr int spheres = 24, degrees = 16;
  REQUIRE(d.size() == std::size_t{2 * spheres * degrees});
  const auto& x = p.positions;
  double area = 0, mean = 0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& t : p.triangles) {
    const double a = 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm();
    area += a;
    c += a * (x[t[0]] + x[t[1]] + x[t[2]]) / 3.0;
  }
  c /= area;
  double inner = std::numeric_limits<double>::infinity(), outer = 0;
  const kernel::Point_3 centre(c.x(), c.y(), c.z());
  for (const auto& t : p.triangles) {
    const double a = 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm();
    mean += a * ((x[t[0]] + x[t[1]] + x[t[2]]) / 3.0 - c).norm();
    const auto point = [&](arges::index_t v) {
      return kernel::Point_3(x[v].x(), x[v].y(), x[v].z());
    };
    inner =
        std::min(inner, std::sqrt(CGAL::to_double(CGAL::squared_distance(
                            centre, kernel::Triangle_3(point(t[0]), point(t[1]), point(t[2]))))));
    for (arges::index_t v : t) outer = std::max(outer, (x[v] - c).norm());
  }
  mean /= area;
  const double shell = 2.5 * mean / spheres;
  int full = 0;
  for (int k = 0; k < spheres; ++k) {
    const bool inside = (k + 1) * shell<inner, outside = k * shell> outer;
    full += inside;
    if (!inside && !outside) continue;
    CAPTURE(k);
    for (int frame = 0; frame < 2; ++frame)
      for (int l = 0; l < degrees; ++l) {
        const double value = d[static_cast<std::size_t>((frame * spheres + k) * degrees + l)];
        if (inside && l == 0)
          CHECK(value == doctest::Approx(std::sqrt(4 * std::numbers::pi)).epsilon(1e-9));
        else
          CHECK(std::abs(value) < 1e-9);
      }
  }
  return full;
}

// The share of a CRSP descriptor's L1 norm in the degrees above 0: small for a round solid,
// large for an elongated one.
inline double anisotropy(const std::vector<double>& d) {
  double round = 0, rest = 0;
  for (std::size_t i = 0; i < d.size(); ++i) (i % 16 == 0 ? round : rest) += std::abs(d[i]);
  return rest / (round + rest);
}


}  // namespace arges::test
