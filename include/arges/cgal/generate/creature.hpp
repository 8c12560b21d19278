// arges/cgal/generate/creature.hpp: generated test shapes with known parts, "creatures": a body
// with k limbs, each face labelled with the part it belongs to (0 = body, 1..k = limbs).
//
// The shape is an implicit surface: the smooth union (polynomial smooth minimum, blend radius
// `blend`) of an ellipsoid and of k limbs, each a chain of two capsules (thigh and shin) that
// bends by `bend` at the knee. The blend gives every junction a smooth concave fold, the cue
// the segmentation's minimum cut looks for (paper, section 3.1.4). It is meshed by CGAL's
// surface mesher (Delaunay refinement, Boissonnat-Oudot; Manifold_tag), so triangles have
// angles of at least 30 degrees away from the fold at a knee, which suits Dijkstra geodesics.
//
// Determinism: the mesher is seeded with surface points found by bisection along fixed rays
// (never CGAL's default random generator); the triangulation's vertices and cells carry time
// stamps, so CGAL orders its sets of handles by creation and not by address; `seed` drives
// only the optional jitter of the limbs through std::mt19937 with an explicit integer-to-real
// conversion. A creature is the same bit for bit on every run with the same CGAL and compiler.
//
// make_creature is defined in creature.ipp (cgal/compiled.hpp: header-only or compiled once).
#pragma once

#include "arges/cgal/component.hpp"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "arges/cgal/compiled.hpp"
#include "arges/error.hpp"
#include "arges/mesh/eigen_mesh.hpp"
#include "arges/parameters.hpp"

namespace arges {

/// One limb placed by hand (`creature_options::placed`): its direction from the centre of the
/// body, its length from the body surface to the tip and its radius; a radius or length of 0
/// takes the creature's `limb_radius` or `limb_length`, a bend of NaN its `bend`.
struct creature_limb {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  double length = 0;
  double radius = 0;
  double bend = std::numeric_limits<double>::quiet_NaN();
  /// A flat fin at the tip (a fish's fluke): an ellipsoid of semi-axes `fin` along the limb
  /// and across it and `fin_thickness` through it, centred 0.6 `fin` beyond the tip and
  /// blended into the limb; 0: none. The fin is part of the limb.
  double fin = 0;
  double fin_thickness = 0.05;
};

/// Parameters of a creature. Lengths are in the units of `body_radius`.
struct creature_options {
  int limbs = 4;                                // k, 0..8
  double body_radius = 1.0;                     // scale of the body
  Eigen::Vector3d body_axes = {1.0, 1.0, 1.0};  // ellipsoid semi-axes / body_radius
  double limb_length = 1.5;                     // from the body surface to the tip
  double limb_radius = 0.25;                    // capsule radius
  double bend = 0.0;                            // knee angle (radians), 0 = straight
  double blend = 0.1;                           // smooth-union radius at the junctions
  double jitter = 0.0;                          // relative random change of each limb's
                                                // length and direction (0.2 = 20%)
  int vertices = 4000;                          // approximate vertex count wanted
  unsigned seed = 1;                            // drives `jitter` only
  /// Limbs placed by hand (a quadruped's legs, head and tail): when not empty, these replace
  /// the `limbs` evenly spread ones (`limbs` is then not used, though held to its range);
  /// `jitter` applies to them too.
  std::vector<creature_limb> placed{};
  /// The scalar fields by name with their ranges (parameters.hpp): a jitter of 1 or more
  /// could give a limb no length, and sizes far from the body's a mesher that never ends.
  template <class Self, class Visit>
  static void fields(Self& o, Visit&& visit) {
    visit("limbs", o.limbs, option_spec{.range = {0, 8}, .help = "the number of limbs"});
    visit("body_radius", o.body_radius,
          option_spec{.range = {0.1, 10}, .unit = "length", .help = "the body's scale"});
    visit("limb_length", o.limb_length,
          option_spec{.range = {0.1, 5},
                      .unit = "length",
                      .help = "a limb's length from the body's surface to its tip"});
    visit("limb_radius", o.limb_radius,
          option_spec{.range = {0.05, 1}, .unit = "length", .help = "a limb's radius"});
    visit("bend", o.bend,
          option_spec{
              .range = {-2, 2}, .unit = "radians", .help = "the knee's angle (0: straight limbs)"});
    visit("blend", o.blend,
          option_spec{.range = {0, 0.5},
                      .unit = "length",
                      .help = "the smooth-union radius at the junctions"});
    visit("jitter", o.jitter,
          option_spec{.range = {0, 0.9},
                      .unit = "share",
                      .help = "the random change of each limb's length and direction"});
    visit("vertices", o.vertices,
          option_spec{.range = {100, 500000}, .help = "the number of vertices wanted, about"});
    visit("seed", o.seed,
          option_spec{.range = {0, 4294967295.0}, .help = "the seed of the jitter"});
  }
};

/// A generated creature: a closed, oriented (outward), connected 2-manifold `mesh`; `labels[f]`
/// the part of face f (0 = body, 1..k = limb); `tips[i]` the outermost surface point of limb
/// i + 1 (the end of its shin's cap, or of its fin).
struct creature {
  eigen_mesh mesh;
  std::vector<int> labels;
  std::vector<Eigen::Vector3d> tips;
};

/// Builds the creature described by `opt`. Limb directions are k points of a Fibonacci sphere
/// (evenly spread for every k); each limb starts inside the body, leaves its surface along its
/// direction and bends by `opt.bend` half-way along its length. Throws `invalid_argument` on
/// options out of their ranges (`creature_options::fields`) and on a placed limb of negative
/// size, of no direction or of a fin without thickness.
/// Limbs are not tested against each other: thick, long or strongly jittered limbs may touch,
/// which still gives a valid closed mesh, but of higher genus and with limb patches that meet.
/// Cost: about 1 s per 7k vertices on one core (CGAL's Delaunay refinement).
ARGES_CGAL_INLINE creature make_creature(const creature_options& opt);

}  // namespace arges

#ifndef ARGES_CGAL_COMPILED
#include "arges/cgal/generate/creature.ipp"
#endif
