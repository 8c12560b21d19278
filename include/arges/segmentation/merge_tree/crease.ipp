// arges/segmentation/merge_tree/crease.ipp: the definitions of crease.hpp. Included by
// crease.hpp when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <cmath>
#include <span>
#include <vector>

#include "arges/mesh/smoothed_dihedrals.hpp"
#include "arges/segmentation/merge_tree/crease.hpp"
#include "arges/segmentation/merge_tree/cut_crease.hpp"

namespace arges::merge_tree {

// The parts the labels drop stay dropped (one that was the body beside the others could be
// a part once a head joins the rest).
ARGES_INLINE void crease::operator()(state& st) const {
  auto& s = st.s;
  const auto& t = st.t;
  if (!opt.on() || s.refined.empty()) return;
  segmenter<>::assign_labels(t, s);
  std::vector<int> group_of(s.parts.size(), -1), owner(t.face_count(), -1);
  for (std::size_t g = 0; g < s.group_label.size(); ++g)
    if (s.group_label[g] > 0) group_of[s.group_label[g]] = static_cast<int>(g);
  for (std::size_t f = 0; f < t.face_count(); ++f) owner[f] = group_of[s.labels[f]];
  // The refinement's angles when they are the same smoothing.
  const std::vector<double> own = st.refine_angles && opt.crease_smoothing == st.katz.opt.smoothing
                                      ? std::vector<double>{}
                                      : smoothed_dihedrals(t, opt.crease_smoothing);
  const std::span<const double> turn = own.empty() ? std::span<const double>(st.angles) : own;
  const std::vector<int> merged = detail::crease_merged(st, opt, group_of, owner, turn);
  for (std::size_t g = 0; g < s.group_label.size(); ++g)
    if (s.group_label[g] <= 0) s.refined[g].valid = false;
  for (int g : merged) {
    s.refined[g].valid = false;
    auto& faces = s.body_limbs.emplace_back();
    for (std::size_t f = 0; f < t.face_count(); ++f)
      if (owner[f] == g) faces.push_back(static_cast<index_t>(f));
  }
  st.lap("crease");
}

namespace detail {

ARGES_INLINE std::vector<int> crease_merged(const state& st, const crease::options& opt,
                                            std::span<const int> group_of,
                                            std::span<const int> owner,
                                            std::span<const double> turn) {
  const double scale = std::sqrt(st.t.area);
  const double band = opt.crease_band * scale;
  std::vector<int> level_owner(st.t.face_count()), merged;
  for (std::size_t l = 1; l < group_of.size(); ++l) {
    const int g = group_of[l];
    if (g == st.neck_group) continue;
    const auto c = cut_crease(st.t, owner, g, turn, band);
    if (c.length >= opt.crease_length * scale && c.concavity < opt.crease &&
        !(g < static_cast<int>(st.region_branch.size()) &&
          crease_above(st, opt, g, turn, band, level_owner)))
      merged.push_back(g);
  }
  return merged;
}

// A thick limb cut at its saddle (a head on a short neck) may meet the body at a crease above
// its cut: level sets of its region, evenly spaced over the lower `crease_reach` of the sweep
// from the cut to the tip, are looked at as cuts too.
ARGES_INLINE bool crease_above(const state& st, const crease::options& opt, int g,
                               std::span<const double> turn, double band,
                               std::vector<int>& level_owner) {
  const auto& pf = st.s.pf;
  const double high = pf[st.s.salient.representatives[g]];
  const double cut = high - st.s.boundaries[g].level;
  for (int k = 1; k <= opt.crease_levels; ++k) {
    const double level = cut + opt.crease_reach * (high - cut) * k / opt.crease_levels;
    for (std::size_t f = 0; f < st.t.face_count(); ++f) {
      bool above = true;
      for (index_t v : st.t.faces[f]) above = above && st.region_of[v] == g && pf[v] > level;
      level_owner[f] = above ? 0 : -1;
    }
    if (cut_crease(st.t, level_owner, 0, turn, band).concavity >= opt.crease) return true;
  }
  return false;
}

}  // namespace detail

}  // namespace arges::merge_tree
