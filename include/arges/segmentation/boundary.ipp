// arges/segmentation/boundary.ipp: the definitions of boundary.hpp. Included by boundary.hpp when
// header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include "arges/segmentation/boundary.hpp"

namespace arges {

ARGES_INLINE std::vector<partition_boundary> boundary::paper::operator()(
    const topology& t, std::span<const double> pf, const salient_points& s,
    const core_approximation& c) const {
  protrusion_cost cost{pf, opt.delta, t.mean_edge_length, 0};
  for (std::size_t e = 0; e < t.edge_count(); ++e)
    cost.avg_prot += std::abs(pf[t.edge_vertices[e][0]] - pf[t.edge_vertices[e][1]]);
  cost.avg_prot /= static_cast<double>(t.edge_count());
  if (!(cost.avg_prot > 0)) cost.avg_prot = 1;  // a constant pf: eq. 2 is then edge length

  std::vector<partition_boundary> out;
  dijkstra_search<> geodesic(t);
  dijkstra_search<protrusion_cost> search(t, cost);
  for (std::size_t g = 0; g < s.group_count(); ++g) {
    partition_boundary b;
    b.group = static_cast<int>(g);
    b.representative = s.representatives[g];
    b.source = refined_source(pf, s, g, geodesic);
    search.run(b.source);
    b.distance = search.distances();
    sweep(t, c, b);
    out.push_back(std::move(b));
  }
  return out;
}

ARGES_INLINE void boundary::paper::sweep(const topology& t, const core_approximation& c,
                                         partition_boundary& b) const {
  const auto n = static_cast<index_t>(t.vertex_count());
  const auto& d = b.distance;
  if (c.in_core[b.source]) return;  // a protrusion that starts in the core has no boundary
  b.d_coremin = unreached;
  for (index_t v = 0; v < n; ++v)
    if (c.in_core[v]) b.d_coremin = std::min(b.d_coremin, d[v]);
  if (!(b.d_coremin > 0) || b.d_coremin == unreached) return;

  std::vector<contour_loop> chosen;
  for (int i = 0; i <= opt.steps; ++i) {
    const double level =
        b.d_coremin * (1 - opt.d1 + (opt.d1 + opt.d2) * i / static_cast<double>(opt.steps));
    auto loop = separating_loop(t, c, d, level);
    if (!loop) continue;
    b.levels.push_back(level);
    b.perimeters.push_back(loop->perimeter);
    chosen.push_back(std::move(*loop));
  }
  if (chosen.empty()) return;
  for (std::size_t i = 1; i < chosen.size(); ++i)
    if (b.perimeters[i] > opt.r_max * b.perimeters[i - 1]) {
      b.jump_found = b.valid = true;
      b.level = b.levels[i - 1];
      b.contour = std::move(chosen[i - 1]);
      if (i == 1 && opt.extend_below) descend(t, c, b);
      return;
    }
  if (!opt.keep_without_jump) return;
  if (auto loop = separating_loop(t, c, d, b.d_coremin)) {
    b.valid = true;
    b.level = b.d_coremin;
    b.contour = std::move(*loop);
  }
}

ARGES_INLINE void boundary::paper::descend(const topology& t, const core_approximation& c,
                                           partition_boundary& b) const {
  const double step = b.d_coremin * (opt.d1 + opt.d2) / static_cast<double>(opt.steps);
  while (b.level - step > step) {
    auto lower = separating_loop(t, c, b.distance, b.level - step);
    if (!lower || b.contour.perimeter <= opt.r_max * lower->perimeter) return;
    b.level -= step;
    b.levels.insert(b.levels.begin(), b.level);
    b.perimeters.insert(b.perimeters.begin(), lower->perimeter);
    b.contour = std::move(*lower);
  }
}

ARGES_INLINE index_t boundary::paper::refined_source(std::span<const double> pf,
                                                     const salient_points& s, std::size_t g,
                                                     dijkstra_search<>& geodesic) {
  const index_t rep = s.representatives[g];
  geodesic.run(rep);
  index_t best = rep;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (s.group[i] != static_cast<int>(g)) continue;
    for (index_t v = s.points[i]; v != -1; v = geodesic.predecessor(v))
      if (pf[v] < pf[best] || (pf[v] == pf[best] && v < best)) best = v;
  }
  return best;
}

ARGES_INLINE std::optional<contour_loop> boundary::paper::separating_loop(
    const topology& t, const core_approximation& c, std::span<const double> d, double level) {
  auto loops = iso_contours(t, d, level);
  if (loops.empty()) return std::nullopt;
  if (loops.size() == 1) return std::move(loops[0]);
  const auto n = static_cast<index_t>(t.vertex_count());
  // Components of the outer side, and their core vertex counts.
  std::vector<int> comp(n, -1);
  std::vector<std::size_t> core_count;
  std::vector<index_t> stack;
  for (index_t v0 = 0; v0 < n; ++v0) {
    if (d[v0] < level || comp[v0] >= 0) continue;
    const int id = static_cast<int>(core_count.size());
    core_count.push_back(0);
    comp[v0] = id;
    stack.assign(1, v0);
    while (!stack.empty()) {
      const index_t u = stack.back();
      stack.pop_back();
      core_count[id] += c.in_core[u] ? 1 : 0;
      for (index_t s = t.vertex_offsets[u]; s < t.vertex_offsets[u + 1]; ++s) {
        const index_t w = t.neighbors[s];
        if (d[w] >= level && comp[w] < 0) {
          comp[w] = id;
          stack.push_back(w);
        }
      }
    }
  }
  std::size_t best = 0, best_core = 0;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const auto [a, b] = t.edge_vertices[loops[i].edges[0]];
    const std::size_t cc = core_count[comp[d[a] >= level ? a : b]];
    if (cc > best_core || (cc == best_core && loops[i].perimeter > loops[best].perimeter)) {
      best = i;
      best_core = cc;
    }
  }
  return std::move(loops[best]);
}

}  // namespace arges
