// tests/creature_cases.hpp: the generated creatures that several checks share.
#pragma once

#include <arges/cgal/generate/creature.hpp>

namespace arges::test {

/// Creature i of a varied set: 3 to 7 limbs (3 + i % 5), straight or bent (0.3 (i % 3)),
/// jittered, 6000 vertices, seed i + 1. The hole checks use i = 0..23, the grid check the
/// even ones.
inline creature_options varied_creature(int i) {
  creature_options c;
  c.limbs = 3 + i % 5;
  c.bend = 0.3 * (i % 3);
  c.jitter = 0.15;
  c.seed = static_cast<unsigned>(i + 1);
  c.vertices = 6000;
  return c;
}

}  // namespace arges::test
