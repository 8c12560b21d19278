// Benchmarks of the retrieval database (arges/retrieval/database.hpp): one query against 1k, 10k
// and 100k generated ARGs, and the all-pairs distance matrix of 380 objects (the PSB's size).
// ARGs have 1 + 0..8 parts (PSB: 1 + 2..6 typically), attributes uniform, from a fixed seed,
// of two kinds: MPEG-7's types (4 unary and 3 binary values, L2) and those of the tool's
// default, crsp+profile (778 unary values, no binary, L1; cgal/attributes/crsp_profile.hpp), with
// its sketches' blocks, so that a query is pruned as the default's (retrieval/sketch_index.hpp).
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <arges/retrieval/database.hpp>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace {

// The MPEG-7 attribute types without their geometry (build_arg is never called here).
struct generated_attributes {
  using unary_type = std::array<double, 4>;
  using binary_type = std::array<double, 3>;
  static constexpr std::string_view name = "generated";
  std::string parameters() const { return ""; }
  unary_type delete_unary() const { return {0, 1, 1, 1}; }
  unary_type unary(const arges::part_geometry&, const arges::object_geometry&) const { return {}; }
  binary_type binary(const arges::part_geometry&, const arges::part_geometry&,
                     const arges::object_geometry&) const {
    return {};
  }
};

using generated_db = arges::database<generated_attributes>;

// The crsp+profile attribute types (cgal/attributes/crsp_profile.hpp: 2 x 24 x 16 CRSP values, then
// 2 + 8 profile values) without their geometry.
struct generated_default_attributes {
  static constexpr std::size_t size = 2 * 24 * 16 + 10;
  using unary_type = std::vector<double>;
  using binary_type = arges::no_binary;
  using norm_type = arges::norm::l1;
  static constexpr std::string_view name = "generated_default";
  std::string parameters() const { return ""; }
  unary_type delete_unary() const { return unary_type(size, 0.0); }
  unary_type unary(const arges::part_geometry&, const arges::object_geometry&) const { return {}; }
  binary_type binary(const arges::part_geometry&, const arges::part_geometry&,
                     const arges::object_geometry&) const {
    return {};
  }
  // crsp+profile's blocks: one per degree over all shells and both frames, then one per
  // profile value. On these independent uniform values the bounds are loose: the worst case of
  // the pruned query (bench_cgal_retrieval has the PSB's attributes).
  std::vector<std::uint32_t> sketch_blocks() const {
    std::vector<std::uint32_t> out;
    for (std::uint32_t i = 0; i < 2 * 24 * 16; ++i) out.push_back(i % 16);
    for (std::uint32_t i = 0; i < 10; ++i) out.push_back(16 + i);
    return out;
  }
};

using default_db = arges::database<generated_default_attributes>;

default_db::arg_type random_default_arg(std::mt19937& g) {
  std::uniform_real_distribution<double> u(0, 0.2);  // the scale of CRSP's values on the PSB
  std::uniform_int_distribution<int> parts(0, 8);
  default_db::arg_type a;
  const int n = 1 + parts(g);
  for (int i = 0; i < n; ++i) {
    std::vector<double> x(generated_default_attributes::size);
    for (double& v : x) v = u(g);
    a.unary.push_back(std::move(x));
    a.binary.push_back({});
  }
  return a;
}

generated_db::arg_type random_arg(std::mt19937& g) {
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> parts(0, 8);
  generated_db::arg_type a;
  const int n = 1 + parts(g);
  for (int i = 0; i < n; ++i) {
    a.unary.push_back({u(g), u(g), u(g), u(g)});
    a.binary.push_back(i == 0 ? std::array<double, 3>{} : std::array<double, 3>{u(g), u(g), u(g)});
  }
  return a;
}

// A database of `n` ARGs drawn by `random` from a fixed seed.
template <class DB, class Random>
DB make_db(std::size_t n, Random random) {
  std::mt19937 g(42);
  DB db;
  for (std::size_t i = 0; i < n; ++i)
    db.add({std::to_string(i), std::to_string(i % 20), i, random(g)});
  return db;
}

// One query of an ARG drawn by `random` against a database of them. Arguments: database size,
// threads. Wall time is what counts (UseRealTime): the scan runs on TBB's workers, not on the
// benchmark's thread.
template <class DB, class Random>
void run_query(benchmark::State& state, Random random) {
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                  static_cast<std::size_t>(state.range(1)));
  const DB db = make_db<DB>(static_cast<std::size_t>(state.range(0)), random);
  std::mt19937 g(7);
  const auto q = random(g);
  std::size_t matched = 0;
  for (auto _ : state) {
    arges::query_stats stats;
    benchmark::DoNotOptimize(db.query(q, 10, &stats));
    matched += stats.matched;
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  // The share of the objects matched in full (the others ruled out by their sketches' bounds).
  state.counters["matched"] = static_cast<double>(matched) /
                              static_cast<double>(state.iterations() * state.range(0));
}

void query(benchmark::State& state) { run_query<generated_db>(state, random_arg); }
BENCHMARK(query)
    ->ArgsProduct({{1000, 10000, 100000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The same with the default attributes' types (3.1 GB of attributes at 100k objects).
void query_default_attributes(benchmark::State& state) {
  run_query<default_db>(state, random_default_arg);
}
BENCHMARK(query_default_attributes)
    ->ArgsProduct({{1000, 10000, 100000}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void distance_matrix(benchmark::State& state) {
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                  static_cast<std::size_t>(state.range(1)));
  const auto db = make_db<generated_db>(static_cast<std::size_t>(state.range(0)), random_arg);
  for (auto _ : state) benchmark::DoNotOptimize(db.distance_matrix());
  state.SetItemsProcessed(state.iterations() * state.range(0) * (state.range(0) - 1) / 2);
}
BENCHMARK(distance_matrix)
    ->ArgsProduct({{380}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
