// Benchmarks of the foundation: topology build, one Dijkstra search, and the
// protrusion function (exact and sampled), on geodesic spheres of about 2k, 10k and 50k
// vertices. Targets: make_topology under 50 ms (a fresh build, bm_make_topology) and
// protrusion::sampled under 1 s on one core, both at 50k vertices.
//
// The meshes are class-I geodesic spheres (each icosahedron face cut into n^2 triangles,
// 10 n^2 + 2 vertices) rather than creatures (cgal/generate/creature.hpp): this target links the
// core only, and none of the measured stages depends on the shape beyond the vertex count and the
// valence, which is 6 almost everywhere on both.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <arges/arges.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

namespace {

using namespace arges;

// The geodesic sphere of frequency n: 10 n^2 + 2 vertices, 20 n^2 faces, outward.
eigen_mesh geodesic_sphere(int n) {
  const double p = (1 + std::sqrt(5.0)) / 2;
  const std::array<Eigen::Vector3d, 12> ico = {{{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0},
                                                {0, -1, p}, {0, 1, p}, {0, -1, -p}, {0, 1, -p},
                                                {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}}};
  const std::array<std::array<int, 3>, 20> faces = {
      {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
       {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
       {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}}};
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> tris;
  // A lattice point is a combination of the icosahedron's corners with integer weights summing
  // to n; keyed by its (corner, weight) pairs sorted by corner, so faces share their edges.
  std::map<std::array<int, 6>, int> index;
  for (const auto& f : faces) {
    auto vertex = [&](int i, int j) {
      std::array<std::pair<int, int>, 3> w = {{{f[0], n - i - j}, {f[1], i}, {f[2], j}}};
      std::sort(w.begin(), w.end());
      std::array<int, 6> key{};
      int k = 0;
      for (const auto& [corner, weight] : w)
        if (weight > 0) {
          key[k++] = corner;
          key[k++] = weight;
        }
      for (; k < 6; ++k) key[k] = -1;
      const auto [it, fresh] = index.try_emplace(key, static_cast<int>(points.size()));
      if (fresh)
        points.push_back((ico[f[0]] * (n - i - j) + ico[f[1]] * i + ico[f[2]] * j).normalized());
      return it->second;
    };
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        tris.push_back({vertex(i, j), vertex(i + 1, j), vertex(i, j + 1)});
        if (i + j + 1 < n)
          tris.push_back({vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
      }
  }
  eigen_mesh m;
  m.V.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t v = 0; v < points.size(); ++v)
    m.V.row(static_cast<Eigen::Index>(v)) = points[v].transpose();
  m.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t f = 0; f < tris.size(); ++f)
    m.F.row(static_cast<Eigen::Index>(f)) << tris[f][0], tris[f][1], tris[f][2];
  return m;
}

// Frequencies giving 1,962, 10,242 and 50,412 vertices, built once each.
int frequency(std::int64_t vertices) {
  return vertices <= 2000 ? 14 : vertices <= 10000 ? 32 : 71;
}
const eigen_mesh& mesh_of(std::int64_t vertices) {
  static std::map<std::int64_t, eigen_mesh> cache;
  auto it = cache.find(vertices);
  if (it == cache.end()) it = cache.emplace(vertices, geodesic_sphere(frequency(vertices))).first;
  return it->second;
}
const topology& topology_of(std::int64_t vertices) {
  static std::map<std::int64_t, topology> cache;
  auto it = cache.find(vertices);
  if (it == cache.end()) it = cache.emplace(vertices, make_topology(mesh_of(vertices))).first;
  return it->second;
}

// A fresh topology per iteration, as `make_topology(mesh)` is used: the target's case. Its
// arrays are freed at the end of each iteration and returned to the system, so every build
// also pays for faulting its memory in again: in huge pages for the arrays of 1 MiB and more
// (mesh/huge_page_allocator.hpp), in 4 KiB pages below.
void bm_make_topology(benchmark::State& state) {
  const eigen_mesh& m = mesh_of(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(make_topology(m));
  state.counters["vertices"] = static_cast<double>(m.V.rows());
}
BENCHMARK(bm_make_topology)->Arg(2000)->Arg(10000)->Arg(50000)->Unit(benchmark::kMillisecond);

// One topology rebuilt in place, as a loop over many meshes does: the computation alone.
void bm_make_topology_reuse(benchmark::State& state) {
  const eigen_mesh& m = mesh_of(state.range(0));
  topology t;
  for (auto _ : state) {
    make_topology(m, t);
    benchmark::DoNotOptimize(t.area);
  }
  state.counters["vertices"] = static_cast<double>(m.V.rows());
}
BENCHMARK(bm_make_topology_reuse)
    ->Arg(2000)
    ->Arg(10000)
    ->Arg(50000)
    ->Unit(benchmark::kMillisecond);

void bm_dijkstra(benchmark::State& state) {
  const topology& t = topology_of(state.range(0));
  dijkstra_search<> search(t);
  for (auto _ : state) {
    search.run(0);
    benchmark::DoNotOptimize(search.distance(static_cast<index_t>(t.vertex_count() - 1)));
  }
  state.counters["vertices"] = static_cast<double>(t.vertex_count());
}
BENCHMARK(bm_dijkstra)->Arg(2000)->Arg(10000)->Arg(50000)->Unit(benchmark::kMillisecond);

// One core, like the sampled policy, so the two compare per core.
void bm_pf_exact(benchmark::State& state) {
  const topology& t = topology_of(state.range(0));
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  for (auto _ : state) benchmark::DoNotOptimize(protrusion::exact{}(t));
  state.counters["vertices"] = static_cast<double>(t.vertex_count());
}
BENCHMARK(bm_pf_exact)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_pf_exact)->Arg(10000)->Iterations(1)->Unit(benchmark::kMillisecond);

void bm_pf_sampled(benchmark::State& state) {
  const topology& t = topology_of(state.range(0));
  const protrusion::sampled pf{{.base_vertices = static_cast<int>(state.range(1))}};
  for (auto _ : state) benchmark::DoNotOptimize(pf(t));
  state.counters["vertices"] = static_cast<double>(t.vertex_count());
}
BENCHMARK(bm_pf_sampled)
    ->ArgsProduct({{2000, 10000, 50000}, {64, 128}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
