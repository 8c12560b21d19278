// Tests of the foundation: the mesh concept and its models, topology, validation, Dijkstra
// geodesics and the protrusion function.
#include <doctest/doctest.h>

#include <arges/arges.hpp>
#include <arges/draw/correspondence_svg.hpp>
#include <arges/draw/orthographic_svg.hpp>
#include <arges/draw/vertex_clustering.hpp>
#include <arges/geodesic/iso_contour.hpp>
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

TEST_CASE("loop aspect: 1 for a circle, the axis ratio for an ellipse, and noise barely moves it") {
  // A loop of n points on the curve (a cos u, b sin u, 0) with radial noise `noise`, turned
  // in space (the aspect does not depend on the loop's plane).
  const auto loop = [](double a, double b, double noise) {
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    contour_loop l;
    const int n = 400;
    for (int i = 0; i < n; ++i) {
      const double u = 2 * std::numbers::pi * i / n;
      const double r = 1 + noise * (i % 2 == 0 ? 1 : -1);  // a zig-zag, as a noisy scan's
      l.points.push_back(turn * Eigen::Vector3d(r * a * std::cos(u), r * b * std::sin(u), 5.0));
    }
    for (int i = 0; i < n; ++i) l.perimeter += (l.points[(i + 1) % n] - l.points[i]).norm();
    return l;
  };
  CHECK(loop_aspect(loop(1, 1, 0)) == doctest::Approx(1).epsilon(1e-9));
  const double ellipse = loop_aspect(loop(1, 0.2, 0));
  CHECK(ellipse > 0.2);  // a fluke's section: 0.27, a little above 0.2 (the weights by length)
  CHECK(ellipse < 0.3);
  CHECK(loop_aspect(loop(1, 0.5, 0)) == doctest::Approx(0.5).epsilon(0.15));
  // A zig-zag of 5% of the radius makes the loop 3 times longer; the aspect stays.
  const contour_loop jagged = loop(1, 1, 0.05);
  CHECK(jagged.perimeter > 3 * 2 * std::numbers::pi);
  CHECK(loop_aspect(jagged) > 0.99);
  CHECK(loop_aspect(contour_loop{}) == 0);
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

TEST_CASE("Dijkstra geodesics on the icosphere against great-circle distances") {
  // Bound (measured, level 4, all vertices from 3 sources): edge paths are at least the chord
  // polyline; on this triangulation they are within [0.99, 1.22] of the great-circle distance
  // for targets farther than 5 edges (worst seen 1.215), and 1.09 on average (seen 1.083).
  const topology t = make_topology(test::icosphere(4));
  for (index_t s : {0, 100, 2000}) {
    const auto d = geodesic_distances(t, std::span<const index_t>(&s, 1));
    double sum = 0, lo = 10, hi = 0;
    int count = 0;
    for (std::size_t v = 0; v < t.vertex_count(); ++v) {
      const double exact = std::acos(std::clamp(t.positions[s].dot(t.positions[v]), -1.0, 1.0));
      if (exact < 5 * t.mean_edge_length) continue;
      const double r = d[v] / exact;
      lo = std::min(lo, r);
      hi = std::max(hi, r);
      sum += r;
      ++count;
    }
    CAPTURE(s);
    CHECK(lo > 0.99);
    CHECK(hi < 1.22);
    CHECK(sum / count < 1.09);
  }
}

TEST_CASE("Dijkstra: radius, multi-source and paths") {
  const topology t = make_topology(test::icosphere(3));
  dijkstra_search<> search(t);
  search.run(index_t{0}, 0.5);
  for (index_t v : search.settled()) CHECK(search.distance(v) <= 0.5);
  std::size_t inside = 0;
  for (double d : search.distances()) inside += d <= 0.5;
  CHECK(inside == search.settled().size());
  CHECK(inside < t.vertex_count());
  // A second run resets what the first touched.
  search.run(index_t{5});
  CHECK(search.distance(5) == 0);
  CHECK(search.distance(0) > 0);
  const auto path = search.path_to(0);
  REQUIRE(path.size() >= 2);
  CHECK(path.front() == 5);
  CHECK(path.back() == 0);
  double len = 0;
  for (std::size_t i = 1; i < path.size(); ++i)
    len += (t.positions[path[i]] - t.positions[path[i - 1]]).norm();
  CHECK(len == doctest::Approx(search.distance(0)));
  // Multi-source: the distance is the minimum over sources, and the source label is right.
  const index_t sources[] = {0, 5};
  search.run(sources);
  const auto d0 = geodesic_distances(t, std::span<const index_t>(sources, 1));
  const auto d5 = geodesic_distances(t, std::span<const index_t>(sources + 1, 1));
  for (std::size_t v = 0; v < t.vertex_count(); ++v) {
    CHECK(search.distance(static_cast<index_t>(v)) == std::min(d0[v], d5[v]));
    if (d0[v] != d5[v]) CHECK(search.source(static_cast<index_t>(v)) == (d0[v] < d5[v] ? 0 : 5));
  }
}

namespace {

// An ellipsoid with semi-axes 3, 1, 0.6: pf is largest at the two tips of the long axis.
eigen_mesh ellipsoid(int levels) {
  eigen_mesh m = test::icosphere(levels);
  m.V.col(0) *= 3;
  m.V.col(2) *= 0.6;
  return m;
}

double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double hi = 0, worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    hi = std::max(hi, std::abs(b[i]));
    worst = std::max(worst, std::abs(a[i] - b[i]));
  }
  return worst / hi;
}

}  // namespace

TEST_CASE("protrusion function: maxima at the tips, sampled close to exact") {
  const topology t = make_topology(ellipsoid(3));
  const auto exact = protrusion::exact{}(t);
  const auto sampled = protrusion::sampled{}(t);
  const auto argmax = [](const std::vector<double>& f) {
    return static_cast<index_t>(std::max_element(f.begin(), f.end()) - f.begin());
  };
  for (const auto* pf : {&exact, &sampled}) {
    const index_t top = argmax(*pf);
    CHECK(std::abs(t.positions[top].x()) > 2.9);  // a tip of the long axis
    const auto low = static_cast<index_t>(std::min_element(pf->begin(), pf->end()) - pf->begin());
    CHECK(std::abs(t.positions[low].x()) < 0.6);  // the waist, within two edges
  }
  CHECK(max_relative_difference(sampled, exact) < 0.02);
  protrusion::sampled few{{.base_vertices = 8}};
  CHECK(max_relative_difference(few(t), exact) > max_relative_difference(sampled, exact));
}

TEST_CASE("protrusion function: invariant under rotation, scale and renumbering") {
  const eigen_mesh m = ellipsoid(3);
  const topology t = make_topology(m);
  const double scale = 2.5;
  const topology moved = make_topology(test::transformed(m, scale));
  std::vector<int> vmap;
  const topology renum = make_topology(test::renumbered(m, &vmap));
  // pf has units of length^3: divide by scale^3 to compare.
  auto check = [&](auto policy, double tol) {
    const auto a = policy(t);
    auto b = policy(moved);
    for (double& x : b) x /= scale * scale * scale;
    CHECK(max_relative_difference(b, a) < tol);
    const auto c = policy(renum);
    std::vector<double> back(a.size());
    for (std::size_t v = 0; v < a.size(); ++v) back[v] = c[vmap[v]];
    CHECK(max_relative_difference(back, a) < tol);
  };
  check(protrusion::exact{}, 1e-9);
  check(protrusion::sampled{}, 0.02);  // a different sample set where geometry ties
}

namespace {

// A unit sphere of 20480 faces, its northern faces labelled 1, the others 0.
picture_mesh labelled_sphere() {
  const topology t = make_topology(test::icosphere(5));
  std::vector<int> labels(t.face_count());
  for (std::size_t f = 0; f < t.face_count(); ++f) {
    const auto& q = t.faces[f];
    labels[f] = (t.positions[q[0]] + t.positions[q[1]] + t.positions[q[2]]).z() > 0 ? 1 : 0;
  }
  return picture_mesh::of(t, labels);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("vertex clustering: fewer faces, each part kept where it was, deterministic") {
  const picture_mesh m = labelled_sphere();
  REQUIRE(m.faces.size() == 20480);
  const picture_mesh c = cluster_vertices(m, 16);
  CHECK(c.faces.size() < m.faces.size() / 4);
  CHECK(c.faces.size() > 500);
  REQUIRE(c.labels.size() == c.faces.size());
  std::size_t north = 0;
  for (std::size_t f = 0; f < c.faces.size(); ++f) {
    const auto& q = c.faces[f];
    const Eigen::Vector3d centre = (c.positions[q[0]] + c.positions[q[1]] + c.positions[q[2]]) / 3;
    CHECK(centre.norm() > 0.85);  // still on the sphere
    CHECK(centre.norm() < 1.0 + 1e-12);
    // A face far from the equator has the label of its hemisphere (a cell is 1/8 of the radius).
    if (std::abs(centre.z()) > 0.2) CHECK(c.labels[f] == (centre.z() > 0 ? 1 : 0));
    north += c.labels[f] == 1 ? 1 : 0;
  }
  CHECK(north > c.faces.size() / 3);
  CHECK(north < 2 * c.faces.size() / 3);
  // Orientation is kept: the normals point outwards.
  for (std::size_t f = 0; f < c.faces.size(); ++f) {
    const auto& q = c.faces[f];
    CHECK(c.normal(f).dot(c.positions[q[0]] + c.positions[q[1]] + c.positions[q[2]]) > 0);
  }
  const picture_mesh again = cluster_vertices(m, 16);
  CHECK(again.faces == c.faces);
  CHECK(again.labels == c.labels);
  CHECK(cluster_vertices(m, 1).faces.size() == m.faces.size());  // no cells: unchanged
}

TEST_CASE("orthographic pictures: the faces facing the viewer, hatched parts hatched") {
  const picture_mesh m = labelled_sphere();
  std::ostringstream one, two;
  const auto style = [](int label) { return part_style{part_colour(label), label == 1}; };
  write_picture_svg(one, m, style, 240, 1, "h1");
  write_picture_svg(two, m, style, 240, 2, "h2");
  // A sphere shows half its faces to each view; the northern ones (half) are hatched.
  const std::size_t drawn = count(one.str(), "<path color=");
  CHECK(drawn * 100 > 45 * m.faces.size());
  CHECK(drawn * 100 < 55 * m.faces.size());
  const std::size_t hatched = count(one.str(), "fill=\"url(#h1)\"");
  CHECK(hatched * 10 > 4 * drawn);
  CHECK(hatched * 10 < 6 * drawn);
  CHECK(count(two.str(), "<path color=") * 10 > 19 * drawn);
  CHECK(count(one.str(), "<pattern id=\"h1\"") == 1);
  // Every point lies inside the picture.
  const orthographic_views v(m.bounding_box(), 240, 2, 0, 0);
  for (int view = 0; view < 2; ++view)
    for (const auto& p : m.positions) {
      const auto x = v.project(view, p);
      CHECK(x[0] >= view * 240);
      CHECK(x[0] <= (view + 1) * 240);
      CHECK(x[1] >= 0);
      CHECK(x[1] <= 240);
    }
}

TEST_CASE("match colours: a pair in one colour, the first object's, and no counterpart hatched") {
  correspondence c;
  c.matched = {{0, 0, 0.25, 0.1, 0}, {1, 2, 0.25, 0.2, 0}, {2, 1, 0.2, 0.3, 0},
               {3, 1, 0.05, 0.3, 0}};  // part 3 of A sends a little to B's 1 too
  c.deleted = {{4, part_pair::unmatched, 0.25, 0.9, 0}, {part_pair::unmatched, 3, 0.25, 0.9, 0}};
  const auto [a, b] = match_styles(c, 5, 4);
  REQUIRE(a.size() == 5);
  REQUIRE(b.size() == 4);
  CHECK(a[0].rgb == part_colour(0));
  CHECK(b[0].rgb == part_colour(0));
  CHECK(a[1].rgb == part_colour(1));
  CHECK(b[2].rgb == part_colour(1));
  CHECK(a[2].rgb == part_colour(2));
  CHECK(b[1].rgb == part_colour(2));  // the larger flow (A's 2) gives B's 1 its colour
  CHECK(a[3].rgb == part_colour(3));
  CHECK_FALSE(a[3].hatched);
  CHECK(a[4].hatched);
  CHECK(b[3].hatched);
  for (std::size_t i = 0; i < 4; ++i) CHECK_FALSE(b[i].hatched != (i == 3));
}
