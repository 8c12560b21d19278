// Tests of the Surface_mesh adapter (include/arges/cgal/surface_mesh.hpp): CGAL's Surface_mesh
// models the mesh concept and gives the topology of the other models.
#include <doctest/doctest.h>

#include <arges/cgal/surface_mesh.hpp>
#include <arges/mesh/topology.hpp>
#include <cmath>

#include "shapes.hpp"

using namespace arges;
using surface_mesh = CGAL::Surface_mesh<cgal_point>;

static_assert(triangle_mesh<surface_mesh>);
static_assert(triangle_mesh<CGAL::Surface_mesh<CGAL::Epick::Point_3>>);

namespace {

template <class M>
M make_model(const eigen_mesh& m);
template <>
eigen_mesh make_model<eigen_mesh>(const eigen_mesh& m) {
  return m;
}
template <>
test::archetype_mesh make_model<test::archetype_mesh>(const eigen_mesh& m) {
  return test::to_archetype(m);
}
template <>
surface_mesh make_model<surface_mesh>(const eigen_mesh& m) {
  return to_surface_mesh(m);
}

}  // namespace

TEST_CASE_TEMPLATE("every mesh model gives the same topology and areas", M, eigen_mesh,
                   test::archetype_mesh, surface_mesh) {
  const eigen_mesh e = test::transformed(test::icosphere(2), 1.7);
  const M m = make_model<M>(e);
  const topology a = make_topology(e), b = make_topology(m);
  REQUIRE(b.positions.size() == a.positions.size());
  REQUIRE(b.faces.size() == a.faces.size());
  CHECK(b.faces == a.faces);
  CHECK(b.edge_vertices == a.edge_vertices);
  CHECK(b.face_neighbors == a.face_neighbors);
  CHECK(b.neighbors == a.neighbors);
  CHECK(b.area == doctest::Approx(a.area).epsilon(1e-14));
  for (std::size_t v = 0; v < a.vertex_areas.size(); ++v)
    CHECK(b.vertex_areas[v] == doctest::Approx(a.vertex_areas[v]).epsilon(1e-14));
  // The sphere of radius 1.7: the inscribed icosphere's area is a little below 4 pi r^2.
  CHECK(a.area < 4 * M_PI * 1.7 * 1.7);
  CHECK(a.area > 0.97 * 4 * M_PI * 1.7 * 1.7);
}
