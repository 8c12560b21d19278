// Tests of the CGAL side: the Surface_mesh adapter, file input with its errors, round trips
// through CGAL's writers, and the repair stage.
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <doctest/doctest.h>
#include <unistd.h>

#include <arges/cgal/io.hpp>
#include <arges/cgal/repair.hpp>
#include <arges/cgal/surface_mesh.hpp>
#include <arges/io/mesh_file.hpp>
#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "shapes.hpp"
#include "skip.hpp"

// The largest single allocation since the last reset: the readers must not allocate what a
// header announces before the data is there. (GCC, inlining this operator new beside the
// library's, would warn of a mismatched free where there is none.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
static std::atomic<std::size_t> largest_allocation{0};
void* operator new(std::size_t n) {
  std::size_t seen = largest_allocation.load(std::memory_order_relaxed);
  while (n > seen && !largest_allocation.compare_exchange_weak(seen, n)) {
  }
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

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
                   "line 1: expected the keyword ply, found 'garbage'"));
    CHECK(contains(expect_defect(write_file("bad.stl", "solid x\n garbage\n"),
                                 mesh_defect::unreadable),
                   "line 2: unexpected 'garbage' in a solid"));
    (void)expect_defect(write_file("nofacet.stl", "solid x\nendsolid x\n"), mesh_defect::empty);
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

namespace {

// The error of reading `path`, checked to name the file and `defect`, and to contain `part`.
void expect_refusal(const std::string& name, const std::string& text, mesh_defect defect,
                    const std::string& part) {
  CAPTURE(name);
  const std::string what = expect_defect(write_file(name, text), defect);
  CHECK_MESSAGE(contains(what, part), what);
}

// A PLY header of the given format and body lines, then `data`.
std::string ply(const std::string& format, const std::string& header, const std::string& data) {
  return "ply\nformat " + format + " 1.0\n" + header + "end_header\n" + data;
}

const std::string tetra_ply_vertices =
    "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n";
const std::string tetra_ply_header =
    tetra_ply_vertices + "element face 4\nproperty list uchar int vertex_indices\n";
const std::string tetra_ply_data = tetra_points + tetra_faces;

}  // namespace

TEST_CASE("hostile PLY: the header's grammar is checked before any data is read") {
  // 38 bytes: a property before any element (CGAL's reader crashed on it).
  const std::string crash = "ply\nformat ascii 1.0\nproperty float x\n";
  REQUIRE(crash.size() == 38);
  expect_refusal("crash.ply", crash, mesh_defect::unreadable, "line 3: property before any element");
  expect_refusal("noformat.ply", "ply\nelement vertex 4\n", mesh_defect::unreadable,
                 "line 2: expected \"format ascii|binary_little_endian|binary_big_endian 1.0\"");
  expect_refusal("fmt.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n",
                 mesh_defect::unreadable, "line 2: unknown format 'binary_middle_en...'");
  expect_refusal("version.ply", "ply\nformat ascii 2.0\nend_header\n", mesh_defect::unreadable,
                 "line 2: expected");
  expect_refusal("type.ply", ply("ascii", "element vertex 1\nproperty float128 x\n", ""),
                 mesh_defect::unreadable, "line 4: unknown type 'float128'");
  expect_refusal("listcount.ply",
                 ply("ascii", "element face 1\nproperty list float int vertex_indices\n", ""),
                 mesh_defect::unreadable, "line 4: a list count of type 'float'");
  expect_refusal("keyword.ply", ply("ascii", "elemental vertex 1\n", ""), mesh_defect::unreadable,
                 "line 3: unknown header line 'elemental'");
  expect_refusal("noend.ply", "ply\nformat ascii 1.0\nelement vertex 4\n", mesh_defect::unreadable,
                 "truncated header");
  expect_refusal("count.ply", ply("ascii", "element vertex 3.5\n", ""), mesh_defect::unreadable,
                 "line 3: expected \"element NAME COUNT\"");
  expect_refusal("negative.ply", ply("ascii", "element vertex -4\n", ""), mesh_defect::unreadable,
                 "line 3: expected \"element NAME COUNT\"");
  expect_refusal("twice.ply", ply("ascii", "element vertex 1\nproperty float x\nproperty float x\n", ""),
                 mesh_defect::unreadable, "line 5: a second property 'x'");
  expect_refusal("noz.ply",
                 ply("ascii", "element vertex 1\nproperty float x\nproperty float y\n", "0 0\n"),
                 mesh_defect::unreadable, "line 3: the element 'vertex' has no property z");
  // Names of the file's own are quoted printable, as any token is.
  const std::string what = expect_defect(
      write_file("name.ply", ply("ascii", "element \xff\x01 1\nproperty float \x80\n", "x\n")),
      mesh_defect::unreadable);
  CHECK(contains(what, "element '\\xff\\x01' 0, property '\\x80'"));
  CHECK(std::all_of(what.begin(), what.end(), [](char c) { return c >= 0x20 && c < 0x7f; }));
  expect_refusal("noindices.ply",
                 ply("ascii", tetra_ply_vertices + "element face 1\nproperty int v\n",
                     tetra_points + "0\n"),
                 mesh_defect::unreadable, "has no list of integers vertex_indices");
}

TEST_CASE("hostile PLY: counts against the file's size, values exact and in range") {
  SUBCASE("a count the bytes left cannot hold is refused before anything is allocated") {
    largest_allocation = 0;
    expect_refusal("huge.ply",
                   ply("ascii",
                       "element vertex 100000000\nproperty float x\nproperty float y\n"
                       "property float z\n",
                       "0 0 0\n"),
                   mesh_defect::unreadable,
                   "line 3: the header announces 100000000 elements 'vertex', more than the 6 "
                   "bytes left can hold");
    CHECK(largest_allocation < 100000);
    expect_refusal("huge_binary.ply",
                   ply("binary_little_endian",
                       "element vertex 4000000000\nproperty double x\nproperty double y\n"
                       "property double z\n",
                       std::string(24, '\0')),
                   mesh_defect::unreadable, "more than the 24 bytes left can hold");
  }
  SUBCASE("binary: exactly the bytes the header announces") {
    std::string data;
    for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f})
      data.append(reinterpret_cast<const char*>(&x), 4);
    for (const auto& f : std::vector<std::array<int, 3>>{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}) {
      data += '\3';
      for (int i : f) data.append(reinterpret_cast<const char*>(&i), 4);
    }
    const std::string good = ply("binary_little_endian", tetra_ply_header, data);
    CHECK(read_topology(write_file("good.ply", good)).faces.size() == 4);
    expect_refusal("short.ply", good.substr(0, good.size() - 1), mesh_defect::unreadable,
                   "truncated file: the data ends before element face 3, property vertex_indices");
    expect_refusal("long.ply", good + "x", mesh_defect::unreadable,
                   "1 bytes after the elements the header announces");
  }
  SUBCASE("ascii: every value a whole token of its type's range") {
    CHECK(read_topology(write_file("good.ply", ply("ascii", tetra_ply_header, tetra_ply_data)))
              .faces.size() == 4);
    expect_refusal("index.ply",
                   ply("ascii", tetra_ply_header, tetra_points + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 0.5\n"),
                   mesh_defect::unreadable,
                   "line 17: element face 3, property vertex_indices: '0.5' is not an integer of "
                   "-2147483648 to 2147483647");
    expect_refusal("bigindex.ply",
                   ply("ascii", tetra_ply_header,
                       tetra_points + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 99999999999999999999\n"),
                   mesh_defect::unreadable, "'9999999999999999...' is not an integer of -2147483648");
    expect_refusal("count300.ply",
                   ply("ascii", tetra_ply_header, tetra_points + "300 0 2 1\n"),
                   mesh_defect::unreadable, "(the list's count): '300' is not an integer of 0 to 255");
    expect_refusal("range.ply",
                   ply("ascii", tetra_ply_header, tetra_points + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 4\n"),
                   mesh_defect::index_out_of_range, "face 3 names vertex 4 of 4");
    expect_refusal("negindex.ply",
                   ply("ascii", tetra_ply_header, tetra_points + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 -1\n"),
                   mesh_defect::index_out_of_range, "face 3 names vertex below 0 of 4");
    expect_refusal("word.ply", ply("ascii", tetra_ply_header, "0 0 0\n1 zero 0\n0 1 0\n0 0 1\n" + tetra_faces),
                   mesh_defect::unreadable,
                   "line 11: element vertex 1, property y: 'zero' is not a number");
    expect_refusal("nan.ply", ply("ascii", tetra_ply_header, "0 0 0\n1 nan 0\n0 1 0\n0 0 1\n" + tetra_faces),
                   mesh_defect::non_finite_coordinate, "element vertex 1, property y is nan");
    expect_refusal("after.ply", ply("ascii", tetra_ply_header, tetra_ply_data + "7\n"),
                   mesh_defect::unreadable, "line 18: data after the elements the header announces");
  }
}

TEST_CASE("hostile OFF: exact integers, counts in range, no allocation by the header") {
  expect_refusal("bigindex.off",
                 off(4, 4, tetra_points + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 99999999999999999999\n"),
                 mesh_defect::index_out_of_range,
                 "line 10: face 3 names vertex '99999999999999999999' of 4");
  expect_refusal("half.off", off(4, 4, tetra_points + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 0.5\n"),
                 mesh_defect::unreadable, "line 10: face 3: '0.5' is not an index");
  expect_refusal("count.off", off(4, 4, tetra_points + "3 0 2 1\n3.5 0 1 3\n3 0 3 2\n3 1 2 3\n"),
                 mesh_defect::unreadable, "line 8: face 1: expected a vertex count and as many indices");
  expect_refusal("counts.off", "OFF\n4 4.5 0\n" + tetra_points + tetra_faces, mesh_defect::unreadable,
                 "line 2: expected the vertex, face and edge counts, 3 integers");
  expect_refusal("toomany.off", "OFF\n3000000000 1 0\n", mesh_defect::unreadable,
                 "line 2: the vertex count 3000000000 is out of range (0 to 2147483647)");
  expect_refusal("4off.off", "4OFF\n4 4 0\n", mesh_defect::unreadable,
                 "the OFF variant '4OFF' is not read");
  expect_refusal("binary.off", "OFF BINARY\n", mesh_defect::unreadable,
                 "the OFF variant 'OFF BINARY' is not read");
  expect_refusal("after.off", off(4, 4, tetra_points + tetra_faces + "3 0 1 2\n"),
                 mesh_defect::unreadable, "line 11: data after the last face");
  SUBCASE("a header of 10^8 vertices and faces in an otherwise empty file fails at once") {
    largest_allocation = 0;
    const auto start = std::chrono::steady_clock::now();
    expect_refusal("empty_body.off", "OFF\n100000000 100000000 0\n", mesh_defect::unreadable,
                   "truncated file: the header announces 100000000 vertices and 100000000 faces, "
                   "the file ends at line 2 after 0 vertices");
    CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(1));
    CHECK(largest_allocation < 100000);
  }
}

TEST_CASE("hostile OBJ and STL: indices of 2^31 or more, sizes, shapes") {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
  expect_refusal("big.obj", v + "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 2147483648\n",
                 mesh_defect::index_out_of_range,
                 "line 8: face 3 names vertex 2147483648 or more (1-based) of 4");
  expect_refusal("huge.obj", v + "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 99999999999999999999\n",
                 mesh_defect::index_out_of_range, "face 3 names vertex 2147483648 or more");
  expect_refusal("wrap.obj", v + "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4294967297\n",
                 mesh_defect::index_out_of_range, "face 3 names vertex 2147483648 or more");
  expect_refusal("negative.obj", v + "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 -5\n",
                 mesh_defect::index_out_of_range, "line 8: face 3 names vertex '-5' with 4 vertices");
  expect_refusal("half.obj", v + "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 0.5\n", mesh_defect::unreadable,
                 "line 8: face 3: '0.5' is not an index");
  expect_refusal("zero.obj", v + "f 0 3 2\n", mesh_defect::unreadable, "'0' is not an index");
  expect_refusal("line.obj", v + "l 1 2\n", mesh_defect::unreadable, "line 5: unknown statement 'l'");
  // Negative indices count back; "i/t/n" reads i: the tetrahedron again.
  CHECK(read_topology(write_file("rel.obj", v + "vt 0 0\nf -4 -2 -3\nf 1/1 2/1 4/1\nf 1//1 4//1 3//1\n"
                                                "f 2/1/1 3/1/1 4/1/1\n"))
            .faces.size() == 4);

  expect_refusal("size.stl", std::string(80, 'x') + std::string("\x02\0\0\0", 4) + std::string(60, '\0'),
                 mesh_defect::unreadable,
                 "a binary STL file whose header announces 2 triangles, 184 bytes, has 144 bytes");
  largest_allocation = 0;
  expect_refusal("count.stl", std::string(80, 'x') + std::string("\xff\xff\xff\x7f", 4),
                 mesh_defect::unreadable, "announces 2147483647 triangles");
  CHECK(largest_allocation < 100000);
  expect_refusal("four.stl",
                 "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                 "vertex 1 1 0\nendloop\nendfacet\nendsolid t\n",
                 mesh_defect::unreadable, "line 7: facet 0 has more than 3 vertices");
  expect_refusal("open.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n",
                 mesh_defect::unreadable, "facet 0 has no endfacet");
  expect_refusal("word.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 x 0\n",
                 mesh_defect::unreadable, "line 4: facet 0: 'x' is not a number");
}

TEST_CASE("an exception inside a reader becomes an invalid_mesh naming the file") {
  const fs::path p = "some/mesh.ply";
  for (int kind = 0; kind < 3; ++kind) {
    CAPTURE(kind);
    try {
      io::reading(p, [&]() -> int {
        if (kind == 0) throw std::bad_alloc();
        if (kind == 1) throw std::length_error("vector::_M_default_append");
        throw CGAL::Precondition_exception("CGAL", "expr", "file", 1, "msg");
      });
      FAIL("nothing thrown");
    } catch (const invalid_mesh& e) {
      CHECK(e.defect() == mesh_defect::unreadable);
      const std::string what = e.what();
      CHECK(what.rfind("some/mesh.ply: unreadable: ", 0) == 0);
      if (kind == 0) CHECK(contains(what, "not enough memory to read the file"));
    }
  }
  // An arges error passes unchanged.
  CHECK_THROWS_WITH_AS(io::reading(p, []() -> int { throw format_error("x"); }), "x", format_error);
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

TEST_CASE("the one-pass OFF parser gives the general reader's mesh, or leaves the file to it") {
  // Files the parser takes, and files it leaves to the general reader (comment, colour, a
  // quad): read_mesh is the same either way.
  const std::string quad = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
  // No structured binding: Clang 14 cannot capture one (CAPTURE is a lambda).
  for (const auto& file : std::vector<std::pair<std::string, std::string>>{
           {"p1.off", off(4, 4, tetra_points + tetra_faces)},
           {"p2.off", "OFF\r\n4 4 0\r\n" + tetra_points + tetra_faces},
           {"p3.off", "# a comment\n" + off(4, 4, tetra_points + tetra_faces)},
           {"p4.off", off(4, 4, tetra_points + "3 0 2 1 255 0 0\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")},
           {"p6.off", off(4, 1, quad + "4 0 1 2 3\n")}}) {
    const std::string& name = file.first;
    const std::string& text = file.second;
    CAPTURE(name);
    const fs::path p = write_file(name, text);
    const eigen_mesh a = read_mesh(p), b = triangulate(read_polygon_soup(p), p);
    CHECK(a.V == b.V);
    CHECK(a.F == b.F);
  }
  CHECK(io::parse_triangle_off(off(4, 4, tetra_points + tetra_faces)).has_value());
  // Valid files it leaves to the general reader.
  for (const std::string& text : {"# c\n" + off(4, 4, tetra_points + tetra_faces),
                                  off(4, 1, quad + "4 0 1 2 3\n"),
                                  "COFF\n4 4 0\n" + tetra_points + tetra_faces}) {
    CAPTURE(text);
    CHECK_FALSE(io::parse_triangle_off(text).has_value());
    CHECK_NOTHROW(io::parse_mesh(text, ".off"));
  }
  // Malformed files it declines, which the general reader then refuses by name; the last three
  // hold numbers that run into the next token.
  for (const std::string& text :
       {off(4, 4, tetra_points + "3 0 2 9\n"), off(4, 4, tetra_points),
        off(4, 4, "0 0 0\n1 nan 0\n0 1 0\n0 0 1\n" + tetra_faces),
        off(4, 4, "0 0 0\n1 0-1\n0 1 0\n0 0 1\n" + tetra_faces),
        off(4, 4, "0 0 0\n1.5.5 0 0\n0 1 0\n0 0 1\n" + tetra_faces),
        "OFF\n4 4-0\n" + tetra_points + tetra_faces}) {
    CAPTURE(text);
    CHECK_FALSE(io::parse_triangle_off(text).has_value());
    CHECK_THROWS_AS(io::parse_mesh(text, ".off"), invalid_mesh);
  }
  // Its errors are the general reader's: a bad file is diagnosed with its line.
  CHECK(contains(expect_defect(write_file("p8.off", off(4, 4, tetra_points + "3 0 2 9\n")),
                               mesh_defect::index_out_of_range),
                 "names vertex 9 of 4"));
}

namespace {

// CGAL's reader's soup of `path` (the reference arges's readers match), nullopt when it fails.
std::optional<polygon_soup> cgal_soup(const fs::path& path) {
  polygon_soup s;
  if (!CGAL::IO::read_polygon_soup(path.string(), s.points, s.polygons,
                                   CGAL::parameters::verbose(false)))
    return std::nullopt;
  return s;
}

// Whether two soups hold the same points, bit for bit, and the same polygons, in order.
bool same_soup(const polygon_soup& a, const polygon_soup& b) {
  if (a.points.size() != b.points.size() || a.polygons != b.polygons) return false;
  for (std::size_t v = 0; v < a.points.size(); ++v)
    for (int k = 0; k < 3; ++k)
      if (std::bit_cast<std::uint64_t>(a.points[v][k]) != std::bit_cast<std::uint64_t>(b.points[v][k]))
        return false;
  return true;
}

}  // namespace

TEST_CASE("arges's readers give CGAL's readers' points and polygons, in order") {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
  std::string be;  // the tetrahedron as big-endian binary PLY, double coordinates
  auto put_be = [&](auto x) {
    char b[sizeof x];
    std::memcpy(b, &x, sizeof x);
    std::reverse(b, b + sizeof x);
    be.append(b, sizeof x);
  };
  for (double x : {0.1, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}) put_be(x);
  for (const auto& f : std::vector<std::array<std::uint32_t, 3>>{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}) {
    put_be(std::uint16_t{3});
    for (std::uint32_t i : f) put_be(i);
  }
  const std::string stl =
      "solid t\n"
      "facet normal 0 0 -1\n outer loop\n  vertex 0 0 0\n  vertex 0 1 0\n  vertex 1 0 0\n"
      " endloop\nendfacet\n"
      "facet normal 0 -1 0\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 0 1\n"
      " endloop\nendfacet\n"
      "facet normal -1 0 0\n outer loop\n  vertex -0 0 0\n  vertex 0 0 1\n  vertex 0 1 0\n"
      " endloop\nendfacet\n"
      "facet normal 1 1 1\n outer loop\n  vertex 1 0 0\n  vertex 0 1 0\n  vertex 0 0 1.0\n"
      " endloop\nendfacet\nendsolid t\n";
  // No structured binding: Clang 14 cannot capture one (CAPTURE is a lambda).
  for (const auto& file : std::vector<std::pair<std::string, std::string>>{
           {"a.off", off(4, 4, tetra_points + tetra_faces)},
           {"comments.off", "# c\nOFF # c\n4 4 0\n\n" + tetra_points + "# c\n" + tetra_faces},
           {"colours.off", "COFF\n4 4 0\n0 0 0 255 0 0 1\n1 0 0 0 255 0 1\n0 1 0 0 0 255 1\n"
                           "0 0 1 9 9 9 1\n3 0 2 1 1 0 0\n3 0 1 3\n3 0 3 2 0.5 0.5 0.5\n3 1 2 3\n"},
           {"normals.off", "NOFF\n4 4 0\n0 0 0 0 0 -1\n1 0 0 1 0 0\n0 1 0 0 1 0\n0 0 1 0 0 1\n" +
                               tetra_faces},
           {"one_line.off", "OFF 4 4 0\n+0 0 0\n1e0 0 0\n0 1.000000000000000000001 0\n0 0 .1\n" +
                                tetra_faces},
           {"quads.off", off(8, 6, "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                                   "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n")},
           {"crlf.off", "OFF\r\n4 4 0\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n0 0 1\r\n3 0 2 1\r\n"
                        "3 0 1 3\r\n3 0 3 2\r\n3 1 2 3\r\n"},
           {"a.obj", "# c\no t\n" + v + "vn 0 0 1\nvt 0 0\ng x\ns 1\nusemtl m\n"
                     "f 1 3 2\nf 1/1 2/1 4/1\nf -4//1 -1//1 -2//1\nf 2/1/1 3/1/1 4/1/1\n"},
           {"w.obj", "v 0 0 0 1\nv 1 0 0 1\nv 0 1 0 1\nv 0 0 1 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"},
           {"a.ply", ply("ascii",
                         "comment c\nobj_info o\nelement vertex 4\nproperty double x\nproperty float y\n"
                         "property float z\nproperty uchar red\nproperty uchar green\n"
                         "property uchar blue\nelement face 4\nproperty list uint8 uint32 vertex_indices\n"
                         "property float quality\nelement edge 1\nproperty int vertex1\n"
                         "property int vertex2\n",
                         "0.1 0.1 0.1 1 2 3\n1 0 0 1 2 3\n0 +1 0 1 2 3\n0 0 1e0 1 2 3\n"
                         "3 0 2 1 0.5\n3 0 1 3 1\n3 0 3 2 -7\n3 1 2 3 1\n0 1\n")},
           {"be.ply", ply("binary_big_endian",
                          "element vertex 4\nproperty float64 x\nproperty float64 y\n"
                          "property float64 z\nelement face 4\nproperty list ushort uint vertex_index\n",
                          be)},
           {"a.stl", stl}}) {
    const std::string& name = file.first;
    const std::string& text = file.second;
    CAPTURE(name);
    const fs::path p = write_file(name, text);
    const auto reference = cgal_soup(p);
    REQUIRE(reference.has_value());
    CHECK(same_soup(read_polygon_soup(p), *reference));
    const eigen_mesh m = read_mesh(p);
    CHECK(m.F.rows() >= 4);
  }
}

TEST_CASE("every PSB file reads as CGAL's reader reads it, bit for bit, by both OFF parsers") {
  const std::string psb = test::psb_folder().string();
  if (psb.empty()) ARGES_SKIP(test::psb_missing);
  int files = 0;
  for (int i = 1; i <= 400; ++i) {
    const fs::path p = fs::path(psb) / "off" / (std::to_string(i) + ".off");
    if (!fs::exists(p)) continue;
    CAPTURE(p.string());
    ++files;
    const std::string bytes = io::file_bytes(p);
    polygon_soup reference;
    std::istringstream in(bytes);
    REQUIRE(CGAL::IO::read_OFF(in, reference.points, reference.polygons));
    // The one-pass parser (read_mesh's path for every PSB file) and the general one.
    const auto fast = io::parse_triangle_off(bytes);
    REQUIRE(fast.has_value());
    const io::mesh_soup general = io::parse_off(bytes);
    REQUIRE(general.points.size() == reference.points.size());
    REQUIRE(fast->V.rows() == static_cast<Eigen::Index>(reference.points.size()));
    bool same = general.polygons == reference.polygons;
    for (std::size_t v = 0; v < reference.points.size(); ++v)
      for (int k = 0; k < 3; ++k) {
        const double x = reference.points[v][k];
        same = same && std::bit_cast<std::uint64_t>(general.points[v][static_cast<std::size_t>(k)]) ==
                           std::bit_cast<std::uint64_t>(x) &&
               std::bit_cast<std::uint64_t>(fast->V(static_cast<Eigen::Index>(v), k)) ==
                   std::bit_cast<std::uint64_t>(x);
      }
    for (std::size_t f = 0; f < reference.polygons.size() && same; ++f)
      for (int k = 0; k < 3; ++k)
        same = same && static_cast<std::size_t>(fast->F(static_cast<Eigen::Index>(f), k)) ==
                           reference.polygons[f][static_cast<std::size_t>(k)];
    CHECK(same);
  }
  CHECK(files == 380);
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
