// Tests of the CGAL side: the Surface_mesh adapter, file input with its errors, round trips
// through CGAL's writers, and the repair stage.
#include <CGAL/IO/polygon_soup_io.h>
#include <doctest/doctest.h>
#include <unistd.h>

#include <arges/cgal/io.hpp>
#include <arges/cgal/repair.hpp>
#include <arges/cgal/surface_mesh.hpp>
#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <cctype>
#include <random>
#include <string>

#include "shapes.hpp"
#include "skip.hpp"

namespace fs = std::filesystem;
using namespace arges;
using surface_mesh = CGAL::Surface_mesh<cgal_point>;

static_assert(triangle_mesh<surface_mesh>);
static_assert(triangle_mesh<CGAL::Surface_mesh<CGAL::Epick::Point_3>>);

namespace {

// A fresh folder per test process, removed at exit.
struct temp_folder {
  fs::path path;
  temp_folder() {
    path = fs::temp_directory_path() / ("arges_test_cgal_io_" + std::to_string(::getpid()));
    fs::create_directories(path);
  }
  ~temp_folder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

fs::path write_file(const std::string& name, const std::string& text) {
  static temp_folder folder;
  static std::atomic<int> counter{0};
  const fs::path p = folder.path / (std::to_string(counter++) + "_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// The error `read_topology` throws on `path`, checked to name the file and `defect`.
std::string expect_defect(const fs::path& path, mesh_defect defect) {
  try {
    (void)read_topology(path);
  } catch (const invalid_mesh& e) {
    const std::string what = e.what();
    CHECK_MESSAGE(e.defect() == defect, what);
    CHECK_MESSAGE(what.rfind(path.string() + ": ", 0) == 0, what);
    return what;
  }
  FAIL("no invalid_mesh thrown for " << path);
  return {};
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// A closed tetrahedron, outward orientation, as OFF text with optional extra face lines.
const std::string tetra_points = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
const std::string tetra_faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

std::string off(std::size_t nv, std::size_t nf, const std::string& body) {
  return "OFF\n" + std::to_string(nv) + " " + std::to_string(nf) + " 0\n" + body;
}

// The vertices and faces of `m` as a CGAL soup, to write with CGAL's writers.
polygon_soup to_soup(const eigen_mesh& m) {
  polygon_soup s;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
    s.points.emplace_back(m.V(v, 0), m.V(v, 1), m.V(v, 2));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    s.polygons.push_back({static_cast<std::size_t>(m.F(f, 0)), static_cast<std::size_t>(m.F(f, 1)),
                          static_cast<std::size_t>(m.F(f, 2))});
  return s;
}

template <class M>
M make_model(const eigen_mesh& m);
template <>
eigen_mesh make_model<eigen_mesh>(const eigen_mesh& m) {
  return m;
}
template <>
test::archetype_mesh make_model<test::archetype_mesh>(const eigen_mesh& m) {
  return test::to_archetype(m);
}
template <>
surface_mesh make_model<surface_mesh>(const eigen_mesh& m) {
  return to_surface_mesh(m);
}

}  // namespace

TEST_CASE_TEMPLATE("every mesh model gives the same topology and areas", M, eigen_mesh,
                   test::archetype_mesh, surface_mesh) {
  const eigen_mesh e = test::transformed(test::icosphere(2), 1.7);
  const M m = make_model<M>(e);
  const topology a = make_topology(e), b = make_topology(m);
  REQUIRE(b.positions.size() == a.positions.size());
  REQUIRE(b.faces.size() == a.faces.size());
  CHECK(b.faces == a.faces);
  CHECK(b.edge_vertices == a.edge_vertices);
  CHECK(b.face_neighbors == a.face_neighbors);
  CHECK(b.neighbors == a.neighbors);
  CHECK(b.area == doctest::Approx(a.area).epsilon(1e-14));
  for (std::size_t v = 0; v < a.vertex_areas.size(); ++v)
    CHECK(b.vertex_areas[v] == doctest::Approx(a.vertex_areas[v]).epsilon(1e-14));
  // The sphere of radius 1.7: the inscribed icosphere's area is a little below 4 pi r^2.
  CHECK(a.area < 4 * M_PI * 1.7 * 1.7);
  CHECK(a.area > 0.97 * 4 * M_PI * 1.7 * 1.7);
}

TEST_CASE("a valid OFF file reads with the file's order") {
  const fs::path p = write_file("tetra.off", off(4, 4, tetra_points + tetra_faces));
  const eigen_mesh m = read_mesh(p);
  CHECK(m.V.rows() == 4);
  CHECK(m.F.rows() == 4);
  CHECK(m.F.row(1) == Eigen::RowVector3i(0, 1, 3));
  CHECK(m.V.row(3) == Eigen::RowVector3d(0, 0, 1));
  const topology t = read_topology(p);
  CHECK(t.area == doctest::Approx(1.5 + std::sqrt(3.0) / 2));
  const surface_mesh s = read_surface_mesh(p);
  CHECK(s.number_of_faces() == 4);
  CHECK(mesh_traits<surface_mesh>::face(s, 1) == std::array<std::size_t, 3>{0, 1, 3});
}

TEST_CASE("convex polygons are fanned, non-convex ones rejected") {
  // The unit cube as 6 outward quads.
  const std::string cube = off(8, 6,
                               "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                               "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n"
                               "4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n");
  const topology t = read_topology(write_file("cube.off", cube));
  CHECK(t.faces.size() == 12);
  CHECK(t.area == doctest::Approx(6.0));
  CHECK(t.faces[0] == std::array<index_t, 3>{0, 3, 2});
  CHECK(t.faces[1] == std::array<index_t, 3>{0, 2, 1});

  // An L-shaped hexagon.
  const std::string l_shape =
      off(6, 1, "0 0 0\n2 0 0\n2 1 0\n1 1 0\n1 2 0\n0 2 0\n6 0 1 2 3 4 5\n");
  const std::string what = expect_defect(write_file("l.off", l_shape), mesh_defect::unreadable);
  CHECK(contains(what, "face 0"));
  CHECK(contains(what, "not convex"));
}

TEST_CASE("file defects: missing, empty, unknown format, truncated, malformed") {
  SUBCASE("missing file") {
    const fs::path p = write_file("x.off", "").parent_path() / "no_such_mesh.off";
    CHECK(contains(expect_defect(p, mesh_defect::unreadable), "no such file"));
  }
  SUBCASE("empty file") {
    CHECK(contains(expect_defect(write_file("empty.off", ""), mesh_defect::empty), "empty"));
    (void)expect_defect(write_file("empty.obj", ""), mesh_defect::empty);
    (void)expect_defect(write_file("empty.stl", ""), mesh_defect::empty);
    (void)expect_defect(write_file("empty.ply", ""), mesh_defect::empty);
    // Not empty but with no data: only a comment, or a header that announces nothing.
    (void)expect_defect(write_file("comment.off", "# nothing\n"), mesh_defect::empty);
    (void)expect_defect(write_file("zero.off", off(0, 0, "")), mesh_defect::empty);
  }
  SUBCASE("unknown format") {
    const std::string what =
        expect_defect(write_file("tetra.xyz", tetra_points), mesh_defect::unreadable);
    CHECK(contains(what, "unknown format '.xyz'"));
    (void)expect_defect(write_file("no_extension", tetra_points), mesh_defect::unreadable);
  }
  SUBCASE("truncated OFF: the header announces more vertices than the file has") {
    const std::string what = expect_defect(write_file("trunc.off", off(100, 4, tetra_points)),
                                           mesh_defect::unreadable);
    CHECK(contains(what, "truncated"));
    CHECK(contains(what, "100 vertices"));
    CHECK(contains(what, "after 4 vertices"));
  }
  SUBCASE("truncated OFF: faces missing") {
    const std::string what =
        expect_defect(write_file("trunc_faces.off", off(4, 4, tetra_points + "3 0 2 1\n")),
                      mesh_defect::unreadable);
    CHECK(contains(what, "after 1 faces"));
  }
  SUBCASE("malformed OFF: a word for a number, a missing keyword") {
    const std::string what = expect_defect(
        write_file("word.off", off(4, 4, "0 0 0\n1 zero 0\n0 1 0\n0 0 1\n" + tetra_faces)),
        mesh_defect::unreadable);
    CHECK(contains(what, "line 4: vertex 1: 'zero' is not a number"));
    CHECK(contains(expect_defect(write_file("nokey.off", "4 4 0\n" + tetra_points + tetra_faces),
                                 mesh_defect::unreadable),
                   "line 1: expected the keyword OFF"));
  }
  SUBCASE("binary bytes are quoted as a short, escaped excerpt") {
    // A binary file named .off: one token of 600 raw bytes (no whitespace, no '#').
    std::string bytes;
    std::mt19937 rng(3);
    while (bytes.size() < 600) {
      const auto c = static_cast<char>(rng() & 0xff);
      if (!std::isspace(static_cast<unsigned char>(c)) && c != '#' && c != 0) bytes += c;
    }
    bytes[0] = '\xb9';
    bytes[1] = '\xf6';
    bytes[2] = '*';
    bytes[3] = 's';
    const std::string what =
        expect_defect(write_file("binary.off", bytes), mesh_defect::unreadable);
    CHECK(contains(what, "line 1: expected the keyword OFF, found '\\xb9\\xf6*s"));
    CHECK(contains(what, "...'"));
    CHECK(what.size() < 200);
    CHECK(std::all_of(what.begin(), what.end(), [](char c) { return c >= 0x20 && c < 0x7f; }));
    // A printable token stays as it is, a short one uncut.
    CHECK(contains(expect_defect(write_file("nokey2.off", "OFX\n" + tetra_points),
                                 mesh_defect::unreadable),
                   "expected the keyword OFF, found 'OFX'"));
  }
  SUBCASE("malformed PLY and STL") {
    CHECK(contains(expect_defect(write_file("bad.ply", "garbage\n"), mesh_defect::unreadable),
                   "ply reader failed"));
    (void)expect_defect(write_file("bad.stl", "solid x\n garbage\n"), mesh_defect::empty);
  }
}

TEST_CASE("file defects: index out of range and non-finite coordinates, with the line") {
  SUBCASE("OFF index out of range") {
    const std::string what = expect_defect(
        write_file("range.off", off(4, 4, tetra_points + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 9\n")),
        mesh_defect::index_out_of_range);
    CHECK(contains(what, "line 10: face 3 names vertex 9 of 4"));
  }
  SUBCASE("OFF negative index") {
    (void)expect_defect(
        write_file("neg.off", off(4, 4, tetra_points + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 -1\n")),
        mesh_defect::index_out_of_range);
  }
  SUBCASE("OBJ index out of range") {
    const std::string what = expect_defect(
        write_file("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 9\n"),
        mesh_defect::index_out_of_range);
    CHECK(contains(what, "line 8: face 3 names vertex 8"));
  }
  SUBCASE("OFF NaN and infinity") {
    const std::string what = expect_defect(
        write_file("nan.off", off(4, 4, "0 0 0\n1 nan 0\n0 1 0\n0 0 1\n" + tetra_faces)),
        mesh_defect::non_finite_coordinate);
    CHECK(contains(what, "line 4: vertex 1"));
    const std::string inf = off(4, 4, "0 0 0\n1 0 0\n0 1 -inf\n0 0 1\n" + tetra_faces);
    (void)expect_defect(write_file("inf.off", inf), mesh_defect::non_finite_coordinate);
  }
  SUBCASE("OBJ NaN") {
    const std::string what = expect_defect(
        write_file("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 NaN\n"
                              "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"),
        mesh_defect::non_finite_coordinate);
    CHECK(contains(what, "line 4: vertex 3"));
  }
  SUBCASE("binary STL with a NaN coordinate") {
    // 80-byte header, count, then per triangle: normal, 3 vertices (float32 LE), attribute.
    std::string stl(80, ' ');
    auto put_u32 = [&](std::uint32_t x) { stl.append(reinterpret_cast<const char*>(&x), 4); };
    auto put_f = [&](float x) { stl.append(reinterpret_cast<const char*>(&x), 4); };
    put_u32(1);
    for (float x : {0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, std::nanf(""), 0.f})
      put_f(x);
    stl.append(2, '\0');
    CHECK(contains(expect_defect(write_file("nan.stl", stl), mesh_defect::non_finite_coordinate),
                   "triangle 0, corner 2"));
    const std::string ascii =
        "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
        "vertex 0 nan 0\nendloop\nendfacet\nendsolid t\n";
    CHECK(contains(expect_defect(write_file("nan_ascii.stl", ascii),
                                 mesh_defect::non_finite_coordinate),
                   "line 6"));
  }
}

TEST_CASE("file defects: the topology checks, with the path in front") {
  SUBCASE("open boundary") {
    const std::string body = tetra_points + "3 0 2 1\n3 0 1 3\n3 0 3 2\n";
    const std::string what =
        expect_defect(write_file("open.off", off(4, 3, body)), mesh_defect::open_boundary);
    CHECK(contains(what, "open boundary: edge"));
  }
  SUBCASE("non-manifold edge: two tetrahedra sharing edge (0, 1)") {
    const std::string body = tetra_points + "0 -1 0\n0 0 -1\n" + tetra_faces +
                             "3 0 1 4\n3 0 5 1\n3 0 4 5\n3 1 5 4\n";
    const std::string what =
        expect_defect(write_file("nm_edge.off", off(6, 8, body)), mesh_defect::non_manifold_edge);
    CHECK(contains(what, "edge (0, 1) belongs to 4 faces"));
  }
  SUBCASE("non-manifold vertex: two tetrahedra sharing vertex 0") {
    const std::string body = tetra_points + "-1 0 0\n0 -1 0\n0 0 -1\n" + tetra_faces +
                             "3 0 4 5\n3 0 5 6\n3 0 6 4\n3 4 6 5\n";
    const std::string what = expect_defect(write_file("nm_vertex.off", off(7, 8, body)),
                                           mesh_defect::non_manifold_vertex);
    CHECK(contains(what, "vertex 0"));
  }
  SUBCASE("inconsistent orientation") {
    const std::string what = expect_defect(
        write_file("flip.off", off(4, 4, tetra_points + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 3 2\n")),
        mesh_defect::inconsistent_orientation);
    CHECK(contains(what, "same direction"));
  }
  SUBCASE("several components") {
    const std::string body = tetra_points + "5 0 0\n6 0 0\n5 1 0\n5 0 1\n" + tetra_faces +
                             "3 4 6 5\n3 4 5 7\n3 4 7 6\n3 5 6 7\n";
    (void)expect_defect(write_file("two.off", off(8, 8, body)), mesh_defect::several_components);
  }
  SUBCASE("duplicated face") {
    const std::string what = expect_defect(
        write_file("dup.off", off(4, 5, tetra_points + tetra_faces + "3 0 1 3\n")),
        mesh_defect::duplicated_face);
    CHECK(contains(what, "duplicated face"));
  }
  SUBCASE("degenerate face: a repeated vertex, a zero area") {
    (void)expect_defect(write_file("repeat.off", off(4, 4, tetra_points + "3 0 2 1\n3 0 1 3\n"
                                                                          "3 0 3 2\n3 1 1 3\n")),
                        mesh_defect::degenerate_face);
    // A tetrahedron whose apex lies on the edge (1, 2): faces on it have zero area.
    const std::string what = expect_defect(
        write_file("flat.off", off(4, 4, "0 0 0\n1 0 0\n0 1 0\n0.5 0.5 0\n" + tetra_faces)),
        mesh_defect::degenerate_face);
    CHECK(contains(what, "zero area"));
  }
  SUBCASE("a face of two vertices") {
    (void)expect_defect(write_file("two.off", off(4, 2, tetra_points + "3 0 2 1\n2 0 1\n")),
                        mesh_defect::degenerate_face);
  }
}

TEST_CASE("round trips through CGAL's writers: OFF, OBJ, PLY, STL") {
  const eigen_mesh m = test::transformed(test::icosphere(2), 2.5);
  const topology reference = make_topology(m);
  const polygon_soup s = to_soup(m);
  for (const char* ext : {"off", "obj", "ply", "stl"}) {
    CAPTURE(ext);
    const fs::path p = write_file(std::string("sphere.") + ext, "");
    REQUIRE(CGAL::IO::write_polygon_soup(p.string(), s.points, s.polygons,
                                         CGAL::parameters::stream_precision(17)));
    const eigen_mesh r = read_mesh(p);
    REQUIRE(r.V.rows() == m.V.rows());
    REQUIRE(r.F.rows() == m.F.rows());
    const topology t = read_topology(p);
    if (std::string(ext) == "stl") {
      // STL stores float triangles: the reader merges equal points in its own order.
      CHECK(t.area == doctest::Approx(reference.area).epsilon(1e-6));
    } else {
      CHECK(r.F == m.F);
      CHECK(r.V == m.V);
      CHECK(t.area == reference.area);
    }
  }
}

TEST_CASE("the one-pass OFF parser gives CGAL's reader's mesh, or leaves the file to it") {
  // Files the parser takes, and files it leaves to CGAL (comment, colour, COFF, a quad,
  // a blank-separated layout): read_mesh is the same either way.
  const std::string quad = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"p1.off", off(4, 4, tetra_points + tetra_faces)},
           {"p2.off", "OFF\r\n4 4 0\r\n" + tetra_points + tetra_faces},
           {"p3.off", "# a comment\n" + off(4, 4, tetra_points + tetra_faces)},
           {"p4.off", off(4, 4, tetra_points + "3 0 2 1 255 0 0\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")},
           {"p6.off", off(4, 1, quad + "4 0 1 2 3\n")}}) {
    CAPTURE(name);
    const fs::path p = write_file(name, text);
    const eigen_mesh a = read_mesh(p), b = triangulate(read_polygon_soup(p), p);
    CHECK(a.V == b.V);
    CHECK(a.F == b.F);
  }
  CHECK(detail::parse_triangle_off(off(4, 4, tetra_points + tetra_faces)).has_value());
  for (const std::string& text :
       {"# c\n" + off(4, 4, tetra_points + tetra_faces), off(4, 1, quad + "4 0 1 2 3\n"),
        off(4, 4, tetra_points + "3 0 2 9\n"), off(4, 4, tetra_points),
        off(4, 4, "0 0 0\n1 nan 0\n0 1 0\n0 0 1\n" + tetra_faces),
        "COFF\n4 4 0\n" + tetra_points + tetra_faces}) {
    CAPTURE(text);
    CHECK_FALSE(detail::parse_triangle_off(text).has_value());
  }
  // Its errors are the CGAL path's: a bad file is diagnosed as before.
  CHECK(contains(expect_defect(write_file("p8.off", off(4, 4, tetra_points + "3 0 2 9\n")),
                               mesh_defect::index_out_of_range),
                 "names vertex 9 of 4"));
}

TEST_CASE("the one-pass OFF parser reads the PSB as CGAL's reader does, bit for bit") {
  const std::string psb = test::psb_folder().string();
  if (psb.empty()) ARGES_SKIP(test::psb_missing);
  for (int i = 1; i <= 400; i += 7) {
    const fs::path p = fs::path(psb) / "off" / (std::to_string(i) + ".off");
    if (!fs::exists(p)) continue;
    CAPTURE(p.string());
    REQUIRE(detail::read_common_off(p).has_value());
    const eigen_mesh a = read_mesh(p), b = triangulate(read_polygon_soup(p), p);
    CHECK(std::memcmp(a.V.data(), b.V.data(), sizeof(double) * std::size_t(a.V.size())) == 0);
    CHECK(a.F == b.F);
  }
}

TEST_CASE("PSB meshes read and are valid closed manifolds") {
  const std::string psb = test::psb_folder().string();
  if (psb.empty()) ARGES_SKIP(test::psb_missing);
  for (int n : {1, 87, 165, 281, 399}) {
    const fs::path p = fs::path(psb) / "off" / (std::to_string(n) + ".off");
    CAPTURE(p);
    const topology t = read_topology(p);
    CHECK(t.faces.size() >= 2000);
    CHECK(2 * t.edge_vertices.size() == 3 * t.faces.size());
  }
}

// ---------------------------------------------------------------------------------------------
// Repair (cgal/repair.hpp).

namespace {

// `m` with the faces of `flip` traversed the other way.
eigen_mesh flipped(eigen_mesh m, const std::vector<Eigen::Index>& flip) {
  for (Eigen::Index f : flip) std::swap(m.F(f, 1), m.F(f, 2));
  return m;
}

// The faces of `m` whose centroid satisfies `pred`.
template <class P>
std::vector<Eigen::Index> faces_where(const eigen_mesh& m, P pred) {
  std::vector<Eigen::Index> out;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector3d c =
        (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))).transpose() / 3;
    if (pred(c)) out.push_back(f);
  }
  return out;
}

// The union of two meshes, b's vertices after a's; the vertices of b listed in `glue` as
// (b vertex, a vertex) are replaced by a's, which makes the two share them.
eigen_mesh joined(const eigen_mesh& a, const eigen_mesh& b,
                  const std::vector<std::pair<int, int>>& glue = {}) {
  std::vector<int> map(static_cast<std::size_t>(b.V.rows()), -1);
  for (const auto& [vb, va] : glue) map[static_cast<std::size_t>(vb)] = va;
  int next = static_cast<int>(a.V.rows());
  for (auto& x : map)
    if (x < 0) x = next++;
  eigen_mesh m;
  m.V.resize(next, 3);
  m.V.topRows(a.V.rows()) = a.V;
  for (Eigen::Index v = 0; v < b.V.rows(); ++v)
    if (const int w = map[static_cast<std::size_t>(v)]; w >= a.V.rows()) m.V.row(w) = b.V.row(v);
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F.topRows(a.F.rows()) = a.F;
  for (Eigen::Index f = 0; f < b.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      m.F(a.F.rows() + f, k) = map[static_cast<std::size_t>(b.F(f, k))];
  return m;
}

eigen_mesh translated(eigen_mesh m, const Eigen::RowVector3d& t) {
  m.V.rowwise() += t;
  return m;
}

mesh_defect defect_of(const eigen_mesh& m) {
  try {
    validate(m);
  } catch (const invalid_mesh& e) {
    return e.defect();
  }
  FAIL("the mesh is valid");
  return mesh_defect::empty;
}

// Checks what every repair must give: a valid closed manifold, a report that says it changed
// and names the input's defect, and the same area as `clean` within 1 %.
repaired_mesh check_repair(const eigen_mesh& broken, const eigen_mesh& clean,
                           const repair_options& options = {}) {
  const mesh_defect defect = defect_of(broken);
  repaired_mesh r = repair(broken, options);
  CAPTURE(r.report.to_string());
  CHECK(r.report.changed);
  CHECK(r.report.input_defect == defect);
  validate(r.mesh);
  CHECK(2 * r.topo.edge_vertices.size() == 3 * r.topo.faces.size());
  CHECK(r.topo.area == doctest::Approx(make_topology(clean).area).epsilon(0.01));
  CHECK(r.topo.faces.size() == static_cast<std::size_t>(r.mesh.F.rows()));
  return r;
}

}  // namespace

TEST_CASE("repair: a valid mesh passes through byte for byte") {
  for (const eigen_mesh& m : {test::icosphere(2), test::renumbered(test::icosphere(3))}) {
    const repaired_mesh r = repair(m);
    CHECK_FALSE(r.report.changed);
    CHECK(r.report.to_string() == "unchanged");
    CHECK(r.report.to_json().rfind("{\"changed\": false, \"points_merged\": 0", 0) == 0);
    REQUIRE(r.mesh.V.rows() == m.V.rows());
    REQUIRE(r.mesh.F.rows() == m.F.rows());
    CHECK(std::memcmp(r.mesh.V.data(), m.V.data(), sizeof(double) * std::size_t(m.V.size())) == 0);
    CHECK(r.mesh.F == m.F);
    CHECK(r.topo.faces.size() == static_cast<std::size_t>(m.F.rows()));
  }
}

TEST_CASE("repair: one flipped face") {
  const eigen_mesh clean = test::icosphere(2);
  const repaired_mesh r = check_repair(flipped(clean, {17}), clean);
  CHECK(r.report.faces_flipped == 1);
  CHECK(r.mesh.V.rows() == clean.V.rows());
  CHECK(r.mesh.F.rows() == clean.F.rows());
  CHECK(r.report.vertices_split == 0);
  CHECK(r.report.to_string() == "repaired (inconsistent_orientation): 1 faces flipped");
  CHECK(r.report.to_json().find("\"faces_flipped\": 1,") != std::string::npos);
  CHECK(r.report.to_json().find("\"input_defect\": \"inconsistent_orientation\"") !=
        std::string::npos);
}

TEST_CASE("repair: a flipped region, half and three quarters of the faces") {
  const eigen_mesh clean = test::icosphere(3);
  for (double z : {0.0, -0.5}) {
    CAPTURE(z);
    const auto region = faces_where(clean, [&](const Eigen::Vector3d& c) { return c.z() > z; });
    const repaired_mesh r = check_repair(flipped(clean, region), clean);
    // Outward orientation is geometric: exactly the flipped faces are turned back.
    CHECK(r.report.faces_flipped == region.size());
    CHECK(r.mesh.V.rows() == clean.V.rows());
    CHECK(r.mesh.F.rows() == clean.F.rows());
  }
}

TEST_CASE("repair: the whole mesh inside out") {
  const eigen_mesh clean = test::icosphere(2);
  std::vector<Eigen::Index> all(static_cast<std::size_t>(clean.F.rows()));
  for (std::size_t f = 0; f < all.size(); ++f) all[f] = static_cast<Eigen::Index>(f);
  // Consistent but inward: make_topology rejects it (inside_out: the Katz-Tal capacities
  // need the outward sign of the dihedral angles), and repair turns every face over.
  const repaired_mesh r = check_repair(flipped(clean, all), clean);
  CHECK(r.report.input_defect == mesh_defect::inside_out);
  CHECK(r.report.faces_flipped == static_cast<std::size_t>(clean.F.rows()));
  CHECK(r.mesh.V.rows() == clean.V.rows());
}

TEST_CASE("repair: duplicated faces, with either orientation") {
  const eigen_mesh clean = test::icosphere(2);
  for (bool reverse : {false, true}) {
    eigen_mesh m = clean;
    m.F.conservativeResize(m.F.rows() + 1, 3);
    m.F.row(m.F.rows() - 1) = clean.F.row(30);
    if (reverse) std::swap(m.F(m.F.rows() - 1, 0), m.F(m.F.rows() - 1, 1));
    const repaired_mesh r = check_repair(m, clean);
    CHECK(r.report.duplicate_faces_removed == 1);
    CHECK(r.mesh.F.rows() == clean.F.rows());
    CHECK(r.mesh.V.rows() == clean.V.rows());
    CHECK(r.report.faces_flipped == 0);
  }
}

TEST_CASE("repair: two spheres glued at one vertex") {
  // Vertex 3 of the icosphere is the antipode of vertex 0: the sphere moved by twice vertex 0
  // touches the first one at vertex 0 exactly.
  const eigen_mesh a = test::icosphere(2), small = test::icosphere(1);
  const Eigen::RowVector3d p = a.V.row(0);
  const eigen_mesh m = joined(a, translated(small, 2 * p), {{3, 0}});
  CHECK(defect_of(m) == mesh_defect::non_manifold_vertex);
  // The small sphere is a fifth of the faces and half the area: above the default max_loss.
  const repaired_mesh r = check_repair(m, a, {.max_loss = 0.5});
  CHECK(r.report.vertices_split == 1);
  CHECK(r.report.components_dropped == 1);
  CHECK(r.report.faces_dropped == static_cast<std::size_t>(small.F.rows()));
  // The vertices of the big sphere, the split copy went with the small one.
  CHECK(r.mesh.V.rows() == m.V.rows() + 1 - small.V.rows());
  CHECK(r.mesh.F.rows() == a.F.rows());

  // Without keeping the largest component, the input's error stands.
  CHECK_THROWS_AS(repair(m, {.keep_largest_component = false}), invalid_mesh);
  try {
    (void)repair(m, {.keep_largest_component = false});
  } catch (const invalid_mesh& e) {
    CHECK(e.defect() == mesh_defect::non_manifold_vertex);
    CHECK(contains(e.what(), "repair failed: 2 connected components"));
  }
}

TEST_CASE("repair: an edge shared by four faces") {
  // A small tetrahedron glued on edge (a, b) of the sphere, outside it.
  const eigen_mesh a = test::icosphere(2);
  const int va = a.F(0, 0), vb = a.F(0, 1);
  const Eigen::RowVector3d pa = a.V.row(va), pb = a.V.row(vb);
  const Eigen::RowVector3d mid = (pa + pb) / 2, out = mid.normalized();
  eigen_mesh tet;
  tet.V.resize(4, 3);
  tet.V << pa, pb, mid + 0.2 * out + 0.1 * (pb - pa).cross(out),
      mid + 0.2 * out - 0.1 * (pb - pa).cross(out);
  tet.F.resize(4, 3);
  tet.F << 0, 1, 2, 1, 0, 3, 0, 3, 2, 1, 2, 3;
  const eigen_mesh m = joined(a, tet, {{0, va}, {1, vb}});
  CHECK(defect_of(m) == mesh_defect::non_manifold_edge);
  const repaired_mesh r = check_repair(m, a);
  CHECK(r.report.vertices_split >= 2);
  CHECK(r.report.components_dropped == 1);
  CHECK(r.report.faces_dropped == 4);
  CHECK(r.mesh.V.rows() == a.V.rows());
  CHECK(r.mesh.F.rows() == a.F.rows());
}

TEST_CASE("repair: a missing face is filled, a large hole is not") {
  const eigen_mesh clean = test::icosphere(2);
  eigen_mesh m = clean;
  m.F.row(9) = m.F.row(m.F.rows() - 1);
  m.F.conservativeResize(m.F.rows() - 1, 3);
  const repaired_mesh r = check_repair(m, clean);
  CHECK(r.report.holes_filled == 1);
  CHECK(r.report.hole_faces_added == 1);
  CHECK(r.mesh.F.rows() == clean.F.rows());

  // The southern hemisphere, removed: a hole of many edges stays and the mesh is rejected.
  const auto north = faces_where(clean, [](const Eigen::Vector3d& c) { return c.z() > 0; });
  eigen_mesh cap = clean;
  cap.F.resize(static_cast<Eigen::Index>(north.size()), 3);
  for (std::size_t i = 0; i < north.size(); ++i)
    cap.F.row(static_cast<Eigen::Index>(i)) = clean.F.row(north[i]);
  try {
    (void)repair(cap);
    FAIL("a hemisphere was repaired");
  } catch (const invalid_mesh& e) {
    CHECK(e.defect() == mesh_defect::open_boundary);
    CHECK(contains(e.what(), "repair failed"));
  }
}

TEST_CASE("repair: several components keep the largest") {
  const eigen_mesh a = test::icosphere(2), b = test::icosphere(1);
  const eigen_mesh m = joined(a, translated(b, {5, 0, 0}));
  // A fifth of the faces and half the area: above the default max_loss.
  CHECK_THROWS_AS(repair(m), invalid_mesh);
  const repaired_mesh r = check_repair(m, a, {.max_loss = 0.5});
  CHECK(r.report.components_dropped == 1);
  CHECK(r.report.faces_dropped == static_cast<std::size_t>(b.F.rows()));
  CHECK(r.mesh.V.rows() == a.V.rows());
}

TEST_CASE("repair: a zero-area face") {
  // Edge (a, b) of face 0 split at its midpoint m on one side only, closed by the zero-area
  // triangle (m, a, b): a closed manifold with one degenerate face.
  const eigen_mesh clean = test::icosphere(2);
  eigen_mesh m = clean;
  const int a = m.F(0, 0), b = m.F(0, 1), c = m.F(0, 2);
  const int mid = static_cast<int>(m.V.rows());
  m.V.conservativeResize(mid + 1, 3);
  m.V.row(mid) = (m.V.row(a) + m.V.row(b)) / 2;
  m.F.row(0) << a, mid, c;
  m.F.conservativeResize(m.F.rows() + 2, 3);
  m.F.row(m.F.rows() - 2) << mid, b, c;
  m.F.row(m.F.rows() - 1) << mid, a, b;
  CHECK(defect_of(m) == mesh_defect::degenerate_face);
  const repaired_mesh r = check_repair(m, clean);
  CHECK(r.report.degenerate_faces_removed >= 1);
  CHECK(r.mesh.V.rows() <= m.V.rows());
}

TEST_CASE("repair: a random triangle soup is rejected with the input's error") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  eigen_mesh m;
  m.V.resize(300, 3);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) m.V.row(v) << u(rng), u(rng), u(rng);
  m.F.resize(100, 3);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    m.F.row(f) << static_cast<int>(3 * f), static_cast<int>(3 * f + 1), static_cast<int>(3 * f + 2);
  const mesh_defect defect = defect_of(m);
  try {
    (void)repair(m);
    FAIL("a random soup was repaired");
  } catch (const invalid_mesh& e) {
    CHECK(e.defect() == defect);
    CHECK(contains(e.what(), "repair failed: the largest of 100 connected components has 1 of"));
  }
}

TEST_CASE("repair: defects no repair addresses keep their error") {
  eigen_mesh m = test::icosphere(1);
  m.V(4, 1) = std::nan("");
  CHECK_THROWS_WITH_AS(repair(m), doctest::Contains("non-finite coordinate"), invalid_mesh);
  m = test::icosphere(1);
  m.F(3, 2) = 1000;
  CHECK_THROWS_AS(repair(m), invalid_mesh);
}

TEST_CASE("repair: from a file, with the path in the error") {
  const fs::path dup =
      write_file("dup_repair.off", off(4, 5, tetra_points + tetra_faces + "3 0 1 3\n"));
  const repaired_mesh r = read_repaired(dup);
  CHECK(r.report.duplicate_faces_removed == 1);
  CHECK(r.mesh.F.rows() == 4);
  // Two triangles: filling their hole would double the faces, so they stay open.
  const fs::path open = write_file("half.off", off(4, 2, tetra_points + "3 0 2 1\n3 0 1 3\n"));
  try {
    (void)read_repaired(open);
    FAIL("two triangles were repaired");
  } catch (const invalid_mesh& e) {
    CHECK(e.defect() == mesh_defect::open_boundary);
    CHECK(std::string(e.what()).rfind(open.string() + ": open boundary", 0) == 0);
  }
}

TEST_CASE("repair: PSB mesh 351, zero-area faces CGAL leaves, stays outward") {
  const std::string psb = test::psb_folder().string();
  if (psb.empty()) ARGES_SKIP(test::psb_missing);
  const fs::path p = fs::path(psb) / "off" / "351.off";
  const eigen_mesh m = read_mesh(p);
  CHECK(defect_of(m) == mesh_defect::degenerate_face);
  const repaired_mesh r = read_repaired(p);
  CAPTURE(r.report.to_string());
  CHECK(r.report.degenerate_faces_removed >= 1);
  CHECK(r.report.faces_flipped == 0);
  CHECK(r.mesh.V.rows() < m.V.rows());
  // Zero-area faces removed: the area is the input's.
  double area = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  CHECK(r.topo.area == doctest::Approx(area).epsilon(1e-3));
}
