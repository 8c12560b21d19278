// A generated creature, CGAL's surface mesher (benchmarks/compile_times).
#include <arges/cgal/generate/creature.hpp>

int main(int argc, char**) {
  return argc > 1 ? static_cast<int>(arges::make_creature({}).labels.size()) : 0;
}
