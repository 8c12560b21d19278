// Tests of the retrieval (include/arges/retrieval) that need the core only: the block sketches'
// lower bounds on the ARG distance, and the retrieval measures of the Princeton Shape Benchmark
// with expected values computed by hand in the comments.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <arges/matching/arg_ground_distance.hpp>
#include <arges/retrieval/block_sketch.hpp>
#include <arges/retrieval/measures.hpp>
#include <arges/retrieval/sketch_index.hpp>
#include <cmath>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace arges;

namespace {

// Attributes like CRSP's: n blocks of values that move together (a common factor per block
// and node), so that the sketches' bound is close; `spread` adds independent noise.
arg<std::vector<double>, std::array<double, 2>> blocky_arg(std::mt19937_64& rng, std::size_t nodes,
                                                          std::size_t blocks, std::size_t size,
                                                          double spread) {
  std::uniform_real_distribution<double> u01(0, 1);
  arg<std::vector<double>, std::array<double, 2>> g;
  for (std::size_t i = 0; i < nodes; ++i) {
    std::vector<double> u;
    for (std::size_t b = 0; b < blocks; ++b) {
      const double level = u01(rng);
      for (std::size_t k = 0; k < size; ++k) u.push_back(level * (1 + spread * u01(rng)));
    }
    g.unary.push_back(std::move(u));
    g.binary.push_back(i == 0 ? std::array<double, 2>{} : std::array<double, 2>{u01(rng), u01(rng)});
  }
  return g;
}

template <class Norm>
void check_sketch_bounds(double spread) {
  std::mt19937_64 rng(11);
  constexpr std::size_t blocks = 9, size = 7;  // 63 values: a sketch of 9, padded to 16
  std::vector<std::uint32_t> block_of;
  for (std::size_t b = 0; b < blocks; ++b) block_of.insert(block_of.end(), size, static_cast<std::uint32_t>(b));
  const block_sketch<Norm> sketch(block_of);
  CHECK(sketch.values() == blocks * size);
  CHECK(sketch.blocks() == blocks);
  std::uniform_int_distribution<std::size_t> nodes(1, 9);
  arg_ground_distance<amplify::coefficient, Norm> d;
  d.delete_unary.assign(blocks * size, 0.25);
  std::vector<arg<std::vector<double>, std::array<double, 2>>> objects;
  sketch_index<Norm> index(sketch, d.delete_unary, 2);
  for (int i = 0; i < 200; ++i) {
    objects.push_back(blocky_arg(rng, nodes(rng), blocks, size, spread));
    index.insert(index.size(), objects.back());
  }
  double ratio = 0;
  for (int t = 0; t < 5; ++t) {
    const auto g = blocky_arg(rng, nodes(rng), blocks, size, spread);
    std::vector<double> lb(objects.size());
    index.bounds(g, d, lb);
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const double exact = arg_distance(g, objects[i], d).distance;
      CAPTURE(i);
      REQUIRE(lb[i] <= exact);
      REQUIRE(lb[i] >= 0);
      ratio += lb[i] / exact;
    }
  }
  ratio /= 5.0 * static_cast<double>(objects.size());
  MESSAGE("mean bound / distance: ", ratio);
  if (spread == 0) CHECK(ratio > 0.95);  // blocks of one value each: close to the distance
  else CHECK(ratio > 0.5);
}

}  // namespace

TEST_CASE("block sketches: the bound of each norm is at most the norm, equal on one block") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const std::vector<std::uint32_t> blocks{0, 0, 1, 2, 1, 2, 2};
  const block_sketch<norm::l1> l1(blocks);
  const block_sketch<norm::l2> l2(blocks);
  for (int t = 0; t < 1000; ++t) {
    std::vector<double> x(7), y(7);
    for (auto& v : x) v = u(rng);
    for (auto& v : y) v = u(rng);
    CHECK(norm::l1{}(l1(x), l1(y)) <= norm::l1{}(x, y) + 1e-15);
    CHECK(norm::l2{}(l2(x), l2(y)) <= norm::l2{}(x, y) + 1e-15);
    // Values that differ with one sign inside each block: the bound is the norm (L1).
    std::vector<double> z = x;
    for (auto& v : z) v += 0.5;
    CHECK(norm::l1{}(l1(x), l1(z)) == doctest::Approx(norm::l1{}(x, z)).epsilon(1e-12));
  }
  CHECK(l2(std::vector<double>{3, 4, 0, 0, 0, 0, 0})[0] == doctest::Approx(7 / std::sqrt(2.0)));
  CHECK_THROWS_AS(block_sketch<norm::l1>(std::vector<std::uint32_t>{0, 2}), invalid_argument);
  CHECK_THROWS_AS(l1(std::vector<double>(6)), invalid_argument);
}

TEST_CASE("sketch_index: every bound is at most the ARG distance, and close on blocks that agree") {
  SUBCASE("L1, coefficient amplifier, blocks of equal values") { check_sketch_bounds<norm::l1>(0); }
  SUBCASE("L1, blocks with noise") { check_sketch_bounds<norm::l1>(0.5); }
  SUBCASE("L2, blocks of equal values") { check_sketch_bounds<norm::l2>(0); }
  SUBCASE("L2, blocks with noise") { check_sketch_bounds<norm::l2>(0.5); }
}

namespace {

// Six objects: 0, 1, 2 of class A, 3, 4 of B, 5 alone in C. Row q: distances from query q.
Eigen::MatrixXd six_distances() {
  Eigen::MatrixXd d(6, 6);
  d << 0.0, 0.5, 0.2, 0.2, 0.9, 0.7,  // ranking 2 3 1 5 4 (2 before 3: the tie goes by index)
      0.3, 0.0, 0.3, 0.3, 0.1, 0.2,   // ranking 4 5 0 2 3 (three-way tie at 0.3)
      0.1, 0.4, 0.0, 0.6, 0.8, 0.9,   // ranking 0 1 3 4 5
      0.5, 0.4, 0.3, 0.0, 0.6, 0.1,   // ranking 5 2 1 0 4
      0.2, 0.2, 0.2, 0.1, 0.0, 0.2,   // ranking 3 0 1 2 5
      0.1, 0.2, 0.3, 0.4, 0.5, 0.0;   // class of one: excluded
  return d;
}

const std::vector<std::string> six_labels{"A", "A", "A", "B", "B", "C"};

}  // namespace

TEST_CASE("retrieval measures: small rankings by hand, with ties and a class of one") {
  const auto ev = evaluate_retrieval(six_distances(), six_labels);
  CHECK(ev.queries == 5);
  CHECK(ev.excluded == 1);
  CHECK(!ev.per_query[5]);
  CHECK(ev.classes.count("C") == 0);
  const double l3 = std::log2(3.0), l5 = std::log2(5.0);

  // Query 0 (R = 2): relevance 1 0 1 0 0. E over all 5: P = 2/5, R' = 1, E = 2/(5/2 + 1) = 4/7.
  // DCG = (1 + 1/log2 3) / (1 + 1/log2 2). Precision 1 at recall 1/2, 2/3 at recall 1.
  const auto& q0 = ev.per_query[0]->scores;
  CHECK(q0.nn == 1);
  CHECK(q0.ft == doctest::Approx(0.5));
  CHECK(q0.st == doctest::Approx(1));
  CHECK(q0.e == doctest::Approx(4.0 / 7));
  CHECK(q0.dcg == doctest::Approx((1 + 1 / l3) / 2));
  const auto& p0 = ev.per_query[0]->precision;
  REQUIRE(p0.size() == 20);
  CHECK(p0[0] == doctest::Approx(1));
  CHECK(p0[9] == doctest::Approx(1));  // recall 0.5
  CHECK(p0[10] == doctest::Approx(2.0 / 3));
  CHECK(p0[19] == doctest::Approx(2.0 / 3));

  // Query 1: the tie at 0.3 is ranked 0, 2, 3 by index, so relevance 0 0 1 1 0: ST = 2/2 (any
  // other order of the tie that puts 3 before 0 or 2 would give 1/2).
  const auto& q1 = ev.per_query[1]->scores;
  CHECK(q1.nn == 0);
  CHECK(q1.ft == 0);
  CHECK(q1.st == doctest::Approx(1));
  CHECK(q1.e == doctest::Approx(4.0 / 7));
  CHECK(q1.dcg == doctest::Approx((1 / l3 + 1 / std::log2(4.0)) / 2));
  // Precision 1/3 at the first relevant, 2/4 at the second: interpolated 1/2 at every level.
  for (double p : ev.per_query[1]->precision) CHECK(p == doctest::Approx(0.5));

  const auto& q2 = ev.per_query[2]->scores;  // relevance 1 1 0 0 0: perfect but for E
  CHECK(q2.nn == 1);
  CHECK(q2.ft == 1);
  CHECK(q2.st == 1);
  CHECK(q2.dcg == doctest::Approx(1));

  // Query 3 (R = 1): its one relevant object last of 5. E: P = 1/5, R' = 1: 1/3.
  const auto& q3 = ev.per_query[3]->scores;
  CHECK(q3.nn == 0);
  CHECK(q3.ft == 0);
  CHECK(q3.st == 0);
  CHECK(q3.e == doctest::Approx(1.0 / 3));
  CHECK(q3.dcg == doctest::Approx(1 / l5));
  for (double p : ev.per_query[3]->precision) CHECK(p == doctest::Approx(0.2));

  // Query 4: the nearest, 3, is its only relevant object.
  const auto& q4 = ev.per_query[4]->scores;
  CHECK(q4.nn == 1);
  CHECK(q4.ft == 1);
  CHECK(q4.dcg == doctest::Approx(1));

  // Averages: per class over its queries, overall over the five counted queries.
  const auto& a = ev.classes.at("A");
  CHECK(ev.class_queries.at("A") == 3);
  CHECK(a.nn == doctest::Approx(2.0 / 3));
  CHECK(a.ft == doctest::Approx(0.5));
  CHECK(a.st == doctest::Approx(1));
  CHECK(a.e == doctest::Approx(4.0 / 7));
  CHECK(a.dcg == doctest::Approx(((1 + 1 / l3) / 2 + (1 / l3 + 0.5) / 2 + 1) / 3));
  const auto& b = ev.classes.at("B");
  CHECK(b.nn == doctest::Approx(0.5));
  CHECK(b.e == doctest::Approx(1.0 / 3));
  CHECK(b.dcg == doctest::Approx((1 / l5 + 1) / 2));
  CHECK(ev.all.nn == doctest::Approx(3.0 / 5));
  CHECK(ev.all.ft == doctest::Approx(2.5 / 5));
  CHECK(ev.all.st == doctest::Approx(4.0 / 5));
  CHECK(ev.all.e == doctest::Approx((3 * 4.0 / 7 + 2.0 / 3) / 5));
  REQUIRE(ev.pr_curve.size() == 20);
  CHECK(ev.pr_curve[0].recall == doctest::Approx(0.05));
  CHECK(ev.pr_curve[0].precision == doctest::Approx((1 + 0.5 + 1 + 0.2 + 1) / 5));
  CHECK(ev.pr_curve[19].recall == doctest::Approx(1));
  CHECK(ev.pr_curve[19].precision == doctest::Approx((2.0 / 3 + 0.5 + 1 + 0.2 + 1) / 5));
  CHECK(ev.class_pr_curves.at("B")[19].precision == doctest::Approx(0.6));

  const auto pc = percent(ev.all);
  CHECK(pc.nn == doctest::Approx(60));
  CHECK(pc.ft == doctest::Approx(50));
}

TEST_CASE("retrieval measures: the three entry points agree") {
  const Eigen::MatrixXd d = six_distances();
  const auto by_matrix = evaluate_retrieval(d, six_labels);
  const auto by_callable = evaluate_retrieval(
      6, [&](index_t q, index_t o) { return d(q, o); }, six_labels);
  const std::vector<std::vector<index_t>> rankings{
      {2, 3, 1, 5, 4}, {4, 5, 0, 2, 3}, {0, 1, 3, 4, 5},
      {5, 2, 1, 0, 4}, {3, 0, 1, 2, 5}, {0, 1, 2, 3, 4}};
  const auto by_ranking = evaluate_rankings(rankings, six_labels);
  for (const auto* ev : {&by_callable, &by_ranking}) {
    CHECK(ev->all.nn == doctest::Approx(by_matrix.all.nn));
    CHECK(ev->all.st == doctest::Approx(by_matrix.all.st));
    CHECK(ev->all.dcg == doctest::Approx(by_matrix.all.dcg));
    CHECK(ev->pr_curve[10].precision == doctest::Approx(by_matrix.pr_curve[10].precision));
  }
}

TEST_CASE("retrieval measures: E-Measure over the first 32 of a larger collection") {
  // Two classes of 20, each object nearest to its own class: NN = FT = ST = DCG = 1. The first
  // 32 results hold all 19 relevant objects: P = 19/32, R' = 1, E = 2 * 19 / (32 + 19).
  std::vector<std::string> labels;
  for (int i = 0; i < 40; ++i) labels.push_back(i < 20 ? "x" : "y");
  const auto ev = evaluate_retrieval(
      40, [&](index_t q, index_t o) { return labels[static_cast<std::size_t>(q)] ==
                                             labels[static_cast<std::size_t>(o)] ? 0.1 : 1.0; },
      labels);
  CHECK(ev.queries == 40);
  CHECK(ev.all.nn == 1);
  CHECK(ev.all.ft == doctest::Approx(1));
  CHECK(ev.all.st == doctest::Approx(1));
  CHECK(ev.all.dcg == doctest::Approx(1));
  CHECK(ev.all.e == doctest::Approx(38.0 / 51));
  for (const auto& p : ev.pr_curve) CHECK(p.precision == doctest::Approx(1));
  // Ten results only: E over them, P = 10/10, R' = 10/19.
  const auto short_e = evaluate_retrieval(
      40, [&](index_t q, index_t o) { return labels[static_cast<std::size_t>(q)] ==
                                             labels[static_cast<std::size_t>(o)] ? 0.1 : 1.0; },
      labels, {.e_measure_depth = 10});
  CHECK(short_e.all.e == doctest::Approx(2 / (1 + 19.0 / 10)));
}

TEST_CASE("retrieval measures: bad input") {
  const Eigen::MatrixXd d = six_distances();
  const std::vector<std::string> five(six_labels.begin(), six_labels.end() - 1);
  CHECK_THROWS_AS(evaluate_retrieval(d, five), invalid_argument);
  CHECK_THROWS_AS(evaluate_retrieval(Eigen::MatrixXd(6, 5), six_labels), invalid_argument);
  Eigen::MatrixXd nan = d;
  nan(2, 4) = std::nan("");
  CHECK_THROWS_WITH(evaluate_retrieval(nan, six_labels),
                    doctest::Contains("object 4 from query 2 is NaN"));
  const std::vector<std::vector<index_t>> repeated{
      {2, 3, 1, 5, 4}, {4, 4, 0, 2, 3}, {0, 1, 3, 4, 5},
      {5, 2, 1, 0, 4}, {3, 0, 1, 2, 5}, {0, 1, 2, 3, 4}};
  CHECK_THROWS_WITH(evaluate_rankings(repeated, six_labels), doctest::Contains("query 1"));
  const std::vector<std::vector<index_t>> with_self{
      {0, 3, 1, 5, 4}, {4, 5, 0, 2, 3}, {0, 1, 3, 4, 5},
      {5, 2, 1, 0, 4}, {3, 0, 1, 2, 5}, {0, 1, 2, 3, 4}};
  CHECK_THROWS_WITH(evaluate_rankings(with_self, six_labels), doctest::Contains("query 0"));
  CHECK_THROWS_AS(evaluate_retrieval(d, six_labels, {.recall_levels = 0}), invalid_argument);
}
