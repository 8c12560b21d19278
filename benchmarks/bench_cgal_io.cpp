// benchmarks/bench_cgal_io.cpp: reading an OFF file through CGAL, and the repair stage.
//
// Inputs: a level-6 icosphere (40,962 vertices, 81,920 faces) written as OFF with 17 digits,
// about three times the faces of a median PSB mesh; for repair, the same sphere valid (the
// pass-through check) and with its northern half flipped. Reference: the PSB reads
// at about 1.4 us per face of CPU time.
//
// Holes: the time the hole repair adds to a mesh, holed against closed, on a
// level-5 icosphere (20,480 faces, about a median PSB mesh) and on a generated creature with
// 5 limbs (about 12,000 faces), each with 4 seeded geodesic holes of 6 to 60 boundary edges
// (generate/holes.hpp, at most 2 % of the area each: four of 2.5 % make patches above the 10 %
// limit on the creature); closed, `repair` only validates.
//
// Reading a valid mesh: `read_repaired` as the tool calls it, today's path (CGAL's
// OFF reader to a polygon soup, copied, triangulated, validated) beside the one-pass parser
// (one parse, one validation), on the sphere and, when ARGES_PSB_DIR is set, on PSB mesh 305
// (27.8k vertices) with the paper's segmentation of the same mesh for scale.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <CGAL/IO/OFF.h>
#include <arges/cgal/generate/creature.hpp>
#include <arges/cgal/io.hpp>
#include <arges/cgal/repair.hpp>
#include <arges/generate/holes.hpp>
#include <arges/segmentation/segment.hpp>
#include <arges/segmentation/segmenter.hpp>
#include <cstdlib>
#include <filesystem>

#include "shapes.hpp"

namespace {

const arges::eigen_mesh& sphere() {
  static const arges::eigen_mesh m = arges::test::icosphere(6);
  return m;
}

// The sphere as an OFF file in the temporary folder, written once, removed at exit.
struct sphere_off {
  std::filesystem::path path;
  sphere_off() {
    path = std::filesystem::temp_directory_path() /
           ("arges_bench_cgal_io_" + std::to_string(::getpid()) + ".off");
    const auto& m = sphere();
    arges::polygon_soup s;
    for (Eigen::Index v = 0; v < m.V.rows(); ++v)
      s.points.emplace_back(m.V(v, 0), m.V(v, 1), m.V(v, 2));
    for (Eigen::Index f = 0; f < m.F.rows(); ++f)
      s.polygons.push_back({static_cast<std::size_t>(m.F(f, 0)),
                            static_cast<std::size_t>(m.F(f, 1)),
                            static_cast<std::size_t>(m.F(f, 2))});
    CGAL::IO::write_OFF(path.string(), s.points, s.polygons,
                        CGAL::parameters::stream_precision(17));
  }
  ~sphere_off() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
};

const std::filesystem::path& sphere_file() {
  static const sphere_off file;
  return file.path;
}

void read_mesh_off(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(arges::read_mesh(sphere_file()));
  state.SetItemsProcessed(state.iterations() * sphere().F.rows());
}
BENCHMARK(read_mesh_off)->Unit(benchmark::kMillisecond);

void read_topology_off(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(arges::read_topology(sphere_file()));
  state.SetItemsProcessed(state.iterations() * sphere().F.rows());
}
BENCHMARK(read_topology_off)->Unit(benchmark::kMillisecond);

void repair_valid(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(arges::repair(sphere()));
}
BENCHMARK(repair_valid)->Unit(benchmark::kMillisecond);

void repair_half_flipped(benchmark::State& state) {
  arges::eigen_mesh m = sphere();
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (m.V(m.F(f, 0), 2) + m.V(m.F(f, 1), 2) + m.V(m.F(f, 2), 2) > 0)
      std::swap(m.F(f, 1), m.F(f, 2));
  for (auto _ : state) benchmark::DoNotOptimize(arges::repair(m));
}
BENCHMARK(repair_half_flipped)->Unit(benchmark::kMillisecond);

// The general path: the soup reader (include/arges/io/; CGAL's OFF reader before, whence
// the name), then repair of the soup.
arges::repaired_mesh read_through_soup(const std::filesystem::path& p) {
  return arges::repair(arges::read_polygon_soup(p));
}

std::filesystem::path psb_305() {
  const char* dir = std::getenv("ARGES_PSB_DIR");
  if (!dir || !*dir) return {};
  return std::filesystem::path(dir) / "off" / "305.off";
}

void read_repaired_cgal_path(benchmark::State& state) {
  const auto p = state.range(0) == 0 ? sphere_file() : psb_305();
  if (p.empty()) return state.SkipWithError("ARGES_PSB_DIR is not set");
  for (auto _ : state) benchmark::DoNotOptimize(read_through_soup(p));
}
BENCHMARK(read_repaired_cgal_path)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void read_repaired_one_pass(benchmark::State& state) {
  const auto p = state.range(0) == 0 ? sphere_file() : psb_305();
  if (p.empty()) return state.SkipWithError("ARGES_PSB_DIR is not set");
  for (auto _ : state) benchmark::DoNotOptimize(arges::read_repaired(p));
}
BENCHMARK(read_repaired_one_pass)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void segment_after_reading(benchmark::State& state) {
  const auto p = state.range(0) == 0 ? sphere_file() : psb_305();
  if (p.empty()) return state.SkipWithError("ARGES_PSB_DIR is not set");
  const arges::topology t = arges::read_topology(p);
  for (auto _ : state) benchmark::DoNotOptimize(arges::segment_paper(t));
}
BENCHMARK(segment_after_reading)->Arg(1)->Unit(benchmark::kMillisecond);

// The closed mesh of a shape, and the same with 4 holes.
struct closed_and_holed {
  arges::eigen_mesh closed, holed;
  std::size_t holes = 0;
  explicit closed_and_holed(arges::eigen_mesh m) : closed(std::move(m)) {
    const arges::topology t = arges::make_topology(closed);
    const arges::holed_mesh h =
        arges::cut_holes(t, {.seed = 11, .min_holes = 4, .max_holes = 4,
                             .max_area_fraction = 0.02});
    holed = h.mesh;
    holes = h.holes.size();
  }
};

const closed_and_holed& shape(int which) {
  static const closed_and_holed sphere5(arges::test::icosphere(5));
  static const closed_and_holed animal([] {
    arges::creature_options o;
    o.limbs = 5;
    o.vertices = 6000;
    return arges::make_creature(o).mesh;
  }());
  return which == 0 ? sphere5 : animal;
}

void repair_closed(benchmark::State& state) {
  const auto& s = shape(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(arges::repair(s.closed));
  state.counters["faces"] = static_cast<double>(s.closed.F.rows());
}
BENCHMARK(repair_closed)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void repair_holed(benchmark::State& state) {
  const auto& s = shape(static_cast<int>(state.range(0)));
  std::size_t filled = 0;
  for (auto _ : state) {
    const arges::repaired_mesh r = arges::repair(s.holed);
    filled = r.report.holes_filled;
    benchmark::DoNotOptimize(r);
  }
  state.counters["faces"] = static_cast<double>(s.holed.F.rows());
  state.counters["holes"] = static_cast<double>(s.holes);
  state.counters["filled"] = static_cast<double>(filled);
  if (filled != s.holes) state.SkipWithError("a hole was not filled");
}
BENCHMARK(repair_holed)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
