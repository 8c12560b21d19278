// fuzz/mesh_reader.cpp: libFuzzer target of a mesh reader (arges/io/), the format fixed at
// compile time by ARGES_FUZZ_FORMAT (".off", ".obj", ".ply", ".stl"): one target per format.
// Any input either reads or throws an `invalid_mesh` with a short printable message; what
// reads has every index in range and every coordinate finite, and makes a topology or an
// `invalid_mesh`. OFF inputs that the one-pass parser takes must read the same by `parse_off`.
#include <arges/io/mesh_file.hpp>
#include <arges/mesh/topology.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

void check_message(const arges::invalid_mesh& e) {
  const std::string_view what = e.what();
  check(!what.empty() && what.size() < 1000);
  for (char c : what) check(c >= 0x20 && c < 0x7f);
}

// The triangles of `s` (polygons of 3 vertices) as an eigen_mesh, for the topology.
arges::eigen_mesh triangles_of(const arges::io::mesh_soup& s) {
  arges::eigen_mesh m;
  m.V.resize(static_cast<Eigen::Index>(s.points.size()), 3);
  for (std::size_t v = 0; v < s.points.size(); ++v)
    for (int k = 0; k < 3; ++k) m.V(static_cast<Eigen::Index>(v), k) = s.points[v][static_cast<std::size_t>(k)];
  Eigen::Index n = 0;
  for (const auto& p : s.polygons) n += p.size() == 3;
  m.F.resize(n, 3);
  n = 0;
  for (const auto& p : s.polygons)
    if (p.size() == 3) {
      for (int k = 0; k < 3; ++k) m.F(n, k) = static_cast<int>(p[static_cast<std::size_t>(k)]);
      ++n;
    }
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  arges::io::mesh_soup s;
  try {
    s = arges::io::parse_mesh(bytes, ARGES_FUZZ_FORMAT);
  } catch (const arges::invalid_mesh& e) {
    check_message(e);
    // The one-pass OFF path declines what the general reader refuses.
    if (std::string_view(ARGES_FUZZ_FORMAT) == ".off") check(!arges::io::parse_triangle_off(bytes));
    return 0;
  }
  check(!s.points.empty() && !s.polygons.empty());
  for (const auto& p : s.points)
    for (double x : p) check(std::isfinite(x));
  for (const auto& polygon : s.polygons)
    for (std::size_t i : polygon) check(i < s.points.size());
  if (std::string_view(ARGES_FUZZ_FORMAT) == ".off")
    if (const auto m = arges::io::parse_triangle_off(bytes)) {
      check(static_cast<std::size_t>(m->V.rows()) == s.points.size());
      check(static_cast<std::size_t>(m->F.rows()) == s.polygons.size());
      for (Eigen::Index f = 0; f < m->F.rows(); ++f)
        for (int k = 0; k < 3; ++k)
          check(s.polygons[static_cast<std::size_t>(f)].size() == 3 &&
                static_cast<std::size_t>(m->F(f, k)) ==
                    s.polygons[static_cast<std::size_t>(f)][static_cast<std::size_t>(k)]);
      for (Eigen::Index v = 0; v < m->V.rows(); ++v)
        for (int k = 0; k < 3; ++k)
          check(m->V(v, k) == s.points[static_cast<std::size_t>(v)][static_cast<std::size_t>(k)]);
    }
  try {
    (void)arges::make_topology(triangles_of(s));
  } catch (const arges::invalid_mesh& e) {
    check_message(e);
  }
  return 0;
}
