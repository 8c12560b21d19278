// The dependency floor: what the core's dependencies cost to parse, for scale against
// arges_hpp.cpp (benchmarks/compile_times).
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <lemon/network_simplex.h>
#include <lemon/preflow.h>
#include <lemon/smart_graph.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

int main() {}
