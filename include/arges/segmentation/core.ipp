// arges/segmentation/core.ipp: the definitions of core.hpp. Included by core.hpp when header-only,
// by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <algorithm>
#include <numeric>

#include "arges/segmentation/core.hpp"

namespace arges {

ARGES_INLINE core_approximation core::paper::operator()(const topology& t,
                                                        std::span<const double> pf,
                                                        const salient_points& s) const {
  const auto n = static_cast<index_t>(t.vertex_count());
  core_approximation out;
  out.in_core.assign(n, 0);
  std::vector<char> on_path(n, 0);
  dijkstra_search<> search(t);
  const auto& reps = s.representatives;
  const auto mark = [&](index_t target) {
    for (index_t w = target; w != -1; w = search.predecessor(w)) on_path[w] = 1;
  };
  if (reps.empty()) {
    std::fill(out.in_core.begin(), out.in_core.end(), 1);
    out.pf_threshold = *std::max_element(pf.begin(), pf.end());
    return out;
  }
  if (reps.size() == 1) {
    search.run(reps[0]);
    mark(static_cast<index_t>(std::min_element(pf.begin(), pf.end()) - pf.begin()));
  }
  for (std::size_t i = 0; i + 1 < reps.size(); ++i) {
    search.run(reps[i]);
    for (std::size_t j = i + 1; j < reps.size(); ++j) mark(reps[j]);
  }
  for (index_t v = 0; v < n; ++v)
    if (on_path[v]) out.paths.push_back(v);

  std::vector<index_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](index_t a, index_t b) { return pf[a] < pf[b] || (pf[a] == pf[b] && a < b); });
  const auto wanted = static_cast<std::size_t>(
      std::ceil(opt.path_fraction * static_cast<double>(out.paths.size())));
  std::size_t have = 0;
  for (index_t v : order) {
    if (have >= wanted && have > 0) break;
    out.in_core[v] = 1;
    out.pf_threshold = pf[v];
    have += on_path[v];
  }
  return out;
}

}  // namespace arges
