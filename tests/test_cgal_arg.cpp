// tests/test_cgal_arg.cpp: the ARG of a segmented mesh, its part geometry and attribute policies.
#include <doctest/doctest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/squared_distance_3.h>

#include <arges/cgal/attributes/crsp.hpp>
#include <arges/cgal/attributes/crsp_profile.hpp>
#include <arges/cgal/attributes/crsp_profile_edges.hpp>
#include <arges/cgal/attributes/mpeg7.hpp>
#include <arges/cgal/generate/creature.hpp>
#include <arges/emd/emd.hpp>
#include <arges/graph/build_arg.hpp>
#include <arges/graph/geodesic_profile.hpp>
#include <arges/matching/correspondence.hpp>
#include <arges/matching/policy_ground_distance.hpp>
#include <arges/mesh/topology.hpp>
#include <arges/retrieval/block_sketch.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <sstream>
#include <vector>

#include "shapes.hpp"

namespace {

using arges::eigen_mesh;

// `m` with every vertex mapped by `f`.
eigen_mesh mapped(const eigen_mesh& m, const std::function<Eigen::Vector3d(Eigen::Vector3d)>& f) {
  eigen_mesh r = m;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) r.V.row(v) = f(m.V.row(v).transpose()).transpose();
  return r;
}

eigen_mesh ellipsoid(double a, double b, double c, int levels = 4) {
  return mapped(arges::test::icosphere(levels), [=](Eigen::Vector3d p) {
    return Eigen::Vector3d(a * p.x(), b * p.y(), c * p.z());
  });
}

// The boundary of a union of grid cells (cells of side 1 / n in [0, nx/n] x ...), two
// triangles per exposed cell face, outward. A closed 2-manifold when no two cells touch along
// an edge or a vertex only.
eigen_mesh voxels(int nx, int ny, int nz, int n, const std::function<bool(int, int, int)>& filled) {
  auto in = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && filled(i, j, k);
  };
  std::vector<int> index(static_cast<std::size_t>((nx + 1) * (ny + 1) * (nz + 1)), -1);
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> tris;
  auto vertex = [&](std::array<int, 3> g) {
    int& id = index[static_cast<std::size_t>((g[0] * (ny + 1) + g[1]) * (nz + 1) + g[2])];
    if (id < 0) {
      id = static_cast<int>(points.size());
      points.emplace_back(g[0] / double(n), g[1] / double(n), g[2] / double(n));
    }
    return id;
  };
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        if (!in(i, j, k)) continue;
        for (int axis = 0; axis < 3; ++axis)
          for (int s : {-1, 1}) {
            std::array<int, 3> nb{i, j, k};
            nb[static_cast<std::size_t>(axis)] += s;
            if (in(nb[0], nb[1], nb[2])) continue;
            const auto b = static_cast<std::size_t>((axis + 1) % 3);
            const auto c = static_cast<std::size_t>((axis + 2) % 3);
            std::array<int, 4> q{};
            const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            for (int t = 0; t < 4; ++t) {
              std::array<int, 3> g{i, j, k};
              g[static_cast<std::size_t>(axis)] += s > 0 ? 1 : 0;
              g[b] += corner[t][0];
              g[c] += corner[t][1];
              q[static_cast<std::size_t>(t)] = vertex(g);
            }
            if (s < 0) std::swap(q[1], q[3]);
            tris.push_back({q[0], q[1], q[2]});
            tris.push_back({q[0], q[2], q[3]});
          }
      }
  return arges::test::mesh_of(points, tris);
}

eigen_mesh cube(int n = 4) {
  return voxels(n, n, n, n, [](int, int, int) { return true; });
}

// Three unit cubes: the 2 x 2 x 1 slab without the cell (1, 1).
eigen_mesh l_solid(int n = 4) {
  return voxels(2 * n, 2 * n, n, n, [n](int i, int j, int) { return i < n || j < n; });
}

// One label per face from its centroid.
std::vector<int> label_faces(const eigen_mesh& m, const std::function<int(Eigen::Vector3d)>& f) {
  std::vector<int> labels(static_cast<std::size_t>(m.F.rows()));
  for (Eigen::Index i = 0; i < m.F.rows(); ++i) {
    const Eigen::Vector3d c =
        (m.V.row(m.F(i, 0)) + m.V.row(m.F(i, 1)) + m.V.row(m.F(i, 2))).transpose() / 3.0;
    labels[static_cast<std::size_t>(i)] = f(c);
  }
  return labels;
}

// The ellipsoid (3, 2, 1) with two protrusions: x > 1.8 and x < -2.2 (asymmetric, so that the
// core's principal axes are well defined and distinct from the protrusions').
struct segmented {
  eigen_mesh mesh;
  std::vector<int> labels;
};
segmented segmented_ellipsoid() {
  segmented s{ellipsoid(3, 2, 1), {}};
  s.labels = label_faces(s.mesh, [](Eigen::Vector3d c) {
    return c.x() > 1.8 ? 1 : c.x() < -2.2 ? 2 : 0;
  });
  return s;
}

template <std::size_t N>
double max_difference(const std::array<double, N>& a, const std::array<double, N>& b) {
  double d = 0;
  for (std::size_t i = 0; i < N; ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

}  // namespace

// The archetype of `attribute_policy`: exactly what the concept asks for. build_arg compiling
// and running with it proves it needs nothing more of a user's policy.
struct archetype_policy {
  using unary_type = std::array<double, 1>;
  using binary_type = arges::no_binary;
  static constexpr std::string_view name = "archetype";
  std::string parameters() const { return ""; }
  unary_type delete_unary() const { return {0}; }
  unary_type unary(const arges::part_geometry& p, const arges::object_geometry&) const {
    return {static_cast<double>(p.label)};
  }
  binary_type binary(const arges::part_geometry&, const arges::part_geometry&,
                     const arges::object_geometry&) const {
    return {};
  }
};
static_assert(arges::attribute_policy<archetype_policy>);
static_assert(arges::attribute_policy<arges::attributes::mpeg7>);
static_assert(arges::attribute_policy<arges::attributes::crsp>);
static_assert(!arges::attribute_policy<int>);

TEST_CASE("build_arg with the archetype policy: one node per label, in label order") {
  const auto s = segmented_ellipsoid();
  const auto g = arges::build_arg(arges::make_topology(s.mesh), s.labels, archetype_policy{});
  REQUIRE(g.node_count() == 3);
  for (std::size_t i = 0; i < 3; ++i) CHECK(g.unary[i][0] == static_cast<double>(i));
  CHECK(g.kind(0) == arges::node_kind::fixed);
  CHECK(g.kind(2) == arges::node_kind::normal);
}

TEST_CASE("bad labels are rejected with a message naming the defect") {
  const auto s = segmented_ellipsoid();
  const auto t = arges::make_topology(s.mesh);
  auto short_labels = s.labels;
  short_labels.pop_back();
  CHECK_THROWS_AS(arges::build_arg(t, short_labels, arges::attributes::mpeg7{}),
                  arges::invalid_argument);
  auto negative = s.labels;
  negative[5] = -1;
  CHECK_THROWS_WITH_AS(arges::build_arg(t, negative, arges::attributes::mpeg7{}),
                       doctest::Contains("face 5"), arges::invalid_argument);
  auto gap = s.labels;
  for (auto& l : gap)
    if (l == 1) l = 3;  // labels 0, 2, 3: 1 is missing
  CHECK_THROWS_WITH_AS(arges::build_arg(t, gap, arges::attributes::mpeg7{}),
                       doctest::Contains("label 1"), arges::invalid_argument);
}

TEST_CASE("capping: planar convex cuts are exact, star segmentations sum to the object") {
  SUBCASE("a cube cut in half along a grid plane: two halves of exactly half the volume") {
    const auto m = cube(4);
    const auto labels = label_faces(m, [](Eigen::Vector3d c) { return c.x() > 0.5 ? 1 : 0; });
    const auto s = arges::make_part_geometry(arges::make_topology(m), labels);
    REQUIRE(s.parts.size() == 2);
    CHECK(s.parts[0].loop_count == 1);
    CHECK(s.object.moments.volume == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(s.parts[0].moments.volume == doctest::Approx(0.5).epsilon(1e-12));
    CHECK(s.parts[1].moments.volume == doctest::Approx(0.5).epsilon(1e-12));
    CHECK(s.parts[1].moments.centroid.x() == doctest::Approx(0.75).epsilon(1e-12));
  }
  SUBCASE("jagged non-planar loops on an ellipsoid: caps cancel, rs sums to 1 to rounding") {
    const auto s = segmented_ellipsoid();
    const auto geo = arges::make_part_geometry(arges::make_topology(s.mesh), s.labels);
    CHECK(geo.parts[0].loop_count == 2);
    CHECK(geo.capping_error < 1e-12);
    const auto g =
        arges::build_arg(arges::make_topology(s.mesh), s.labels, arges::attributes::mpeg7{});
    double sum = 0;
    for (const auto& u : g.unary) sum += u[0];
    CHECK(sum == doctest::Approx(1.0).epsilon(1e-12));
  }
  SUBCASE("three parts meeting along a loop: the caps no longer cancel; the error is measured") {
    const auto m = arges::test::icosphere(4);
    const auto labels = label_faces(m, [](Eigen::Vector3d c) {
      return c.x() < 0 ? 0 : c.y() > 0 ? 1 : 2;  // half sphere + two quarters touching each other
    });
    const auto geo = arges::make_part_geometry(arges::make_topology(m), labels);
    double sum = 0;
    for (const auto& p : geo.parts) sum += p.moments.volume;
    CHECK(geo.capping_error ==
          doctest::Approx(std::abs(sum - geo.object.moments.volume) / geo.object.moments.volume));
    // A quarter's loop is two half great circles at a right angle; its one fan cuts straight
    // across the wedge, so the fans of the quarters and of the half disagree by a volume of
    // the order of the sphere's, not of its discretisation (measured: 0.163). The paper's
    // segmentations never do this: protrusions are components of the non-core region and
    // touch the core only.
    MESSAGE(
        "capping error, three parts meeting on a unit icosphere (level 4): " << geo.capping_error);
    CHECK(geo.capping_error > 0.05);  // of the order of the volume, not of the discretisation
    CHECK(geo.capping_error < 0.5);
  }
}

TEST_CASE("mpeg7: analytic answers") {
  const arges::attributes::mpeg7 mpeg7;
  auto unary_of = [&](const eigen_mesh& m) {
    const std::vector<int> labels(static_cast<std::size_t>(m.F.rows()), 0);
    return arges::build_arg(arges::make_topology(m), labels, mpeg7).unary[0];
  };
  SUBCASE("a sphere: rs 1, convex, eccentricities 0") {
    // The icosphere is a convex polyhedron (convexity exactly 1), and its icosahedral symmetry
    // makes its covariance isotropic: the eccentricities are 0 up to rounding, not just up to
    // the discretisation error (which is ~1e-3 on the volume at level 4).
    const auto u = unary_of(arges::test::icosphere(4));
    CHECK(u[0] == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(u[1] == doctest::Approx(1.0).epsilon(1e-9));
    CHECK(u[2] == doctest::Approx(0.0).epsilon(1e-6));
    CHECK(u[3] == doctest::Approx(0.0).epsilon(1e-6));
  }
  SUBCASE("an ellipsoid with axes 3 > 2 > 1: e1 = sqrt(1 - 4/9), e2 = sqrt(1 - 1/9)") {
    // An affine image of the isotropic icosphere: covariance diag(9, 4, 1) s exactly.
    for (int levels : {2, 4}) {
      const auto u = unary_of(ellipsoid(3, 2, 1, levels));
      CHECK(u[1] == doctest::Approx(1.0).epsilon(1e-9));
      CHECK(u[2] == doctest::Approx(std::sqrt(1 - 4.0 / 9)).epsilon(1e-9));
      CHECK(u[3] == doctest::Approx(std::sqrt(1 - 1.0 / 9)).epsilon(1e-9));
    }
    const auto flat = unary_of(ellipsoid(2, 2, 0.5));
    CHECK(flat[2] == doctest::Approx(0.0).epsilon(1e-6));
    CHECK(flat[3] == doctest::Approx(std::sqrt(1 - 0.25 / 4)).epsilon(1e-9));
  }
  SUBCASE("a cube is convex with eccentricities 0; an L-solid has convexity 3 / 3.5") {
    const auto c = unary_of(cube());
    CHECK(c[1] == doctest::Approx(1.0).epsilon(1e-9));
    CHECK(c[2] == doctest::Approx(0.0).epsilon(1e-6));
    const auto l = unary_of(l_solid());
    // Volume 3; the hull is the 2 x 2 x 1 slab without the triangle (1,2),(2,2),(2,1): 3.5.
    CHECK(l[1] == doctest::Approx(3.0 / 3.5).epsilon(1e-9));
    CHECK(l[0] == doctest::Approx(1.0).epsilon(1e-12));
  }
  SUBCASE("delete node and name") {
    CHECK(mpeg7.delete_unary() == std::array<double, 4>{0, 1, 1, 1});
    CHECK(arges::attributes::mpeg7::name == "mpeg7");
  }
}

TEST_CASE("mpeg7: binary attributes of an ellipsoid with two end protrusions") {
  const auto s = segmented_ellipsoid();
  const auto g =
      arges::build_arg(arges::make_topology(s.mesh), s.labels, arges::attributes::mpeg7{});
  REQUIRE(g.node_count() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    for (double x : g.unary[i]) CHECK((x >= 0 && x <= 1));
    for (double x : g.binary[i]) CHECK((x >= 0 && x <= 1));
  }
  // The end caps along x are flat along x: their major axis lies in the y-z plane (along y),
  // perpendicular to the core's (x), so a1 = 1; the second axes are z against y: also 1.
  CHECK(g.binary[1][1] == doctest::Approx(1.0).epsilon(1e-6));
  CHECK(g.binary[1][2] == doctest::Approx(1.0).epsilon(1e-6));
  // The farther cut leaves the smaller cap.
  CHECK(g.unary[2][0] < g.unary[1][0]);
  // rs of the caps against the solid ellipsoid's: beyond x = h a, the share (1 - h)^2 (2 + h) / 4
  // of the volume (h = 0.6: 0.104; h = 2.2 / 3: 0.0486). The cut follows the faces whose
  // centroid lies beyond the plane, within half an edge (about 0.12 along x) of it: measured
  // 0.1045 and 0.0474.
  const auto cap = [](double h) { return (1 - h) * (1 - h) * (2 + h) / 4; };
  MESSAGE("rs of the caps " << g.unary[1][0] << ", " << g.unary[2][0] << "; of the solid's caps "
                            << cap(0.6) << ", " << cap(2.2 / 3));
  CHECK(g.unary[1][0] == doctest::Approx(cap(0.6)).epsilon(0.05));
  CHECK(g.unary[2][0] == doctest::Approx(cap(2.2 / 3)).epsilon(0.05));
  CHECK(g.binary[0] == std::array<double, 3>{});
}

TEST_CASE("mpeg7: rotated, scaled and renumbered meshes give the same ARG") {
  // Tolerance 1e-9: every attribute is a ratio of sums over the same triangles, so only
  // rounding differs (the sums' order for a renumbered mesh, the coordinates for a moved one).
  const auto s = segmented_ellipsoid();
  const arges::attributes::mpeg7 mpeg7;
  const auto g = arges::build_arg(arges::make_topology(s.mesh), s.labels, mpeg7);
  auto compare = [&](const eigen_mesh& m, const std::vector<int>& labels) {
    const auto h = arges::build_arg(arges::make_topology(m), labels, mpeg7);
    REQUIRE(h.node_count() == g.node_count());
    for (std::size_t i = 0; i < g.node_count(); ++i) {
      CHECK(max_difference(g.unary[i], h.unary[i]) < 1e-9);
      CHECK(max_difference(g.binary[i], h.binary[i]) < 1e-9);
    }
  };
  for (double scale : {1.0, 0.01, 250.0})
    compare(arges::test::transformed(s.mesh, scale), s.labels);
  std::vector<int> face_map;
  const auto r = arges::test::renumbered(s.mesh, nullptr, &face_map);
  std::vector<int> labels(s.labels.size());
  for (std::size_t f = 0; f < labels.size(); ++f)
    labels[static_cast<std::size_t>(face_map[f])] = s.labels[f];
  compare(r, labels);
}

TEST_CASE("a built ARG survives a serialisation round trip") {
  const auto s = segmented_ellipsoid();
  const auto g =
      arges::build_arg(arges::make_topology(s.mesh), s.labels, arges::attributes::mpeg7{});
  std::stringstream io;
  arges::write(io, g);
  std::remove_const_t<decltype(g)> h;
  arges::read(io, h);
  CHECK(h == g);
}

namespace {

double l1(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d += std::abs(a[i] - b[i]);
  return d;
}

double l1(const std::vector<double>& a) { return l1(a, std::vector<double>(a.size(), 0.0)); }

std::vector<double> crsp_of(const eigen_mesh& m, const arges::attributes::crsp& c = {}) {
  const std::vector<int> labels(static_cast<std::size_t>(m.F.rows()), 0);
  return arges::build_arg(arges::make_topology(m), labels, c).unary[0];
}

// Checks the CRSP descriptor `d` (default options: 24 shells, 16 degrees, two frames) of the
// closed part `p` against what its definition implies, computed here without the descriptor:
// from the part's area centroid c and the mean distance r of its surface from c (area-weighted
// over triangle centroids), the shells are [k, k + 1) 2.5 r / 24. A shell inside the largest
// ball about c in the solid (its radius: the distance from c to the nearest triangle) is all
// inside along every ray: its function is 1, whose expansion is sqrt(4 pi) Y_00, so degree 0
// is sqrt(4 pi) and every other degree 0 in both frames. A shell beyond the farthest vertex is
// all outside: every value 0. Returns the number of full shells (> 0 for a useful check).
int check_crsp_shells(const std::vector<double>& d, const arges::part_geometry& p) {
  using kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  constexpr int spheres = 24, degrees = 16;
  REQUIRE(d.size() == std::size_t{2 * spheres * degrees});
  const auto& x = p.positions;
  double area = 0, mean = 0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& t : p.triangles) {
    const double a = 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm();
    area += a;
    c += a * (x[t[0]] + x[t[1]] + x[t[2]]) / 3.0;
  }
  c /= area;
  double inner = std::numeric_limits<double>::infinity(), outer = 0;
  const kernel::Point_3 centre(c.x(), c.y(), c.z());
  for (const auto& t : p.triangles) {
    const double a = 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm();
    mean += a * ((x[t[0]] + x[t[1]] + x[t[2]]) / 3.0 - c).norm();
    const auto point = [&](arges::index_t v) {
      return kernel::Point_3(x[v].x(), x[v].y(), x[v].z());
    };
    inner =
        std::min(inner, std::sqrt(CGAL::to_double(CGAL::squared_distance(
                            centre, kernel::Triangle_3(point(t[0]), point(t[1]), point(t[2]))))));
    for (arges::index_t v : t) outer = std::max(outer, (x[v] - c).norm());
  }
  mean /= area;
  const double shell = 2.5 * mean / spheres;
  int full = 0;
  for (int k = 0; k < spheres; ++k) {
    const bool inside = (k + 1) * shell<inner, outside = k * shell> outer;
    full += inside;
    if (!inside && !outside) continue;
    CAPTURE(k);
    for (int frame = 0; frame < 2; ++frame)
      for (int l = 0; l < degrees; ++l) {
        const double value = d[static_cast<std::size_t>((frame * spheres + k) * degrees + l)];
        if (inside && l == 0)
          CHECK(value == doctest::Approx(std::sqrt(4 * std::numbers::pi)).epsilon(1e-9));
        else
          CHECK(std::abs(value) < 1e-9);
      }
  }
  return full;
}

// The share of a CRSP descriptor's L1 norm in the degrees above 0: small for a round solid,
// large for an elongated one.
double anisotropy(const std::vector<double>& d) {
  double round = 0, rest = 0;
  for (std::size_t i = 0; i < d.size(); ++i) (i % 16 == 0 ? round : rest) += std::abs(d[i]);
  return rest / (round + rest);
}

}  // namespace

TEST_CASE("crsp: the quadrature grid makes the real harmonics orthonormal") {
  // Gauss-Legendre in cos(theta) with n rings and 2n meridians integrates products of degree
  // < 2n exactly: the Gram matrix of degrees < n is the identity to rounding.
  for (int n : {1, 4, 9}) {
    const arges::attributes::detail::sh_grid g(n, n);
    Eigen::MatrixXd y(g.weighted.rows(), n * n);
    std::vector<double> row(static_cast<std::size_t>(n * n));
    for (Eigen::Index r = 0; r < y.rows(); ++r) {
      const auto& d = g.directions[static_cast<std::size_t>(r)];
      arges::attributes::detail::real_spherical_harmonics(n, d.z(), std::atan2(d.y(), d.x()),
                                                          row.data());
      for (int k = 0; k < n * n; ++k) y(r, k) = row[static_cast<std::size_t>(k)];
    }
    const Eigen::MatrixXd gram = g.weighted.transpose() * y;
    CHECK((gram - Eigen::MatrixXd::Identity(n * n, n * n)).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("attribute policies are rebuilt from their recorded parameters") {
  using arges::attributes::crsp;
  const crsp a{{.spheres = 12,
                .bandwidth = 8,
                .grid = 10,
                .outer_radius = 1.0 / 3.0,
                .kept = crsp::coefficients::per_order}};
  const crsp b = crsp::from_parameters(a.parameters());
  CHECK(b.parameters() == a.parameters());
  CHECK(b.opt.outer_radius == a.opt.outer_radius);  // 17 digits read back the same double
  CHECK(b.opt.kept == crsp::coefficients::per_order);
  CHECK(crsp::from_parameters("").parameters() == crsp{}.parameters());
  CHECK_THROWS_AS(crsp::from_parameters("spheres=twelve"), arges::invalid_argument);
  CHECK_THROWS_AS(crsp::from_parameters("kept=all"), arges::invalid_argument);
  CHECK_THROWS_AS(crsp::from_parameters("rays=3"), arges::invalid_argument);
  using arges::attributes::mpeg7;
  CHECK(mpeg7::from_parameters(mpeg7{}.parameters()).parameters() == mpeg7{}.parameters());
  CHECK_THROWS_AS(mpeg7::from_parameters("spheres=24"), arges::invalid_argument);
}

TEST_CASE("crsp: policy members, sizes, delete node") {
  const arges::attributes::crsp c;
  CHECK(c.descriptor_size() == 2 * 24 * 16);
  CHECK(c.delete_unary() == std::vector<double>(c.descriptor_size(), 0.0));
  CHECK(arges::attributes::crsp::name == "crsp");
  CHECK(c.parameters().find("spheres=24") != std::string::npos);
  const arges::attributes::crsp order{{.kept = arges::attributes::crsp::coefficients::per_order}};
  CHECK(order.descriptor_size() == 2 * 24 * 16 * 17 / 2);
  CHECK(crsp_of(arges::test::icosphere(2), order).size() == order.descriptor_size());
  const arges::attributes::crsp bad{{.bandwidth = 16, .grid = 8}};
  CHECK_THROWS_AS(crsp_of(arges::test::icosphere(1), bad), arges::invalid_argument);
}

TEST_CASE("crsp: a ball has the energy of degree 0 only") {
  // The level-4 icosphere's radius varies by about 1e-3 (its facets' sagitta), which only the
  // shell holding the surface sees, as a fraction of about 1e-2 of that shell's value.
  const arges::attributes::crsp c;
  const auto d = crsp_of(arges::test::icosphere(4), c);
  double degree0 = 0, rest = 0;
  for (std::size_t i = 0; i < d.size(); ++i) (i % 16 == 0 ? degree0 : rest) += d[i];
  CHECK(rest < 1e-2 * degree0);
  // The ball of radius 1 has mean distance ~1: shells of width 2.5 / 24, the first 9 full.
  for (std::size_t k = 0; k < 9; ++k)
    CHECK(d[k * 16] == doctest::Approx(std::sqrt(4 * std::numbers::pi)).epsilon(1e-9));
  CHECK(d[12 * 16] == 0);
}

TEST_CASE("crsp: invariant under rotation, scale and renumbering, and a ball is far from a cube") {
  const arges::attributes::crsp c;
  SUBCASE("an ellipsoid with distinct axes: its frames are well defined, equal to rounding") {
    // Tolerance 1e-9 relative (L1): the aligned rays are the same up to rounding, and no ray of
    // the Gauss grid passes within rounding of an edge of this mesh.
    const auto m = ellipsoid(3, 2, 1, 3);
    const auto d = crsp_of(m, c);
    for (unsigned seed : {1u, 2u, 3u, 4u, 5u})
      for (double scale : {1.0, 0.05, 40.0})
        CHECK(l1(d, crsp_of(arges::test::transformed(m, scale, seed), c)) < 1e-9 * l1(d));
    CHECK(l1(d, crsp_of(arges::test::renumbered(m), c)) < 1e-9 * l1(d));
    const arges::attributes::crsp order{{.kept = arges::attributes::crsp::coefficients::per_order}};
    const auto o = crsp_of(m, order);
    CHECK(l1(o, crsp_of(arges::test::transformed(m, 3.0, 9), order)) < 1e-9 * l1(o));
  }
  SUBCASE("a cube: its PCA frames are arbitrary, the per-degree energies nearly invariant") {
    const auto m = cube(4);
    const auto d = crsp_of(m, c);
    double worst = 0;
    for (unsigned seed : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u})
      worst = std::max(worst, l1(d, crsp_of(arges::test::transformed(m, 1.0, seed), c)) / l1(d));
    const auto ball = crsp_of(arges::test::icosphere(4), c);
    const double apart = l1(d, ball) / l1(d);
    MESSAGE("crsp of a cube under 8 random rotations: worst relative L1 change "
            << worst << "; ball against cube: " << apart);
    // The cube's functions are step functions sampled by rays whose frame turns with the
    // PCA's arbitrary choice: aliasing changes them by a few percent at most.
    CHECK(worst < 0.05);
    CHECK(apart > 10 * worst);
  }
}

TEST_CASE("crsp: an ARG of a segmented ellipsoid, and its serialisation") {
  const auto s = segmented_ellipsoid();
  const arges::attributes::crsp c;
  const auto t = arges::make_topology(s.mesh);
  const auto g = arges::build_arg(t, s.labels, c);
  REQUIRE(g.node_count() == 3);
  const auto geo = arges::make_part_geometry(t, s.labels);
  for (std::size_t i = 0; i < 3; ++i) {
    CAPTURE(i);
    CHECK(g.unary[i].size() == c.descriptor_size());
    CHECK(check_crsp_shells(g.unary[i], geo.parts[i]) >= 1);
  }
  // The two end caps differ in size but, normalised for scale, less than either from the core.
  CHECK(l1(g.unary[1], g.unary[2]) < l1(g.unary[0], g.unary[1]));
  // Cut symmetrically (|x| > 2), the caps are mirror images (the icosphere is symmetric under
  // x -> -x to the last bit): the descriptor is invariant under reflections, equal to rounding.
  const auto mirror = label_faces(s.mesh, [](Eigen::Vector3d p) {
    return p.x() > 2 ? 1 : p.x() < -2 ? 2 : 0;
  });
  const auto m = arges::build_arg(t, mirror, c);
  REQUIRE(m.node_count() == 3);
  MESSAGE("crsp of mirrored caps: L1 apart " << l1(m.unary[1], m.unary[2]) << " of "
                                             << l1(m.unary[1]));
  CHECK(l1(m.unary[1], m.unary[2]) < 1e-9 * l1(m.unary[1]));
  // The ARG of the moved mesh: every part's descriptor equal to rounding (caps included).
  for (double scale : {1.0, 0.02, 30.0}) {
    CAPTURE(scale);
    const auto h = arges::build_arg(
        arges::make_topology(arges::test::transformed(s.mesh, scale, 4)), s.labels, c);
    for (std::size_t i = 0; i < 3; ++i) CHECK(l1(g.unary[i], h.unary[i]) < 1e-9 * l1(g.unary[i]));
  }
  std::stringstream io;
  arges::write(io, g);
  std::remove_const_t<decltype(g)> h;
  arges::read(io, h);
  CHECK(h == g);
}

TEST_CASE("the ARG of a generated creature has one node per limb plus the core") {
  for (int limbs : {0, 3, 5}) {
    const auto c = arges::make_creature({.limbs = limbs, .vertices = 3000});
    const auto t = arges::make_topology(c.mesh);
    const auto geo = arges::make_part_geometry(t, c.labels);
    CHECK(geo.capping_error < 1e-12);  // limbs touch the body only: every cap cancels
    const auto g = arges::build_arg(t, c.labels, arges::attributes::mpeg7{});
    REQUIRE(g.node_count() == static_cast<std::size_t>(limbs) + 1);
    double sum = 0;
    for (std::size_t i = 0; i < g.node_count(); ++i) {
      sum += g.unary[i][0];
      for (double x : g.unary[i]) CHECK((x >= 0 && x <= 1));
      for (double x : g.binary[i]) CHECK((x >= 0 && x <= 1));
    }
    CHECK(sum == doctest::Approx(1.0).epsilon(1e-12));
    const auto h = arges::build_arg(t, c.labels, arges::attributes::crsp{});
    REQUIRE(h.node_count() == g.node_count());
    // Each part's CRSP against its definition (full shells, empty shells).
    for (std::size_t i = 0; i < h.node_count(); ++i) {
      CAPTURE(i);
      CHECK(check_crsp_shells(h.unary[i], geo.parts[i]) >= 2);
    }
    // The limbs are congruent (the same capsule on a round body, no jitter): their descriptors
    // are close, and far from the round body's, which is nearly a ball (little energy above
    // degree 0) where a limb is elongated.
    const double body = anisotropy(h.unary[0]);
    double limbs_apart = 0, body_apart = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < h.node_count(); ++i) {
      CAPTURE(i);
      CHECK(anisotropy(h.unary[i]) > 10 * body);
      body_apart = std::min(body_apart, l1(h.unary[0], h.unary[i]));
      for (std::size_t j = 1; j < i; ++j)
        limbs_apart = std::max(limbs_apart, l1(h.unary[i], h.unary[j]));
    }
    MESSAGE(limbs, " limbs: anisotropy of the body ", body, ", of limb 1 ",
            h.node_count() > 1 ? anisotropy(h.unary[1]) : 0.0, "; limbs at most ", limbs_apart,
            " apart, the body at least ", body_apart, " from a limb");
    if (limbs >= 2) CHECK(limbs_apart < 0.2 * body_apart);
    CHECK(body < 0.05);
  }
}

TEST_CASE("profile: sizes sum to 1, a limb's length and profile do not change when it bends") {
  using arges::attributes::crsp;
  using arges::attributes::geodesic_profile;
  const geodesic_profile profile;
  auto arg_of = [](const arges::creature& c, const auto& policy) {
    return arges::build_arg(arges::make_topology(c.mesh), c.labels, policy);
  };
  const auto straight = arges::make_creature({.limbs = 3, .bend = 0.0, .vertices = 4000});
  const auto bent = arges::make_creature({.limbs = 3, .bend = 1.2, .vertices = 4000});
  const auto longer =
      arges::make_creature({.limbs = 3, .limb_length = 2.25, .bend = 0.0, .vertices = 4000});
  const auto g = arg_of(straight, profile), h = arg_of(bent, profile), l = arg_of(longer, profile);
  REQUIRE(g.node_count() == 4);
  REQUIRE(h.node_count() == 4);
  REQUIRE(l.node_count() == 4);
  double areas = 0;
  for (const auto& u : g.unary) {
    REQUIRE(u.size() == profile.descriptor_size());
    areas += u[0];
    double bands = 0;
    for (std::size_t k = 2; k < u.size(); ++k) bands += u[k];
    CHECK(bands == doctest::Approx(1.0).epsilon(1e-9));
  }
  CHECK(areas == doctest::Approx(1.0).epsilon(1e-9));
  auto l1 = [](const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0;
    for (std::size_t k = 0; k < a.size(); ++k) s += std::abs(a[k] - b[k]);
    return s;
  };
  const auto gc = arg_of(straight, crsp{}), hc = arg_of(bent, crsp{});
  for (std::size_t i = 1; i < 4; ++i) {
    CAPTURE(i);
    // Bending at the knee: the geodesic length stays within 5% (a straight-line extent would
    // shrink by a fifth at 1.2 rad), and the whole descriptor moves far less, against its
    // size, than the extrinsic CRSP one does.
    CHECK(h.unary[i][1] == doctest::Approx(g.unary[i][1]).epsilon(0.05));
    const double profile_change =
        l1(g.unary[i], h.unary[i]) / l1(g.unary[i], profile.delete_unary());
    const double crsp_change =
        l1(gc.unary[i], hc.unary[i]) / l1(gc.unary[i], crsp{}.delete_unary());
    MESSAGE("limb " << i << ": relative change when bent, profile " << profile_change << ", crsp "
                    << crsp_change);
    CHECK(profile_change < 0.5 * crsp_change);
    // Limbs 1.5 times as long: about 1.3 times the length against sqrt(A) (the limbs' area
    // grows too: sqrt(A) by about 9%; the base sits in the body's blend).
    const double ratio = l.unary[i][1] / g.unary[i][1];
    CHECK(ratio > 1.2);
    CHECK(ratio < 1.6);
  }
  // The core's base is its three loops; a core without protrusions has none.
  const auto ball = arges::make_creature({.limbs = 0, .vertices = 2000});
  const auto b = arg_of(ball, profile);
  REQUIRE(b.node_count() == 1);
  CHECK(b.unary[0][0] == doctest::Approx(1.0));
  CHECK(b.unary[0][1] == 0.0);
  CHECK(b.unary[0][2] == doctest::Approx(1.0));
  CHECK(geodesic_profile::from_parameters(profile.parameters()).parameters() ==
        profile.parameters());
  CHECK_THROWS_AS(arg_of(ball, geodesic_profile{{.bands = 0}}), arges::invalid_argument);
}

TEST_CASE("crsp+profile: CRSP's values, then the profile's times profile_weight") {
  using arges::attributes::crsp_profile;
  const auto c = arges::make_creature({.limbs = 2, .vertices = 2000});
  const auto t = arges::make_topology(c.mesh);
  crsp_profile both;
  both.opt.profile_weight = 0.25;
  both.shape.opt.spheres = 8;
  both.profile.opt.bands = 4;
  const auto g = arges::build_arg(t, c.labels, both);
  const auto s = arges::build_arg(t, c.labels, both.shape);
  const auto p = arges::build_arg(t, c.labels, both.profile);
  REQUIRE(g.node_count() == 3);
  for (std::size_t i = 0; i < g.node_count(); ++i) {
    REQUIRE(g.unary[i].size() == s.unary[i].size() + p.unary[i].size());
    for (std::size_t k = 0; k < s.unary[i].size(); ++k) CHECK(g.unary[i][k] == s.unary[i][k]);
    for (std::size_t k = 0; k < p.unary[i].size(); ++k)
      CHECK(g.unary[i][s.unary[i].size() + k] == 0.25 * p.unary[i][k]);
  }
  CHECK(both.delete_unary().size() == g.unary[0].size());
  const crsp_profile back = crsp_profile::from_parameters(both.parameters());
  CHECK(back.parameters() == both.parameters());
  CHECK(back.shape.opt.spheres == 8);
  CHECK(back.profile.opt.bands == 4);
  CHECK(back.opt.profile_weight == 0.25);
  CHECK(both.parameters().find("profile_weight=0.25") != std::string::npos);
  CHECK_THROWS_AS(crsp_profile::from_parameters("clusters=3"), arges::invalid_argument);
  both.opt.profile_weight = -1;
  CHECK_THROWS_AS(arges::build_arg(t, c.labels, both), arges::invalid_argument);
}

TEST_CASE("crsp+profile+edges: crsp+profile's nodes, MPEG-7's edges times edge_weight") {
  using arges::attributes::crsp_profile_edges;
  static_assert(arges::attribute_policy<crsp_profile_edges>);
  static_assert(arges::sketched_policy<crsp_profile_edges>);  // its edges bound too
  const auto c = arges::make_creature({.limbs = 3, .vertices = 2000});
  const auto t = arges::make_topology(c.mesh);
  crsp_profile_edges edges;
  edges.opt.edge_weight = 40;
  edges.parts.shape.opt.spheres = 8;
  const auto g = arges::build_arg(t, c.labels, edges);
  const auto u = arges::build_arg(t, c.labels, edges.parts);
  const auto m = arges::build_arg(t, c.labels, arges::attributes::mpeg7{});
  REQUIRE(g.node_count() == 4);
  CHECK(g.unary == u.unary);
  for (std::size_t i = 1; i < g.node_count(); ++i) {
    CHECK(m.binary[i][0] > 0);  // the limbs' centroids are off the core's
    for (std::size_t k = 0; k < 3; ++k) CHECK(g.binary[i][k] == 40 * m.binary[i][k]);
  }
  // The edges add to the protrusions' cost: the distance to another pose grows with the weight
  // and, at weight 0, is crsp+profile's.
  const auto c2 = arges::make_creature({.limbs = 3, .bend = 0.5, .vertices = 2000, .seed = 9});
  const auto t2 = arges::make_topology(c2.mesh);
  const auto distance = [&](const crsp_profile_edges& p) {
    return arges::arg_distance(arges::build_arg(t, c.labels, p), arges::build_arg(t2, c2.labels, p),
                               arges::policy_ground_distance(p))
        .distance;
  };
  crsp_profile_edges none = edges;
  none.opt.edge_weight = 0;
  const double parts_only =
      arges::arg_distance(u, arges::build_arg(t2, c2.labels, edges.parts),
                          arges::policy_ground_distance(edges.parts))
          .distance;
  CHECK(distance(none) == doctest::Approx(parts_only).epsilon(1e-12));
  crsp_profile_edges heavy = edges;
  heavy.opt.edge_weight = 400;
  CHECK(distance(none) <= distance(edges));
  CHECK(distance(edges) <= distance(heavy));
  CHECK(distance(none) < distance(heavy));
  const crsp_profile_edges back = crsp_profile_edges::from_parameters(edges.parameters());
  CHECK(back.parameters() == edges.parameters());
  CHECK(back.opt.edge_weight == 40);
  CHECK(back.parts.shape.opt.spheres == 8);
  CHECK_THROWS_AS(crsp_profile_edges::from_parameters("edge_weight=x"), arges::invalid_argument);
  edges.opt.edge_weight = -1;
  CHECK_THROWS_AS(arges::build_arg(t, c.labels, edges), arges::invalid_argument);
}

TEST_CASE(
    "correspondence: a bent limb still matches itself, a removed limb goes to a delete node") {
  using arges::part_pair;
  using arges::attributes::geodesic_profile;
  // Four limbs of distinct lengths along +-x, +-y; the profile (pose-invariant) tells them apart.
  auto limbs = [](double bend_of_second, int first) {
    const std::vector<Eigen::Vector3d> dirs = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                               Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY()};
    std::vector<arges::creature_limb> placed;
    for (int i = first; i < 4; ++i)
      placed.push_back({.direction = dirs[static_cast<std::size_t>(i)],
                        .length = 0.8 + 0.4 * i,
                        .radius = 0.25,
                        .bend = i == 1 ? bend_of_second : 0.0});
    return arges::make_creature({.vertices = 4000, .placed = placed});
  };
  const geodesic_profile profile;
  const auto d = arges::policy_ground_distance(profile);
  auto arg_of = [&](const arges::creature& c) {
    return arges::build_arg(arges::make_topology(c.mesh), c.labels, profile);
  };
  const auto g = arg_of(limbs(0.0, 0)), bent = arg_of(limbs(1.2, 0)), three = arg_of(limbs(0.0, 1));
  REQUIRE(g.node_count() == 5);
  REQUIRE(bent.node_count() == 5);
  REQUIRE(three.node_count() == 4);

  auto pairs = [](const arges::correspondence& c) {
    std::vector<std::pair<int, int>> out;
    for (const part_pair& p : c.matched) out.emplace_back(p.a, p.b);
    for (const part_pair& p : c.deleted) out.emplace_back(p.a, p.b);
    return out;
  };
  const auto r = arges::arg_distance(g, bent, d);
  const auto c = arges::correspond(g, bent, d, r);
  CHECK(c.distance == r.distance);
  CHECK(pairs(c) == std::vector<std::pair<int, int>>{{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}});
  double shares = 0, distance = 0;
  for (const part_pair& p : c.matched) {
    shares += p.share;
    distance += p.flow * p.cost;
    CHECK(p.flow == doctest::Approx(0.2));
  }
  CHECK(shares == doctest::Approx(1.0));
  CHECK(distance == doctest::Approx(r.distance));  // the flows weigh 1 in all
  // The bent limb contributes the most: the others are the same shapes.
  for (const part_pair& p : c.matched)
    if (p.a != 2) CHECK(p.share < c.matched[2].share);

  // The shortest limb removed: it goes to a delete node, the other three match themselves.
  // (Remove a longer one and the match drops the shortest instead and shifts the others by
  // one: eq. 4 amplifies a small difference as (x / (1 + x))^3, far below a delete's cost.)
  const auto r3 = arges::arg_distance(g, three, d);
  const auto c3 = arges::correspond(g, three, d, r3);
  CHECK(pairs(c3) == std::vector<std::pair<int, int>>{
                         {0, 0}, {2, 1}, {3, 2}, {4, 3}, {1, part_pair::unmatched}});
  REQUIRE(c3.deleted.size() == 1);
  CHECK(c3.deleted[0].cost == doctest::Approx(d.delete_cost(g.unary[1])));
  // The other way round, the delete node is on the first graph's side.
  const auto c3r = arges::correspond(three, g, d, arges::arg_distance(three, g, d));
  REQUIRE(c3r.deleted.size() == 1);
  CHECK(c3r.deleted[0].a == part_pair::unmatched);
  CHECK(c3r.deleted[0].b == 1);

  // The three solvers give the same pairs.
  for (const auto& other :
       {arges::correspond(g, three, d,
                          arges::arg_distance(g, three, d, arges::transportation_simplex{})),
        arges::correspond(g, three, d,
                          arges::arg_distance(g, three, d, arges::lemon_network_simplex{}))})
    CHECK(pairs(other) == pairs(c3));
  arges::emd_result broken = r3;
  broken.flows.push_back({7, 0, 0.1});
  CHECK_THROWS_AS(arges::correspond(g, three, d, broken), arges::invalid_argument);
}
