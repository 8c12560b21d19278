// Builds against arges as a user would, and checks one real result: an octahedron's area (and,
// with the cgal component, the same through CGAL's Surface_mesh; with the compiled library,
// the same read from an OFF file by the library's reader; with the core's compiled library,
// its volume from the library's part geometry).
#include <arges/arges.hpp>
#ifdef ARGES_CONSUMER_CGAL
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <arges/cgal/surface_mesh.hpp>
#endif
#ifdef ARGES_CONSUMER_COMPILED
#include <arges/cgal/io.hpp>
#include <filesystem>
#include <fstream>
#endif

#include <cmath>
#include <cstdio>
#include <vector>

int main() {
  arges::eigen_mesh m;
  m.V.resize(6, 3);
  m.V << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  m.F.resize(8, 3);
  m.F << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  const arges::topology t = arges::make_topology(m);
  const double expected = 8 * std::sqrt(3.0) / 2;  // eight equilateral triangles of side sqrt 2
  std::printf("octahedron area %.6f (expected %.6f)\n", t.area, expected);
  if (!(std::abs(t.area - expected) < 1e-12)) return 1;
#ifdef ARGES_CONSUMER_CGAL
  CGAL::Surface_mesh<CGAL::Epick::Point_3> sm;
  std::vector<CGAL::Surface_mesh<CGAL::Epick::Point_3>::Vertex_index> v;
  for (int i = 0; i < 6; ++i) v.push_back(sm.add_vertex({m.V(i, 0), m.V(i, 1), m.V(i, 2)}));
  for (int f = 0; f < 8; ++f) sm.add_face(v[m.F(f, 0)], v[m.F(f, 1)], v[m.F(f, 2)]);
  const double cgal_area = arges::make_topology(sm).area;
  std::printf("the same through CGAL's Surface_mesh %.6f\n", cgal_area);
  if (!(std::abs(cgal_area - expected) < 1e-12)) return 1;
#endif
#ifdef ARGES_CONSUMER_COMPILED
#ifndef ARGES_CGAL_COMPILED
#error "arges::cgal_compiled did not define ARGES_CGAL_COMPILED"
#endif
  const auto file = std::filesystem::temp_directory_path() / "arges_consumer_octahedron.off";
  {
    std::ofstream off(file);
    off << "OFF\n6 8 0\n";
    for (int i = 0; i < 6; ++i) off << m.V(i, 0) << ' ' << m.V(i, 1) << ' ' << m.V(i, 2) << '\n';
    for (int f = 0; f < 8; ++f)
      off << "3 " << m.F(f, 0) << ' ' << m.F(f, 1) << ' ' << m.F(f, 2) << '\n';
  }
  const double read_area = arges::read_topology(file).area;
  std::filesystem::remove(file);
  std::printf("the same read by the compiled library %.6f\n", read_area);
  if (!(std::abs(read_area - expected) < 1e-12)) return 1;
#endif
#ifdef ARGES_CONSUMER_CORE_COMPILED
#ifndef ARGES_COMPILED
#error "arges::compiled did not define ARGES_COMPILED"
#endif
  const std::vector<int> labels(8, 0);  // one part: the whole octahedron
  const double volume = arges::make_part_geometry(t, labels).object.moments.volume;
  std::printf("its volume by the core's compiled library %.6f (expected %.6f)\n", volume, 4 / 3.0);
  if (!(std::abs(volume - 4 / 3.0) < 1e-12)) return 1;
#endif
  return 0;
}
