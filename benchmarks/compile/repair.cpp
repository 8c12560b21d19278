// The repair on CGAL's Polygon Mesh Processing (benchmarks/compile_times).
#include <arges/cgal/repair.hpp>

int main(int argc, char** argv) {
  return argc > 1 ? static_cast<int>(arges::read_repaired(argv[1]).report.changed) : 0;
}
