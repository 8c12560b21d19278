// examples/04_custom_arg_distance.cpp: ARGs compared under a ground distance of your own.
//
// `arg_distance` takes any `arg_node_distance`: three costs between the nodes of two ARGs (two
// cores, two protrusions, a protrusion deleted). Here the parts are described by two values, a
// share of the object's area and an elongation, and the distance weighs the elongation twice
// and caps every cost at 1; the paper's distance (arg_ground_distance) is one model among
// others, and both take the same structured solve.
#include <arges/matching/arg_ground_distance.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

using part = std::array<double, 2>;  // [area share, elongation]
using graph = arges::arg<part, arges::no_binary>;

struct weighted_distance {
  double elongation_weight = 2;

  double parts(const part& a, const part& b) const {
    return std::min(1.0, std::abs(a[0] - b[0]) + elongation_weight * std::abs(a[1] - b[1]));
  }
  double core_cost(const part& a, const part& b) const { return parts(a, b); }
  double protrusion_cost(const part& a, arges::no_binary, const part& b, arges::no_binary) const {
    return parts(a, b);
  }
  double delete_cost(const part& a) const { return parts(a, {0, 0}); }  // against nothing
};
static_assert(arges::arg_node_distance<weighted_distance, part, arges::no_binary>);

// An ARG of the parts: the first one the core, no binary attributes.
graph make_graph(std::vector<part> parts) {
  graph g;
  g.binary.resize(parts.size());
  g.unary = std::move(parts);
  return g;
}

int main() {
  // A body with four legs, one with three legs and a tail, and a ball.
  const graph four_legs = make_graph({{0.6, 0.2}, {0.1, 0.8}, {0.1, 0.8}, {0.1, 0.8}, {0.1, 0.8}});
  const graph tailed = make_graph({{0.62, 0.25}, {0.1, 0.8}, {0.1, 0.8}, {0.1, 0.8}, {0.08, 0.9}});
  const graph ball = make_graph({{1.0, 0.0}});

  const weighted_distance mine;
  const double near = arges::arg_distance(four_legs, tailed, mine).distance;
  const double far = arges::arg_distance(four_legs, ball, mine).distance;
  std::printf("four legs - tailed: %.4f\nfour legs - ball:   %.4f\n", near, far);

  // The paper's ground distance on the same graphs, for comparison.
  const double paper =
      arges::arg_distance(four_legs, tailed, arges::arg_ground_distance<>{}).distance;
  std::printf("four legs - tailed, the paper's distance: %.4f\n", paper);
  return near < far ? 0 : 1;  // checked, as this example runs as a test
}
