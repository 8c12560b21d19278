// benchmarks/bench_cgal_retrieval.cpp: one query against 100k objects with the tool's default
// attributes (crsp+profile, 778 values a node) drawn around real ARGs: those of a database of
// the PSB built with the defaults, named by ARGES_PSB_DB (`arges index labels.tsv -o psb.arges`),
// and fused as it is (the default: the global distance at weight 0.2, its scales the PSB's).
//
// Object j is the PSB's object j mod 380 with every attribute value multiplied by exp(s z),
// z standard normal, s the first argument in percent, from a fixed seed; a query is another
// such draw of one of 16 PSB objects. The noise is independent value by value, which the
// sketches' block sums average out: their bound is looser here than between real parts.
// `full_scan` matches every object (the ground distance given as a plain functor, which the
// database cannot bound); `query` prunes by the sketches (retrieval/block_sketch.hpp). Counter
// `matched`: the share of the objects matched in full. Arguments: noise (percent), threads.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <arges/cgal/attributes/crsp_profile.hpp>
#include <arges/retrieval/database_file.hpp>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>
#include <string>

namespace {

using policy = arges::attributes::crsp_profile;
using db_type = arges::database<policy>;

// Why psb() is null: no ARGES_PSB_DB, or the error that loading it gave (a database built with
// other policies than the defaults is refused by the typed database).
std::string psb_missing = "ARGES_PSB_DB names no database of the PSB";

const db_type* psb() {
  static const std::unique_ptr<db_type> db = []() -> std::unique_ptr<db_type> {
    const char* file = std::getenv("ARGES_PSB_DB");
    if (!file || !*file) return nullptr;
    try {
      return std::make_unique<db_type>(arges::load_database<policy>(file));
    } catch (const std::exception& e) {
      psb_missing = e.what();
      return nullptr;
    }
  }();
  return db.get();
}

db_type::arg_type noisy(const db_type::arg_type& g, double s, std::mt19937& r) {
  std::normal_distribution<double> z;
  auto out = g;
  for (auto* values : {&out.unary, &out.whole})
    for (auto& u : *values)
      for (double& x : u) x *= std::exp(s * z(r));
  return out;
}

// 100k noisy copies of the PSB's objects, per noise level.
const db_type& collection(int noise) {
  static std::map<int, db_type> made;
  auto [at, fresh] =
      made.try_emplace(noise, psb()->policy(), psb()->segmentation(), psb()->fusion());
  if (fresh) {
    std::mt19937 r(42);
    const auto& base = psb()->entries();
    for (std::size_t j = 0; j < 100000; ++j) {
      const auto& e = base[j % base.size()];
      at->second.add({std::to_string(j), e.label, j, noisy(e.graph, noise / 100.0, r)});
    }
  }
  return at->second;
}

// The default ground distance as a plain functor: the database matches every object with it.
struct unbounded {
  arges::arg_ground_distance<arges::amplify::power, arges::norm::l1> d;
  double core_cost(const std::vector<double>& u, const std::vector<double>& v) const {
    return d.core_cost(u, v);
  }
  double protrusion_cost(const std::vector<double>& u, const arges::no_binary& b,
                         const std::vector<double>& v, const arges::no_binary& c) const {
    return d.protrusion_cost(u, b, v, c);
  }
  double delete_cost(const std::vector<double>& u) const { return d.delete_cost(u); }
};

template <bool Pruned>
void run(benchmark::State& state) {
  if (!psb()) return state.SkipWithError(psb_missing.c_str());
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                  static_cast<std::size_t>(state.range(1)));
  const auto& db = collection(static_cast<int>(state.range(0)));
  std::mt19937 r(7);
  std::vector<db_type::arg_type> queries;
  for (std::size_t q = 0; q < 16; ++q)
    queries.push_back(noisy(psb()->entries()[q * 23 % psb()->size()].graph,
                            static_cast<double>(state.range(0)) / 100.0, r));
  const auto d = arges::policy_ground_distance(db.policy());
  std::size_t i = 0, matched = 0, asked = 0;
  for (auto _ : state) {
    const auto& q = queries[i++ % queries.size()];
    arges::query_stats stats;
    if constexpr (Pruned) {
      benchmark::DoNotOptimize(db.query(q, 10, d, &stats));
    } else {
      benchmark::DoNotOptimize(db.query(q, 10, unbounded{d}, &stats));
    }
    matched += stats.matched;
    asked += stats.objects;
  }
  state.counters["matched"] = static_cast<double>(matched) / static_cast<double>(asked);
}

void full_scan(benchmark::State& state) { run<false>(state); }
void query(benchmark::State& state) { run<true>(state); }
BENCHMARK(full_scan)->ArgsProduct({{10, 30}, {2}})->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(query)->ArgsProduct({{10, 30}, {1, 2}})->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
