// An attribute policy that gives the blocks of a query's lower bound (retrieval/block_sketch.hpp)
// as the wrong type: the concept `sketched_policy` rejects it, and a database of it does not
// compile (a policy that means to be sketched never falls back to a full scan unseen). Built
// twice by tests/CMakeLists.txt: as is it compiles; with ARGES_BREAK it must fail, naming the
// concept.
#include <arges/retrieval/block_sketch.hpp>

#include <cstdint>
#include <vector>

struct policy {
#ifdef ARGES_BREAK
  std::vector<int> sketch_blocks() const { return {0, 0, 1}; }
#else
  std::vector<std::uint32_t> sketch_blocks() const { return {0, 0, 1}; }
#endif
};

template <arges::sketched_policy P>
void use(const P&) {}

int main() { use(policy{}); }
