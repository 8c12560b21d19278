// tests/shapes.hpp: small meshes the tests build themselves, and the mesh-concept archetype.
#pragma once

#include <Eigen/Geometry>
#include <arges/mesh/eigen_mesh.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace arges::test {

/// The archetype of `triangle_mesh`: exactly the four members the concept asks for, nothing
/// more. An algorithm that compiles with it needs nothing else of a user's mesh.
struct archetype_mesh {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::size_t vertex_count() const { return points.size(); }
  std::size_t face_count() const { return triangles.size(); }
  Eigen::Vector3d position(std::size_t v) const { return points[v]; }
  std::array<std::size_t, 3> face(std::size_t f) const { return triangles[f]; }
};
static_assert(triangle_mesh<archetype_mesh>);

inline archetype_mesh to_archetype(const eigen_mesh& m) {
  archetype_mesh a;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) a.points.push_back(m.V.row(v).transpose());
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    a.triangles.push_back({static_cast<std::size_t>(m.F(f, 0)), static_cast<std::size_t>(m.F(f, 1)),
                           static_cast<std::size_t>(m.F(f, 2))});
  return a;
}

/// The mesh of `points` and `triangles` (vertex indices).
template <class Index>
eigen_mesh mesh_of(const std::vector<Eigen::Vector3d>& points,
                   const std::vector<std::array<Index, 3>>& triangles) {
  eigen_mesh m;
  m.V.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i)
    m.V.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  m.F.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t i = 0; i < triangles.size(); ++i)
    m.F.row(static_cast<Eigen::Index>(i)) << triangles[i][0], triangles[i][1], triangles[i][2];
  return m;
}

/// Unit icosphere: the icosahedron with each face split into 4, `levels` times, projected to
/// the sphere. 10 * 4^levels + 2 vertices, 20 * 4^levels faces.
inline eigen_mesh icosphere(int levels) {
  const double p = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> v = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0},
                                    {0, -1, p}, {0, 1, p}, {0, -1, -p}, {0, 1, -p},
                                    {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
  for (auto& x : v) x.normalize();
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size() - 1);
    };
    std::vector<std::array<int, 3>> g;
    for (const auto& t : f) {
      const int a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
      g.push_back({t[0], a, c});
      g.push_back({t[1], b, a});
      g.push_back({t[2], c, b});
      g.push_back({a, b, c});
    }
    f = std::move(g);
  }
  return mesh_of(v, f);
}

/// A closed vessel: the surface of revolution about z of a cup's wall, `wall` thick, with an
/// outer radius 1 and height `height`: the inner bottom, the inner wall, a round rim, the outer
/// wall and the outer bottom, `around` segments around and about `wall / 2` along the profile.
inline eigen_mesh vessel(double height = 1.6, double wall = 0.06, int around = 64) {
  std::vector<Eigen::Vector2d> profile;  // (r, z) from the inner bottom's centre to the outer's
  const double step = wall / 2, inner = 1 - wall;
  const auto line = [&](Eigen::Vector2d a, Eigen::Vector2d b) {
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int i = 0; i < n; ++i) profile.push_back(a + (b - a) * (static_cast<double>(i) / n));
  };
  line({0, wall}, {inner, wall});
  line({inner, wall}, {inner, height});
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < 8; ++i) {  // the rim: a half circle from the inner wall to the outer
    const double a = pi - pi * i / 8;
    profile.push_back({1 - wall / 2 + wall / 2 * std::cos(a), height + wall / 2 * std::sin(a)});
  }
  line({1, height}, {1, 0});
  line({1, 0}, {0, 0});
  profile.push_back({0, 0});
  // Vertices: the two poles (profile's ends on the axis) and a ring per inner profile point.
  const int rings = static_cast<int>(profile.size()) - 2;
  std::vector<Eigen::Vector3d> v{{0, 0, profile.front().y()}};
  for (int k = 1; k <= rings; ++k)
    for (int j = 0; j < around; ++j) {
      const double a = 2 * pi * j / around;
      v.push_back({profile[k].x() * std::cos(a), profile[k].x() * std::sin(a), profile[k].y()});
    }
  v.push_back({0, 0, profile.back().y()});
  const auto ring = [&](int k, int j) { return 1 + (k - 1) * around + (j % around); };
  const int last = static_cast<int>(v.size()) - 1;
  std::vector<std::array<int, 3>> f;
  // Seen from the inside of the cup the inner bottom faces up (+z): counter-clockwise from above.
  for (int j = 0; j < around; ++j) f.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int k = 1; k < rings; ++k)
    for (int j = 0; j < around; ++j) {
      f.push_back({ring(k, j), ring(k + 1, j), ring(k + 1, j + 1)});
      f.push_back({ring(k, j), ring(k + 1, j + 1), ring(k, j + 1)});
    }
  for (int j = 0; j < around; ++j) f.push_back({last, ring(rings, j + 1), ring(rings, j)});
  return mesh_of(v, f);
}

/// A torus about the axis `axis` through `centre`: major radius `R`, minor radius `r`,
/// `around` x `section` quads split in two, oriented outward.
inline eigen_mesh torus(double R, double r,
                        const Eigen::Vector3d& centre = Eigen::Vector3d::Zero(),
                        const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ(),
                        int around = 96, int section = 24) {
  const double pi = 3.14159265358979323846;
  const Eigen::Vector3d w = axis.normalized();
  const Eigen::Vector3d u = w.unitOrthogonal(), v = w.cross(u);
  eigen_mesh m;
  m.V.resize(static_cast<Eigen::Index>(around) * section, 3);
  m.F.resize(2 * static_cast<Eigen::Index>(around) * section, 3);
  const auto id = [&](int i, int j) { return (i % around) * section + (j % section); };
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < section; ++j) {
      const double a = 2 * pi * i / around, b = 2 * pi * j / section;
      const Eigen::Vector3d radial = std::cos(a) * u + std::sin(a) * v;
      const Eigen::Vector3d p = centre + (R + r * std::cos(b)) * radial + r * std::sin(b) * w;
      m.V.row(id(i, j)) = p.transpose();
    }
  Eigen::Index f = 0;
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < section; ++j) {
      m.F.row(f++) << id(i, j), id(i + 1, j), id(i + 1, j + 1);
      m.F.row(f++) << id(i, j), id(i + 1, j + 1), id(i, j + 1);
    }
  return m;
}

/// `m` moved by a rigid rotation (random axis, fixed seed), uniform scale and translation.
inline eigen_mesh transformed(const eigen_mesh& m, double scale, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n;
  const Eigen::Quaterniond q = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
  eigen_mesh r = m;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
    r.V.row(v) = (scale * (q * m.V.row(v).transpose()) + Eigen::Vector3d(0.3, -2, 5)).transpose();
  return r;
}

/// `m` with every vertex moved by Gaussian noise, `share` of the mean edge length in each
/// coordinate (fixed seed): a scan's noise.
inline eigen_mesh noisy(const eigen_mesh& m, double share, unsigned seed = 5) {
  double length = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) length += (m.V.row(m.F(f, k)) - m.V.row(m.F(f, (k + 1) % 3))).norm();
  length /= 3.0 * static_cast<double>(m.F.rows());
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, share * length);
  eigen_mesh r = m;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
    for (int k = 0; k < 3; ++k) r.V(v, k) += n(rng);
  return r;
}

/// `m` with its vertices and faces renumbered by a random permutation (fixed seed).
/// `perm[old] = new` for vertices is returned through `vertex_map`.
inline eigen_mesh renumbered(const eigen_mesh& m, std::vector<int>* vertex_map = nullptr,
                             std::vector<int>* face_map = nullptr, unsigned seed = 11) {
  std::mt19937 rng(seed);
  std::vector<int> pv(static_cast<std::size_t>(m.V.rows())), pf(static_cast<std::size_t>(m.F.rows()));
  for (std::size_t i = 0; i < pv.size(); ++i) pv[i] = static_cast<int>(i);
  for (std::size_t i = 0; i < pf.size(); ++i) pf[i] = static_cast<int>(i);
  std::shuffle(pv.begin(), pv.end(), rng);
  std::shuffle(pf.begin(), pf.end(), rng);
  eigen_mesh r = m;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) r.V.row(pv[static_cast<std::size_t>(v)]) = m.V.row(v);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      r.F(pf[static_cast<std::size_t>(f)], k) = pv[static_cast<std::size_t>(m.F(f, (k + f) % 3))];
  if (vertex_map) *vertex_map = pv;
  if (face_map) *face_map = pf;
  return r;
}

}  // namespace arges::test
