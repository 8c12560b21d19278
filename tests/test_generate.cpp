// Tests of the generators of include/arges/generate that need the core only: the seeded holes.
#include <doctest/doctest.h>

#include <arges/arges.hpp>
#include <arges/generate/holes.hpp>
#include <cstdint>

#include "shapes.hpp"

using namespace arges;

TEST_CASE("holes: the generator cuts seeded discs, the same for the same seed") {
  const topology t = make_topology(test::icosphere(4));
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    CAPTURE(seed);
    const holed_mesh a = cut_holes(t, {.seed = seed}), b = cut_holes(t, {.seed = seed});
    CHECK(a.mesh.F == b.mesh.F);
    REQUIRE(a.holes.size() >= 1);
    CHECK(a.holes.size() <= 4);
    std::size_t removed = 0;
    for (const cut_hole& h : a.holes) {
      CHECK(h.boundary_edges >= 6);
      CHECK(h.boundary_edges <= 60 + 2);  // one face adds at most two edges past the target
      CHECK(h.area_fraction <= 0.025);
      removed += h.faces;
    }
    CHECK(a.kept_faces.size() + removed == t.face_count());
    CHECK_THROWS_WITH_AS(validate(a.mesh), doctest::Contains("open boundary"), invalid_mesh);
  }
}
