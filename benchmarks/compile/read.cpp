// File input through CGAL's readers (benchmarks/compile_times).
#include <arges/cgal/io.hpp>

int main(int argc, char** argv) {
  return argc > 1 ? static_cast<int>(arges::read_topology(argv[1]).vertex_count()) : 0;
}
