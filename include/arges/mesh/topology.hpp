// arges/mesh/topology.hpp: the adjacency of a closed triangle mesh, built once and shared
// read-only by every later stage (docs/design.md, principle 4).
//
// `make_topology(mesh)` reads any `triangle_mesh`, validates it (mesh/validate.hpp: it throws
// `invalid_mesh` naming the defect and where) and builds compact arrays:
//   - the vertex graph in CSR form with edge lengths (Dijkstra, geodesics);
//   - the edges, each with its two faces, length and signed dihedral angle;
//   - the dual graph: for face f and k in 0..2, the edge (F[f][k], F[f][k+1]) and the face
//     across it (min-cut refinement, breadth-first regions);
//   - face areas (normals on demand), vertex areas, total area and bounding box.
// The arrays are std::vectors whose large blocks are mapped in huge pages
// (mesh/huge_page_allocator.hpp): page faults were two thirds of a fresh 50k-vertex build.
//
// Vertex areas are barycentric: a third of the area of each incident face. They sum exactly to
// the total area, which is what the protrusion function (eq. 1) integrates against; mixed
// Voronoi areas would follow the geometry slightly better on obtuse meshes but need per-corner
// cotangents and gain nothing measurable at the resolution of a sampled protrusion function.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "arges/mesh/huge_page_allocator.hpp"
#include "arges/mesh/triangle_mesh.hpp"
#include "arges/mesh/validate.hpp"

namespace arges {

/// Adjacency and measures of a validated closed triangle mesh. Sizes: V vertices, E edges,
/// F faces; a closed manifold has E = 3F/2.
struct topology {
  huge_page_vector<Eigen::Vector3d> positions;        // V
  huge_page_vector<std::array<index_t, 3>> faces;     // F, counter-clockwise seen from outside

  // Vertex graph, CSR: the neighbours of v are neighbors[vertex_offsets[v] .. [v+1]),
  // sorted by index_t; neighbor_edge gives the edge of each entry and neighbor_length(slot)
  // its length. A stored copy of the lengths in CSR order made no measurable difference to
  // Dijkstra or to a whole segmentation (bench_mesh, bench_cgal_segmentation).
  huge_page_vector<index_t> vertex_offsets;           // V + 1
  huge_page_vector<index_t> neighbors;                // 2E
  huge_page_vector<index_t> neighbor_edge;            // 2E

  // Edges, numbered in order of (smaller vertex, larger vertex).
  huge_page_vector<std::array<index_t, 2>> edge_vertices;  // E, first < second
  huge_page_vector<std::array<index_t, 2>> edge_faces;     // E, the two faces
  huge_page_vector<double> edge_length;                    // E
  /// E, the angle between the two face normals in [0, pi], positive where the edge is convex,
  /// negative where it is concave (a valley). Katz-Tal capacities use it (section 3.1.4).
  huge_page_vector<double> edge_dihedral;

  // Dual graph: face_edges[f][k] is the edge (faces[f][k], faces[f][(k+1)%3]) and
  // face_neighbors[f][k] the face across it.
  huge_page_vector<std::array<index_t, 3>> face_edges;      // F
  huge_page_vector<std::array<index_t, 3>> face_neighbors;  // F

  huge_page_vector<double> face_areas;    // F
  huge_page_vector<double> vertex_areas;  // V, barycentric
  double area = 0;                        // total surface area
  double mean_edge_length = 0;
  Eigen::AlignedBox3d bounding_box;

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t face_count() const { return faces.size(); }
  std::size_t edge_count() const { return edge_vertices.size(); }
  /// Unit normal of face f, pointing outside. Computed, not stored: its only users are the
  /// dihedral angles and the pictures, and 2.4 MB less at 50k vertices is 2.4 MB less to fault
  /// in.
  Eigen::Vector3d face_normal(index_t f) const {
    const auto& q = faces[static_cast<std::size_t>(f)];
    const Eigen::Vector3d n =
        (positions[q[1]] - positions[q[0]]).cross(positions[q[2]] - positions[q[0]]);
    return n / n.norm();
  }
  /// Length of the edge of CSR entry `slot` (an entry of `neighbors`).
  double neighbor_length(index_t slot) const { return edge_length[neighbor_edge[slot]]; }

  /// Area-weighted centroid of the surface.
  Eigen::Vector3d centroid() const {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (std::size_t f = 0; f < faces.size(); ++f) {
      const auto& t = faces[f];
      c += face_areas[f] * (positions[t[0]] + positions[t[1]] + positions[t[2]]) / 3.0;
    }
    return c / area;
  }
};

namespace detail {

// Signed angle between the normals of the two faces of edge (a, b); `far` is the vertex of the
// second face opposite the edge. Convex when `far` lies below the plane of the first face.
inline double signed_dihedral(const Eigen::Vector3d& n0, const Eigen::Vector3d& n1,
                              const Eigen::Vector3d& a, const Eigen::Vector3d& far) {
  const double angle = std::atan2(n0.cross(n1).norm(), n0.dot(n1));
  return n0.dot(far - a) <= 0 ? angle : -angle;
}

// The signed dihedral angle of edge e of `t`, its vertices at `p` (t.positions, or a smoothed
// copy: mesh/smoothed_dihedrals.hpp) and its faces' unit normals `normal(f)`.
template <class Positions, class Normal>
double edge_dihedral(const topology& t, std::size_t e, const Positions& p, Normal&& normal) {
  const auto [a, b] = t.edge_vertices[e];
  const auto [f0, f1] = t.edge_faces[e];
  index_t far = 0;  // the vertex of f1 off the edge
  for (index_t w : t.faces[static_cast<std::size_t>(f1)])
    if (w != a && w != b) far = w;
  return signed_dihedral(normal(f0), normal(f1), p[a], p[far]);
}

}  // namespace detail

/// Builds the topology of `mesh` into `out` after validating it (throws `invalid_mesh`; `out`
/// is then left valid but unspecified). `out`'s arrays are cleared, not freed: for a caller that
/// builds many topologies in a loop (the retrieval index), reusing one `topology` keeps its
/// memory instead of having the allocator return it to the system and fault it in again (even
/// in huge pages, a fifth of a fresh 50k-vertex build on the project's machine, and in small
/// pages, below 1 MiB an array, about half of a 10k-vertex one: bench_mesh.cpp). The result is
/// identical to `make_topology(mesh)`.
/// Cost: O(V + F) with a bucket sort of the half-edges by their smaller vertex. No scratch but
/// F bytes and a stack for the component check: the CSR arrays serve as the sort buffers.
template <triangle_mesh M>
void make_topology(const M& mesh, topology& t) {
  using traits = mesh_traits<M>;
  const std::size_t nv = traits::vertex_count(mesh);
  const std::size_t nf = traits::face_count(mesh);
  detail::check_counts(nv, nf);
  // clear + reserve + push_back: nothing is value-initialised only to be overwritten.
  t.positions.clear();
  t.positions.reserve(nv);
  for (std::size_t v = 0; v < nv; ++v) t.positions.push_back(traits::position(mesh, v));
  detail::check_positions(t.positions);
  t.faces.clear();
  t.faces.reserve(nf);
  for (std::size_t f = 0; f < nf; ++f)
    t.faces.push_back(detail::checked_face(traits::face(mesh, f), f, nv));

  // Face areas; a zero-area face has no normal and is rejected.
  t.face_areas.clear();
  t.face_areas.reserve(nf);
  t.bounding_box.setEmpty();
  for (const auto& p : t.positions) t.bounding_box.extend(p);
  const double diag = t.bounding_box.diagonal().norm();
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& q = t.faces[f];
    const Eigen::Vector3d n = (t.positions[q[1]] - t.positions[q[0]])
                                  .cross(t.positions[q[2]] - t.positions[q[0]]);
    const double len = n.norm();
    // Relative to the bounding box: an area below 1e-14 diag^2 is rounding noise, not a face.
    if (!(len > 1e-14 * diag * diag)) detail::degenerate_area(f, q);
    t.face_areas.push_back(0.5 * len);
  }

  // Half-edges bucketed by their smaller vertex, each as its corner c = 3 f + k (the half-edge
  // faces[f][k] -> faces[f][k+1]). The arrays of the vertex graph, rebuilt below, serve as the
  // buffers (3F = 2E entries on a closed mesh, their final size): vertex_offsets[v] ends
  // bucket v, `neighbors` holds the corners bucket by bucket, neighbor_edge[c] the larger
  // vertex of corner c.
  auto& bucket_end = t.vertex_offsets;
  auto& corners = t.neighbors;
  auto& larger = t.neighbor_edge;
  bucket_end.assign(nv + 1, 0);
  larger.resize(3 * nf);
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const index_t a = t.faces[f][k], b = t.faces[f][(k + 1) % 3];
      ++bucket_end[std::min(a, b) + 1];
      larger[3 * f + static_cast<std::size_t>(k)] = std::max(a, b);
    }
  for (std::size_t v = 0; v < nv; ++v) bucket_end[v + 1] += bucket_end[v];
  corners.resize(3 * nf);
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const index_t a = t.faces[f][k], b = t.faces[f][(k + 1) % 3];
      corners[bucket_end[std::min(a, b)]++] = static_cast<index_t>(3 * f) + k;  // < 2^31
    }

  // Pair the half-edges of each vertex pair into edges, checking the manifold conditions.
  // Sorted by (larger vertex, corner), the half-edges of an edge are adjacent and in order of
  // face.
  t.edge_vertices.clear();
  t.edge_vertices.reserve(3 * nf / 2);
  t.edge_faces.clear();
  t.edge_faces.reserve(3 * nf / 2);
  t.face_edges.resize(nf);
  t.face_neighbors.resize(nf);
  std::vector<index_t> on_edge;
  for (std::size_t v = 0; v < nv; ++v) {
    index_t* first = corners.data() + (v == 0 ? 0 : bucket_end[v - 1]);
    index_t* last = corners.data() + bucket_end[v];
    std::sort(first, last, [&](index_t x, index_t y) {
      return larger[x] != larger[y] ? larger[x] < larger[y] : x < y;
    });
    for (index_t* h = first; h != last;) {
      const index_t other = larger[*h];
      index_t* g = h;
      while (g != last && larger[*g] == other) ++g;
      const std::array<index_t, 2> ev{static_cast<index_t>(v), other};
      if (g - h == 1) detail::open_edge(ev, h[0] / 3);
      if (g - h > 2) {
        on_edge.clear();
        for (index_t* x = h; x != g; ++x) on_edge.push_back(*x / 3);
        detail::non_manifold_edge(ev, on_edge, t.faces);
      }
      const index_t f0 = h[0] / 3, k0 = h[0] % 3, f1 = h[1] / 3, k1 = h[1] % 3;
      if (t.faces[f0][k0] == t.faces[f1][k1]) detail::same_direction(ev, f0, f1, t.faces);
      const auto e = static_cast<index_t>(t.edge_vertices.size());
      t.edge_vertices.push_back(ev);
      t.edge_faces.push_back({f0, f1});
      t.face_edges[f0][k0] = e;
      t.face_edges[f1][k1] = e;
      t.face_neighbors[f0][k0] = f1;
      t.face_neighbors[f1][k1] = f0;
      h = g;
    }
  }

  // Edge measures.
  const std::size_t ne = t.edge_vertices.size();
  t.edge_length.clear();
  t.edge_length.reserve(ne);
  t.edge_dihedral.clear();
  t.edge_dihedral.reserve(ne);
  double total_length = 0;
  for (std::size_t e = 0; e < ne; ++e) {
    const auto [a, b] = t.edge_vertices[e];
    const double length = (t.positions[a] - t.positions[b]).norm();
    t.edge_length.push_back(length);
    total_length += length;
    t.edge_dihedral.push_back(
        detail::edge_dihedral(t, e, t.positions, [&](index_t f) { return t.face_normal(f); }));
  }
  t.mean_edge_length = total_length / static_cast<double>(ne);

  // Vertex graph in CSR, neighbours sorted by index_t.
  auto& offsets = t.vertex_offsets;
  offsets.assign(nv + 1, 0);
  for (const auto& [a, b] : t.edge_vertices) {
    ++offsets[a + 1];
    ++offsets[b + 1];
  }
  for (std::size_t v = 0; v < nv; ++v) offsets[v + 1] += offsets[v];
  t.neighbors.resize(2 * ne);
  t.neighbor_edge.resize(2 * ne);
  // Edges are ordered by (a, b) with a < b: visiting them in order fills every row sorted for
  // its larger neighbours; the smaller ones come first because edge (c, v) with c < v precedes
  // every edge (v, w). offsets[v] serves as row v's cursor and ends at the start of row v + 1.
  for (std::size_t e = 0; e < ne; ++e) {
    const auto [a, b] = t.edge_vertices[e];
    for (const auto& [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
      const index_t slot = offsets[from]++;
      t.neighbors[slot] = to;
      t.neighbor_edge[slot] = static_cast<index_t>(e);
    }
  }
  std::copy_backward(offsets.begin(), offsets.end() - 1, offsets.end());
  offsets[0] = 0;

  // Nothing above throws from the pairing on: the defects are reported in the same order as
  // if these checks ran right after it.
  detail::check_fans_components_and_duplicates(t.faces, t.face_neighbors, t.vertex_offsets,
                                               t.neighbor_edge, t.edge_faces);

  // Outward orientation: the concave/convex sign of the dihedral angles (Katz-Tal capacities)
  // depends on it. The enclosed volume, by signed tetrahedra from the box centre, is positive.
  {
    const Eigen::Vector3d o = t.bounding_box.center();
    double volume = 0;
    for (const auto& q : t.faces)
      volume += (t.positions[q[0]] - o).dot((t.positions[q[1]] - o).cross(t.positions[q[2]] - o));
    if (volume < 0) detail::inside_out(volume / 6);
  }

  t.vertex_areas.assign(nv, 0.0);
  t.area = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    t.area += t.face_areas[f];
    for (index_t v : t.faces[f]) t.vertex_areas[v] += t.face_areas[f] / 3.0;
  }
}

/// Builds the topology of `mesh` after validating it (throws `invalid_mesh`).
template <triangle_mesh M>
topology make_topology(const M& mesh) {
  topology t;
  make_topology(mesh, t);
  return t;
}

/// Throws `invalid_mesh` naming the first defect of `mesh`; returns when it is valid.
template <triangle_mesh M>
void validate(const M& mesh) {
  (void)make_topology(mesh);
}

}  // namespace arges
