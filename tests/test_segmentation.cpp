// Tests of the segmentation (include/arges/segmentation) that need the core only: the
// protrusion function, the segmentation scores of the Princeton Segmentation Benchmark and the
// `.seg` format. Expected values are computed by hand in the comments.
#include <doctest/doctest.h>

#include <arges/arges.hpp>
#include <arges/segmentation/protrusion.hpp>
#include <arges/segmentation/scores.hpp>
#include <arges/segmentation/seg_file.hpp>
#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "shapes.hpp"

using namespace arges;

namespace {

// The octahedron with vertices 0: +x, 1: -x, 2: +y, 3: -y, 4: +z, 5: -z; face f lies in the
// octant of signs (bit 0: x < 0, bit 1: y < 0, bit 2: z < 0). Edges of length sqrt(2), eight
// equal faces, so area weights equal face counts; face centroids at distance 1/sqrt(3).
eigen_mesh octahedron() {
  eigen_mesh m;
  m.V.resize(6, 3);
  m.V << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  m.F.resize(8, 3);
  for (int f = 0; f < 8; ++f) {
    const int x = f & 1 ? 1 : 0, y = f & 2 ? 3 : 2, z = f & 4 ? 5 : 4;
    const int flips = (f & 1) + ((f >> 1) & 1) + ((f >> 2) & 1);
    if (flips % 2 == 0)
      m.F.row(f) << x, y, z;
    else
      m.F.row(f) << x, z, y;
  }
  return m;
}

bool x_neg(int f) { return (f & 1) != 0; }
bool z_neg(int f) { return (f & 4) != 0; }

// Brute-force Rand Index error over all face pairs.
double rand_error_by_pairs(std::span<const int> a, std::span<const int> b) {
  double disagree = 0, pairs = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = i + 1; j < a.size(); ++j) {
      pairs += 1;
      if ((a[i] == a[j]) != (b[i] == b[j])) disagree += 1;
    }
  return disagree / pairs;
}

// Brute-force area-weighted directional Hamming distance: for each segment of `to`, the largest
// area it shares with one segment of `from`, summed; the rest of the area, over the area. With
// from = test and to = reference it is Rm, the other way round Rf.
double hamming_by_faces(const topology& t, std::span<const int> from, std::span<const int> to) {
  std::map<int, std::map<int, double>> shared;  // to label -> from label -> area
  for (std::size_t f = 0; f < from.size(); ++f) shared[to[f]][from[f]] += t.face_areas[f];
  double matched = 0;
  for (const auto& [label, row] : shared) {
    double best = 0;
    for (const auto& [other, area] : row) best = std::max(best, area);
    matched += best;
  }
  return (t.area - matched) / t.area;
}

// Brute-force consistency errors by face counts: E(f) = |R1 \ R2| / |R1| for the segments R1,
// R2 holding f; GCE = min(sum E12, sum E21) / N, LCE = sum min(E12, E21) / N.
std::pair<double, double> consistency_by_faces(std::span<const int> a, std::span<const int> b) {
  const std::size_t n = a.size();
  double e12 = 0, e21 = 0, local = 0;
  for (std::size_t f = 0; f < n; ++f) {
    double in_a = 0, in_b = 0, both = 0;
    for (std::size_t g = 0; g < n; ++g) {
      in_a += a[g] == a[f];
      in_b += b[g] == b[f];
      both += a[g] == a[f] && b[g] == b[f];
    }
    e12 += 1 - both / in_a;
    e21 += 1 - both / in_b;
    local += std::min(1 - both / in_a, 1 - both / in_b);
  }
  return {std::min(e12, e21) / static_cast<double>(n), local / static_cast<double>(n)};
}

}  // namespace

TEST_CASE("octahedron: the mesh the hand computations assume") {
  const topology t = make_topology(octahedron());
  CHECK(t.face_count() == 8);
  CHECK(t.edge_count() == 12);
  CHECK(detail::average_radius(t) == doctest::Approx(1 / std::sqrt(3.0)));
}

TEST_CASE("segmentation scores: identical labellings score 0 everywhere") {
  const topology t = make_topology(test::icosphere(2));
  std::vector<int> labels(t.face_count());
  for (std::size_t f = 0; f < labels.size(); ++f) labels[f] = static_cast<int>(f % 5);
  // The same partition under other label values is the same segmentation.
  std::vector<int> renamed(labels.size());
  for (std::size_t f = 0; f < labels.size(); ++f) renamed[f] = 40 - 7 * labels[f];
  const auto s = score_segmentation(t, labels, renamed);
  CHECK(s.rand_index == doctest::Approx(0));
  CHECK(s.hamming == doctest::Approx(0));
  CHECK(s.hamming_rm == doctest::Approx(0));
  CHECK(s.hamming_rf == doctest::Approx(0));
  CHECK(s.gce == doctest::Approx(0));
  CHECK(s.lce == doctest::Approx(0));
  REQUIRE(s.cut_discrepancy);
  CHECK(*s.cut_discrepancy == doctest::Approx(0));
}

TEST_CASE("segmentation scores: one segment against anything") {
  const topology t = make_topology(test::icosphere(2));
  const std::vector<int> one(t.face_count(), 3);
  std::vector<int> other(t.face_count());
  std::mt19937 rng(5);
  for (auto& l : other) l = static_cast<int>(rng() % 4);
  for (bool swap : {false, true}) {
    const auto s = swap ? score_segmentation(t, other, one) : score_segmentation(t, one, other);
    CHECK(s.gce == doctest::Approx(0));
    CHECK(s.lce == doctest::Approx(0));
    // Four random segments: the pairs the other splits, 1 - sum_j C(b_j, 2) / C(N, 2).
    CHECK(s.rand_index == doctest::Approx(rand_error_by_pairs(one, other)));
    CHECK(s.rand_index > 0.7);  // about 3/4 of the pairs
    // Each quarter lies inside the single segment (nothing missed from the quarters' side);
    // the single segment matches its largest quarter only, about 3/4 of the area left.
    const double rest = hamming_by_faces(t, other, one);
    CHECK(rest > 0.7);
    CHECK((swap ? s.hamming_rm : s.hamming_rf) == doctest::Approx(rest).epsilon(1e-12));
    CHECK((swap ? s.hamming_rf : s.hamming_rm) == doctest::Approx(0));
    CHECK(!s.cut_discrepancy);  // the single segment has no cut
  }
  // One segment per face: GCE = LCE = 0 as well (every E12 is 0).
  std::vector<int> each(t.face_count());
  for (std::size_t f = 0; f < each.size(); ++f) each[f] = static_cast<int>(f);
  const auto s = score_segmentation(t, each, other);
  CHECK(s.gce == doctest::Approx(0));
  CHECK(s.lce == doctest::Approx(0));
}

TEST_CASE("segmentation scores: a refinement of the reference") {
  // Reference: upper (z > 0) and lower halves. Test: lower, upper x > 0, upper x < 0.
  const topology t = make_topology(octahedron());
  std::vector<int> ref(8), test(8);
  for (int f = 0; f < 8; ++f) {
    ref[static_cast<std::size_t>(f)] = z_neg(f) ? 1 : 0;
    test[static_cast<std::size_t>(f)] = z_neg(f) ? 0 : (x_neg(f) ? 2 : 1);
  }
  const auto s = score_segmentation(t, test, ref);
  // Disagreeing pairs: the 2 x 2 upper pairs the test splits; C(8, 2) = 28.
  CHECK(s.rand_index == doctest::Approx(4.0 / 28));
  // Rm: upper matches 2 of its 4 faces, lower all 4: (8 - 6) / 8. Rf: every test segment lies
  // inside one reference segment.
  CHECK(s.hamming_rm == doctest::Approx(0.25));
  CHECK(s.hamming_rf == doctest::Approx(0));
  CHECK(s.hamming == doctest::Approx(0.125));
  // A refinement: every E12 is 0, so GCE = LCE = 0.
  CHECK(s.gce == doctest::Approx(0));
  CHECK(s.lce == doctest::Approx(0));
}

TEST_CASE("segmentation scores: a 3-segment split against a 2-segment one, by hand") {
  // Reference: z > 0 (label 0) and z < 0 (1). Test: x > 0 (0), x < 0 and z > 0 (1),
  // x < 0 and z < 0 (2). Cells: (0, upper) 2, (0, lower) 2, (1, upper) 2, (2, lower) 2.
  const topology t = make_topology(octahedron());
  std::vector<int> ref(8), test(8);
  for (int f = 0; f < 8; ++f) {
    ref[static_cast<std::size_t>(f)] = z_neg(f) ? 1 : 0;
    test[static_cast<std::size_t>(f)] = !x_neg(f) ? 0 : (z_neg(f) ? 2 : 1);
  }
  const auto s = score_segmentation(t, test, ref);
  // (C(4,2) + 2 C(2,2)) + 2 C(4,2) - 2 * 4 C(2,2) = 8 + 12 - 8 = 12 pairs of 28.
  CHECK(s.rand_index == doctest::Approx(12.0 / 28));
  CHECK(s.rand_index == doctest::Approx(rand_error_by_pairs(test, ref)));
  // Rm: each reference half shares at most 2 faces with one test segment: (8 - 4) / 8.
  // Rf: test 0 shares 2 with a half, tests 1 and 2 lie in one half: (8 - 6) / 8.
  CHECK(s.hamming_rm == doctest::Approx(0.5));
  CHECK(s.hamming_rf == doctest::Approx(0.25));
  CHECK(s.hamming == doctest::Approx(0.375));
  // Faces of test 0: E12 = 1 - 2/4, E21 = 1 - 2/4. Faces of tests 1, 2: E12 = 0, E21 = 1 - 2/4.
  // sum E12 = 4 * 0.5 = 2, sum E21 = 8 * 0.5 = 4: GCE = 2/8; LCE = (4 * 0.5 + 4 * 0) / 8.
  CHECK(s.gce == doctest::Approx(0.25));
  CHECK(s.lce == doctest::Approx(0.25));
  // Cut vertices: reference {+x, -x, +y, -y} (the equator); test {-x, +y, -y, +z, -z}.
  // From the reference cut: +z and -z are one edge (sqrt 2) away, the rest 0: sum 2 sqrt 2.
  // From the test cut: +x is one edge away, the rest 0: sum sqrt 2. Pooled over 5 + 4 vertices:
  // 3 sqrt(2) / 9, over the average radius 1 / sqrt(3): sqrt(6) / 3.
  REQUIRE(s.cut_discrepancy);
  CHECK(*s.cut_discrepancy == doctest::Approx(std::sqrt(6.0) / 3));

  // Swapping the roles swaps Rm and Rf and leaves the symmetric scores alone.
  const auto r = score_segmentation(t, ref, test);
  CHECK(r.rand_index == doctest::Approx(s.rand_index));
  CHECK(r.hamming_rm == doctest::Approx(s.hamming_rf));
  CHECK(r.hamming_rf == doctest::Approx(s.hamming_rm));
  CHECK(r.gce == doctest::Approx(s.gce));
  CHECK(r.lce == doctest::Approx(s.lce));
  REQUIRE(r.cut_discrepancy);
  CHECK(*r.cut_discrepancy == doctest::Approx(*s.cut_discrepancy));
}

TEST_CASE("segmentation scores: Hamming distance weighs faces by area") {
  // Move vertex +z up to (0, 0, 3): the four upper faces grow, the lower ones stay.
  eigen_mesh m = octahedron();
  m.V.row(4) << 0, 0, 3;
  const topology t = make_topology(m);
  const double up = t.face_areas[0], low = t.face_areas[4];
  REQUIRE(up > 2 * low);
  // Reference: x > 0 / x < 0. Test: everything one segment except the upper x < 0 faces.
  std::vector<int> ref(8), test(8);
  for (int f = 0; f < 8; ++f) {
    ref[static_cast<std::size_t>(f)] = x_neg(f) ? 1 : 0;
    test[static_cast<std::size_t>(f)] = x_neg(f) && !z_neg(f) ? 1 : 0;
  }
  const auto s = score_segmentation(t, test, ref);
  // Rm: ref x > 0 lies wholly in test 0 (2 up + 2 low); ref x < 0 best matches test 1 (2 up)
  // rather than test 0 (2 low): 2 low missed. Rf: test 0 (2 up + 4 low) best matches ref x > 0
  // (2 up + 2 low), 2 low missed; test 1 lies inside ref x < 0. By face counts both would be
  // 2 of 8: the area weighting is what makes them smaller.
  const double area = 4 * up + 4 * low;
  CHECK(s.hamming_rm == doctest::Approx(2 * low / area));
  CHECK(s.hamming_rf == doctest::Approx(2 * low / area));
  // The Rand Index counts faces, not area: test {6, 2}, ref {4, 4}, cells {4, 2, 2}:
  // 15 + 1 + 12 - 2 (6 + 1 + 1) = 12 of 28.
  CHECK(s.rand_index == doctest::Approx(12.0 / 28));
}

TEST_CASE("segmentation scores: Cut Discrepancy between parallel cuts of an icosphere") {
  // Cuts along a plane z = h on a sphere: two labellings cut at different heights. The
  // discrepancy grows with the offset and is symmetric; the cut vertices of one are on or next
  // to the plane, so CD is within an edge or two of the geodesic gap between the planes.
  const topology t = make_topology(test::icosphere(4));
  auto cut_at = [&](double h) {
    std::vector<int> l(t.face_count());
    for (std::size_t f = 0; f < l.size(); ++f) {
      double z = 0;
      for (index_t v : t.faces[f]) z += t.positions[static_cast<std::size_t>(v)].z() / 3;
      l[f] = z > h ? 1 : 0;
    }
    return l;
  };
  const auto a = cut_at(0.0);
  double previous = 0;
  for (double h : {0.2, 0.4, 0.6}) {
    const auto b = cut_at(h);
    const auto s = score_segmentation(t, a, b);
    REQUIRE(s.cut_discrepancy);
    CHECK(*s.cut_discrepancy > previous);
    // The arc between latitudes 0 and asin(h) on the unit sphere, over the average radius
    // (about 1). Cut vertices lie within an edge of their plane, and edge paths are at most
    // 1.15 times the geodesic (geodesic/dijkstra.hpp).
    const double r = detail::average_radius(t), arc = std::asin(h), e = t.mean_edge_length;
    CHECK(*s.cut_discrepancy > (arc - 2 * e) / r);
    CHECK(*s.cut_discrepancy < (1.15 * arc + 2 * e) / r);
    CHECK(*score_segmentation(t, b, a).cut_discrepancy == doctest::Approx(*s.cut_discrepancy));
    previous = *s.cut_discrepancy;
  }
}

TEST_CASE("segmentation scores: Rand Index equals the pair count on random labellings") {
  const topology t = make_topology(test::icosphere(1));
  std::mt19937 rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<int> a(t.face_count()), b(t.face_count());
    for (auto& l : a) l = static_cast<int>(rng() % 3);
    for (auto& l : b) l = static_cast<int>(rng() % 6) * 10 - 20;
    const auto s = score_segmentation(t, a, b);
    CHECK(s.rand_index == doctest::Approx(rand_error_by_pairs(a, b)));
    CHECK(s.lce <= s.gce + 1e-12);  // LCE <= GCE always
    // Rm, Rf and GCE, LCE against their definitions, face by face. The icosphere's faces differ
    // in area by up to ~20%, so Rm and Rf differ from their face-count versions.
    CHECK(s.hamming_rm == doctest::Approx(hamming_by_faces(t, a, b)).epsilon(1e-12));
    CHECK(s.hamming_rf == doctest::Approx(hamming_by_faces(t, b, a)).epsilon(1e-12));
    CHECK(s.hamming == doctest::Approx((s.hamming_rm + s.hamming_rf) / 2).epsilon(1e-12));
    const auto [gce, lce] = consistency_by_faces(a, b);
    CHECK(s.gce == doctest::Approx(gce).epsilon(1e-12));
    CHECK(s.lce == doctest::Approx(lce).epsilon(1e-12));
  }
}

TEST_CASE("segmentation scores: bad input") {
  const topology t = make_topology(octahedron());
  const std::vector<int> ok(8, 0), short_labels(7, 0);
  CHECK_THROWS_AS(score_segmentation(t, short_labels, ok), invalid_argument);
  CHECK_THROWS_WITH(score_segmentation(t, ok, short_labels),
                    doctest::Contains("reference has 7 labels for 8 faces"));
  const std::vector<std::vector<int>> one{ok};
  CHECK_THROWS_AS(score_against_each_other(t, one), invalid_argument);
  CHECK_THROWS_AS(score_against_references(t, ok, {}), invalid_argument);
}

TEST_CASE("segmentation scores: averaging over references, against each other") {
  const topology t = make_topology(octahedron());
  std::vector<int> halves(8), thirds(8);
  for (int f = 0; f < 8; ++f) {
    halves[static_cast<std::size_t>(f)] = z_neg(f) ? 1 : 0;
    thirds[static_cast<std::size_t>(f)] = !x_neg(f) ? 0 : (z_neg(f) ? 2 : 1);
  }
  const std::vector<int> one(8, 0);
  const std::vector<std::vector<int>> humans{halves, thirds, one};

  // The mean of each score; CD only over the pairs where it is defined.
  const auto m = score_against_references(t, halves, humans);
  CHECK(m.rand_index == doctest::Approx((0 + 12.0 / 28 + 16.0 / 28) / 3));
  CHECK(m.hamming_rm == doctest::Approx((0 + 0.25 + 0.5) / 3));
  REQUIRE(m.cut_discrepancy);
  CHECK(*m.cut_discrepancy == doctest::Approx((0 + std::sqrt(6.0) / 3) / 2));

  const auto each = score_against_each_other(t, humans);
  REQUIRE(each.size() == 3);
  const std::vector<segmentation_scores> h0{score_segmentation(t, halves, thirds),
                                            score_segmentation(t, halves, one)};
  CHECK(each[0].rand_index == doctest::Approx(mean_scores(h0).rand_index));
  CHECK(each[0].gce == doctest::Approx(mean_scores(h0).gce));
  CHECK(*each[0].cut_discrepancy == doctest::Approx(*mean_scores(h0).cut_discrepancy));
  CHECK(!each[2].cut_discrepancy);  // one segment: no cut, against anyone
  CHECK(mean_scores(each).cut_discrepancy);
  CHECK(!mean_scores({}).cut_discrepancy);
}

TEST_CASE(".seg files: round trip and errors") {
  const std::vector<int> labels{0, 3, 3, 1, 12, 0};
  std::stringstream out;
  write_seg(out, labels);
  CHECK(out.str() == "0\n3\n3\n1\n12\n0\n");
  std::istringstream in(out.str());
  CHECK(read_seg(in, "mem", labels.size()) == labels);

  const auto path = std::filesystem::temp_directory_path() / "arges_test_scores.seg";
  write_seg(path, labels);
  CHECK(read_seg(path) == labels);
  CHECK_THROWS_WITH(read_seg(path, 7), doctest::Contains("6 labels for a mesh of 7 faces"));
  std::filesystem::remove(path);
  CHECK_THROWS_AS(read_seg(path), format_error);

  std::istringstream blanks(" 2 \r\n1\n\n\n");
  CHECK(read_seg(blanks, "mem") == std::vector<int>{2, 1});
  std::istringstream bad("0\n1\nx2\n");
  CHECK_THROWS_WITH(read_seg(bad, "m.seg"), doctest::Contains("m.seg:3: expected"));
  std::istringstream fraction("0\n1.5\n");
  CHECK_THROWS_WITH(read_seg(fraction, "m.seg"), doctest::Contains("m.seg:2"));
  std::istringstream negative("-1\n");
  CHECK_THROWS_AS(read_seg(negative, "m.seg"), format_error);
  std::istringstream hole("0\n\n1\n");
  CHECK_THROWS_WITH(read_seg(hole, "m.seg"), doctest::Contains("m.seg:2: blank line"));
  std::stringstream sink;
  CHECK_THROWS_AS(write_seg(sink, std::vector<int>{0, -2}), invalid_argument);
  CHECK(sink.str().empty());
  // A file is written whole or not at all: a bad label leaves the previous file as it was, and
  // no temporary file beside it.
  write_seg(path, labels);
  CHECK_THROWS_AS(write_seg(path, std::vector<int>{0, -2}), invalid_argument);
  CHECK(read_seg(path) == labels);
  CHECK_THROWS_AS(write_seg(path.parent_path() / "no such folder" / "a.seg", labels), format_error);
  std::size_t beside = 0;
  for (const auto& e : std::filesystem::directory_iterator(path.parent_path()))
    beside += e.path().filename().string().starts_with("arges_test_scores.seg.tmp");
  CHECK(beside == 0);
  std::filesystem::remove(path);
}

namespace {

// An ellipsoid with semi-axes 3, 1, 0.6: pf is largest at the two tips of the long axis.
eigen_mesh ellipsoid(int levels) {
  eigen_mesh m = test::icosphere(levels);
  m.V.col(0) *= 3;
  m.V.col(2) *= 0.6;
  return m;
}

double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double hi = 0, worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    hi = std::max(hi, std::abs(b[i]));
    worst = std::max(worst, std::abs(a[i] - b[i]));
  }
  return worst / hi;
}

}  // namespace

TEST_CASE("protrusion function: maxima at the tips, sampled close to exact") {
  const topology t = make_topology(ellipsoid(3));
  const auto exact = protrusion::exact{}(t);
  const auto sampled = protrusion::sampled{}(t);
  const auto argmax = [](const std::vector<double>& f) {
    return static_cast<index_t>(std::max_element(f.begin(), f.end()) - f.begin());
  };
  for (const auto* pf : {&exact, &sampled}) {
    const index_t top = argmax(*pf);
    CHECK(std::abs(t.positions[top].x()) > 2.9);  // a tip of the long axis
    const auto low = static_cast<index_t>(std::min_element(pf->begin(), pf->end()) - pf->begin());
    CHECK(std::abs(t.positions[low].x()) < 0.6);  // the waist, within two edges
  }
  CHECK(max_relative_difference(sampled, exact) < 0.02);
  protrusion::sampled few{{.base_vertices = 8}};
  CHECK(max_relative_difference(few(t), exact) > max_relative_difference(sampled, exact));
}

TEST_CASE("protrusion function: invariant under rotation, scale and renumbering") {
  const eigen_mesh m = ellipsoid(3);
  const topology t = make_topology(m);
  const double scale = 2.5;
  const topology moved = make_topology(test::transformed(m, scale));
  std::vector<int> vmap;
  const topology renum = make_topology(test::renumbered(m, &vmap));
  // pf has units of length^3: divide by scale^3 to compare.
  auto check = [&](auto policy, double tol) {
    const auto a = policy(t);
    auto b = policy(moved);
    for (double& x : b) x /= scale * scale * scale;
    CHECK(max_relative_difference(b, a) < tol);
    const auto c = policy(renum);
    std::vector<double> back(a.size());
    for (std::size_t v = 0; v < a.size(); ++v) back[v] = c[vmap[v]];
    CHECK(max_relative_difference(back, a) < tol);
  };
  check(protrusion::exact{}, 1e-9);
  check(protrusion::sampled{}, 0.02);  // a different sample set where geometry ties
}
