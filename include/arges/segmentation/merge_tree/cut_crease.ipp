// arges/segmentation/merge_tree/cut_crease.ipp: the definitions of cut_crease.hpp. Included by
// cut_crease.hpp when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <algorithm>
#include <stdexcept>

#include "arges/geodesic/dijkstra.hpp"
#include "arges/segmentation/merge_tree/cut_crease.hpp"

namespace arges {

ARGES_INLINE cut_crease_measure cut_crease(const topology& t, std::span<const int> owner,
                                           int part, std::span<const double> angles,
                                           double radius) {
  if (owner.size() != t.face_count() || angles.size() != t.edge_count())
    throw std::invalid_argument("cut_crease: owner or angles of another count than the mesh's");
  cut_crease_measure m;
  std::vector<index_t> sources;
  for (std::size_t e = 0; e < t.edge_count(); ++e) {
    const auto [f0, f1] = t.edge_faces[e];
    const bool a = owner[f0] == part, b = owner[f1] == part;
    if (a == b || (a ? owner[f1] : owner[f0]) >= 0) continue;
    m.length += t.edge_length[e];
    sources.push_back(t.edge_vertices[e][0]);
    sources.push_back(t.edge_vertices[e][1]);
  }
  if (m.length == 0) return m;
  std::sort(sources.begin(), sources.end());
  sources.erase(std::unique(sources.begin(), sources.end()), sources.end());
  dijkstra_search<> search(t);
  search.run(sources, radius);
  double turn = 0;
  for (index_t u : search.settled())
    for (index_t slot = t.vertex_offsets[u]; slot < t.vertex_offsets[u + 1]; ++slot) {
      const index_t v = t.neighbors[slot];
      if (v < u || search.distance(v) > radius) continue;  // each band edge once
      const index_t e = t.neighbor_edge[slot];
      if (angles[e] >= 0) continue;
      const double l = t.edge_length[e];
      const double slope = (search.distance(u) - search.distance(v)) / l;
      turn += -angles[e] * l * std::max(0.0, 1 - slope * slope);
    }
  m.concavity = turn / m.length;
  return m;
}

}  // namespace arges
