// arges/segmentation/merge_tree/core_neck.ipp: the definitions of core_neck.hpp. Included by
// core_neck.hpp when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "arges/geodesic/iso_contour.hpp"
#include "arges/segmentation/merge_tree/core_neck.hpp"
#include "arges/segmentation/merge_tree/superlevel_branches.hpp"

namespace arges {

ARGES_INLINE std::optional<core_neck_cut> core_neck(const topology& t, std::span<const double> pf,
                                                    std::span<const char> in_part,
                                                    double min_persistence,
                                                    const core_neck_options& opt) {
  const auto n = static_cast<index_t>(t.vertex_count());
  const std::size_t nf = t.face_count();
  std::vector<char> in_core(n, 0);
  double core_area = 0;
  for (std::size_t f = 0; f < nf; ++f)
    if (!in_part[f]) {
      core_area += t.face_areas[f];
      for (index_t v : t.faces[f]) in_core[v] = 1;
    }
  if (!(core_area > 0)) return std::nullopt;
  // pf on the core; the other vertices below it, so that they join only after every meeting
  // inside the core.
  double low = std::numeric_limits<double>::infinity();
  for (index_t v = 0; v < n; ++v)
    if (in_core[v]) low = std::min(low, pf[v]);
  std::vector<double> f(pf.begin(), pf.end());
  for (index_t v = 0; v < n; ++v)
    if (!in_core[v]) f[v] = low - 1;
  std::vector<index_t> rank;
  const auto branches = superlevel_branches(t, f, &rank);
  int best = -1;
  for (std::size_t i = 1; i < branches.size(); ++i) {
    const auto& b = branches[i];
    if (!in_core[b.maximum] || b.saddle < 0 || !in_core[b.saddle]) continue;
    if (b.persistence >= min_persistence &&
        (best < 0 || b.persistence > branches[best].persistence))
      best = static_cast<int>(i);
  }
  if (best < 0) return std::nullopt;
  const auto& b = branches[best];
  // Its body: the core's vertices above the saddle reached from its maximum.
  std::vector<char> side(n, 0);
  std::vector<index_t> body;
  side[b.maximum] = 1;
  const auto claim = [&](index_t w) {
    if (side[w] || !in_core[w]) return false;
    side[w] = 1;
    return true;
  };
  superlevel_component(t, rank, b.maximum, rank[b.saddle], claim, body);
  // The neck: the level set at the saddle across the core's faces between the two bodies.
  const double c = f[b.saddle];
  double neck = 0, side_area = 0;
  std::vector<index_t> side_faces, rest_faces;
  for (std::size_t fi = 0; fi < nf; ++fi) {
    if (in_part[fi]) continue;
    const auto& q = t.faces[fi];
    const int inside = side[q[0]] + side[q[1]] + side[q[2]];
    (inside >= 2 ? side_faces : rest_faces).push_back(static_cast<index_t>(fi));
    if (inside >= 2) side_area += t.face_areas[fi];
    if (inside == 1 || inside == 2) neck += iso_segment_length(t, q, f, c);
  }
  const double smaller = std::min(side_area, core_area - side_area);
  if (!(smaller >= opt.balance * core_area) || !(neck < opt.ratio * std::sqrt(smaller)))
    return std::nullopt;
  if (opt.narrowing > 0) {
    // The body's own sections, at levels between the saddle and its maximum: a neck is
    // narrower than the body it holds (a board's middle is as wide as the board).
    constexpr int levels = 8;
    std::array<double, levels> section{};
    const double top = f[b.maximum];
    for (index_t fi : side_faces) {
      const auto& q = t.faces[fi];
      if (!(side[q[0]] && side[q[1]] && side[q[2]])) continue;
      for (int k = 1; k < levels; ++k)
        section[k] += iso_segment_length(t, q, f, c + (top - c) * k / levels);
    }
    if (!(neck <= opt.narrowing * *std::max_element(section.begin(), section.end())))
      return std::nullopt;
  }
  core_neck_cut cut;
  cut.faces = side_area <= core_area - side_area ? std::move(side_faces) : std::move(rest_faces);
  cut.maximum = t.faces[cut.faces.front()][0];  // the highest pf of the smaller body
  for (index_t fi : cut.faces)
    for (index_t v : t.faces[fi])
      if (pf[v] > pf[cut.maximum]) cut.maximum = v;
  return cut;
}

}  // namespace arges
