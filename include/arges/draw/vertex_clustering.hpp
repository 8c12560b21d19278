// arges/draw/vertex_clustering.hpp: a mesh simplified for a picture by vertex clustering
// (Rossignac and Borrel 1993).
//
// The bounding box is cut into cubic cells, `cells` along its longest side; the vertices of a
// cell become one, at their mean; a face whose three vertices fall in three cells is kept with
// its part label, the others vanish, and of faces with the same three cells one is kept (the
// first, by face order); so does a face the clustering turned over (a fold). One pass, linear in the mesh, deterministic, and every part keeps its
// label: what a page of pictures needs, where 30k faces drawn as SVG paths would weigh 2 MB per
// object and a picture of 240 pixels shows no more than about 60 cells across. The result need
// not be a manifold (two sheets may meet at a cell), which the drawing does not mind; it is not
// meant for geometry.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "arges/draw/orthographic_svg.hpp"

namespace arges {

/// `m` with its vertices clustered in cells of 1/`cells` of its bounding box's longest side
/// (see the header comment); `m` itself when it has no faces or `cells` < 2.
inline picture_mesh cluster_vertices(const picture_mesh& m, int cells) {
  if (m.faces.empty() || cells < 2) return m;
  const Eigen::AlignedBox3d box = m.bounding_box();
  const double side = std::max(box.sizes().maxCoeff(), 1e-300) / cells;
  const auto cell_of = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d c = ((p - box.min()) / side).array().floor();
    const auto clamp = [&](double x) {
      return static_cast<std::uint64_t>(std::clamp(x, 0.0, static_cast<double>(cells)));
    };
    return (clamp(c[0]) * (cells + 1) + clamp(c[1])) * (cells + 1) + clamp(c[2]);
  };
  picture_mesh out;
  std::unordered_map<std::uint64_t, index_t> cell_vertex;
  std::vector<index_t> vertex(m.positions.size());
  std::vector<int> members;
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const auto [it, fresh] =
        cell_vertex.emplace(cell_of(m.positions[v]), static_cast<index_t>(out.positions.size()));
    if (fresh) {
      out.positions.push_back(Eigen::Vector3d::Zero());
      members.push_back(0);
    }
    vertex[v] = it->second;
    out.positions[static_cast<std::size_t>(it->second)] += m.positions[v];
    ++members[static_cast<std::size_t>(it->second)];
  }
  for (std::size_t c = 0; c < out.positions.size(); ++c) out.positions[c] /= members[c];
  // A face is known by its three cells, smallest first, orientation kept.
  struct key_hash {
    std::size_t operator()(const std::array<index_t, 3>& k) const {
      std::uint64_t h = 1469598103934665603ull;
      for (const index_t x : k) h = (h ^ static_cast<std::uint64_t>(x)) * 1099511628211ull;
      return static_cast<std::size_t>(h);
    }
  };
  std::unordered_map<std::array<index_t, 3>, char, key_hash> seen;
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const auto& q = m.faces[f];
    std::array<index_t, 3> c = {vertex[static_cast<std::size_t>(q[0])],
                                vertex[static_cast<std::size_t>(q[1])],
                                vertex[static_cast<std::size_t>(q[2])]};
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
    // A face the clustering turned over is a fold of the surface: drawn, it would show its
    // back, and its neighbours cover the place.
    const auto normal = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& d) { return (b - a).cross(d - a); };
    const auto at = [&](index_t v) -> const Eigen::Vector3d& {
      return out.positions[static_cast<std::size_t>(v)];
    };
    if (normal(at(c[0]), at(c[1]), at(c[2]))
            .dot(normal(m.positions[q[0]], m.positions[q[1]], m.positions[q[2]])) <= 0)
      continue;
    std::array<index_t, 3> key = c;
    std::rotate(key.begin(), std::min_element(key.begin(), key.end()), key.end());
    if (!seen.emplace(key, 0).second) continue;
    out.faces.push_back(c);
    if (!m.labels.empty()) out.labels.push_back(m.labels[f]);
  }
  return out;
}

}  // namespace arges
