// Tests of the ARG matching (include/arges/matching) on generated creatures: the correspondence
// of their parts.
#include <doctest/doctest.h>

#include <arges/cgal/attributes/crsp.hpp>
#include <arges/cgal/generate/creature.hpp>
#include <arges/emd/emd.hpp>
#include <arges/graph/build_arg.hpp>
#include <arges/graph/geodesic_profile.hpp>
#include <arges/matching/correspondence.hpp>
#include <arges/matching/policy_ground_distance.hpp>
#include <arges/mesh/topology.hpp>
#include <cmath>
#include <vector>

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
