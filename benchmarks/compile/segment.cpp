// The core's main path: a mesh segmented (benchmarks/compile_times).
#include <arges/arges.hpp>

int main(int argc, char**) {
  const arges::topology t;
  return argc > 1 ? static_cast<int>(arges::segment(t).protrusion_count()) : 0;
}
