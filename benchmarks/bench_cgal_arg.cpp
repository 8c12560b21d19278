// benchmarks/bench_cgal_arg.cpp: building the ARG of a segmented mesh, per attribute policy.
//
// Inputs: a generated part (a level-4 icosphere scaled to an ellipsoid, 2562 vertices, one
// label) and a generated creature of about 8k vertices whose ground-truth labels give a body
// and 5 limbs (include/arges/cgal/generate/creature.hpp). Target: the ARG of an 8k-vertex
// segmented mesh in under 100 ms with CRSP.
#include <benchmark/benchmark.h>

#include <arges/cgal/attributes/crsp.hpp>
#include <arges/cgal/attributes/mpeg7.hpp>
#include <arges/cgal/generate/creature.hpp>
#include <arges/graph/build_arg.hpp>
#include <arges/mesh/topology.hpp>

#include "shapes.hpp"

namespace {

struct input {
  arges::topology topo;
  std::vector<int> labels;
};

const input& part() {
  static const input in = [] {
    auto m = arges::test::icosphere(4);
    for (Eigen::Index v = 0; v < m.V.rows(); ++v)
      m.V.row(v).array() *= Eigen::Array3d(3, 2, 1).transpose();
    return input{arges::make_topology(m),
                 std::vector<int>(static_cast<std::size_t>(m.F.rows()), 0)};
  }();
  return in;
}

const input& creature() {
  static const input in = [] {
    const auto c = arges::make_creature({.limbs = 5, .bend = 0.6, .vertices = 8000});
    return input{arges::make_topology(c.mesh), c.labels};
  }();
  return in;
}

const input& pick(int which) { return which == 0 ? part() : creature(); }

void set_label(benchmark::State& state, const input& in) {
  state.SetLabel(std::to_string(in.topo.vertex_count()) + " vertices, " +
                 std::to_string(*std::max_element(in.labels.begin(), in.labels.end()) + 1) +
                 " parts");
}

void part_geometry(benchmark::State& state) {
  const auto& in = pick(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(arges::make_part_geometry(in.topo, in.labels));
  set_label(state, in);
}

template <class Policy>
void arg(benchmark::State& state) {
  const auto& in = pick(static_cast<int>(state.range(0)));
  const Policy policy{};
  for (auto _ : state) benchmark::DoNotOptimize(arges::build_arg(in.topo, in.labels, policy));
  set_label(state, in);
}

}  // namespace

// Argument 0: the generated part; 1: the 8k-vertex creature.
BENCHMARK(part_geometry)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(arg<arges::attributes::mpeg7>)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(arg<arges::attributes::crsp>)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
