// The one include of the core with an empty main (benchmarks/compile_times).
#include <arges/arges.hpp>

int main() {}
