// A mesh type without face(): make_topology rejects it by the concept `triangle_mesh`, at the
// call. Built twice by tests/CMakeLists.txt: as is it compiles (the archetype models the
// concept); with ARGES_BREAK it must fail, naming the concept.
#include <arges/mesh/topology.hpp>

struct mesh {
  std::size_t vertex_count() const { return 0; }
  std::size_t face_count() const { return 0; }
  Eigen::Vector3d position(std::size_t) const { return {}; }
#ifndef ARGES_BREAK
  std::array<std::size_t, 3> face(std::size_t) const { return {}; }
#endif
};

void use(const mesh& m) { (void)arges::make_topology(m); }
