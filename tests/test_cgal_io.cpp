// Tests of the mesh files (include/arges/cgal/io.hpp and the readers of include/arges/io): file
// input with its errors, hostile headers, the readers against CGAL's, and round trips through
// CGAL's writers.
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <doctest/doctest.h>

#include <arges/cgal/io.hpp>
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

#include "mesh_files.hpp"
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

namespace {

using test::off;
using test::tetra_faces;
using test::tetra_points;
using test::write_file;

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

}  // namespace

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
