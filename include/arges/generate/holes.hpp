// arges/generate/holes.hpp: seeded holes cut into a closed mesh, as scans and cut-outs leave them:
// the test data of the hole repair (cgal/repair.hpp), never a step of the method.
//
// Each hole is a geodesic disc: the faces nearest to a centre vertex (Dijkstra over the edges,
// a face at the largest distance of its corners), added one by one until the disc's boundary
// has the drawn number of edges (6 to 60 by default) or its area reaches
// `max_area_fraction` of the surface (so that a 60-edge hole does not take half of a coarse
// mesh), or until one more face would make it deeper than a hemisphere: an area above twice
// that of a flat disc of its boundary's length L, L^2 / (2 pi). A disc grown at the tip of a
// thin limb stops widening at the limb's girth and would otherwise run down the limb to the
// area limit and cut the limb off (PSB 381, seed 7: both hind legs, 14 and 16 boundary edges
// round 8 times the flat disc's area): an amputation, which no filling of its boundary could
// restore, not a hole as a scan leaves it. The centre is drawn at a limb tip, on a limb or on the
// body, by the distance from the vertex nearest to the centroid: a tip is a local maximum of it
// above 3/4 of its maximum, a limb vertex lies between 0.35 and 0.7 of it, a body vertex below
// 0.15. A disc is kept only when it is one: connected, Euler characteristic 1, its boundary one
// simple loop; it touches no other hole (no shared vertex). Else another centre is drawn. Same mesh
// and options, same holes.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "arges/geodesic/dijkstra.hpp"
#include "arges/mesh/eigen_mesh.hpp"
#include "arges/mesh/topology.hpp"

namespace arges {

struct hole_options {
  std::uint64_t seed = 1;
  int min_holes = 1, max_holes = 4;           ///< holes per mesh, drawn uniformly
  std::size_t min_edges = 6, max_edges = 60;  ///< boundary edges wanted, drawn uniformly
  double max_area_fraction = 0.025;           ///< each disc's area at most this share of A
  int attempts = 200;                         ///< centres tried in all before giving up
};

enum class hole_site { tip, limb, body };

inline const char* to_string(hole_site s) {
  return s == hole_site::tip ? "tip" : s == hole_site::limb ? "limb" : "body";
}

struct cut_hole {
  hole_site site = hole_site::body;
  index_t centre = 0;              ///< the centre vertex, in the input's numbering
  std::size_t wanted_edges = 0;    ///< the boundary edges drawn
  std::size_t boundary_edges = 0;  ///< the boundary edges cut
  std::size_t faces = 0;           ///< the faces removed
  double area_fraction = 0;        ///< their area over the surface area
  double boundary_length = 0;      ///< the length of the boundary cut
};

/// A mesh with holes: face i of `mesh` is face `kept_faces[i]` of the input (same order),
/// vertex j of `mesh` is vertex `kept_vertices[j]` (the vertices no kept face uses dropped).
struct holed_mesh {
  eigen_mesh mesh;
  std::vector<index_t> kept_faces;
  std::vector<index_t> kept_vertices;
  std::vector<cut_hole> holes;
};

namespace detail {

// splitmix64: a portable seeded sequence (std:: distributions differ between libraries).
struct hole_rng {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n ? static_cast<std::size_t>(next() % n) : 0; }
};

// Whether `region` (faces, flagged in `in`) is a disc whose boundary is one simple loop, and
// that loop's edge count.
inline bool is_disc(const topology& t, const std::vector<index_t>& region,
                    const std::vector<char>& in, std::size_t& boundary) {
  std::set<index_t> vertices, edges;
  std::map<index_t, int> boundary_degree;
  boundary = 0;
  for (index_t f : region)
    for (int k = 0; k < 3; ++k) {
      vertices.insert(t.faces[f][k]);
      const index_t e = t.face_edges[f][k];
      edges.insert(e);
      if (!in[t.face_neighbors[f][k]]) {
        ++boundary;
        ++boundary_degree[t.edge_vertices[e][0]];
        ++boundary_degree[t.edge_vertices[e][1]];
      }
    }
  const auto chi = static_cast<long long>(vertices.size()) - static_cast<long long>(edges.size()) +
                   static_cast<long long>(region.size());
  if (chi != 1 || boundary < 3) return false;
  for (const auto& [v, d] : boundary_degree)
    if (d != 2) return false;
  // Connected (through edges), and the boundary one loop: a disc with one boundary vertex
  // count equal to its edge count.
  if (boundary_degree.size() != boundary) return false;
  std::vector<index_t> stack{region.front()};
  std::set<index_t> seen{region.front()};
  while (!stack.empty()) {
    const index_t f = stack.back();
    stack.pop_back();
    for (int k = 0; k < 3; ++k) {
      const index_t g = t.face_neighbors[f][k];
      if (in[g] && seen.insert(g).second) stack.push_back(g);
    }
  }
  if (seen.size() != region.size()) return false;
  // One loop: walk it from one boundary vertex.
  std::map<index_t, std::vector<index_t>> next;
  for (index_t f : region)
    for (int k = 0; k < 3; ++k)
      if (!in[t.face_neighbors[f][k]]) {
        const index_t a = t.faces[f][k], b = t.faces[f][(k + 1) % 3];
        next[a].push_back(b);
        next[b].push_back(a);
      }
  const index_t start = next.begin()->first;
  index_t prev = start, at = next[start][0];
  std::size_t steps = 1;
  while (at != start && steps <= boundary) {
    const auto& n = next[at];
    const index_t step = n[0] == prev ? n[1] : n[0];
    prev = at;
    at = step;
    ++steps;
  }
  return at == start && steps == boundary;
}

}  // namespace detail

/// Cuts seeded holes into the closed mesh `t` (see the header comment). Fewer holes than drawn
/// when no more disc fits in `options.attempts` tries.
inline holed_mesh cut_holes(const topology& t, const hole_options& options = {}) {
  detail::hole_rng rng{options.seed * 0x2545f4914f6cdd1dull + 1};
  const std::size_t nv = t.vertex_count(), nf = t.face_count();
  // Distances from the vertex nearest to the centroid.
  const Eigen::Vector3d c = t.centroid();
  index_t middle = 0;
  for (std::size_t v = 1; v < nv; ++v)
    if ((t.positions[v] - c).squaredNorm() < (t.positions[middle] - c).squaredNorm())
      middle = static_cast<index_t>(v);
  dijkstra_search<> search(t);
  search.run(middle);
  std::vector<double> d(nv);
  double dmax = 0;
  for (std::size_t v = 0; v < nv; ++v) {
    d[v] = search.distance(static_cast<index_t>(v));
    if (d[v] != unreached) dmax = std::max(dmax, d[v]);
  }
  std::array<std::vector<index_t>, 3> sites;
  for (std::size_t v = 0; v < nv; ++v) {
    if (d[v] == unreached) continue;
    const double x = d[v] / dmax;
    bool peak = x >= 0.75;
    for (index_t s = t.vertex_offsets[v]; peak && s < t.vertex_offsets[v + 1]; ++s)
      if (d[t.neighbors[s]] > d[v]) peak = false;
    const auto vi = static_cast<index_t>(v);
    if (peak) sites[0].push_back(vi);
    if (x >= 0.35 && x <= 0.7) sites[1].push_back(vi);
    if (x <= 0.15) sites[2].push_back(vi);
  }

  holed_mesh out;
  std::vector<char> removed(nf, 0), blocked(nv, 0);
  const int span = options.max_holes - options.min_holes + 1;
  const int wanted =
      options.min_holes + static_cast<int>(rng.below(static_cast<std::size_t>(std::max(span, 1))));
  dijkstra_search<> disc(t);
  // Far enough for any disc of the largest area allowed, even on a thin limb.
  const double radius = 4 * std::sqrt(options.max_area_fraction * t.area / 3.14159265358979);
  for (int attempt = 0; attempt < options.attempts && static_cast<int>(out.holes.size()) < wanted;
       ++attempt) {
    cut_hole h;
    h.site = static_cast<hole_site>(rng.below(3));
    const auto& candidates = sites[static_cast<std::size_t>(h.site)];
    const std::size_t edge_span = options.max_edges - options.min_edges + 1;
    h.wanted_edges = options.min_edges + rng.below(edge_span);
    if (candidates.empty()) continue;
    h.centre = candidates[rng.below(candidates.size())];
    if (blocked[h.centre]) continue;
    disc.run(h.centre, radius);
    // The faces by the largest distance of their corners.
    std::vector<std::pair<double, index_t>> order;
    for (std::size_t f = 0; f < nf; ++f) {
      const auto& q = t.faces[f];
      const double r = std::max({disc.distance(q[0]), disc.distance(q[1]), disc.distance(q[2])});
      if (r != unreached) order.emplace_back(r, static_cast<index_t>(f));
    }
    std::sort(order.begin(), order.end());
    std::vector<char> in(nf, 0);
    std::vector<index_t> region;
    std::size_t boundary = 0;
    double area = 0, length = 0;  // the disc's area and the length of its boundary
    for (const auto& [r, f] : order) {
      const auto& q = t.faces[f];
      if (blocked[q[0]] || blocked[q[1]] || blocked[q[2]]) break;  // another hole
      if (area + t.face_areas[f] > options.max_area_fraction * t.area) break;
      // The boundary with f in the disc: an edge shared with the disc leaves it, the others
      // join it.
      double longer = length;
      std::size_t edges = boundary;
      for (int k = 0; k < 3; ++k) {
        const bool shared = in[t.face_neighbors[f][k]];
        const double l = t.edge_length[t.face_edges[f][k]];
        longer += shared ? -l : l;
        edges = shared ? edges - 1 : edges + 1;
      }
      if (area + t.face_areas[f] > longer * longer / (2 * std::numbers::pi)) break;  // too deep
      length = longer;
      boundary = edges;
      in[f] = 1;
      region.push_back(f);
      area += t.face_areas[f];
      if (boundary >= h.wanted_edges) break;
    }
    if (region.empty()) continue;
    std::size_t loop = 0;
    if (!detail::is_disc(t, region, in, loop) || loop < options.min_edges) continue;
    h.boundary_edges = loop;
    h.faces = region.size();
    h.area_fraction = area / t.area;
    h.boundary_length = length;
    for (index_t f : region) removed[f] = 1;
    // No later hole may share a vertex with this one or its boundary.
    for (index_t f : region)
      for (int k = 0; k < 3; ++k) {
        const index_t v = t.faces[f][k];
        blocked[v] = 1;
        for (index_t s = t.vertex_offsets[v]; s < t.vertex_offsets[v + 1]; ++s)
          blocked[t.neighbors[s]] = 1;
      }
    out.holes.push_back(h);
  }

  std::vector<index_t> new_index(nv, -1);
  for (std::size_t f = 0; f < nf; ++f)
    if (!removed[f]) {
      out.kept_faces.push_back(static_cast<index_t>(f));
      for (const index_t v : t.faces[f]) new_index[v] = 0;
    }
  for (std::size_t v = 0; v < nv; ++v)
    if (new_index[v] == 0) {
      new_index[v] = static_cast<index_t>(out.kept_vertices.size());
      out.kept_vertices.push_back(static_cast<index_t>(v));
    }
  out.mesh.V.resize(static_cast<Eigen::Index>(out.kept_vertices.size()), 3);
  for (std::size_t j = 0; j < out.kept_vertices.size(); ++j)
    out.mesh.V.row(static_cast<Eigen::Index>(j)) = t.positions[out.kept_vertices[j]].transpose();
  out.mesh.F.resize(static_cast<Eigen::Index>(out.kept_faces.size()), 3);
  for (std::size_t i = 0; i < out.kept_faces.size(); ++i)
    for (int k = 0; k < 3; ++k)
      out.mesh.F(static_cast<Eigen::Index>(i), k) =
          static_cast<int>(new_index[t.faces[out.kept_faces[i]][k]]);
  return out;
}

}  // namespace arges
