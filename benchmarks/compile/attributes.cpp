// The paper's two attribute policies and the EMD between ARGs (benchmarks/compile_times).
#include <arges/arges.hpp>
#include <arges/cgal/attributes/crsp.hpp>
#include <arges/cgal/attributes/mpeg7.hpp>

int main(int argc, char**) {
  if (argc < 2) return 0;
  const arges::topology t;
  const arges::segmentation s = arges::segment(t);
  const arges::attributes::mpeg7 m;
  const arges::attributes::crsp c;
  const auto gm = arges::build_arg(t, s.labels, m);
  const auto gc = arges::build_arg(t, s.labels, c);
  return static_cast<int>(arges::arg_distance(gm, gm, arges::policy_ground_distance(m)).distance +
                          arges::arg_distance(gc, gc, arges::policy_ground_distance(c)).distance);
}
