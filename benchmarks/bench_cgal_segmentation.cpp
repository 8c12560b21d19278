// Benchmarks of the segmentation (paper, section 3.1): each stage alone and the whole
// pipeline, and beside it the whole merge-tree segmentation (segmentation/merge_tree.hpp), on
// PSB meshes of about 2k, 8k and 28k vertices (hand 185, ant 85, bust 305; the merge tree also
// on a fish of 7k, 221), or on generated creatures of those sizes when the benchmark is not
// unpacked (ARGES_PSB_DIR).
// Run on one core: `taskset -c 0 bench_cgal_segmentation` (the stages are sequential; only
// protrusion::exact is parallel, and it is not timed here).
#include <benchmark/benchmark.h>

#include <arges/cgal/generate/creature.hpp>
#include <arges/cgal/io.hpp>
#include <arges/segmentation/merge_tree.hpp>
#include <arges/segmentation/segment.hpp>
#include <arges/segmentation/segmenter.hpp>
#include <cstdlib>
#include <filesystem>
#include <map>

namespace {

using namespace arges;

const topology& mesh(int size) {
  static std::map<int, topology> cache;
  auto it = cache.find(size);
  if (it != cache.end()) return it->second;
  const std::map<int, const char*> psb = {{2, "185"}, {7, "221"}, {8, "85"}, {28, "305"}};
  const char* dir = std::getenv("ARGES_PSB_DIR");
  std::filesystem::path file = std::filesystem::path(dir ? dir : "/work/shared/data/psb") / "off" /
                               (std::string(psb.at(size)) + ".off");
  if (std::filesystem::exists(file)) return cache[size] = read_topology(file);
  return cache[size] =
             make_topology(make_creature({.limbs = 6, .bend = 0.5, .vertices = size * 1000}).mesh);
}

struct stages {
  segmenter<> seg;
  std::vector<double> pf;
  salient_points salient;
  core_approximation core;
  std::vector<partition_boundary> boundaries;
  explicit stages(const topology& t) {
    pf = seg.protrusion(t);
    salient = seg.salient(t, pf);
    core = seg.core(t, pf, salient);
    boundaries = seg.boundary(t, pf, salient, core);
  }
};

void label(benchmark::State& state, const topology& t) {
  state.SetLabel(std::to_string(t.vertex_count()) + " vertices");
}

void bm_protrusion(benchmark::State& state) {
  const topology& t = mesh(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(protrusion::sampled{}(t));
  label(state, t);
}
void bm_salient(benchmark::State& state) {
  const topology& t = mesh(static_cast<int>(state.range(0)));
  const stages s(t);
  for (auto _ : state) benchmark::DoNotOptimize(s.seg.salient(t, s.pf));
  label(state, t);
}
void bm_core(benchmark::State& state) {
  const topology& t = mesh(static_cast<int>(state.range(0)));
  const stages s(t);
  for (auto _ : state) benchmark::DoNotOptimize(s.seg.core(t, s.pf, s.salient));
  label(state, t);
}
void bm_boundary(benchmark::State& state) {
  const topology& t = mesh(static_cast<int>(state.range(0)));
  const stages s(t);
  for (auto _ : state) benchmark::DoNotOptimize(s.seg.boundary(t, s.pf, s.salient, s.core));
  label(state, t);
}
void bm_refine(benchmark::State& state) {
  const topology& t = mesh(static_cast<int>(state.range(0)));
  const stages s(t);
  for (auto _ : state)
    for (const auto& b : s.boundaries) benchmark::DoNotOptimize(s.seg.refine(t, b));
  label(state, t);
}
void bm_segment(benchmark::State& state) {
  const topology& t = mesh(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(segment_paper(t));
  label(state, t);
}

void bm_segment_merge_tree(benchmark::State& state) {
  const topology& t = mesh(static_cast<int>(state.range(0)));
  const merge_tree_segmenter seg;
  for (auto _ : state) benchmark::DoNotOptimize(seg(t));
  label(state, t);
}

// The merge tree with other options than the default's, beside it (BENCHMARK_CAPTURE below).
template <class Change>
void bm_segment_merge_tree_as(benchmark::State& state, Change change) {
  const topology& t = mesh(static_cast<int>(state.range(0)));
  merge_tree_segmenter seg;
  change(seg.opt);
  for (auto _ : state) benchmark::DoNotOptimize(seg(t));
  label(state, t);
}

}  // namespace

BENCHMARK(bm_protrusion)->Arg(2)->Arg(8)->Arg(28)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_salient)->Arg(2)->Arg(8)->Arg(28)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_core)->Arg(2)->Arg(8)->Arg(28)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_boundary)->Arg(2)->Arg(8)->Arg(28)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_refine)->Arg(2)->Arg(8)->Arg(28)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_segment)->Arg(2)->Arg(8)->Arg(28)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_segment_merge_tree)->Arg(2)->Arg(7)->Arg(8)->Arg(28)->Unit(benchmark::kMillisecond);
// The previous cut: 16 levels from the saddle to the tip, the narrowest one above the jump
// (the default: levels at the body's size, the bisected base).
BENCHMARK_CAPTURE(bm_segment_merge_tree_as, narrowest,
                  [](auto& o) { o.step = 0, o.narrowest = true; })
    ->Arg(2)->Arg(8)->Arg(28)->Unit(benchmark::kMillisecond);
// Without the blade rule (the previous default); on the fish (7k vertices) the rule cuts the
// tail at its fluke's neck, elsewhere it only checks.
BENCHMARK_CAPTURE(bm_segment_merge_tree_as, no_blades, [](auto& o) { o.blade = 0; })
    ->Arg(2)->Arg(7)->Arg(8)->Arg(28)->Unit(benchmark::kMillisecond);
// Without the crease rule (the previous default); on the fish (7k vertices) it keeps the
// head in the body.
BENCHMARK_CAPTURE(bm_segment_merge_tree_as, no_crease, [](auto& o) { o.crease = 0; })
    ->Arg(2)->Arg(7)->Arg(8)->Arg(28)->Unit(benchmark::kMillisecond);
// Without the thin-wall rule and the handles (an earlier default).
BENCHMARK_CAPTURE(bm_segment_merge_tree_as, previous,
                  [](auto& o) { o.wall = 0, o.handles = 0; })
    ->Arg(2)->Arg(8)->Arg(28)->Unit(benchmark::kMillisecond);
// The minimum cut on the mesh's own angles (the default before the smoothed ones,
// mesh/smoothed_dihedrals.hpp).
BENCHMARK_CAPTURE(bm_segment_merge_tree_as, mesh_angles,
                  [](auto& o) { o.katz_tal.smoothing = 0; })
    ->Arg(2)->Arg(8)->Arg(28)->Unit(benchmark::kMillisecond);
