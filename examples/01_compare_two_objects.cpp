// examples/01_compare_two_objects.cpp: segment two objects, build their ARGs, compare them;
// then swap the attribute policy. `01_compare_two_objects A.off B.off`, or no argument for
// two generated creatures.
#include <arges/arges.hpp>
#include <arges/cgal/attributes/crsp.hpp>
#include <arges/cgal/attributes/mpeg7.hpp>
#include <arges/cgal/generate/creature.hpp>
#include <arges/cgal/io.hpp>
#include <arges/cgal/surface_mesh.hpp>
#include <arges/graph/build_arg.hpp>
#include <arges/matching/arg_ground_distance.hpp>
#include <arges/segmentation/segment.hpp>
#include <arges/segmentation/segmenter.hpp>
#include <cstdio>

int main(int argc, char** argv) {
  arges::topology a, b;
  if (argc == 3) {
    const CGAL::Surface_mesh<arges::cgal_point> ma = arges::read_surface_mesh(argv[1]);
    const CGAL::Surface_mesh<arges::cgal_point> mb = arges::read_surface_mesh(argv[2]);
    a = arges::make_topology(ma);  // any triangle_mesh: Surface_mesh, eigen_mesh, your own
    b = arges::make_topology(mb);
  } else {
    a = arges::make_topology(
        arges::make_creature({.limbs = 5, .bend = 0.3, .vertices = 3000}).mesh);
    b = arges::make_topology(
        arges::make_creature({.limbs = 5, .bend = 0.8, .vertices = 3000}).mesh);
  }
  const arges::segmentation sa = arges::segment(a), sb = arges::segment(b);
  std::printf("parts: %zu and %zu protrusions\n", sa.protrusion_count(), sb.protrusion_count());

  // MPEG-7 attributes, L2 norm (the paper's EMD-MPEG7).
  const arges::attributes::mpeg7 mpeg7;
  const auto ga = arges::build_arg(a, sa.labels, mpeg7), gb = arges::build_arg(b, sb.labels, mpeg7);
  const auto d_mpeg7 = arges::policy_ground_distance(mpeg7);  // u_delete and L2 from the policy
  std::printf("EMD-MPEG7: %.4f\n", arges::arg_distance(ga, gb, d_mpeg7).distance);

  // Swap one policy: CRSP spherical-harmonic attributes, L1 norm (the paper's EMD-PPPT).
  const arges::attributes::crsp crsp;
  const auto ca = arges::build_arg(a, sa.labels, crsp), cb = arges::build_arg(b, sb.labels, crsp);
  const auto d_crsp = arges::policy_ground_distance(crsp);  // power amplifiers, L1
  std::printf("EMD-CRSP:  %.4f\n", arges::arg_distance(ca, cb, d_crsp).distance);
  return arges::arg_distance(ga, ga, d_mpeg7).distance == 0 ? 0 : 1;  // an object matches itself
}
