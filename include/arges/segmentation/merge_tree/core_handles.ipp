// arges/segmentation/merge_tree/core_handles.ipp: the definitions of core_handles.hpp. Included by
// core_handles.hpp when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>
#include <vector>

#include "arges/geodesic/iso_contour.hpp"
#include "arges/segmentation/merge_tree/core_handles.hpp"

namespace arges {

namespace detail {

// The vertex graph's search from both ends of `edge` that crosses no edge marked in `cut`:
// true when the two ends are joined (the cut does not separate them). `mark_a`, `mark_b` are
// per-vertex stamps, `stamp` new for this call.
inline bool joined_around(const topology& t, const std::vector<char>& cut, index_t edge,
                          std::vector<int>& mark_a, std::vector<int>& mark_b, int stamp,
                          std::vector<index_t>& qa, std::vector<index_t>& qb) {
  const index_t a = t.edge_vertices[edge][0], b = t.edge_vertices[edge][1];
  qa.assign(1, a);
  qb.assign(1, b);
  mark_a[a] = stamp;
  mark_b[b] = stamp;
  std::size_t ia = 0, ib = 0;
  // One vertex of a side: -1 when that side has run out, 1 when it meets the other.
  const auto step = [&](std::vector<index_t>& q, std::size_t& i, std::vector<int>& mine,
                        const std::vector<int>& other) {
    if (i >= q.size()) return -1;
    const index_t v = q[i++];
    for (index_t s = t.vertex_offsets[v]; s < t.vertex_offsets[v + 1]; ++s) {
      if (cut[t.neighbor_edge[s]]) continue;
      const index_t w = t.neighbors[s];
      if (other[w] == stamp) return 1;
      if (mine[w] != stamp) {
        mine[w] = stamp;
        q.push_back(w);
      }
    }
    return 0;
  };
  while (true) {
    if (const int r = step(qa, ia, mark_a, mark_b)) return r > 0;
    if (const int r = step(qb, ib, mark_b, mark_a)) return r > 0;
  }
}

}  // namespace detail

ARGES_INLINE std::vector<core_handle> core_handles(const topology& t, std::span<const double> pf,
                                                   std::span<const char> in_part,
                                                   const handle_options& opt) {
  std::vector<core_handle> found;
  const std::size_t nf = t.face_count(), nv = t.vertex_count();
  std::vector<char> core_vertex(nv, 0);
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t f = 0; f < nf; ++f)
    if (!in_part[f])
      for (index_t v : t.faces[f]) {
        core_vertex[v] = 1;
        lo = std::min(lo, pf[v]);
        hi = std::max(hi, pf[v]);
      }
  if (opt.levels < 2 || !(hi > lo)) return found;

  // The meridians: short loops of the levels, in the core, that do not cut the surface.
  std::vector<char> cut(t.edge_count(), 0);
  std::vector<int> mark_a(nv, 0), mark_b(nv, 0);
  std::vector<index_t> qa, qb;
  int stamp = 0;
  std::vector<std::vector<index_t>> meridians;
  for (int k = 1; k < opt.levels; ++k) {
    const auto loops = iso_contours(t, pf, lo + (hi - lo) * k / opt.levels);
    double longest = 0;
    for (const auto& l : loops) longest = std::max(longest, l.perimeter);
    for (const auto& l : loops) {
      if (l.edges.empty() || !(l.perimeter < opt.ratio * longest)) continue;
      const bool in_core = std::all_of(l.edges.begin(), l.edges.end(), [&](index_t e) {
        return !in_part[t.edge_faces[e][0]] && !in_part[t.edge_faces[e][1]];
      });
      if (!in_core) continue;
      for (index_t e : l.edges) cut[e] = 1;
      const bool meridian =
          detail::joined_around(t, cut, l.edges[0], mark_a, mark_b, ++stamp, qa, qb);
      for (index_t e : l.edges) cut[e] = 0;
      if (meridian) meridians.push_back(l.edges);
    }
  }
  if (meridians.size() < 2) return found;

  // The core cut along every meridian: its pieces over the vertex graph.
  for (const auto& m : meridians)
    for (index_t e : m) cut[e] = 1;
  std::vector<int> piece(nv, -1);
  std::vector<double> area;
  for (std::size_t s = 0; s < nv; ++s) {
    if (piece[s] >= 0 || !core_vertex[s]) continue;
    const int id = static_cast<int>(area.size());
    area.push_back(0);
    piece[s] = id;
    qa.assign(1, static_cast<index_t>(s));
    for (std::size_t i = 0; i < qa.size(); ++i) {
      const index_t v = qa[i];
      area[id] += t.vertex_areas[v];
      for (index_t slot = t.vertex_offsets[v]; slot < t.vertex_offsets[v + 1]; ++slot) {
        const index_t w = t.neighbors[slot];
        if (cut[t.neighbor_edge[slot]] || piece[w] >= 0 || !core_vertex[w]) continue;
        piece[w] = id;
        qa.push_back(w);
      }
    }
  }
  const int pieces = static_cast<int>(area.size());
  const int body = static_cast<int>(std::max_element(area.begin(), area.end()) - area.begin());
  // Slices joined across a meridian are one handle (union-find over the pieces).
  std::vector<int> parent(static_cast<std::size_t>(pieces));
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<char> slice(static_cast<std::size_t>(pieces), 0);
  for (const auto& m : meridians)
    for (index_t e : m) {
      const int a = piece[t.edge_vertices[e][0]], b = piece[t.edge_vertices[e][1]];
      if (a < 0 || b < 0) continue;
      slice[a] |= a != body;
      slice[b] |= b != body;
      if (a != body && b != body) parent[root(a)] = root(b);
    }
  std::vector<double> handle_area(static_cast<std::size_t>(pieces), 0.0);
  for (int p = 0; p < pieces; ++p)
    if (slice[p]) handle_area[root(p)] += area[p];
  std::vector<int> handle_of(static_cast<std::size_t>(pieces), -1);
  for (int p = 0; p < pieces; ++p) {
    const double share = handle_area[p] / t.area;
    if (!slice[p] || root(p) != p || share < opt.min_area || share > opt.max_area) continue;
    handle_of[p] = static_cast<int>(found.size());
    found.emplace_back();
  }
  // A face is the handle's when two of its vertices are.
  for (std::size_t f = 0; f < nf; ++f) {
    if (in_part[f]) continue;
    const auto& q = t.faces[f];
    const auto of = [&](index_t v) {
      return piece[v] >= 0 && slice[piece[v]] ? handle_of[root(piece[v])] : -1;
    };
    const int a = of(q[0]), b = of(q[1]), c = of(q[2]);
    const int h = (a >= 0 && (a == b || a == c)) ? a : (b >= 0 && b == c) ? b : -1;
    if (h < 0) continue;
    auto& handle = found[static_cast<std::size_t>(h)];
    handle.faces.push_back(static_cast<index_t>(f));
    for (index_t v : q)
      if (handle.top < 0 || pf[v] > pf[handle.top]) handle.top = v;
  }
  std::erase_if(found, [](const core_handle& h) { return h.faces.empty(); });
  return found;
}

}  // namespace arges
