// Tests of the geodesics (include/arges/geodesic): Dijkstra against great-circle distances,
// its radius, sources and paths, and the aspect of an iso-contour's loop.
#include <doctest/doctest.h>

#include <arges/arges.hpp>
#include <arges/geodesic/dijkstra.hpp>
#include <arges/geodesic/iso_contour.hpp>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "shapes.hpp"

using namespace arges;

TEST_CASE("loop aspect: 1 for a circle, the axis ratio for an ellipse, and noise barely moves it") {
  // A loop of n points on the curve (a cos u, b sin u, 0) with radial noise `noise`, turned
  // in space (the aspect does not depend on the loop's plane).
  const auto loop = [](double a, double b, double noise) {
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    contour_loop l;
    const int n = 400;
    for (int i = 0; i < n; ++i) {
      const double u = 2 * std::numbers::pi * i / n;
      const double r = 1 + noise * (i % 2 == 0 ? 1 : -1);  // a zig-zag, as a noisy scan's
      l.points.push_back(turn * Eigen::Vector3d(r * a * std::cos(u), r * b * std::sin(u), 5.0));
    }
    for (int i = 0; i < n; ++i) l.perimeter += (l.points[(i + 1) % n] - l.points[i]).norm();
    return l;
  };
  CHECK(loop_aspect(loop(1, 1, 0)) == doctest::Approx(1).epsilon(1e-9));
  const double ellipse = loop_aspect(loop(1, 0.2, 0));
  CHECK(ellipse > 0.2);  // a fluke's section: 0.27, a little above 0.2 (the weights by length)
  CHECK(ellipse < 0.3);
  CHECK(loop_aspect(loop(1, 0.5, 0)) == doctest::Approx(0.5).epsilon(0.15));
  // A zig-zag of 5% of the radius makes the loop 3 times longer; the aspect stays.
  const contour_loop jagged = loop(1, 1, 0.05);
  CHECK(jagged.perimeter > 3 * 2 * std::numbers::pi);
  CHECK(loop_aspect(jagged) > 0.99);
  CHECK(loop_aspect(contour_loop{}) == 0);
}

TEST_CASE("Dijkstra geodesics on the icosphere against great-circle distances") {
  // Bound (measured, level 4, all vertices from 3 sources): edge paths are at least the chord
  // polyline; on this triangulation they are within [0.99, 1.22] of the great-circle distance
  // for targets farther than 5 edges (worst seen 1.215), and 1.09 on average (seen 1.083).
  const topology t = make_topology(test::icosphere(4));
  for (index_t s : {0, 100, 2000}) {
    const auto d = geodesic_distances(t, std::span<const index_t>(&s, 1));
    double sum = 0, lo = 10, hi = 0;
    int count = 0;
    for (std::size_t v = 0; v < t.vertex_count(); ++v) {
      const double exact = std::acos(std::clamp(t.positions[s].dot(t.positions[v]), -1.0, 1.0));
      if (exact < 5 * t.mean_edge_length) continue;
      const double r = d[v] / exact;
      lo = std::min(lo, r);
      hi = std::max(hi, r);
      sum += r;
      ++count;
    }
    CAPTURE(s);
    CHECK(lo > 0.99);
    CHECK(hi < 1.22);
    CHECK(sum / count < 1.09);
  }
}

TEST_CASE("Dijkstra: radius, multi-source and paths") {
  const topology t = make_topology(test::icosphere(3));
  dijkstra_search<> search(t);
  search.run(index_t{0}, 0.5);
  for (index_t v : search.settled()) CHECK(search.distance(v) <= 0.5);
  std::size_t inside = 0;
  for (double d : search.distances()) inside += d <= 0.5;
  CHECK(inside == search.settled().size());
  CHECK(inside < t.vertex_count());
  // A second run resets what the first touched.
  search.run(index_t{5});
  CHECK(search.distance(5) == 0);
  CHECK(search.distance(0) > 0);
  const auto path = search.path_to(0);
  REQUIRE(path.size() >= 2);
  CHECK(path.front() == 5);
  CHECK(path.back() == 0);
  double len = 0;
  for (std::size_t i = 1; i < path.size(); ++i)
    len += (t.positions[path[i]] - t.positions[path[i - 1]]).norm();
  CHECK(len == doctest::Approx(search.distance(0)));
  // Multi-source: the distance is the minimum over sources, and the source label is right.
  const index_t sources[] = {0, 5};
  search.run(sources);
  const auto d0 = geodesic_distances(t, std::span<const index_t>(sources, 1));
  const auto d5 = geodesic_distances(t, std::span<const index_t>(sources + 1, 1));
  for (std::size_t v = 0; v < t.vertex_count(); ++v) {
    CHECK(search.distance(static_cast<index_t>(v)) == std::min(d0[v], d5[v]));
    if (d0[v] != d5[v]) CHECK(search.source(static_cast<index_t>(v)) == (d0[v] < d5[v] ? 0 : 5));
  }
}

