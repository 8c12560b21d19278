// Tests of the mesh (include/arges/mesh): the mesh concept and its models, topology, smoothed
// dihedral angles, the huge-page allocator and validation.
#include <doctest/doctest.h>

#include <arges/arges.hpp>
#include <arges/mesh/huge_page_allocator.hpp>
#include <arges/mesh/smoothed_dihedrals.hpp>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>
#include <string>

#include "shapes.hpp"

using namespace arges;

namespace {

eigen_mesh tetrahedron() {
  eigen_mesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  m.F.resize(4, 3);
  m.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return m;
}

// The defect make_topology reports for `m`, or nothing.
std::string defect_of(const eigen_mesh& m, std::string* message = nullptr) {
  try {
    (void)make_topology(m);
  } catch (const invalid_mesh& e) {
    if (message) *message = e.what();
    return to_string(e.defect());
  }
  return "none";
}

eigen_mesh with_faces(const eigen_mesh& m, const std::vector<std::array<int, 3>>& faces) {
  eigen_mesh r;
  r.V = m.V;
  r.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i)
    r.F.row(static_cast<Eigen::Index>(i)) << faces[i][0], faces[i][1], faces[i][2];
  return r;
}

std::vector<std::array<int, 3>> faces_of(const eigen_mesh& m) {
  std::vector<std::array<int, 3>> f;
  for (Eigen::Index i = 0; i < m.F.rows(); ++i) f.push_back({m.F(i, 0), m.F(i, 1), m.F(i, 2)});
  return f;
}

}  // namespace

TEST_CASE("topology of a tetrahedron") {
  const topology t = make_topology(tetrahedron());
  CHECK(t.vertex_count() == 4);
  CHECK(t.face_count() == 4);
  CHECK(t.edge_count() == 6);
  CHECK(t.area == doctest::Approx(1.5 + std::sqrt(3.0) / 2));
  double sum = 0;
  for (double a : t.vertex_areas) sum += a;
  CHECK(sum == doctest::Approx(t.area));
  for (std::size_t v = 0; v < 4; ++v) CHECK(t.vertex_offsets[v + 1] - t.vertex_offsets[v] == 3);
  for (double d : t.edge_dihedral) CHECK(d > 0);  // every edge of a convex solid is convex
  for (std::size_t f = 0; f < 4; ++f)
    for (int k = 0; k < 3; ++k) {
      const index_t g = t.face_neighbors[f][k];
      const index_t e = t.face_edges[f][k];
      CHECK(g != static_cast<index_t>(f));
      CHECK((t.edge_faces[e][0] == g || t.edge_faces[e][1] == g));
    }
}

namespace {

// Every array and measure of `a` and `b` equal, bit for bit.
void check_same_topology(const topology& a, const topology& b) {
  CHECK(a.positions == b.positions);
  CHECK(a.faces == b.faces);
  CHECK(a.vertex_offsets == b.vertex_offsets);
  CHECK(a.neighbors == b.neighbors);
  CHECK(a.neighbor_edge == b.neighbor_edge);
  CHECK(a.edge_vertices == b.edge_vertices);
  CHECK(a.edge_faces == b.edge_faces);
  CHECK(a.edge_length == b.edge_length);
  CHECK(a.edge_dihedral == b.edge_dihedral);
  CHECK(a.face_edges == b.face_edges);
  CHECK(a.face_neighbors == b.face_neighbors);
  CHECK(a.face_areas == b.face_areas);
  CHECK(a.vertex_areas == b.vertex_areas);
  CHECK(a.area == b.area);
  CHECK(a.mean_edge_length == b.mean_edge_length);
  CHECK(a.bounding_box.min() == b.bounding_box.min());
  CHECK(a.bounding_box.max() == b.bounding_box.max());
}

}  // namespace

TEST_CASE("the archetype and the Eigen model give the same topology") {
  const eigen_mesh m = test::icosphere(3);
  const topology a = make_topology(m);
  check_same_topology(a, make_topology(test::to_archetype(m)));
  for (std::size_t s = 0; s < a.neighbors.size(); ++s) {
    const auto slot = static_cast<index_t>(s);
    const auto [u, v] = a.edge_vertices[a.neighbor_edge[s]];
    CHECK(a.neighbor_length(slot) == (a.positions[u] - a.positions[v]).norm());
  }
}

TEST_CASE("a topology rebuilt in place equals a fresh one") {
  // Left over in `t`: a larger mesh, then a build that threw half-way (an open boundary).
  const eigen_mesh small = test::renumbered(test::icosphere(2));
  topology t = make_topology(test::icosphere(4));
  eigen_mesh open = test::icosphere(3);
  open.F.conservativeResize(open.F.rows() - 1, 3);
  CHECK_THROWS_AS(make_topology(open, t), invalid_mesh);
  make_topology(small, t);
  check_same_topology(t, make_topology(small));
  make_topology(test::icosphere(3), t);  // and larger again
  check_same_topology(t, make_topology(test::icosphere(3)));
}

TEST_CASE("smoothed dihedrals: a noisy sphere's random valleys fade step by step") {
  const auto concave_share = [](const std::vector<double>& angles) {
    return static_cast<double>(std::count_if(angles.begin(), angles.end(),
                                             [](double a) { return a < 0; })) /
           static_cast<double>(angles.size());
  };
  const topology t = make_topology(test::noisy(test::icosphere(4), 0.3));
  const std::vector<double> raw = smoothed_dihedrals(t, 0);
  CHECK(raw == std::vector<double>(t.edge_dihedral.begin(), t.edge_dihedral.end()));
  // A sphere is convex everywhere: its concave edges are the noise's, about half of them.
  double before = concave_share(raw);
  MESSAGE("concave edges of a noisy sphere: ", before);
  CHECK(before > 0.3);
  for (int steps : {2, 5, 10}) {
    const double after = concave_share(smoothed_dihedrals(t, steps));
    MESSAGE("after ", steps, " steps: ", after);
    CHECK(after < before);
    before = after;
  }
  CHECK(before < 0.1);
  // A clean sphere stays convex.
  const topology clean = make_topology(test::icosphere(4));
  CHECK(concave_share(smoothed_dihedrals(clean, 5)) == 0);
}

TEST_CASE("huge_page_allocator: aligned large arrays that keep their contents") {
  using alloc = huge_page_allocator<double>;
  // Sizes around the threshold, and a vector grown by push_back through every size between,
  // so that each reallocation frees a block of the size it was allocated with.
  for (const std::size_t bytes : {std::size_t{1} << 12, alloc::threshold - 8, alloc::threshold,
                                  3 * alloc::huge_page + 8}) {
    huge_page_vector<double> a(bytes / sizeof(double));
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = static_cast<double>(i);
    const auto address = reinterpret_cast<std::uintptr_t>(a.data());
#if defined(__linux__)
    CHECK((bytes < alloc::threshold || address % alloc::huge_page == 0));
#endif
    huge_page_vector<double> b = a;  // a copy, then a move, hold the same values
    huge_page_vector<double> c = std::move(a);
    CHECK(b == c);
    CHECK(c.back() == static_cast<double>(c.size() - 1));
  }
  huge_page_vector<index_t> grown;
  for (index_t i = 0; i < (1 << 20); ++i) grown.push_back(i);
  bool intact = true;
  for (index_t i = 0; i < (1 << 20); ++i) intact = intact && grown[static_cast<std::size_t>(i)] == i;
  CHECK(intact);
}

TEST_CASE("icosphere area and concave edges") {
  // Inscribed polyhedron: its area converges to 4 pi from below, error O(h^2).
  for (int level : {2, 3, 4}) {
    const topology t = make_topology(test::icosphere(level));
    const double rel = (4 * std::numbers::pi - t.area) / (4 * std::numbers::pi);
    CAPTURE(level);
    CHECK(rel > 0);
    CHECK(rel < 0.08 / std::pow(4.0, level - 1));  // quadratic: 1.9%, 0.48%, 0.12%
    // Face normals are unit and point away from the centre: the faces are counter-clockwise.
    for (std::size_t f = 0; f < t.face_count(); ++f) {
      const Eigen::Vector3d n = t.face_normal(static_cast<index_t>(f));
      CHECK(n.norm() == doctest::Approx(1.0).epsilon(1e-12));
      CHECK(n.dot(t.positions[t.faces[f][0]]) > 0.9);
    }
  }
  // A dent: vertex 0 pushed halfway to the centre makes the edges around it concave (the
  // valley of the dent) and leaves the others convex.
  eigen_mesh m = test::icosphere(2);
  m.V.row(0) *= 0.5;
  const topology dented = make_topology(m);
  for (std::size_t e = 0; e < dented.edge_count(); ++e) {
    const bool at_dent = dented.edge_vertices[e][0] == 0;
    CAPTURE(e);
    CHECK((dented.edge_dihedral[e] < 0) == at_dent);
  }
}

TEST_CASE("validation: one clear error per defect") {
  const eigen_mesh tet = tetrahedron();
  auto f = faces_of(tet);
  std::string msg;

  SUBCASE("empty") { CHECK(defect_of(eigen_mesh{}) == "empty"); }
  SUBCASE("index out of range") {
    auto g = f;
    g[2][1] = 9;
    CHECK(defect_of(with_faces(tet, g), &msg) == "index_out_of_range");
    CHECK(msg.find("face 2") != std::string::npos);
    g[2][1] = -1;
    CHECK(defect_of(with_faces(tet, g)) == "index_out_of_range");
  }
  SUBCASE("non-finite coordinate") {
    eigen_mesh m = tet;
    m.V(3, 1) = std::nan("");
    CHECK(defect_of(m, &msg) == "non_finite_coordinate");
    CHECK(msg.find("vertex 3") != std::string::npos);
    m.V(3, 1) = INFINITY;
    CHECK(defect_of(m) == "non_finite_coordinate");
  }
  SUBCASE("degenerate faces") {
    auto g = f;
    g[1] = {0, 1, 1};
    CHECK(defect_of(with_faces(tet, g)) == "degenerate_face");
    eigen_mesh m = tet;
    m.V.row(3) << 0.5, 0.5, 0;  // on the plane of face 0 but on a line with nothing: flat tet
    m.V.row(2) << 1, 0, 0;      // vertex 2 on vertex 1: faces 0 and 2 collapse to zero area
    CHECK(defect_of(m, &msg) == "degenerate_face");
    CHECK(msg.find("zero area") != std::string::npos);
  }
  SUBCASE("open boundary") {
    auto g = f;
    g.pop_back();
    CHECK(defect_of(with_faces(tet, g), &msg) == "open_boundary");
    CHECK(msg.find("edge (") != std::string::npos);
  }
  SUBCASE("non-manifold edge") {
    // Two tetrahedra sharing the edge (0, 1): four faces on it.
    eigen_mesh m;
    m.V.resize(6, 3);
    m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1;
    m = with_faces(m, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3},
                       {0, 1, 4}, {0, 5, 1}, {0, 4, 5}, {1, 5, 4}});
    CHECK(defect_of(m, &msg) == "non_manifold_edge");
    CHECK(msg.find("4 faces") != std::string::npos);
  }
  SUBCASE("non-manifold vertex") {
    // Two tetrahedra touching at vertex 0 only.
    eigen_mesh m;
    m.V.resize(7, 3);
    m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1;
    m = with_faces(m, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3},
                       {0, 5, 4}, {0, 4, 6}, {0, 6, 5}, {4, 5, 6}});
    CHECK(defect_of(m, &msg) == "non_manifold_vertex");
    CHECK(msg.find("vertex 0") != std::string::npos);
  }
  SUBCASE("inconsistent orientation") {
    auto g = f;
    std::swap(g[3][0], g[3][1]);
    CHECK(defect_of(with_faces(tet, g)) == "inconsistent_orientation");
  }
  SUBCASE("inside out") {
    eigen_mesh m = tet;
    m.F.col(1).swap(m.F.col(2));
    CHECK(defect_of(m, &msg) == "inside_out");
    CHECK(msg.find("inwards") != std::string::npos);
  }
  SUBCASE("duplicated face") {
    auto g = f;
    g.push_back(f[1]);
    CHECK(defect_of(with_faces(tet, g), &msg) == "duplicated_face");
    CHECK(msg.find("face 1") != std::string::npos);
    // Two faces on the same vertices with opposite orientation: closed, but a duplicate.
    CHECK(defect_of(with_faces(tet, {{0, 1, 2}, {0, 2, 1}})) == "duplicated_face");
  }
  SUBCASE("unreferenced vertex") {
    eigen_mesh m = tet;
    m.V.conservativeResize(5, 3);
    m.V.row(4) << 5, 5, 5;
    CHECK(defect_of(m) == "unreferenced_vertex");
  }
  SUBCASE("several components") {
    eigen_mesh m;
    m.V.resize(8, 3);
    m.V.topRows(4) = tet.V;
    m.V.bottomRows(4) = tet.V.rowwise() + Eigen::RowVector3d(5, 0, 0);
    auto g = f;
    for (auto q : f) g.push_back({q[0] + 4, q[1] + 4, q[2] + 4});
    CHECK(defect_of(with_faces(m, g), &msg) == "several_components");
    CHECK(msg.find("4 of 8") != std::string::npos);
  }
  SUBCASE("a valid mesh") { CHECK(defect_of(tet) == "none"); }
}

