// Tests of the ARG matching (include/arges/matching): the paper's ground distance on ARGs
// (eqs. 3-5), the structured assignment path and the vectorised costs against the generic
// solve, a user's own ground distance, and the node weights of weighted_arg_distance.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <arges/emd/emd.hpp>
#include <arges/emd/ground_distance.hpp>
#include <arges/matching/arg_ground_distance.hpp>
#include <arges/matching/weighted_arg_distance.hpp>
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

using mpeg7_like = arg<std::array<double, 4>, std::array<double, 2>>;

mpeg7_like random_arg(std::mt19937_64& rng, std::size_t nodes) {
  std::uniform_real_distribution<double> u01(0, 1);
  mpeg7_like g;
  g.unary.resize(nodes);
  g.binary.resize(nodes);
  for (std::size_t i = 0; i < nodes; ++i) {
    for (auto& x : g.unary[i]) x = u01(rng);
    if (i > 0)
      for (auto& x : g.binary[i]) x = u01(rng);
  }
  return g;
}

}  // namespace

TEST_CASE("the paper's ground distance on ARGs (eqs. 3-5)") {
  using g1 = arg<std::array<double, 1>, no_binary>;
  SUBCASE("a hand-computed match: core to core, one protrusion deleted") {
    const g1 g{{{0.0}, {1.0}, {3.0}}, {{}, {}, {}}, {}};
    const g1 h{{{0.5}, {1.0}}, {{}, {}}, {}};
    const auto A = [](double x) { return std::pow(x / (1 + x), 3); };
    const auto B = [](double x) { return std::pow(x / (0.1 + x), 5); };
    // protrusion 1 <-> 1 and 3 deleted (cost B(3)) beats 1 deleted and 3 <-> 1 (B(1) + A(2)).
    const double expected = (A(0.5) + A(0) + B(3)) / 3;
    REQUIRE(B(3) + A(0) < B(1) + A(2));
    for (const emd_result& r :
         {arg_distance(g, h), arg_distance(g, h, {}, transportation_simplex{}),
          arg_distance(g, h, {}, lemon_network_simplex{}), arg_distance(h, g)}) {
      CHECK(r.status == emd_status::optimal);
      CHECK(r.distance == doctest::Approx(expected).epsilon(1e-9));
    }
    const auto coefficient = arg_ground_distance<amplify::coefficient>{};
    const double expected_coefficient =
        (1.5 / 1.5 + 0 + std::min(15 / 3.1 + 0, 5 / 1.1 + 6 / 3.0)) / 3;
    CHECK(arg_distance(g, h, coefficient).distance ==
          doctest::Approx(expected_coefficient).epsilon(1e-12));
    // The padding of h is its node 2, matched to g's protrusion 2 (u = 3).
    const emd_result r = arg_distance(g, h);
    bool deleted = false;
    for (const auto& f : r.flows) deleted = deleted || (f.from == 2 && f.to == 2);
    CHECK(deleted);
    // The delete node's attributes: with u_delete = [3], protrusion 2 is deleted for free.
    const arg_ground_distance<> at3{.delete_unary = {3.0}};
    CHECK(arg_distance(g, h, at3).distance == doctest::Approx((A(0.5) + 0 + 0) / 3));
  }
  SUBCASE("one node against one node: the cores") {
    const g1 g{{{0.25}}, {{}}, {}}, h{{{1.0}}, {{}}, {}};
    CHECK(arg_distance(g, h).distance == doctest::Approx(std::pow(0.75 / 1.75, 3)));
  }
  SUBCASE("random ARGs: identity, symmetry, the three solvers, the padded signatures") {
    std::mt19937_64 rng(11);
    std::uniform_int_distribution<std::size_t> parts(1, 13);
    emd_workspace<assignment> hungarian;
    emd_workspace<transportation_simplex> simplex;
    emd_workspace<lemon_network_simplex> lemon;
    const arg_ground_distance<> d{.delete_unary = {0, 1, 1, 1}};
    for (int t = 0; t < 300; ++t) {
      const auto g = random_arg(rng, parts(rng)), h = random_arg(rng, parts(rng));
      CAPTURE(t);
      CHECK(arg_distance(g, g, d, hungarian).distance == 0);
      CHECK(arg_distance(g, g, d, simplex).distance <= 1e-15);
      const double gh = arg_distance(g, h, d, hungarian).distance;
      const emd_result& hg = arg_distance(h, g, d, hungarian);
      CHECK(hg.distance == doctest::Approx(gh).epsilon(1e-12));
      // The cores are matched to each other with all their weight.
      bool cores = false;
      for (const auto& f : hg.flows) cores = cores || (f.from == 0 && f.to == 0);
      CHECK(cores);
      CHECK(arg_distance(g, h, d, simplex).distance == doctest::Approx(gh).epsilon(1e-9));
      CHECK(std::abs(arg_distance(g, h, d, lemon).distance - gh) <= 1e-8);
      const std::size_t n = std::max(g.node_count(), h.node_count());
      CHECK(emd(arg_signature(g, n), arg_signature(h, n), d).distance ==
            doctest::Approx(gh).epsilon(1e-9));
    }
  }
  SUBCASE("malformed ARGs are rejected") {
    g1 bad{{{0.0}, {1.0}}, {{}}, {}};
    const g1 ok{{{0.0}}, {{}}, {}};
    CHECK_THROWS_AS((void)arg_distance(bad, ok), invalid_argument);
    CHECK_THROWS_AS((void)arg_signature(ok, 0), invalid_argument);
    using gv = arg<std::vector<double>, no_binary>;
    const gv x{{{0.0, 1.0}, {1.0, 2.0}}, {{}, {}}, {}}, y{{{0.0}, {1.0}}, {{}, {}}, {}};
    CHECK_THROWS_AS((void)arg_distance(x, y), invalid_argument);
  }
}

namespace {

// An amplifier that forbids matches beyond a distance: the structured assignment path must
// hand such costs to the generic one.
struct forbid_far {
  double matched(double x) const { return x > 1.2 ? inf : x; }
  double deleted(double x) const { return 2 * x; }
};

// The structured path of arg_distance (assignment) against the generic padded solve (the
// assignment and simplex solvers on the n x n padded signatures), for ground distance `d`.
template <class D>
void check_structured(std::mt19937_64& rng, const D& d, int trials, bool coarse) {
  std::uniform_int_distribution<std::size_t> nodes(1, 16);
  std::uniform_int_distribution<int> level(0, 2);
  emd_workspace<assignment> structured, generic;
  emd_workspace<transportation_simplex> simplex;
  int unequal = 0, g_larger = 0, infeasible = 0;
  for (int t = 0; t < trials; ++t) {
    auto g = random_arg(rng, nodes(rng)), h = random_arg(rng, nodes(rng));
    if (coarse)  // attributes on a grid of 3 values: ties between matchings
      for (auto* x : {&g, &h}) {
        for (auto& u : x->unary)
          for (auto& v : u) v = level(rng) * 0.5;
        for (std::size_t i = 1; i < x->node_count(); ++i)
          for (auto& v : x->binary[i]) v = level(rng) * 0.5;
      }
    const std::size_t n = std::max(g.node_count(), h.node_count());
    unequal += g.node_count() != h.node_count();
    g_larger += g.node_count() > h.node_count();
    CAPTURE(t);
    CAPTURE(g.node_count());
    CAPTURE(h.node_count());
    const auto sg = arg_signature(g, n), sh = arg_signature(h, n);
    const emd_result& r = arg_distance(g, h, d, structured);
    const emd_result& e = generic(sg, sh, d);
    REQUIRE(r.status == e.status);
    if (e.status == emd_status::infeasible) {  // only with forbid_far, if the cores are far
      ++infeasible;
      CHECK(std::isinf(r.distance));
      continue;
    }
    CHECK(std::abs(r.distance - e.distance) <= 1e-12 * (1 + e.distance));
    if (t % 8 == 0)
      CHECK(std::abs(r.distance - simplex(sg, sh, d).distance) <= 1e-9 * (1 + e.distance));
    // A permutation of the padded nodes, cores paired, each pair carrying 1/n.
    std::vector<int> out(n, 0), in(n, 0);
    bool cores = false;
    for (const auto& f : r.flows) {
      ++out[static_cast<std::size_t>(f.from)];
      ++in[static_cast<std::size_t>(f.to)];
      cores = cores || (f.from == 0 && f.to == 0);
      CHECK(f.amount == 1.0 / static_cast<double>(n));
    }
    CHECK(cores);
    CHECK(std::all_of(out.begin(), out.end(), [](int c) { return c == 1; }));
    CHECK(std::all_of(in.begin(), in.end(), [](int c) { return c == 1; }));
    // The potentials certify optimality on the padded problem.
    instance p{n, n, {}, {}, {}};
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) p.cost.push_back(d(sg.features[i], sh.features[j]));
    p.a = sg.weights;
    p.b = sh.weights;
    const std::string violation = certificate_violation(p, r);
    CHECK_MESSAGE(violation.empty(), violation);
  }
  CHECK(unequal > trials / 2);
  CHECK(g_larger > trials / 4);
  CHECK(infeasible < trials / 4);
}

}  // namespace

TEST_CASE("arg_distance with assignment: the structured path equals the generic padded solve") {
  std::mt19937_64 rng(4);
  check_structured(rng, arg_ground_distance<>{.delete_unary = {0, 1, 1, 1}}, 2000, false);
  check_structured(rng, arg_ground_distance<>{}, 500, true);
  check_structured(rng, arg_ground_distance<amplify::coefficient, norm::l1>{}, 1000, false);
  check_structured(rng, arg_ground_distance<amplify::coefficient, norm::l1>{}, 500, true);
    // Infinite costs: the generic path solves them.
  check_structured(rng, arg_ground_distance<forbid_far>{}, 500, false);
  // NaN attributes: the same error as the generic path.
  mpeg7_like g = random_arg(rng, 5), h = random_arg(rng, 3);
  g.unary[2][1] = std::numeric_limits<double>::quiet_NaN();
  emd_workspace<assignment> ws;
  CHECK_THROWS_AS((void)arg_distance(g, h, arg_ground_distance<>{}, ws), invalid_argument);
  CHECK_THROWS_AS((void)arg_distance(h, g, arg_ground_distance<>{}, ws), invalid_argument);
  // The workspace still works after the exception.
  CHECK(arg_distance(h, h, arg_ground_distance<>{}, ws).distance == 0);
  // The structured path's check of its costs, on the bits: what it lets through.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double tiny = std::numeric_limits<double>::denorm_min();
  const double big = std::numeric_limits<double>::max();
  for (const double x : {0.0, tiny, 1.0, big})
    CHECK(detail::finite_non_negative(std::vector<double>{1, x, 2}.data(), 3));
  for (const double x : {-0.0, -tiny, -1.0, inf, -inf, nan, -nan})
    CHECK_FALSE(detail::finite_non_negative(std::vector<double>{1, x, 2}.data(), 3));
}

namespace {

// arg_costs of g against h (g the smaller), g the ground distance's first argument or (not
// `g_first`) h, against `d` called pair by pair in that order: equal bits, or the first
// difference.
template <class G, class D>
std::string costs_differ(const G& g, const G& h, const D& d, bool g_first = true) {
  const std::size_t p = g.node_count() - 1, q = h.node_count() - 1;
  std::vector<double> c(p * q + q + 1);
  detail::arg_costs(g, h, g_first, d, c.data(), c.data() + p * q, c.data() + p * q + q);
  using node = arg_node<typename G::unary_type, typename G::binary_type>;
  const auto at = [](const G& x, std::size_t i) {
    return node{x.kind(i), &x.unary[i], &x.binary[i]};
  };
  const auto ordered = [&](const node& x, const node& y) { return g_first ? d(x, y) : d(y, x); };
  const node deleted{node_kind::deleted, nullptr, nullptr};
  for (std::size_t i = 0; i < p; ++i)
    for (std::size_t j = 0; j < q; ++j)
      if (c[i * q + j] != ordered(at(g, i + 1), at(h, j + 1)))
        return "pair " + std::to_string(i + 1) + ", " + std::to_string(j + 1);
  for (std::size_t j = 0; j < q; ++j)
    if (c[p * q + j] != d(at(h, j + 1), deleted)) return "delete " + std::to_string(j + 1);
  if (c[p * q + q] != ordered(at(g, 0), at(h, 0))) return "cores";
  return {};
}

}  // namespace

TEST_CASE("arg_costs: every vectorised way gives the ground distance's bits, on every lane set") {
  using detail::lane_set;
  using long_arg = arg<std::vector<double>, no_binary>;  // CRSP's shape: one long vector
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u01(0, 1);
  std::uniform_int_distribution<std::size_t> nodes(1, 20);
  const auto long_random = [&](std::size_t n, std::size_t size) {
    long_arg g;
    g.unary.assign(n, std::vector<double>(size));
    g.binary.resize(n);
    for (auto& u : g.unary)
      for (auto& x : u) x = u01(rng) * 4 - 2;
    return g;
  };
  const lane_set widest = detail::widest_lane_set();
  int kernel = 0;  // pairs on the kernel's path (8 columns and 4 rows, or long attributes)
  for (int set = 0; set <= static_cast<int>(widest); ++set) {
    detail::lane_set_in_use() = static_cast<lane_set>(set);
    CAPTURE(set);
    for (int t = 0; t < 300; ++t) {
      std::size_t ng = nodes(rng), nh = nodes(rng);
      if (ng > nh) std::swap(ng, nh);
      const auto g = random_arg(rng, ng), h = random_arg(rng, nh);
      kernel += nh >= 9 && ng >= 5;
      CHECK(costs_differ(g, h, arg_ground_distance<>{.delete_unary = {0, 1, 1, 1}}) == "");
      CHECK(costs_differ(g, h, arg_ground_distance<amplify::coefficient, norm::l1>{}) == "");
      CHECK(costs_differ(g, h, arg_ground_distance<>{}, false) == "");  // h first
      const std::size_t size = 1 + t % 40;
      const auto lg = long_random(ng, size), lh = long_random(nh, size);
      kernel += (nh >= 9 && ng >= 5) || (nh >= 5 && size >= 32);
      CHECK(costs_differ(lg, lh, arg_ground_distance<amplify::power, norm::l1>{}) == "");
      CHECK(costs_differ(lg, lh, arg_ground_distance<amplify::coefficient, norm::l2>{}) == "");
      CHECK(costs_differ(lg, lh, arg_ground_distance<amplify::power, norm::l1>{}, false) == "");
    }
  }
  CHECK(kernel > 100 * (static_cast<int>(widest) + 1));
  detail::lane_set_in_use() = widest;
  // A vector of another length, on the kernel's path: the norms' error, naming both lengths.
  auto g = long_random(3, 40), h = long_random(12, 40);
  h.unary[7].resize(39);
  emd_workspace<assignment> ws;
  const arg_ground_distance<amplify::power, norm::l1> d;
  CHECK_THROWS_WITH_AS((void)arg_distance(g, h, d, ws),
                       "ground distance: attribute vectors of lengths 39 and 40", invalid_argument);
}

static_assert(attribute_norm<norm::l1> && attribute_norm<norm::l2>);
static_assert(amplifier<amplify::power> && amplifier<amplify::coefficient>);

namespace {

// A ground distance of a user's own, written from eqs. 4-5 alone (power amplifiers, L2, MPEG-7's
// u_delete) with none of arg_ground_distance's code, so that it must give the paper's distance.
struct users_paper_distance {
  static double l2(std::span<const double> x, std::span<const double> y) {
    double s = 0;
    for (std::size_t k = 0; k < x.size(); ++k) s += (x[k] - y[k]) * (x[k] - y[k]);
    return std::sqrt(s);
  }
  static double a(double x) { return std::pow(x / (1 + x), 3); }
  static double b(double x) { return std::pow(x / (0.1 + x), 5); }
  double core_cost(const std::array<double, 4>& u, const std::array<double, 4>& v) const {
    return a(l2(u, v));
  }
  double protrusion_cost(const std::array<double, 4>& u, const std::array<double, 2>& bu,
                         const std::array<double, 4>& v, const std::array<double, 2>& bv) const {
    return a(std::hypot(l2(u, v), l2(bu, bv)));
  }
  double delete_cost(const std::array<double, 4>& u) const {
    return b(l2(u, std::array<double, 4>{0, 1, 1, 1}));
  }
};

// Another one, capped and weighing the binary attributes thrice: no arg_ground_distance gives
// it. `as_node_functor` makes it a functor of two arg_nodes for emd() on the padded signatures.
struct capped_distance {
  double core_cost(const std::array<double, 4>& u, const std::array<double, 4>& v) const {
    return std::min(0.5, users_paper_distance::l2(u, v));
  }
  double protrusion_cost(const std::array<double, 4>& u, const std::array<double, 2>& bu,
                         const std::array<double, 4>& v, const std::array<double, 2>& bv) const {
    return std::min(1.0, users_paper_distance::l2(u, v) + 3 * users_paper_distance::l2(bu, bv));
  }
  double delete_cost(const std::array<double, 4>& u) const { return 0.2 + u[0]; }
};

template <class D>
auto as_node_functor(const D& d) {
  using node = arg_node<std::array<double, 4>, std::array<double, 2>>;
  return [&d](const node& x, const node& y) {
    if (x.kind == node_kind::fixed && y.kind == node_kind::fixed)
      return d.core_cost(*x.unary, *y.unary);
    if (x.kind == node_kind::normal && y.kind == node_kind::normal)
      return d.protrusion_cost(*x.unary, *x.binary, *y.unary, *y.binary);
    if (x.kind == node_kind::normal && y.kind == node_kind::deleted) return d.delete_cost(*x.unary);
    if (x.kind == node_kind::deleted && y.kind == node_kind::normal) return d.delete_cost(*y.unary);
    return std::numeric_limits<double>::infinity();
  };
}

}  // namespace

TEST_CASE("arg_distance under a user's ground distance: eqs. 4-5 rewritten, and a capped one") {
  static_assert(arg_node_distance<users_paper_distance, std::array<double, 4>,
                                  std::array<double, 2>>);
  static_assert(!arg_node_distance<unary_distance<>, std::array<double, 4>,
                                   std::array<double, 2>>);
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<std::size_t> nodes(1, 12);
  const arg_ground_distance<> paper{.delete_unary = {0, 1, 1, 1}};
  emd_workspace<assignment> fast;
  emd_workspace<transportation_simplex> simplex;
  for (int t = 0; t < 500; ++t) {
    const auto g = random_arg(rng, nodes(rng)), h = random_arg(rng, nodes(rng));
    CAPTURE(t);
    const double built_in = arg_distance(g, h, paper, fast).distance;
    CHECK(arg_distance(g, h, users_paper_distance{}, fast).distance ==
          doctest::Approx(built_in).epsilon(1e-12));
    CHECK(arg_distance(g, h, users_paper_distance{}, simplex).distance ==
          doctest::Approx(built_in).epsilon(1e-12));
    // The capped distance: the structured solve against the simplex on the padded signatures.
    const std::size_t n = std::max(g.node_count(), h.node_count());
    const capped_distance capped;
    const double structured = arg_distance(g, h, capped, fast).distance;
    const double padded =
        simplex(arg_signature(g, n), arg_signature(h, n), as_node_functor(capped)).distance;
    CHECK(structured == doctest::Approx(padded).epsilon(1e-12));
    CHECK(arg_distance(h, g, capped, fast).distance == doctest::Approx(padded).epsilon(1e-12));
  }
}

namespace {

// `g` with area shares: the core's `core`, the protrusions' from `parts` (in node order).
template <class G>
G with_areas(G g, double core, std::vector<double> parts) {
  g.area = {core};
  g.area.insert(g.area.end(), parts.begin(), parts.end());
  return g;
}

// A random MPEG-7-like ARG with random area shares summing to 1.
mpeg7_like random_arg_with_areas(std::mt19937_64& rng, std::size_t nodes) {
  mpeg7_like g = random_arg(rng, nodes);
  std::uniform_real_distribution<double> u(0.01, 1);
  double total = 0;
  for (std::size_t i = 0; i < nodes; ++i) total += g.area.emplace_back(u(rng));
  for (double& a : g.area) a /= total;
  return g;
}

// The weighted EMD written as the header comment states it, with none of its code: the
// (p + 2) x (q + 2) signatures (core, protrusions, delete node) through emd() and the simplex,
// the cost over the mass moved without the delete nodes' exchange.
double weighted_by_signatures(const mpeg7_like& g, const mpeg7_like& h, double e,
                              const users_paper_distance& d) {
  const std::size_t p = g.node_count() - 1, q = h.node_count() - 1;
  const double c = 1.0 / static_cast<double>(std::max(p, q) + 1);
  const auto masses = [&](const mpeg7_like& x) {
    std::vector<double> m;
    double total = 0;
    for (std::size_t i = 1; i < x.node_count(); ++i) total += std::pow(x.area[i], e);
    const double protrusions = c * static_cast<double>(x.node_count() - 1);
    for (std::size_t i = 1; i < x.node_count(); ++i)
      m.push_back(protrusions * std::pow(x.area[i], e) / total);
    return m;
  };
  const auto mg = masses(g), mh = masses(h);
  const double sg = std::accumulate(mg.begin(), mg.end(), 0.0);
  const double sh = std::accumulate(mh.begin(), mh.end(), 0.0);
  std::vector<double> a{c}, b{c};
  a.insert(a.end(), mg.begin(), mg.end());
  a.push_back(sh);
  b.insert(b.end(), mh.begin(), mh.end());
  b.push_back(sg);
  const auto cost = [&](std::size_t i, std::size_t j) {
    const bool gd = i == p + 1, hd = j == q + 1;
    if (i == 0 || j == 0)
      return i == 0 && j == 0 ? d.core_cost(g.unary[0], h.unary[0])
                              : std::numeric_limits<double>::infinity();
    if (gd && hd) return 0.0;
    if (gd) return d.delete_cost(h.unary[j]);
    if (hd) return d.delete_cost(g.unary[i]);
    return d.protrusion_cost(g.unary[i], g.binary[i], h.unary[j], h.binary[j]);
  };
  signature<std::size_t> sa, sb;
  for (std::size_t i = 0; i < a.size(); ++i) sa.features.push_back(i);
  for (std::size_t j = 0; j < b.size(); ++j) sb.features.push_back(j);
  sa.weights = a;
  sb.weights = b;
  const emd_result r = emd(sa, sb, by_index{cost});
  double exchanged = 0;
  for (const flow& f : r.flows)
    if (f.from == static_cast<index_t>(p + 1) && f.to == static_cast<index_t>(q + 1))
      exchanged += f.amount;
  return r.total_cost / (r.total_flow - exchanged);
}

// Costs of a user's own, simple enough to solve by hand: cores 0, protrusions |u - v|, a
// deletion 0.1 whatever the part.
struct hand_distance {
  double core_cost(const std::array<double, 1>&, const std::array<double, 1>&) const { return 0; }
  double protrusion_cost(const std::array<double, 1>& u, no_binary, const std::array<double, 1>& v,
                         no_binary) const {
    return std::abs(u[0] - v[0]);
  }
  double delete_cost(const std::array<double, 1>&) const { return 0.1; }
};

}  // namespace

TEST_CASE("node weights: names, and the rules refused") {
  CHECK(node_weights{}.uniform());
  for (const char* name : {"uniform", "area", "sqrt_area", "area^0.25", "area^0"})
    CHECK(node_weights::from_name(name).name() == name);
  CHECK(node_weights::from_name("area^1") == node_weights::from_name("area"));
  CHECK(*node_weights::from_name("area^0.25").area_exponent == 0.25);
  for (const char* bad : {"", "areas", "area^", "area^-1", "area^x", "area^inf", "area^1 "})
    CHECK_THROWS_AS((void)node_weights::from_name(bad), invalid_argument);
}

TEST_CASE("weighted_arg_distance by hand: a large part matched to a small one pays the deletion "
          "of the excess") {
  using g1 = arg<std::array<double, 1>, no_binary>;
  // g: one protrusion (u = 0, area 0.5); h: a small one like it (u = 0, area 0.05) and a
  // large unlike one (u = 10, area 0.45). Nodes of 1/3: g's protrusion weighs 1/3, h's two
  // share 2/3 by area: 1/15 and 0.6.
  const g1 g = with_areas(g1{{{0.0}, {0.0}}, {{}, {}}, {}, {}}, 0.5, {0.5});
  const g1 h = with_areas(g1{{{0.0}, {0.0}, {10.0}}, {{}, {}, {}}, {}, {}}, 0.5, {0.05, 0.45});
  const hand_distance d;
  // Uniform (the paper): the two like parts match for free, h's other one is deleted: 0.1 / 3.
  CHECK(weighted_arg_distance(g, h, d, node_weights{}).distance == doctest::Approx(0.1 / 3));
  // Area: 1/15 of g's part matches h's small one for free; its other 4/15 is deleted (0.1),
  // and so is h's large part (0.1), cheaper than matching them (10). Cost 0.1 (4/15 + 0.6)
  // over the mass moved: 1/3 + 1/15 + 4/15 + 0.6 = 19/15.
  const emd_result r = weighted_arg_distance(g, h, d, node_weights{1.0});
  CHECK(r.status == emd_status::optimal);
  CHECK(r.total_cost == doctest::Approx(0.1 * (4.0 / 15 + 0.6)));
  CHECK(r.total_flow == doctest::Approx(19.0 / 15));
  CHECK(r.distance == doctest::Approx(0.1 * (4.0 / 15 + 0.6) * 15 / 19));
  // The flows: g's part to h's delete node (node 3), g's delete node (node 2) to h's large
  // part, none between the delete nodes.
  double to_delete = 0, from_delete = 0;
  for (const flow& f : r.flows) {
    CHECK_FALSE((f.from == 2 && f.to == 3));
    if (f.from == 1 && f.to == 3) to_delete += f.amount;
    if (f.from == 2 && f.to == 2) from_delete += f.amount;
  }
  CHECK(to_delete == doctest::Approx(4.0 / 15));
  CHECK(from_delete == doctest::Approx(0.6));
  // Symmetric. The square root of the areas gives h's parts the shares 0.25 and 0.75 of 2/3:
  // 1/6 of g's part is deleted, and h's large one, 0.5.
  CHECK(weighted_arg_distance(h, g, d, node_weights{1.0}).distance == doctest::Approx(r.distance));
  CHECK(weighted_arg_distance(g, h, d, node_weights{0.5}).distance ==
        doctest::Approx(0.1 * (1.0 / 6 + 0.5) / (1.0 / 3 + 1.0 / 6 + 1.0 / 6 + 0.5)));
  // Without protrusions on one side, all of the other's is deleted: the paper's for e = 0.
  const g1 core_only = with_areas(g1{{{0.0}}, {{}}, {}, {}}, 1, {});
  CHECK(weighted_arg_distance(core_only, h, d, node_weights{1.0}).distance ==
        doctest::Approx(2.0 / 3 * 0.1));
  CHECK(weighted_arg_distance(core_only, core_only, d, node_weights{1.0}).distance == 0);
  // ARGs without area shares are refused, naming the rule.
  g1 unknown = h;
  unknown.area.clear();
  CHECK_THROWS_WITH_AS((void)weighted_arg_distance(g, unknown, d, node_weights{1.0}),
                       doctest::Contains("\"area\" need the area share"), invalid_argument);
  CHECK(weighted_arg_distance(g, unknown, d, node_weights{}).distance ==
        doctest::Approx(0.1 / 3));
}

TEST_CASE("weighted_arg_distance: uniform weights are the paper's to the bit, others the "
          "balanced problem of the header comment") {
  std::mt19937_64 rng(23);
  std::uniform_int_distribution<std::size_t> nodes(1, 12);
  const arg_ground_distance<> paper{.delete_unary = {0, 1, 1, 1}};
  weighted_arg_workspace<> ws;
  weighted_arg_workspace<lemon_network_simplex> lemon;
  emd_workspace<assignment> fast;
  for (int t = 0; t < 300; ++t) {
    const auto g = random_arg_with_areas(rng, nodes(rng));
    const auto h = random_arg_with_areas(rng, nodes(rng));
    CAPTURE(t);
    const double uniform = arg_distance(g, h, paper, fast).distance;
    CHECK(weighted_arg_distance(g, h, paper, node_weights{}, ws).distance == uniform);
    for (const double e : {1.0, 0.5, 0.0}) {
      CAPTURE(e);
      const double gh = weighted_arg_distance(g, h, paper, node_weights{e}, ws).distance;
      CHECK(gh == doctest::Approx(weighted_by_signatures(g, h, e, users_paper_distance{}))
                      .epsilon(1e-9));
      CHECK(weighted_arg_distance(h, g, paper, node_weights{e}, ws).distance ==
            doctest::Approx(gh).epsilon(1e-9));
      CHECK(std::abs(weighted_arg_distance(g, h, paper, node_weights{e}, lemon).distance - gh) <=
            1e-8);
      CHECK(weighted_arg_distance(g, g, paper, node_weights{e}, ws).distance <= 1e-15);
      // Equal shares: every node weighs 1/n, the paper's weights. Deleting a part of each
      // graph, which the paper's padding cannot, never pays with eq. 4's amplifiers here.
      if (e == 0) CHECK(gh == doctest::Approx(uniform).epsilon(1e-9));
    }
  }
}

TEST_CASE("weighted_arg_distance: an object of slivers is near every object under uniform "
          "weights, not under area weights") {
  using g1 = arg<std::array<double, 1>, no_binary>;
  const arg_ground_distance<> d;  // u_delete = 0: a sliver (u = 0.01) is deleted for ~nothing
  // Pairs of a class: two protrusions (u = s, 2s), and (u = 1.6 s, 2.6 s), shares 0.2 each.
  // The sliver object: one part (u = 1, share 0.3) and ten slivers (u = 0.01, share 0.001).
  g1 slivers{{{0.0}, {1.0}}, {{}, {}}, {}, {0.69, 0.3}};
  for (int k = 0; k < 10; ++k) {
    slivers.unary.push_back({0.01});
    slivers.binary.push_back({});
    slivers.area.push_back(0.001);
  }
  for (const double s : {1.0, 0.8, 1.2}) {
    CAPTURE(s);
    const g1 x{{{0.0}, {s}, {2 * s}}, {{}, {}, {}}, {}, {0.6, 0.2, 0.2}};
    const g1 y{{{0.0}, {1.6 * s}, {2.6 * s}}, {{}, {}, {}}, {}, {0.6, 0.2, 0.2}};
    const auto at = [&](const g1& a, const g1& b, node_weights w) {
      return weighted_arg_distance(a, b, d, w).distance;
    };
    CHECK(at(x, slivers, {}) < at(x, y, {}));  // uniform: the slivers are nearer than y
    CHECK(at(x, y, {1.0}) < at(x, slivers, {1.0}));
    CHECK(at(x, y, {0.5}) < at(x, slivers, {0.5}));
    CHECK(at(x, y, {1.0}) == doctest::Approx(at(x, y, {})));  // equal shares: the paper's
  }
}
