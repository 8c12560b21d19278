// arges/segmentation/merge_tree/cut.ipp: the definitions of cut.hpp. Included by cut.hpp
// when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "arges/geodesic/iso_contour.hpp"
#include "arges/segmentation/boundary.hpp"
#include "arges/segmentation/core.hpp"
#include "arges/segmentation/merge_tree/cut.hpp"

namespace arges::merge_tree {

ARGES_INLINE void cut::operator()(state& st) const {
  if (opt.cut == limb_cut::paper) return detail::paper_stages(st);
  st.ensure_regions();
  const auto& pf = st.s.pf;
  detail::sweep w;
  for (std::size_t g = 0; g < st.region_branch.size(); ++g) {
    const double high = pf[st.s.salient.representatives[g]];
    const double low = pf[st.meet[st.region_branch[g]]];
    double level = low;
    if (opt.cut == limb_cut::jump && (opt.step > 0 || opt.steps > 1) && high > low)
      level = detail::cut_level(st, opt, static_cast<int>(g), low, high, w);
    st.s.boundaries.push_back(detail::limb_boundary(st, static_cast<int>(g), low, level));
  }
  st.lap("cut");
}

namespace detail {

// The levels: `steps` of them from the saddle to the tip, or, with `step`, levels `step` times
// the body's size apart from the saddle up, which do not move when the tip does (a hole there
// lowers it). Level 0 is the region's own border, where the isoline leaves its faces.
ARGES_INLINE void sweep_region(const state& st, const cut::options& opt, int g, double low,
                               double high, sweep& out) {
  const auto& t = st.t;
  const auto& pf = st.s.pf;
  out.low = low;
  out.count = opt.steps;
  out.step = (high - low) / out.count;
  if (opt.step > 0 && st.floor_pf > 0) {
    out.step = opt.step * st.floor_pf;
    out.count = static_cast<int>(std::clamp(std::ceil((high - low) / out.step), 2.0, 4096.0));
  }
  out.perimeter.assign(static_cast<std::size_t>(out.count), 0.0);
  out.faces.clear();
  for (std::size_t f = 0; f < t.face_count(); ++f) {
    const auto& q = t.faces[f];
    const auto& r = st.region_of;
    if (r[q[0]] != g || r[q[1]] != g || r[q[2]] != g) continue;
    out.faces.push_back(static_cast<index_t>(f));
    const double lo = std::min({pf[q[0]], pf[q[1]], pf[q[2]]});
    const double hi = std::max({pf[q[0]], pf[q[1]], pf[q[2]]});
    const int k0 = std::max(0, static_cast<int>(std::ceil((lo - low) / out.step)));
    const int k1 = std::min(out.count - 1, static_cast<int>(std::floor((hi - low) / out.step)));
    for (int k = k0; k <= k1; ++k)
      out.perimeter[k] += iso_segment_length(t, q, pf, low + k * out.step);
  }
  out.last = std::min(out.count - 1,
                      static_cast<int>(std::floor(opt.search_fraction * (high - low) / out.step)));
}

ARGES_INLINE int jump_level(const sweep& w, const cut::options& opt) {
  const int window = std::max(1, opt.window);
  int best = -1;
  double best_ratio = opt.min_ratio;
  for (int k = 1 + window; k <= w.last; ++k) {
    if (!(w.perimeter[k] > 0)) continue;
    const double ratio = w.perimeter[k - window] / w.perimeter[k];
    if (ratio >= best_ratio) {
      best_ratio = ratio;
      best = k;
    }
  }
  return best;
}

// The narrowest level from the jump up over the lower `blade_reach` of the sweep, below a
// section `blade` times as long whose loops (in the region alone: pf elsewhere lowered to the
// region's floor) are flat, their aspects (iso_contour.hpp, loop_aspect) weighted by length.
ARGES_INLINE std::optional<double> blade_neck(const state& st, const sweep& w,
                                              const cut::options& opt, int g, int best) {
  const auto& p = w.perimeter;
  const int reach = std::min(w.count - 1, static_cast<int>(std::ceil(opt.blade_reach * w.count)));
  int neck = -1, widest = -1;
  for (int k = std::max(1, best); k < reach; ++k)
    if (p[k] > 0 && (neck < 0 || p[k] < p[neck])) neck = k;
  for (int k = neck + 1; neck > 0 && k < w.count; ++k)
    if (widest < 0 || p[k] > p[widest]) widest = k;
  if (!(widest > 0 && p[widest] >= opt.blade * p[neck])) return std::nullopt;
  std::vector<double> field(st.s.pf.begin(), st.s.pf.end());
  for (std::size_t v = 0; v < field.size(); ++v)
    if (st.region_of[v] != g) field[v] = w.low;
  double length = 0, weighted = 0;
  for (const auto& loop : iso_contours(st.t, field, w.low + widest * w.step)) {
    length += loop.perimeter;
    weighted += loop.perimeter * loop_aspect(loop);
  }
  if (length > 0 && weighted < opt.blade_aspect * length) return w.low + neck * w.step;
  return std::nullopt;
}

// The section narrows between the wide level best - window and best, to the limb's own
// section (the least there); the base is the lowest level whose section is at most
// `base_tolerance` times the limb's, on the grid and then by bisection between two levels.
ARGES_INLINE double limb_base(const state& st, const sweep& w, const cut::options& opt, int best) {
  const auto& p = w.perimeter;
  const int window = std::max(1, opt.window);
  double limb = p[best];
  for (int k = best - window + 1; k < best; ++k)
    if (p[k] > 0) limb = std::min(limb, p[k]);
  const auto narrow = [&](double x) { return x > 0 && x <= opt.base_tolerance * limb; };
  int j = best - window + 1;
  while (j < best && !narrow(p[j])) ++j;
  double wide = w.low + (j - 1) * w.step, base = w.low + j * w.step;
  for (int i = 0; i < 10; ++i) {
    const double mid = 0.5 * (wide + base);
    double x = 0;
    for (index_t f : w.faces) x += iso_segment_length(st.t, st.t.faces[f], st.s.pf, mid);
    (narrow(x) ? base : wide) = mid;
  }
  return base;
}

ARGES_INLINE double cut_level(const state& st, const cut::options& opt, int g, double low,
                              double high, sweep& w) {
  sweep_region(st, opt, g, low, high, w);
  int best = jump_level(w, opt);
  if (opt.blade > 0)
    if (const auto neck = blade_neck(st, w, opt, g, best)) return *neck;
  if (best < 0) return low;
  if (!opt.narrowest) return limb_base(st, w, opt, best);
  // Up to the narrowest level just above the jump, within the searched share.
  const auto& p = w.perimeter;
  while (best + 1 <= w.last && p[best + 1] > 0 && p[best + 1] < p[best]) ++best;
  return low + best * w.step;
}

// The loop that separates the limb from the rest: the rest of the mesh is the "core" whose
// side the loop's outside must hold. At the saddle: the region's own border, the loop just
// above the meeting level.
ARGES_INLINE partition_boundary limb_boundary(const state& st, int g, double low, double level) {
  const auto& pf = st.s.pf;
  const auto n = static_cast<index_t>(st.t.vertex_count());
  const index_t top = st.s.salient.representatives[g];
  const double high = pf[top];
  partition_boundary b;
  b.group = g;
  b.representative = b.source = top;
  b.level = high - level;
  b.distance.resize(n);
  for (index_t v = 0; v < n; ++v) b.distance[v] = high - pf[v];
  core_approximation rest;
  rest.in_core.resize(n);
  for (index_t v = 0; v < n; ++v) rest.in_core[v] = st.region_of[v] != g;
  if (level > low)
    if (auto loop = boundary::paper::separating_loop(st.t, rest, b.distance, b.level)) {
      b.contour = std::move(*loop);
      b.valid = b.jump_found = true;
    }
  if (!b.valid) {
    const double eps = 1e-9 * std::max(1.0, std::abs(high));
    b.level = high - low - eps;
    if (auto loop = boundary::paper::separating_loop(st.t, rest, b.distance, b.level)) {
      b.contour = std::move(*loop);
      b.valid = true;
    }
  }
  return b;
}

// An absorbed limb's maximum is a salient point of its elder's group (its refined source then
// lies below both); the core is eq. 2's sweep, kept at D_coremin when it finds no jump.
ARGES_INLINE void paper_stages(state& st) {
  auto& s = st.s;
  const auto& branches = st.branches;
  std::vector<int> group_of(branches.size(), -1);
  for (std::size_t g = 0; g < s.salient.points.size(); ++g)
    for (int i : st.limbs)
      if (branches[i].maximum == s.salient.points[g]) group_of[i] = static_cast<int>(g);
  for (int i : st.limbs) {
    if (group_of[i] >= 0) continue;
    int j = branches[i].into;  // absorbed: the group of the elder it joined, up the tree
    while (j >= 0 && group_of[j] < 0) j = branches[j].into;
    if (j < 0) continue;
    s.salient.points.push_back(branches[i].maximum);
    s.salient.group.push_back(group_of[j]);
  }
  s.core = core::paper{}(st.t, s.pf, s.salient);
  st.lap("core");
  boundary::paper sweep;
  sweep.opt.keep_without_jump = true;
  s.boundaries = sweep(st.t, s.pf, s.salient, s.core);
  st.lap("boundary");
  const std::vector<double> angles = st.katz.edge_angles(st.t);
  for (const auto& b : s.boundaries) s.refined.push_back(st.katz(st.t, b, angles));
  st.lap("refine");
  segmenter<>::assign_labels(st.t, s);
  st.lap("labels");
  st.done = true;
}

}  // namespace detail

}  // namespace arges::merge_tree
