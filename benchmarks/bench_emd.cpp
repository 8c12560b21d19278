// Benchmarks of the EMD solvers, side by side in one run: dense random problems of n = 2 to 64
// (uniform or random weights; costs precomputed) and ARG matches as in the paper (1 core and 2
// to 12 protrusions, MPEG-7-like attributes; the ground distance is part of the time).
// Each benchmark cycles through a pool of instances with one reused workspace.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <arges/emd/emd.hpp>
#include <arges/matching/arg_ground_distance.hpp>
#include <arges/matching/weighted_arg_distance.hpp>
#include <random>
#include <vector>

using namespace arges;

namespace {

struct instance {
  std::size_t n;
  std::vector<double> cost, a, b;
};

std::vector<instance> pool(std::size_t n, bool uniform) {
  std::mt19937_64 rng(n * 2 + (uniform ? 1 : 0));
  std::uniform_real_distribution<double> u01(0, 1);
  std::vector<instance> out(16);
  for (auto& p : out) {
    p.n = n;
    for (std::size_t k = 0; k < n * n; ++k) p.cost.push_back(u01(rng));
    for (std::size_t k = 0; k < n; ++k) {
      p.a.push_back(uniform ? 1.0 / static_cast<double>(n) : u01(rng) + 0.01);
      p.b.push_back(uniform ? 1.0 / static_cast<double>(n) : u01(rng) + 0.01);
    }
  }
  return out;
}

// `problems` in turn, checked and solved by emd_workspace::solve.
template <class Solver>
void solve_each(benchmark::State& state, const std::vector<instance>& problems) {
  emd_workspace<Solver> ws;
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& p = problems[k++ % problems.size()];
    benchmark::DoNotOptimize(ws.solve(p.n, p.n, p.cost, p.a, p.b).distance);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

template <class Solver>
void dense(benchmark::State& state, bool uniform) {
  solve_each<Solver>(state, pool(static_cast<std::size_t>(state.range(0)), uniform));
}

using mpeg7_like = arg<std::array<double, 4>, std::array<double, 3>>;

// Pairs of ARGs with `nodes` and nodes - 2 .. nodes nodes (1 core, the rest protrusions), or
// `smaller` nodes when it is given.
std::vector<std::pair<mpeg7_like, mpeg7_like>> arg_pool(std::size_t nodes,
                                                        std::size_t smaller = 0) {
  std::mt19937_64 rng(nodes);
  std::uniform_real_distribution<double> u01(0, 1);
  std::uniform_int_distribution<std::size_t> fewer(0, nodes >= 5 ? 2 : nodes - 3);
  auto random_arg = [&](std::size_t size) {
    mpeg7_like g;
    g.unary.resize(size);
    g.binary.resize(size);
    for (std::size_t i = 0; i < size; ++i) {
      for (auto& x : g.unary[i]) x = u01(rng);
      if (i > 0)
        for (auto& x : g.binary[i]) x = u01(rng);
    }
    return g;
  };
  std::vector<std::pair<mpeg7_like, mpeg7_like>> out;
  for (int k = 0; k < 32; ++k)
    out.emplace_back(random_arg(nodes), random_arg(smaller > 0 ? smaller : nodes - fewer(rng)));
  return out;
}

// A user's ground distance (an arg_node_distance that is not arg_ground_distance) with the
// paper's costs: arg_distance computes them pair by pair, without the vectorised kernel.
struct users_distance {
  arg_ground_distance<> paper;
  template <class U>
  double core_cost(const U& u, const U& v) const {
    return paper.core_cost(u, v);
  }
  template <class U, class B>
  double protrusion_cost(const U& u, const B& bu, const U& v, const B& bv) const {
    return paper.protrusion_cost(u, bu, v, bv);
  }
  template <class U>
  double delete_cost(const U& u) const {
    return paper.delete_cost(u);
  }
};

// `padded`: the generic path, the n x n padded problem (what every solver but `assignment` gets
// from arg_distance); otherwise arg_distance itself (structured for `assignment`). D: the
// paper's ground distance, or the same costs as a user's (users_distance).
template <class Solver, bool padded = false, class D = arg_ground_distance<>>
void match_pairs(benchmark::State& state,
                 const std::vector<std::pair<mpeg7_like, mpeg7_like>>& pairs) {
  const arg_ground_distance<> paper{.delete_unary = {0, 1, 1, 1}};  // MPEG-7's delete node
  D d;
  if constexpr (std::same_as<D, arg_ground_distance<>>)
    d = paper;
  else
    d.paper = paper;
  emd_workspace<Solver> ws;
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& [g, h] = pairs[k++ % pairs.size()];
    if constexpr (padded)
      benchmark::DoNotOptimize(detail::arg_padded(g, h, d, ws).distance);
    else
      benchmark::DoNotOptimize(arg_distance(g, h, d, ws).distance);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

template <class Solver, bool padded = false, class D = arg_ground_distance<>>
void arg_match(benchmark::State& state) {
  match_pairs<Solver, padded, D>(state, arg_pool(static_cast<std::size_t>(state.range(0))));
}

// arg_match's pairs with random area shares (their own generator: the attributes stay
// arg_match's), matched by weighted_arg_distance under `weights`: uniform (the paper's path,
// what it costs to go through weighted_arg_distance) or from the areas (the (p + 1) x (q + 1)
// problem, by the simplex or LEMON).
template <class Solver = transportation_simplex>
void weighted_match(benchmark::State& state, const node_weights& weights) {
  auto pairs = arg_pool(static_cast<std::size_t>(state.range(0)));
  std::mt19937_64 rng(state.range(0) + 1);
  std::uniform_real_distribution<double> share(0.01, 1);
  for (auto& [g, h] : pairs)
    for (mpeg7_like* x : {&g, &h}) {
      double total = 0;
      for (std::size_t i = 0; i < x->node_count(); ++i) total += x->area.emplace_back(share(rng));
      for (double& a : x->area) a /= total;
    }
  const arg_ground_distance<> d{.delete_unary = {0, 1, 1, 1}};
  weighted_arg_workspace<Solver> ws;
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& [g, h] = pairs[k++ % pairs.size()];
    benchmark::DoNotOptimize(weighted_arg_distance(g, h, d, weights, ws).distance);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

// Pairs of unequal sizes, as in a collection: 13 nodes against range(0) nodes. The shapes
// solve_rectangular tells apart (many free columns, or few).
template <class Solver>
void arg_uneven(benchmark::State& state) {
  match_pairs<Solver>(state, arg_pool(13, static_cast<std::size_t>(state.range(0))));
}

// The two parts of arg_assignment's time on the same pairs: the costs alone (detail::arg_costs:
// p q pair costs, q delete costs, the cores') and the p x q assignment alone on costs computed
// beforehand (assignment::solve_rectangular); the rest of a match is checks and the result.
struct arg_costs_of {
  std::size_t p, q;
  std::vector<double> costs;  // p x q, then q delete costs, then the cores'
};

std::vector<arg_costs_of> arg_cost_pool(std::size_t nodes, const arg_ground_distance<>& d) {
  std::vector<arg_costs_of> out;
  for (const auto& [g, h] : arg_pool(nodes)) {
    const bool g_smaller = g.node_count() <= h.node_count();
    const auto& s = g_smaller ? g : h;
    const auto& l = g_smaller ? h : g;
    arg_costs_of c{s.node_count() - 1, l.node_count() - 1, {}};
    c.costs.resize(c.p * c.q + c.q + 1);
    double* m = c.costs.data();
    detail::arg_costs(s, l, g_smaller, d, m, m + c.p * c.q, m + c.p * c.q + c.q);
    out.push_back(std::move(c));
  }
  return out;
}

// detail::arg_costs on `pairs` in turn (up to 16 x 16 nodes).
template <class G, class D>
void time_costs(benchmark::State& state, const std::vector<std::pair<G, G>>& pairs, const D& d) {
  std::vector<double> buffer(16 * 16 + 17);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& [g, h] = pairs[k++ % pairs.size()];
    const bool g_smaller = g.node_count() <= h.node_count();
    const auto& s = g_smaller ? g : h;
    const auto& l = g_smaller ? h : g;
    const std::size_t cells = (s.node_count() - 1) * (l.node_count() - 1);
    double* m = buffer.data();
    detail::arg_costs(s, l, g_smaller, d, m, m + cells, m + cells + l.node_count() - 1);
    benchmark::DoNotOptimize(m);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void arg_part_costs(benchmark::State& state) {
  time_costs(state, arg_pool(static_cast<std::size_t>(state.range(0))),
             arg_ground_distance<>{.delete_unary = {0, 1, 1, 1}});
}

// The costs of CRSP attributes (cgal/attributes/crsp.hpp): one unary vector of 768 values (2 frames
// x 24 spheres x 16 degrees), the L1 norm, no binary attributes; pairs as arg_pool's.
using crsp_like = arg<std::vector<double>, no_binary>;

void arg_part_costs_crsp(benchmark::State& state) {
  const auto nodes = static_cast<std::size_t>(state.range(0));
  std::mt19937_64 rng(nodes);
  std::uniform_real_distribution<double> u01(0, 1);
  std::uniform_int_distribution<std::size_t> fewer(0, nodes >= 5 ? 2 : nodes - 3);
  auto random_arg = [&](std::size_t size) {
    crsp_like g;
    g.unary.assign(size, std::vector<double>(768));
    g.binary.resize(size);
    for (auto& u : g.unary)
      for (auto& x : u) x = u01(rng);
    return g;
  };
  std::vector<std::pair<crsp_like, crsp_like>> pairs;
  for (int k = 0; k < 8; ++k) pairs.emplace_back(random_arg(nodes), random_arg(nodes - fewer(rng)));
  time_costs(state, pairs, arg_ground_distance<amplify::power, norm::l1>{});
}

void arg_part_solve(benchmark::State& state) {
  const auto problems = arg_cost_pool(static_cast<std::size_t>(state.range(0)),
                                      arg_ground_distance<>{.delete_unary = {0, 1, 1, 1}});
  assignment::workspace w;
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& c = problems[k++ % problems.size()];
    const std::span<const double> all(c.costs);
    assignment::solve_rectangular(c.p, c.q, all.first(c.p * c.q), all.subspan(c.p * c.q, c.q), w);
    benchmark::DoNotOptimize(w.u.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

// The solvers alone on the padded problems of arg_pool's pairs, costs computed beforehand:
// the same n x n instances for any solver.
template <class Solver>
void arg_solve(benchmark::State& state) {
  const arg_ground_distance<> d{.delete_unary = {0, 1, 1, 1}};
  std::vector<instance> problems;
  for (const auto& [g, h] : arg_pool(static_cast<std::size_t>(state.range(0)))) {
    const std::size_t n = std::max(g.node_count(), h.node_count());
    const auto a = arg_signature(g, n), b = arg_signature(h, n);
    instance p{n, {}, a.weights, b.weights};
    for (const auto& x : a.features)
      for (const auto& y : b.features) p.cost.push_back(d(x, y));
    problems.push_back(std::move(p));
  }
  solve_each<Solver>(state, problems);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int n : {2, 4, 8, 16, 32, 64}) b->Arg(n);
}
void arg_sizes(benchmark::internal::Benchmark* b) {
  for (int n : {3, 5, 7, 9, 11, 13, 16}) b->Arg(n);  // 1 core + 2 .. 15 protrusions
  // With repetitions, the least time too: on a machine shared with other work the median of a
  // few repetitions moves by tens of percent, the minimum much less.
  b->ComputeStatistics("min", [](const std::vector<double>& v) {
    return *std::min_element(v.begin(), v.end());
  });
}

}  // namespace

// Names: solver/weights/n for the dense problems, arg_solver/largest node count for ARGs
// (arg_assignment: the structured path; arg_assignment_padded: the same solver on the padded
// problem, as arg_lemon and arg_simplex; arg_part_costs and arg_part_solve: the two parts of
// arg_assignment; arg_part_costs_crsp: the costs of CRSP attributes; arg_uneven_solver/n: 13
// nodes against n; arg_solve_solver: the solver alone on the padded problem, costs given;
// arg_weighted_uniform and arg_weighted_area: weighted_arg_distance with uniform and area
// node weights on the same pairs, side by side; arg_weighted_area_lemon: LEMON's solve).
void assignment_uniform(benchmark::State& s) { dense<assignment>(s, true); }
void simplex_uniform(benchmark::State& s) { dense<transportation_simplex>(s, true); }
void lemon_uniform(benchmark::State& s) { dense<lemon_network_simplex>(s, true); }
void simplex_random_weights(benchmark::State& s) { dense<transportation_simplex>(s, false); }
void lemon_random_weights(benchmark::State& s) { dense<lemon_network_simplex>(s, false); }
void arg_assignment(benchmark::State& s) { arg_match<assignment>(s); }
void arg_assignment_padded(benchmark::State& s) { arg_match<assignment, true>(s); }
void arg_assignment_users(benchmark::State& s) { arg_match<assignment, false, users_distance>(s); }
void arg_simplex(benchmark::State& s) { arg_match<transportation_simplex>(s); }
void arg_lemon(benchmark::State& s) { arg_match<lemon_network_simplex>(s); }
void arg_uneven_assignment(benchmark::State& s) { arg_uneven<assignment>(s); }
void arg_uneven_lemon(benchmark::State& s) { arg_uneven<lemon_network_simplex>(s); }
void arg_solve_assignment(benchmark::State& s) { arg_solve<assignment>(s); }
void arg_solve_lemon(benchmark::State& s) { arg_solve<lemon_network_simplex>(s); }
void arg_weighted_uniform(benchmark::State& s) { weighted_match(s, {}); }
void arg_weighted_area(benchmark::State& s) { weighted_match(s, {1.0}); }
void arg_weighted_area_lemon(benchmark::State& s) {
  weighted_match<lemon_network_simplex>(s, {1.0});
}

BENCHMARK(assignment_uniform)->Apply(sizes);
BENCHMARK(simplex_uniform)->Apply(sizes);
BENCHMARK(lemon_uniform)->Apply(sizes);
BENCHMARK(simplex_random_weights)->Apply(sizes);
BENCHMARK(lemon_random_weights)->Apply(sizes);
BENCHMARK(arg_assignment)->Apply(arg_sizes);
BENCHMARK(arg_assignment_padded)->Apply(arg_sizes);
BENCHMARK(arg_assignment_users)->Apply(arg_sizes);
BENCHMARK(arg_simplex)->Apply(arg_sizes);
BENCHMARK(arg_lemon)->Apply(arg_sizes);
BENCHMARK(arg_part_costs)->Apply(arg_sizes);
BENCHMARK(arg_part_costs_crsp)->Apply(arg_sizes);
BENCHMARK(arg_part_solve)->Apply(arg_sizes);
BENCHMARK(arg_uneven_assignment)->Apply(arg_sizes);
BENCHMARK(arg_uneven_lemon)->Apply(arg_sizes);
BENCHMARK(arg_solve_assignment)->Apply(arg_sizes);
BENCHMARK(arg_solve_lemon)->Apply(arg_sizes);
BENCHMARK(arg_weighted_uniform)->Apply(arg_sizes);
BENCHMARK(arg_weighted_area)->Apply(arg_sizes);
BENCHMARK(arg_weighted_area_lemon)->Apply(arg_sizes);
