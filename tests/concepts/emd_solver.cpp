// A solver without a workspace type: emd() rejects it by the concept `emd_solver`, at the
// call. Built twice by tests/CMakeLists.txt: as is it compiles; with ARGES_BREAK it must fail,
// naming the concept.
#include <arges/emd/emd.hpp>

#include <array>
#include <vector>

struct solver {
#ifndef ARGES_BREAK
  struct workspace {};
#endif
  template <class W>
  void solve(const arges::transport_problem&, W&, arges::emd_result&) const {}
};

double use(const arges::signature<std::array<double, 2>>& a) {
  const auto d = [](const std::array<double, 2>& x, const std::array<double, 2>& y) {
    return x[0] - y[0];
  };
  return arges::emd(a, a, d, solver{}).distance;
}
