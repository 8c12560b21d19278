// arges/graph/part_geometry.ipp: the definitions of part_geometry.hpp. Included by
// part_geometry.hpp when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "arges/error.hpp"
#include "arges/graph/part_geometry.hpp"

namespace arges {

namespace detail {

// Accumulates the tetrahedron moments of the triangles of a closed surface.
template <class Positions, class Triangles>
volume_moments compute_volume_moments(const Positions& p, const Triangles& tris,
                                      const Eigen::Vector3d& r) {
  double v_sum = 0;
  Eigen::Vector3d m1 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d m2 = Eigen::Matrix3d::Zero();
  for (const auto& t : tris) {
    const Eigen::Vector3d a = p[t[0]] - r, b = p[t[1]] - r, c = p[t[2]] - r;
    const double v = a.dot(b.cross(c)) / 6.0;
    const Eigen::Vector3d s = a + b + c;
    v_sum += v;
    m1 += v / 4.0 * s;
    m2 +=
        v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  volume_moments m;
  m.volume = v_sum;
  if (!(v_sum > 0)) return m;  // a flat or inverted part: no centroid, no axes
  const Eigen::Vector3d mean = m1 / v_sum;
  m.centroid = r + mean;
  m.covariance = m2 / v_sum - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m.covariance);
  for (int k = 0; k < 3; ++k) {
    m.principal_values[k] = std::max(0.0, eig.eigenvalues()[2 - k]);
    m.principal_axes.col(k) = eig.eigenvectors().col(2 - k);
  }
  return m;
}

// Closes part `label` by fans over its boundary loops (see the header comment).
ARGES_INLINE part_geometry cap_part(const topology& t, std::span<const int> labels, int label,
                                    const std::vector<index_t>& part_faces,
                                    std::vector<index_t>& local) {
  part_geometry g;
  g.label = label;
  // Compact vertex numbering in order of first use by the part's faces.
  std::vector<index_t> used;
  for (index_t f : part_faces)
    for (index_t v : t.faces[f])
      if (local[v] < 0) {
        local[v] = static_cast<index_t>(used.size());
        used.push_back(v);
      }
  g.positions.reserve(used.size() + 8);
  for (index_t v : used) g.positions.push_back(t.positions[v]);
  g.mesh_vertices = used;
  g.triangles.reserve(part_faces.size() + 64);
  // Boundary half-edges a -> b (as the part's face traverses them), bucketed by a.
  std::vector<std::array<index_t, 2>> boundary;
  for (index_t f : part_faces) {
    const auto& q = t.faces[f];
    g.triangles.push_back({local[q[0]], local[q[1]], local[q[2]]});
    g.area += t.face_areas[f];
    for (int k = 0; k < 3; ++k)
      if (labels[static_cast<std::size_t>(t.face_neighbors[f][k])] != label)
        boundary.push_back({local[q[k]], local[q[(k + 1) % 3]]});
  }
  g.surface_triangles = g.triangles.size();
  std::sort(boundary.begin(), boundary.end());
  std::vector<char> done(boundary.size(), 0);
  auto next_from = [&](index_t a) -> std::ptrdiff_t {
    // The first unused half-edge leaving a: at a pinch vertex (two loops through it) any
    // pairing closes the loops, and taking the first keeps the choice deterministic.
    auto it = std::lower_bound(boundary.begin(), boundary.end(), std::array<index_t, 2>{a, -1});
    for (; it != boundary.end() && (*it)[0] == a; ++it)
      if (!done[static_cast<std::size_t>(it - boundary.begin())]) return it - boundary.begin();
    return -1;
  };
  std::vector<std::array<index_t, 2>> loop;
  for (std::size_t start = 0; start < boundary.size(); ++start) {
    if (done[start]) continue;
    loop.clear();
    std::ptrdiff_t h = static_cast<std::ptrdiff_t>(start);
    while (h >= 0) {
      done[static_cast<std::size_t>(h)] = 1;
      loop.push_back(boundary[static_cast<std::size_t>(h)]);
      h = next_from(boundary[static_cast<std::size_t>(h)][1]);
    }
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    double length = 0;
    for (const auto& [a, b] : loop) {
      const double l = (g.positions[a] - g.positions[b]).norm();
      c += l * 0.5 * (g.positions[a] + g.positions[b]);
      length += l;
    }
    const auto centre = static_cast<index_t>(g.positions.size());
    g.positions.push_back(c / length);
    // The part traverses a -> b, so the cap traverses b -> a: the closed surface stays oriented.
    for (const auto& [a, b] : loop) g.triangles.push_back({b, a, centre});
    ++g.loop_count;
  }
  for (index_t v : used) local[v] = -1;
  return g;
}

}  // namespace detail

ARGES_INLINE segmented_geometry make_part_geometry(const topology& t, std::span<const int> labels) {
  if (labels.size() != t.face_count())
    throw invalid_argument("part geometry: " + std::to_string(labels.size()) + " labels for " +
                           std::to_string(t.face_count()) + " faces");
  int k = 0;
  for (std::size_t f = 0; f < labels.size(); ++f) {
    if (labels[f] < 0)
      throw invalid_argument("part geometry: face " + std::to_string(f) + " has label " +
                             std::to_string(labels[f]) + " (labels are 0 = core, 1..k)");
    k = std::max(k, labels[f]);
  }
  std::vector<std::vector<index_t>> faces(static_cast<std::size_t>(k) + 1);
  for (std::size_t f = 0; f < labels.size(); ++f)
    faces[static_cast<std::size_t>(labels[f])].push_back(static_cast<index_t>(f));
  for (int l = 0; l <= k; ++l)
    if (faces[static_cast<std::size_t>(l)].empty())
      throw invalid_argument("part geometry: label " + std::to_string(l) + " has no face (labels " +
                             "must be 0..k without gaps, 0 = core)");

  segmented_geometry s;
  const Eigen::Vector3d r = t.bounding_box.center();
  s.object.moments = detail::compute_volume_moments(t.positions, t.faces, r);
  s.object.area = t.area;
  if (!(s.object.moments.volume > 0))
    throw invalid_argument("part geometry: the mesh encloses no positive volume (inward normals?)");
  for (const auto& p : t.positions)
    s.object.radius = std::max(s.object.radius, (p - s.object.moments.centroid).norm());

  std::vector<index_t> local(t.vertex_count(), -1);
  double sum = 0;
  for (int l = 0; l <= k; ++l) {
    s.parts.push_back(detail::cap_part(t, labels, l, faces[static_cast<std::size_t>(l)], local));
    auto& g = s.parts.back();
    g.moments = detail::compute_volume_moments(g.positions, g.triangles, r);
    sum += g.moments.volume;
  }
  s.capping_error = std::abs(sum - s.object.moments.volume) / s.object.moments.volume;
  return s;
}

}  // namespace arges
