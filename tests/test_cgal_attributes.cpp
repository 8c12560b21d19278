// Tests of the attribute policies (include/arges/cgal/attributes): MPEG-7's analytic answers and
// invariance, CRSP's quadrature, invariance and descriptors, and the combined policies
// crsp+profile and crsp+profile+edges.
#include <doctest/doctest.h>

#include <arges/cgal/attributes/crsp.hpp>
#include <arges/cgal/attributes/crsp_profile.hpp>
#include <arges/cgal/attributes/crsp_profile_edges.hpp>
#include <arges/cgal/attributes/mpeg7.hpp>
#include <arges/cgal/generate/creature.hpp>
#include <arges/emd/emd.hpp>
#include <arges/graph/build_arg.hpp>
#include <arges/graph/geodesic_profile.hpp>
#include <arges/matching/policy_ground_distance.hpp>
#include <arges/mesh/topology.hpp>
#include <arges/retrieval/block_sketch.hpp>
#include <arges/retrieval/object_arg.hpp>
#include <arges/spectral/heat_kernel_signature.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <vector>

#include "shapes.hpp"
#include "solids.hpp"

namespace {

using arges::eigen_mesh;
using namespace arges::test;

}  // namespace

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

namespace {
// The heat-kernel histogram of a creature's whole surface, as crsp+profile appends it.
std::vector<double> creature_histogram(const arges::creature_options& o, double scale = 1) {
  auto c = arges::make_creature(o);
  c.mesh.V *= scale;
  const auto t = arges::make_topology(c.mesh);
  return arges::heat_kernel_histogram{}(t.positions, t.faces);
}
double histogram_l1(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += std::abs(a[i] - b[i]);
  return s;
}
}  // namespace

TEST_CASE("heat-kernel histogram: a bent creature and a remeshed one are near their straight copy, unlike another body") {
  // Bending the knees does not stretch the surface; a mesh of 2.5 times the vertices samples
  // the same surface; limbs 20 % thicker are another body of the same topology.
  const arges::creature_options straight{.limbs = 4, .limb_radius = 0.25, .vertices = 2500};
  arges::creature_options bent = straight, dense = straight, thick = straight;
  bent.bend = 1.0;
  dense.vertices = 6000;
  thick.limb_radius = 0.30;
  const auto s = creature_histogram(straight), b = creature_histogram(bent),
             d = creature_histogram(dense), t = creature_histogram(thick);
  const double pose = histogram_l1(s, b), mesh = histogram_l1(s, d), body = histogram_l1(s, t);
  MESSAGE("L1 to the straight creature: bent " << pose << ", remeshed " << mesh
                                                << ", limbs 20 % thicker " << body);
  CHECK(pose < body / 2);
  CHECK(mesh < body / 2);
  // Scale changes nothing.
  CHECK(histogram_l1(s, creature_histogram(straight, 3)) < body / 100);
}

TEST_CASE("crsp+profile: the whole object's attributes end with hks_weight times its heat-kernel histogram") {
  using arges::attributes::crsp_profile;
  static_assert(arges::whole_attribute_policy<crsp_profile>);
  const auto c = arges::make_creature({.limbs = 2, .vertices = 1500});
  const auto t = arges::make_topology(c.mesh);
  crsp_profile p;
  p.opt.hks_weight = 3;
  const auto g = arges::build_arg(t, c.labels, p);
  const auto w = arges::whole_attributes(t, p);
  p.opt.hks_weight = 0;
  CHECK(g.unary == arges::build_arg(t, c.labels, p).unary);  // the parts are described as before
  const auto plain = arges::whole_attributes(t, p);
  const std::vector<double> h = p.intrinsic(t.positions, t.faces);
  REQUIRE(w.size() == plain.size() + h.size());
  for (std::size_t i = 0; i < plain.size(); ++i) CHECK(w[i] == plain[i]);
  for (std::size_t i = 0; i < h.size(); ++i)
    CHECK(w[plain.size() + i] == doctest::Approx(3 * h[i]).epsilon(1e-12));
  p.opt.hks_weight = 3;
  CHECK(p.whole_sketch_blocks().size() == w.size());
  CHECK(crsp_profile::from_parameters(p.parameters()).parameters() == p.parameters());
  CHECK_THROWS_WITH_AS(crsp_profile::from_parameters("t_min=5 t_max=1"), doctest::Contains("t_min"),
                       arges::invalid_argument);
}

TEST_CASE("crsp+profile: a part's attributes end with part_hks_weight times its mean heat-kernel signature") {
  using arges::attributes::crsp_profile;
  const auto c = arges::make_creature({.limbs = 3, .limb_radius = 0.2, .vertices = 2000});
  const auto t = arges::make_topology(c.mesh);
  crsp_profile p;
  p.opt.part_hks_weight = 2;
  const auto g = arges::build_arg(t, c.labels, p);
  crsp_profile plain = p;
  plain.opt.part_hks_weight = 0;
  const auto h = arges::build_arg(t, c.labels, plain);
  REQUIRE(g.node_count() == 4);
  const auto times = static_cast<std::size_t>(p.intrinsic.opt.times);
  CHECK(p.delete_unary().size() == h.unary[0].size() + times);
  CHECK(p.sketch_blocks().size() == p.delete_unary().size());
  for (std::size_t i = 0; i < g.node_count(); ++i) {
    REQUIRE(g.unary[i].size() == h.unary[i].size() + times);
    for (std::size_t k = 0; k < h.unary[i].size(); ++k) CHECK(g.unary[i][k] == h.unary[i][k]);
  }
  // A thin limb keeps its heat longer than the body at every time: its tip is far from the
  // rest of the surface, and it is more curved.
  const std::size_t first = h.unary[0].size();
  for (std::size_t j = 0; j < times; ++j)
    for (std::size_t limb = 1; limb < g.node_count(); ++limb) {
      CAPTURE(j);
      CHECK(g.unary[limb][first + j] > g.unary[0][first + j]);
    }
  // The object's signature is computed once for the parts and the whole: the same values as
  // computing it for each.
  const auto both = arges::object_arg(t, arges::default_segmentation{}, p, true);
  const auto s = arges::default_segmentation{}(t);
  CHECK(both.unary == arges::build_arg(t, arges::arg_labels(s), p).unary);
  CHECK(both.whole.at(0) == arges::whole_attributes(t, p));
  // A signature of another mesh's size is refused.
  CHECK_THROWS_WITH_AS(arges::build_arg(t, c.labels, p, Eigen::MatrixXd::Zero(5, 12)),
                       doctest::Contains("vertex signature"), arges::invalid_argument);
  CHECK_THROWS_WITH_AS(arges::whole_attributes(t, p, Eigen::MatrixXd::Zero(5, 12)),
                       doctest::Contains("vertex signature"), arges::invalid_argument);
}
