// Tests of the ARG (include/arges/graph) on segmented solids and generated creatures: build_arg
// with the archetype policy and bad labels, the part geometry's capping, a round trip through
// serialisation, and the geodesic profile.
#include <doctest/doctest.h>

#include <arges/cgal/attributes/crsp.hpp>
#include <arges/cgal/attributes/mpeg7.hpp>
#include <arges/cgal/generate/creature.hpp>
#include <arges/graph/build_arg.hpp>
#include <arges/graph/geodesic_profile.hpp>
#include <arges/mesh/topology.hpp>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "shapes.hpp"
#include "solids.hpp"

namespace {

using arges::eigen_mesh;
using namespace arges::test;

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
