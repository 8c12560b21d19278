// Tests of the EMD (include/arges/emd): the three solvers against each other and against brute
// force, the optimality certificate of every simplex answer, the checks on bad input, and the
// ground distances on features or on indices.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <arges/emd/emd.hpp>
#include <arges/emd/ground_distance.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "transport.hpp"

using namespace arges;

namespace {

using test::certificate_violation;
using test::inf;
using test::instance;

enum class weights_kind { uniform, random, random_with_zeros };

// Random costs in [0, 1), or small integers (heavy degeneracy), with a fraction forbidden.
instance random_instance(std::mt19937_64& rng, std::size_t n, std::size_t m, weights_kind wk,
                         double forbidden, bool integer_costs) {
  std::uniform_real_distribution<double> u01(0, 1);
  std::uniform_int_distribution<int> small(0, 3);
  instance p{n, m, {}, {}, {}};
  for (std::size_t k = 0; k < n * m; ++k)
    p.cost.push_back(u01(rng) < forbidden ? inf : integer_costs ? small(rng) : u01(rng));
  auto weights = [&](std::size_t size) {
    std::vector<double> w(size, 1.0 / static_cast<double>(size));
    if (wk != weights_kind::uniform)
      for (auto& x : w)
        x = (wk == weights_kind::random_with_zeros && u01(rng) < 0.2) ? 0 : u01(rng) + 0.01;
    return w;
  };
  p.a = weights(n);
  p.b = weights(m);
  return p;
}

template <class Solver>
const emd_result& solve(emd_workspace<Solver>& ws, const instance& p) {
  return ws.solve(p.n, p.m, p.cost, p.a, p.b);
}


// Least assignment cost over all permutations (uniform weights), +inf if none is allowed.
double brute_force(const instance& p) {
  std::vector<std::size_t> perm(p.n);
  std::iota(perm.begin(), perm.end(), 0);
  double best = inf;
  do {
    double c = 0;
    for (std::size_t i = 0; i < p.n; ++i) c += p.at(i, perm[i]);
    best = std::min(best, c);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best / static_cast<double>(p.n);
}

}  // namespace

TEST_CASE("the three solvers agree on random instances, and the simplex passes its certificate") {
  std::mt19937_64 rng(20260);
  std::uniform_int_distribution<std::size_t> size(1, 40);
  emd_workspace<transportation_simplex> simplex;
  emd_workspace<assignment> hungarian;
  emd_workspace<lemon_network_simplex> lemon;  // reused across sizes and arc patterns
  emd_workspace<transportation_simplex> bland(transportation_simplex{.bland_after = 0});
  int solved = 0, infeasible = 0, assignments = 0;
  double worst_lemon = 0, worst_assignment = 0;
  for (int t = 0; t < 3000; ++t) {
    const weights_kind wk = t % 3 == 0   ? weights_kind::uniform
                            : t % 3 == 1 ? weights_kind::random
                                         : weights_kind::random_with_zeros;
    const bool square = wk == weights_kind::uniform && t % 2 == 0;
    const std::size_t n = size(rng), m = square ? n : size(rng);
    const double forbidden = t % 4 == 0 ? 0.0 : t % 4 == 1 ? 0.1 : t % 4 == 2 ? 0.3 : 0.7;
    const bool integer_costs = t % 5 == 0;
    instance p = random_instance(rng, n, m, wk, forbidden, integer_costs);
    if (std::accumulate(p.a.begin(), p.a.end(), 0.0) == 0) p.a[0] = 1;
    if (std::accumulate(p.b.begin(), p.b.end(), 0.0) == 0) p.b[0] = 1;
    CAPTURE(t);
    CAPTURE(n);
    CAPTURE(m);
    const emd_result s = solve(simplex, p);
    const emd_result& l = solve(lemon, p);
    REQUIRE(s.status == l.status);
    if (s.status == emd_status::infeasible) {
      ++infeasible;
      CHECK(s.flows.empty());
      CHECK(std::isinf(s.distance));
    } else {
      ++solved;
      const std::string violation = certificate_violation(p, s);
      CHECK_MESSAGE(violation.empty(), violation);
      if (t % 10 == 0) {  // Bland's rule throughout: slower, the same optimum
        const emd_result& b = solve(bland, p);
        CHECK(std::abs(b.distance - s.distance) <= 1e-9);
        CHECK(certificate_violation(p, b).empty());
      }
      const double A = std::accumulate(p.a.begin(), p.a.end(), 0.0);
      const double B = std::accumulate(p.b.begin(), p.b.end(), 0.0);
      double cmax = 0;
      for (double c : p.cost)
        if (!std::isinf(c)) cmax = std::max(cmax, c);
      const double bound =
          lemon_network_simplex::error_bound(n, m, cmax, std::max(A, B) / std::min(A, B));
      CHECK(std::abs(s.distance - l.distance) <= bound);
      worst_lemon = std::max(worst_lemon, std::abs(s.distance - l.distance));
    }
    if (square) {
      ++assignments;
      const emd_result& h = solve(hungarian, p);
      REQUIRE(h.status == s.status);
      if (h.status == emd_status::optimal) {
        CHECK(std::abs(h.distance - s.distance) <= 1e-9);
        worst_assignment = std::max(worst_assignment, std::abs(h.distance - s.distance));
        const std::string violation = certificate_violation(p, h);
        CHECK_MESSAGE(violation.empty(), violation);
      }
    }
  }
  MESSAGE("solved " << solved << ", infeasible " << infeasible << ", assignment " << assignments
                    << "; worst |simplex - lemon| " << worst_lemon
                    << ", worst |simplex - assignment| " << worst_assignment);
  CHECK(infeasible > 50);  // the infeasible branch is exercised
  CHECK(solved > 2000);
}

TEST_CASE("brute force over all permutations agrees with every solver, sizes 1 to 7") {
  std::mt19937_64 rng(7);
  emd_workspace<transportation_simplex> simplex;
  emd_workspace<assignment> hungarian;
  emd_workspace<lemon_network_simplex> lemon;
  emd_workspace<transportation_simplex> bland(transportation_simplex{.bland_after = 0});
  for (std::size_t n = 1; n <= 7; ++n)
    for (int t = 0; t < 150; ++t) {
      const instance p =
          random_instance(rng, n, n, weights_kind::uniform, t % 3 == 0 ? 0.0 : 0.4, t % 4 == 0);
      const double best = brute_force(p);
      CAPTURE(n);
      CAPTURE(t);
      for (const emd_result* r : {&solve(simplex, p), &solve(hungarian, p), &solve(lemon, p),
                                  &solve(bland, p)}) {
        if (std::isinf(best)) {
          CHECK(r->status == emd_status::infeasible);
        } else {
          REQUIRE(r->status == emd_status::optimal);
          CHECK(std::abs(r->distance - best) <= 1e-9);
        }
      }
    }
}

namespace {

// Least cost of the rectangular assignment with free prices (assignment::solve_rectangular) by
// trying every injective map of the rows into the columns.
double brute_force_rectangular(std::size_t rows, std::size_t cols, const std::vector<double>& c,
                               const std::vector<double>& free_cost) {
  std::vector<char> taken(cols, 0);
  double best = inf;
  const auto place = [&](const auto& self, std::size_t i, double sum) -> void {
    if (i == rows) {
      for (std::size_t j = 0; j < cols; ++j)
        if (!taken[j]) sum += free_cost[j];
      best = std::min(best, sum);
      return;
    }
    for (std::size_t j = 0; j < cols; ++j)
      if (!taken[j]) {
        taken[j] = 1;
        self(self, i + 1, sum + c[i * cols + j]);
        taken[j] = 0;
      }
  };
  place(place, 0, 0.0);
  return best;
}

}  // namespace

TEST_CASE("rectangular assignment with free prices: brute force and the dual certificate") {
  // Rows 1 and 2 take the closed form, 0 and 3 to 5 the square problem with implicit padding
  // rows; small integer costs make ties, negative ones are allowed.
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u01(0, 1);
  std::uniform_int_distribution<int> small(-1, 3);
  assignment::workspace w;
  int instances = 0, shared_best = 0;
  for (std::size_t rows = 0; rows <= 5; ++rows)
    for (std::size_t cols = std::max<std::size_t>(rows, 1); cols <= 7; ++cols)
      for (int t = 0; t < 300; ++t) {
        const bool ties = t % 2 == 0;
        std::vector<double> c(rows * cols), f(cols);
        for (auto& x : c) x = ties ? small(rng) : u01(rng);
        for (auto& x : f) x = ties ? small(rng) + 1 : u01(rng) + 0.5;
        CAPTURE(rows);
        CAPTURE(cols);
        CAPTURE(t);
        assignment::solve_rectangular(rows, cols, c, f, w);
        // A matching of every row, the inverse maps consistent, at the least cost.
        double cost = 0;
        std::vector<int> hits(cols, 0);
        for (std::size_t i = 0; i < rows; ++i) {
          REQUIRE(w.col_of[i] >= 0);
          const auto j = static_cast<std::size_t>(w.col_of[i]);
          REQUIRE(j < cols);
          CHECK(w.row_of[j] == static_cast<index_t>(i));
          ++hits[j];
          cost += c[i * cols + j];
        }
        for (std::size_t j = 0; j < cols; ++j) {
          CHECK(hits[j] <= 1);
          if (w.row_of[j] < 0) cost += f[j];
          else CHECK(hits[j] == 1);
        }
        CHECK(std::abs(cost - brute_force_rectangular(rows, cols, c, f)) <= 1e-12);
        // Dual feasibility and complementary slackness, which certify the optimum.
        for (std::size_t i = 0; i < rows; ++i)
          for (std::size_t j = 0; j < cols; ++j) {
            CHECK(w.u[i] + w.v[j] <= c[i * cols + j] + 1e-12);
            if (w.col_of[i] == static_cast<index_t>(j))
              CHECK(std::abs(w.u[i] + w.v[j] - c[i * cols + j]) <= 1e-12);
          }
        for (std::size_t j = 0; j < cols && rows < cols; ++j) {  // the padding rows' constraints
          CHECK(w.v[j] <= f[j] + 1e-12);
          if (w.row_of[j] < 0) CHECK(std::abs(w.v[j] - f[j]) <= 1e-12);
        }
        if (rows == 2) {  // both rows prefer the same column: the closed form's other case
          const auto best = [&](std::size_t i) {
            std::size_t b = 0;
            for (std::size_t j = 1; j < cols; ++j)
              if (c[i * cols + j] - f[j] < c[i * cols + b] - f[b]) b = j;
            return b;
          };
          shared_best += best(0) == best(1);
        }
        ++instances;
      }
  MESSAGE(instances << " instances, " << shared_best << " with a shared best column");
  CHECK(shared_best > 300);
}

TEST_CASE("hand-made cases: one against one, partial matching, infeasible") {
  const auto d = [](double x, double y) { return std::abs(x - y); };
  // One against one: all the weight moves, whatever the totals.
  for (double wb : {0.5, 1.0, 3.0}) {
    const signature<double> a{{2.0}, {1.0}}, b{{5.0}, {wb}};
    for (const emd_result& r : {emd(a, b, d), emd(a, b, d, lemon_network_simplex{})}) {
      CHECK(r.status == emd_status::optimal);
      CHECK(r.distance == doctest::Approx(3.0));
      CHECK(r.total_flow == doctest::Approx(std::min(1.0, wb)));
    }
  }
  CHECK(emd(signature<double>{{2.0}, {1.0}}, signature<double>{{5.0}, {1.0}}, d, assignment{})
            .distance == 3.0);
  // Partial matching (Rubner et al.): the lighter signature is matched to its nearest mass.
  const signature<double> a{{0.0, 10.0}, {1.0, 1.0}}, b{{9.0}, {1.0}};
  const emd_result r = emd(a, b, d);
  CHECK(r.distance == doctest::Approx(1.0));
  REQUIRE(r.flows.size() == 1);
  CHECK(r.flows[0].from == 1);
  CHECK(r.flows[0].to == 0);
  // Infeasible: every arc forbidden, or a row with no allowed arc.
  const auto never = [](std::size_t, std::size_t) { return inf; };
  const auto row0_blocked = [](std::size_t i, std::size_t j) {
    return i == 0 ? inf : 1.0 + static_cast<double>(j);
  };
  const signature<int> two{{0, 1}, {0.5, 0.5}};  // the features are their indices
  for (const auto& res : {emd(two, two, never), emd(two, two, never, assignment{}),
                          emd(two, two, never, lemon_network_simplex{}),
                          emd(two, two, row0_blocked), emd(two, two, row0_blocked, assignment{}),
                          emd(two, two, row0_blocked, lemon_network_simplex{})}) {
    CHECK(res.status == emd_status::infeasible);
    CHECK(std::isinf(res.distance));
    CHECK(res.flows.empty());
  }
  // Forbidden arcs that still leave a way: the flow avoids them.
  const auto diagonal_only = [](std::size_t i, std::size_t j) { return i == j ? 0.25 : inf; };
  for (const auto& res : {emd(two, two, diagonal_only), emd(two, two, diagonal_only, assignment{}),
                          emd(two, two, diagonal_only, lemon_network_simplex{})}) {
    CHECK(res.status == emd_status::optimal);
    CHECK(res.distance == doctest::Approx(0.25));
  }
  // A row with one allowed column, taken by another row after the column reduction: it gets
  // that column, and every potential stays finite (a row reduction lowering a column by an
  // infinite second least would leave the flows right and the potentials infinite).
  const double table[3][3] = {{0, 2, 2}, {0, inf, inf}, {3, 1, 1}};
  const auto one_way = [&](std::size_t i, std::size_t j) { return table[i][j]; };
  const signature<int> three{{0, 1, 2}, {1.0 / 3, 1.0 / 3, 1.0 / 3}};
  const emd_result e = emd(three, three, one_way, assignment{});
  REQUIRE(e.status == emd_status::optimal);
  CHECK(e.distance == doctest::Approx(1.0));
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      CAPTURE(i);
      CAPTURE(j);
      REQUIRE(std::isfinite(e.potentials_a[i]));
      REQUIRE(std::isfinite(e.potentials_b[j]));
      CHECK(e.potentials_a[i] + e.potentials_b[j] <= table[i][j] + 1e-12);
    }
}

TEST_CASE("bad input is rejected with the entry named") {
  const auto d = [](double x, double y) { return std::abs(x - y); };
  const signature<double> ok{{0.0, 1.0}, {0.5, 0.5}};
  auto message = [&](const signature<double>& a, auto dist) {
    try {
      (void)emd(a, ok, dist);
    } catch (const invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(message({{0.0, 1.0}, {0.5, -0.1}}, d).find("a[1]") != std::string::npos);
  CHECK(message({{0.0, 1.0}, {nan, 0.5}}, d).find("a[0]") != std::string::npos);
  CHECK(message({{0.0, 1.0}, {inf, 0.5}}, d).find("a[0]") != std::string::npos);
  CHECK(message({{0.0, 1.0}, {0.0, 0.0}}, d).find("total weight 0") != std::string::npos);
  CHECK(message({{}, {}}, d).find("empty") != std::string::npos);
  CHECK(message({{0.0, 1.0}, {0.5}}, d).find("weights") != std::string::npos);
  const auto nan_at_1_0 = [&](std::size_t i, std::size_t j) {
    return i == 1 && j == 0 ? nan : 1.0;
  };
  const auto negative_at_0_1 = [&](std::size_t i, std::size_t j) {
    return i == 0 && j == 1 ? -1.0 : 1.0;
  };
  CHECK(message(ok, by_index{nan_at_1_0}).find("d(1, 0)") != std::string::npos);
  CHECK(message(ok, by_index{negative_at_0_1}).find("d(0, 1)") != std::string::npos);
  // The assignment solver refuses what it cannot solve exactly.
  CHECK_THROWS_AS(emd(signature<double>{{0.0, 1.0}, {0.3, 0.7}}, ok, d, assignment{}),
                  invalid_argument);
  CHECK_THROWS_AS(emd(signature<double>{{0.0}, {1.0}}, ok, d, assignment{}), invalid_argument);
}

TEST_CASE("plain unary distance: identity gives 0, swapping the signatures gives the same EMD") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u01(0, 1);
  auto random_signature = [&](std::size_t n) {
    signature<std::vector<double>> s;
    for (std::size_t i = 0; i < n; ++i) {
      s.features.push_back({u01(rng), u01(rng), u01(rng)});
      s.weights.push_back(u01(rng) + 0.05);
    }
    return s;
  };
  for (int t = 0; t < 100; ++t) {
    const auto a = random_signature(1 + static_cast<std::size_t>(t % 9));
    const auto b = random_signature(1 + static_cast<std::size_t>(t % 13));
    CHECK(emd(a, a, unary_distance<>{}).distance <= 1e-12);
    CHECK(emd(a, b, unary_distance<norm::l1>{}).distance ==
          doctest::Approx(emd(b, a, unary_distance<norm::l1>{}).distance).epsilon(1e-12));
    CHECK(emd(a, b, unary_distance<>{}).distance ==
          doctest::Approx(emd(b, a, unary_distance<>{}, lemon_network_simplex{}).distance)
              .epsilon(1e-7));
  }
}

namespace {
// A feature type with nothing but copy: what `emd` may ask of features.
struct archetype_feature {
  int id;
};
struct archetype_distance {
  double operator()(const archetype_feature& x, const archetype_feature& y) const {
    return std::abs(x.id - y.id);
  }
};
}  // namespace

static_assert(emd_solver<transportation_simplex> && emd_solver<assignment> &&
              emd_solver<lemon_network_simplex>);
static_assert(ground_distance<archetype_distance, archetype_feature, archetype_feature>);
static_assert(!ground_distance<archetype_distance, double, double>);
static_assert(!ground_distance<int, archetype_feature, archetype_feature>);

TEST_CASE("ground distances on features or on indices, and workspace reuse gives the same answers") {
  const signature<archetype_feature> a{{{0}, {4}}, {0.5, 0.5}}, b{{{1}, {2}, {3}}, {0.2, 0.3, 0.5}};
  // Not callable on archetype_feature, so called on indices.
  const auto by_position = [](std::size_t i, std::size_t j) {
    return std::abs(static_cast<double>(i) - static_cast<double>(j));
  };
  const double on_features = emd(a, b, archetype_distance{}).distance;
  CHECK(on_features == doctest::Approx((0.2 * 1 + 0.3 * 2 + 0.5 * 1) / 1.0));
  CHECK(emd(a, b, by_position).distance == doctest::Approx(0.2 * 0 + 0.3 * 1 + 0.5 * 1));
  emd_workspace<> ws;
  for (int k = 0; k < 3; ++k) {
    CHECK(ws(a, b, archetype_distance{}).distance == on_features);
    CHECK(ws(b, a, archetype_distance{}).distance == doctest::Approx(on_features));
  }
}
