// examples/03_custom_attributes.cpp: an attribute policy of one's own, swapped in at compile time.
//
// A policy is a small value type satisfying `arges::attribute_policy` (graph/build_arg.hpp):
// its unary and binary types, a name and its parameters (recorded in database files), the
// delete node's attributes, and two functions from the part geometry that build_arg computes
// (each part closed by its caps, with its volume moments: graph/part_geometry.hpp).
//
// This one describes a part by its share of the surface area and its elongation, and an edge
// by nothing: two numbers per node, all in [0, 1].
#include <arges/cgal/attributes/crsp.hpp>
#include <arges/cgal/attributes/mpeg7.hpp>
#include <arges/cgal/generate/creature.hpp>
#include <arges/graph/build_arg.hpp>
#include <arges/mesh/topology.hpp>
#include <array>
#include <cmath>
#include <iostream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

struct area_and_elongation {
  using unary_type = std::array<double, 2>;  // [area share, elongation]
  using binary_type = arges::no_binary;
  static constexpr std::string_view name = "area_elongation";

  std::string parameters() const { return "elongation=1-sqrt(l2/l1)"; }
  unary_type delete_unary() const { return {0, 1}; }

  unary_type unary(const arges::part_geometry& part, const arges::object_geometry& object) const {
    const auto& l = part.moments.principal_values;  // volume covariance, largest first
    return {part.area / object.area, l[0] > 0 ? 1 - std::sqrt(l[1] / l[0]) : 0.0};
  }
  binary_type binary(const arges::part_geometry&, const arges::part_geometry&,
                     const arges::object_geometry&) const {
    return {};
  }
};
static_assert(arges::attribute_policy<area_and_elongation>);

// Any code written against the concept takes any policy: the choice is a template argument.
template <arges::attribute_policy Policy>
void describe(const arges::topology& t, const std::vector<int>& labels, const Policy& policy) {
  const auto g = arges::build_arg(t, labels, policy);
  std::cout << Policy::name << " (" << policy.parameters() << "): " << g.node_count() << " nodes\n";
  if constexpr (std::is_same_v<Policy, area_and_elongation>) std::cout << g;
}

int main() {
  const auto creature = arges::make_creature({.limbs = 4, .vertices = 2000});
  const auto t = arges::make_topology(creature.mesh);
  describe(t, creature.labels, area_and_elongation{});
  describe(t, creature.labels, arges::attributes::mpeg7{});
  describe(t, creature.labels, arges::attributes::crsp{{.spheres = 8, .bandwidth = 8, .grid = 8}});

  // The area shares of a segmentation sum to 1 (caps are not counted in a part's area).
  const auto g = arges::build_arg(t, creature.labels, area_and_elongation{});
  double sum = 0;
  for (const auto& u : g.unary) sum += u[0];
  return std::abs(sum - 1) < 1e-9 ? 0 : 1;
}
