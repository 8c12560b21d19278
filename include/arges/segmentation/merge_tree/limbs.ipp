// arges/segmentation/merge_tree/limbs.ipp: the definitions of limbs.hpp. Included by
// limbs.hpp when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

#include "arges/segmentation/merge_tree/limbs.hpp"

namespace arges::merge_tree {

ARGES_INLINE void limbs::operator()(state& st) const {
  st.branches = superlevel_branches(st.t, st.s.pf, &st.rank);
  const auto& branches = st.branches;
  st.range = branches.empty() ? 0 : branches[0].persistence;
  // Two scales: the body's, the least pf, and the range.
  st.floor_pf = st.range > 0 ? st.s.pf[branches[0].maximum] - st.range : 0;
  st.least = std::max(opt.persistence * st.range, opt.min_height * st.floor_pf);
  st.limbs = detail::limbs_above(st, st.least);
  if (st.limbs.size() <= 1 && opt.fallback > 0) {  // no limb besides the global maximum's
    st.least = std::max(opt.fallback * st.range, opt.fallback_min_height * st.floor_pf);
    st.limbs = detail::limbs_above(st, st.least);
  }
  detail::find_meetings(st, opt);
  if (!opt.nested) detail::absorb_into_elders(st);
  st.set_salient();
  st.lap("merge tree");
}

namespace detail {

ARGES_INLINE std::vector<int> limbs_above(const state& st, double threshold) {
  std::vector<int> found;
  for (std::size_t i = 0; i < st.branches.size(); ++i)
    if (st.range > 0 && st.branches[i].persistence >= threshold)
      found.push_back(static_cast<int>(i));
  return found;
}

// A limb's events: the persistent limbs that die into it and its own death, from the highest
// level down. Its part ends at its first event whose dying limb is not absorbed: a limb B is
// absorbed (an ear into its head) when its height pf(max B) - pf(saddle) is below `absorb`
// times the height of the limb above its next event. A stem (the first gap between two of
// the limb's events that is at least `stem` of the body's size and longer than every limb
// that died into it above the gap) makes those limbs digits of this one (a fluke's two lobes
// above the tail's stalk, the fingers of an arm): its part ends at the event below the stem.
ARGES_INLINE void find_meetings(state& st, const limbs::options& opt) {
  const auto& branches = st.branches;
  const auto& pf = st.s.pf;
  std::vector<std::vector<std::pair<index_t, int>>> events(branches.size());
  for (int i : st.limbs)
    if (const auto& b = branches[i]; b.saddle >= 0) {
      events[i].emplace_back(b.saddle, -1);
      events[b.into].emplace_back(b.saddle, i);
    }
  st.meet.assign(branches.size(), -1);
  for (int i : st.limbs) {
    auto& e = events[i];
    std::sort(e.begin(), e.end(), [&](const auto& x, const auto& y) {
      return st.rank[x.first] < st.rank[y.first] || (x.first == y.first && x.second < y.second);
    });
    const double top = pf[branches[i].maximum];
    const auto height = [&](std::size_t k) {
      return pf[branches[e[k].second].maximum] - pf[e[k].first];
    };
    std::size_t m = 0;
    for (; m < e.size() && e[m].second >= 0; ++m) {
      const double next = m + 1 < e.size() ? pf[e[m + 1].first] : st.floor_pf;
      if (!(height(m) < opt.absorb * (top - next))) break;
    }
    if (opt.stem > 0) {
      double tallest = 0;
      for (std::size_t k = 0; k + 1 < e.size() && e[k].second >= 0; ++k) {
        tallest = std::max(tallest, height(k));
        const double gap = pf[e[k].first] - pf[e[k + 1].first];
        if (gap >= opt.stem * st.floor_pf && tallest < gap) {
          m = std::max(m, k + 1);
          break;
        }
      }
    }
    if (m < e.size()) st.meet[i] = e[m].first;
  }
}

// An absorbed limb has no part of its own: its region is inside the region of the nearest
// elder that has one.
ARGES_INLINE void absorb_into_elders(state& st) {
  for (int i : st.limbs) {
    const auto& b = st.branches[i];
    int j = b.into;
    while (j >= 0 && st.meet[j] < 0 && st.branches[j].into >= 0) j = st.branches[j].into;
    if (j < 0 || st.meet[j] < 0 || st.meet[i] < 0) continue;
    if (st.rank[b.saddle] < st.rank[st.meet[j]]) st.meet[i] = -1;
  }
}

}  // namespace detail

}  // namespace arges::merge_tree
