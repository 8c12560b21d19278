// arges/segmentation/protrusion.ipp: the definitions of protrusion.hpp. Included by protrusion.hpp
// when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <algorithm>

#include "arges/segmentation/protrusion.hpp"

namespace arges {

ARGES_INLINE std::vector<double> protrusion::exact::operator()(const topology& t) const {
  const auto n = static_cast<index_t>(t.vertex_count());
  std::vector<double> pf(n, 0.0);
  // pf(v) = sum_p g(v, p) a(p) = sum_p g(p, v) a(p): row v of the symmetric distance matrix,
  // so each task computes its own vertices' values from their own searches.
  tbb::parallel_for(tbb::blocked_range<index_t>(0, n, 16),
                    [&](const tbb::blocked_range<index_t>& r) {
                      dijkstra_search<> search(t);
                      for (index_t v = r.begin(); v != r.end(); ++v) {
                        search.run(v);
                        double sum = 0;
                        for (index_t p = 0; p < n; ++p)
                          sum += search.distance(p) * t.vertex_areas[p];
                        pf[v] = sum;
                      }
                    });
  return pf;
}

ARGES_INLINE std::vector<double> protrusion::sampled::operator()(const topology& t) const {
  const auto n = static_cast<index_t>(t.vertex_count());
  const int b_count = std::clamp(opt.base_vertices, 1, static_cast<int>(n));
  const Eigen::Vector3d c = t.centroid();
  index_t base = 0;
  for (index_t v = 1; v < n; ++v)
    if ((t.positions[v] - c).squaredNorm() > (t.positions[base] - c).squaredNorm()) base = v;

  std::vector<double> nearest(n, unreached);  // distance to the closest base so far
  std::vector<int> cell(n, -1);               // which base that is
  std::vector<std::vector<double>> field;     // field[b][v] = g(base b, v)
  field.reserve(b_count);
  dijkstra_search<> search(t);
  for (int b = 0; b < b_count; ++b) {
    search.run(base);
    field.push_back(search.distances());
    const auto& d = field.back();
    index_t next = 0;
    for (index_t v = 0; v < n; ++v) {
      if (d[v] < nearest[v]) {
        nearest[v] = d[v];
        cell[v] = b;
      }
      if (nearest[v] > nearest[next]) next = v;
    }
    base = next;
  }
  std::vector<double> weight(b_count, 0.0);
  for (index_t v = 0; v < n; ++v) weight[cell[v]] += t.vertex_areas[v];
  std::vector<double> pf(n, 0.0);
  for (int b = 0; b < b_count; ++b)
    for (index_t v = 0; v < n; ++v) pf[v] += weight[b] * field[b][v];
  return pf;
}

}  // namespace arges
