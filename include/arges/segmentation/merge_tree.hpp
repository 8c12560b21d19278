// arges/segmentation/merge_tree.hpp: a segmentation into a core and one part per limb from
// the merge tree (persistence) of the protrusion function's superlevel sets.
//
//   arges::merge_tree_segmenter seg;          // "merge_tree" in database files
//   arges::segmentation s = seg(topo);
//
// pf (protrusion.hpp, eq. 1) is high at the tips of the limbs and low in the body. Sweep a
// level c down from max pf: the superlevel set {pf > c} is born at the tips, one component
// per maximum, and its components grow down the limbs until two of them meet at a saddle on
// the body. By the elder rule the component of the lower maximum dies there; its persistence
// is pf(maximum) - pf(saddle), the length of its limb in pf. A maximum is a limb when its
// persistence is at least `min_height` (0.18) times the least pf, the body's own size (its
// area times the mean geodesic distance from its centre), and at least `persistence` (0.15)
// times the range of pf: heads, tails, legs and short thick limbs have much persistence, bumps
// of the body, fingers of a human hand and a mesh's noise little, and a knee or an ankle, where
// pf has no maximum, never splits a limb. The body's size is the main scale because the range
// is that of the longest limb: beside a gull's long wings its head and tail are short against
// the range (the rule of persistence 0.25 of the range alone missed them) but not against its
// body; on a sphere the range is the mesh's noise, and the body's size rejects it.
//
// A limb's part ends at its first meeting with another limb (its death, or the first death of
// a limb into it), so the regions of different limbs are disjoint; with `absorb` > 0 a limb
// lower than `absorb` times its elder's height above the elder's next meeting joins the
// elder's part instead (an ear its head; `nested` keeps it a part inside the elder's). Below
// a limb's meetings there may be a stem: a gap between two of its meetings of at least `stem`
// (0.2) times the least pf that is longer than every limb that met it above the gap. Those
// limbs are then digits of this one (a fluke's two lobes above a tail's stalk, the fingers of
// an arm), with no part of their own, and its part ends below the stem;
// prongs longer than their stem (two legs that meet at a crotch) stay limbs. The region is the
// limb's component above its meeting level, which lies on the body, so the region may hold a
// piece of the body. The cut (`cut`):
//   - `saddle`: the region as it is, the contour at the saddle level.
//   - `jump` (default): the level in the region's sweep where the cross-section shrinks most:
//     the perimeter of {pf = c} in the region at `steps` levels from the saddle up to the tip;
//     over the lower `search_fraction` of them, the level k whose perimeter is the most times
//     smaller than that `window` steps below (the body side), then up to the narrowest section
//     within that share (a neck, a wrist). Without a ratio of at least `min_ratio` (a short
//     thick limb, whose section never shrinks) the saddle is kept.
//   - `paper`: the paper's core approximation, eq. 2 sweep (kept at D_coremin when it finds
//     no jump) and Katz-Tal refinement on the limbs' maxima as the groups of salient points.
// With `refine` (default) the contour is refined by the Katz-Tal minimum cut of the paper
// (refine.hpp, 3.1.4) in the band [0.9, 1.1] of the limb's own field, pf below its tip, at the
// contour's level: a band along the level sets. Without, the part is the faces with two
// vertices in the region above the level. With `neck` > 0 a core that is two bodies joined by a
// neck (a pair of glasses' lenses) is cut in two there (core_neck.hpp); off by default, since
// it costs retrieval (README). The merge tree itself is superlevel_branches.hpp's. Labels
// follow the paper's pipeline (segmenter.hpp, `assign_labels`); limbs are numbered by
// decreasing pf of their maximum. README: the measured choices (two-fold cross-validation on
// the PSB).
#pragma once

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "arges/geodesic/iso_contour.hpp"
#include "arges/mesh/topology.hpp"
#include "arges/parameters.hpp"
#include "arges/segmentation/boundary.hpp"
#include "arges/segmentation/core.hpp"
#include "arges/segmentation/core_neck.hpp"
#include "arges/segmentation/protrusion.hpp"
#include "arges/segmentation/refine.hpp"
#include "arges/segmentation/segmenter.hpp"
#include "arges/segmentation/superlevel_branches.hpp"

namespace arges {

/// Where a limb is cut (see the header comment).
enum class limb_cut { saddle, jump, paper };

inline const char* to_string(limb_cut c) {
  return c == limb_cut::saddle ? "saddle" : c == limb_cut::jump ? "jump" : "paper";
}
/// Sets `c` from its name; false when `text` names none.
inline bool from_string(std::string_view text, limb_cut& c) {
  return enum_from_string(text, c, {limb_cut::saddle, limb_cut::jump, limb_cut::paper});
}

/// The merge-tree segmentation (see the header comment).
struct merge_tree_segmenter {
  struct options {
    int base_vertices = 64;     // pf samples (protrusion::sampled)
    double persistence = 0.15;  // a limb's persistence, as a fraction of the range of pf
    double min_height = 0.18;   // and at least this share of the least pf (see operator())
    double absorb = 0;          // a limb shorter than this share of its elder's part joins it
    double stem = 0.2;          // limbs above a stem this share of the least pf join its limb
    bool nested = false;        // an absorbed limb is still a part (inside its elder's)
    limb_cut cut = limb_cut::jump;
    int steps = 16;             // levels of the sweep from the saddle to the tip
    int window = 2;             // the jump compares a level with the one this many steps below
    double search_fraction = 0.6;  // the jump is looked for over this lower share of the sweep
    double min_ratio = 1.5;     // the least perimeter ratio that counts as a jump
    bool refine = true;         // Katz-Tal minimum cut around the chosen contour
    double neck = 0;            // a core with a neck shorter than this is cut (core_neck.hpp)
    double neck_balance = 0.25;  // ... when its smaller body holds this share of the core
    refine::katz_tal::options katz_tal{};
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("B", o.base_vertices);
      visit("persistence", o.persistence);
      visit("min_height", o.min_height);
      visit("absorb", o.absorb);
      visit("stem", o.stem);
      visit("nested", o.nested);
      visit("cut", o.cut);
      visit("steps", o.steps);
      visit("window", o.window);
      visit("search_fraction", o.search_fraction);
      visit("min_ratio", o.min_ratio);
      visit("refine", o.refine);
      visit("neck", o.neck);
      visit("neck_balance", o.neck_balance);
      refine::katz_tal::options::fields(o.katz_tal, visit);
    }
  };
  options opt{};

  /// Its name in database files (segmenter.hpp, `segmentation_policy`).
  static constexpr std::string_view name = "merge_tree";
  std::string parameters() const { return parameters_of(opt); }
  /// The segmenter whose `parameters()` are `text` (absent keys keep their defaults).
  static merge_tree_segmenter from_parameters(std::string_view text) {
    return {options_from<options>(text, "merge_tree_segmenter")};
  }

  segmentation operator()(const topology& t) const {
    segmentation s;
    stage_timer lap(s);
    const auto n = static_cast<index_t>(t.vertex_count());
    protrusion::sampled pf_stage;
    pf_stage.opt.base_vertices = opt.base_vertices;
    s.pf = pf_stage(t);
    const auto& pf = s.pf;
    lap("protrusion");

    std::vector<index_t> rank;
    const auto branches = superlevel_branches(t, pf, &rank);
    const double range = branches.empty() ? 0 : branches[0].persistence;
    std::vector<int> limbs;  // persistent branches, by decreasing pf of their maximum
    // Two scales (see the header comment): the body's, the least pf, and the range.
    const double floor_pf = range > 0 ? pf[branches[0].maximum] - range : 0;
    const double least = std::max(opt.persistence * range, opt.min_height * floor_pf);
    for (std::size_t i = 0; i < branches.size(); ++i)
      if (range > 0 && branches[i].persistence >= least) limbs.push_back(static_cast<int>(i));
    // A limb's events: the persistent limbs that die into it and its own death, from the
    // highest level down. Its part ends at its first event whose dying limb is not absorbed:
    // a limb B is absorbed (an ear into its head) when its height pf(max B) - pf(saddle) is
    // below `absorb` times the height of the limb above its next event.
    std::vector<std::vector<std::pair<index_t, int>>> events(branches.size());
    for (int i : limbs) {
      const auto& b = branches[i];
      if (b.saddle >= 0) {
        events[i].emplace_back(b.saddle, -1);
        events[b.into].emplace_back(b.saddle, i);
      }
    }
    const double pf_min = floor_pf;
    std::vector<index_t> meet(branches.size(), -1);
    for (int i : limbs) {
      auto& e = events[i];
      std::sort(e.begin(), e.end(), [&](const auto& x, const auto& y) {
        return rank[x.first] < rank[y.first] || (x.first == y.first && x.second < y.second);
      });
      const double top = pf[branches[i].maximum];
      std::size_t m = 0;
      const auto height = [&](std::size_t k) {
        return pf[branches[e[k].second].maximum] - pf[e[k].first];
      };
      for (; m < e.size() && e[m].second >= 0; ++m) {
        const double next = m + 1 < e.size() ? pf[e[m + 1].first] : pf_min;
        if (!(height(m) < opt.absorb * (top - next))) break;
      }
      // A stem: the first gap between two of the limb's events that is at least `stem` of the
      // body's size and longer than every limb that died into it above the gap. Those limbs
      // are digits of this one (a fluke's two lobes above the tail's stalk, the fingers of an
      // arm), and its part ends at the event below the stem.
      if (opt.stem > 0) {
        double tallest = 0;
        for (std::size_t k = 0; k + 1 < e.size() && e[k].second >= 0; ++k) {
          tallest = std::max(tallest, height(k));
          const double gap = pf[e[k].first] - pf[e[k + 1].first];
          if (gap >= opt.stem * floor_pf && tallest < gap) {
            m = std::max(m, k + 1);
            break;
          }
        }
      }
      if (m < e.size()) meet[i] = e[m].first;
    }
    // An absorbed limb has no part of its own: its region is inside the region of the nearest
    // elder that has one (unless `nested`: then it keeps its part, inside its elder's, as an
    // ear inside a head).
    for (int i : limbs) {
      if (opt.nested) break;
      const auto& b = branches[i];
      int j = b.into;
      while (j >= 0 && meet[j] < 0 && branches[j].into >= 0) j = branches[j].into;
      if (j < 0 || meet[j] < 0 || meet[i] < 0) continue;
      if (rank[b.saddle] < rank[meet[j]]) meet[i] = -1;
    }
    s.salient.points.clear();
    for (int i : limbs)
      if (meet[i] >= 0) {
        s.salient.group.push_back(static_cast<int>(s.salient.points.size()));
        s.salient.points.push_back(branches[i].maximum);
        s.salient.representatives.push_back(branches[i].maximum);
      }
    s.salient.group_distance = opt.persistence * range;  // the threshold, for inspection
    lap("merge tree");

    if (opt.cut == limb_cut::paper) {
      // The paper's stages from here on, on the limbs as groups: an absorbed limb's maximum
      // is a salient point of its elder's group (its refined source then lies below both).
      std::vector<int> group_of(branches.size(), -1);
      for (std::size_t g = 0; g < s.salient.points.size(); ++g)
        for (int i : limbs)
          if (branches[i].maximum == s.salient.points[g]) group_of[i] = static_cast<int>(g);
      for (int i : limbs) {
        if (group_of[i] >= 0) continue;
        int j = branches[i].into;  // absorbed: the group of the elder it joined, up the tree
        while (j >= 0 && group_of[j] < 0) j = branches[j].into;
        if (j < 0) continue;
        s.salient.points.push_back(branches[i].maximum);
        s.salient.group.push_back(group_of[j]);
      }
      s.core = core::paper{}(t, pf, s.salient);
      lap("core");
      boundary::paper sweep;
      sweep.opt.keep_without_jump = true;
      s.boundaries = sweep(t, pf, s.salient, s.core);
      lap("boundary");
      const refine::katz_tal katz{opt.katz_tal};
      for (const auto& b : s.boundaries) s.refined.push_back(katz(t, b));
      lap("refine");
      segmenter<>::assign_labels(t, s);
      lap("labels");
      return s;
    }

    // Each limb's region: its component above its meeting vertex (a search that stays on
    // vertices of smaller rank), the limbs that meet first searched first, so that a part
    // inside another's region (a finger kept apart inside an absorbing hand) keeps its own.
    s.core.in_core.assign(n, 1);
    std::vector<int> region_branch;  // the branch of each region, by decreasing pf of its max
    for (int i : limbs)
      if (meet[i] >= 0) region_branch.push_back(i);
    std::vector<std::size_t> search_order(region_branch.size());
    std::iota(search_order.begin(), search_order.end(), 0);
    std::sort(search_order.begin(), search_order.end(), [&](std::size_t a, std::size_t b) {
      return rank[meet[region_branch[a]]] < rank[meet[region_branch[b]]];
    });
    std::vector<int> region_of(n, -1);
    std::vector<index_t> r;
    for (std::size_t g : search_order) {
      const int i = region_branch[g];
      const index_t top = branches[i].maximum, limit = rank[meet[i]];
      const int id = static_cast<int>(g);
      if (region_of[top] >= 0) continue;  // cannot happen: maxima lie in their own regions
      r.assign(1, top);
      region_of[top] = id;
      for (std::size_t k = 0; k < r.size(); ++k) {
        const index_t u = r[k];
        for (index_t e = t.vertex_offsets[u]; e < t.vertex_offsets[u + 1]; ++e) {
          const index_t w = t.neighbors[e];
          if (region_of[w] < 0 && rank[w] < limit) {
            region_of[w] = id;
            r.push_back(w);
          }
        }
      }
      for (index_t v : r) s.core.in_core[v] = 0;
    }

    std::vector<double> perimeter(static_cast<std::size_t>(std::max(opt.steps, 1)) + 1);
    for (std::size_t g = 0; g < region_branch.size(); ++g) {
      const index_t top = s.salient.representatives[g];
      const double high = pf[top];
      const double low = pf[meet[region_branch[g]]];
      double level = low;
      if (opt.cut == limb_cut::jump && opt.steps > 1 && high > low)
        level = jump_level(t, pf, region_of, static_cast<int>(g), low, high, perimeter);
      partition_boundary b;
      b.group = static_cast<int>(g);
      b.representative = b.source = top;
      b.level = high - level;
      b.distance.resize(n);
      for (index_t v = 0; v < n; ++v) b.distance[v] = high - pf[v];
      // The loop that separates the limb from the rest: the rest of the mesh is the "core"
      // whose side the loop's outside must hold.
      core_approximation rest;
      rest.in_core.resize(n);
      for (index_t v = 0; v < n; ++v) rest.in_core[v] = region_of[v] != static_cast<int>(g);
      if (level > low) {
        if (auto loop = boundary::paper::separating_loop(t, rest, b.distance, b.level)) {
          b.contour = std::move(*loop);
          b.valid = b.jump_found = true;
        }
      }
      if (!b.valid) {
        // At the saddle: the region's own border (the loop just above the meeting level).
        const double eps = 1e-9 * std::max(1.0, std::abs(high));
        b.level = high - low - eps;
        if (auto loop = boundary::paper::separating_loop(t, rest, b.distance, b.level)) {
          b.contour = std::move(*loop);
          b.valid = true;
        }
      }
      s.boundaries.push_back(std::move(b));
    }
    lap("cut");

    const refine::katz_tal katz{opt.katz_tal};
    for (std::size_t g = 0; g < s.boundaries.size(); ++g) {
      const auto& b = s.boundaries[g];
      refined_part part;
      if (opt.refine && b.valid) {
        // The band of the paper's refinement (3.1.4: [0.9, 1.1] of the boundary's distance),
        // here in the limb's own field, pf below its tip: a band along the level sets.
        part = katz.cut(t, b.source, b.distance, opt.katz_tal.band_low * b.level,
                        opt.katz_tal.band_high * b.level);
      }
      if (!part.valid) {
        // The faces with two vertices in the region above the level.
        part = {};
        for (std::size_t f = 0; f < t.face_count(); ++f) {
          int inside = 0;
          for (index_t v : t.faces[f])
            inside += region_of[v] == static_cast<int>(g) && b.distance[v] < b.level;
          if (inside >= 2) part.faces.push_back(static_cast<index_t>(f));
        }
        part.valid = !part.faces.empty();
      }
      s.refined.push_back(std::move(part));
    }
    lap("refine");
    if (opt.neck > 0) {
      // The core the limbs leave, cut in two at a neck: one more part, the smaller body; its
      // ends count as a limb would.
      std::vector<char> in_part(t.face_count(), 0);
      for (const auto& p : s.refined)
        if (p.valid)
          for (index_t f : p.faces) in_part[f] = 1;
      if (auto cut = core_neck(t, pf, in_part, least, {opt.neck, opt.neck_balance})) {
        const int g = static_cast<int>(s.boundaries.size());
        s.salient.group.push_back(g);
        s.salient.points.push_back(cut->maximum);
        s.salient.representatives.push_back(cut->maximum);
        partition_boundary b;
        b.group = g;
        b.representative = b.source = cut->maximum;
        s.boundaries.push_back(std::move(b));
        refined_part part;
        part.faces = std::move(cut->faces);
        part.valid = true;
        s.refined.push_back(std::move(part));
      }
      lap("neck");
    }
    segmenter<>::assign_labels(t, s);
    lap("labels");
    return s;
  }

 private:
  // The level of the cut of region g by the jump rule (see the header comment); `low` when
  // no step shrinks by min_ratio.
  double jump_level(const topology& t, std::span<const double> pf, const std::vector<int>& region_of,
                    int g, double low, double high, std::vector<double>& perimeter) const {
    const int k_count = opt.steps;
    const double step = (high - low) / k_count;
    std::fill(perimeter.begin(), perimeter.end(), 0.0);
    // Level k = low + k step, k = 0..k_count - 1; the isoline's piece in each face of the region.
    for (std::size_t f = 0; f < t.face_count(); ++f) {
      const auto& q = t.faces[f];
      if (region_of[q[0]] != g || region_of[q[1]] != g || region_of[q[2]] != g) continue;
      const double lo = std::min({pf[q[0]], pf[q[1]], pf[q[2]]});
      const double hi = std::max({pf[q[0]], pf[q[1]], pf[q[2]]});
      const int k0 = std::max(0, static_cast<int>(std::ceil((lo - low) / step)));
      const int k1 = std::min(k_count - 1, static_cast<int>(std::floor((hi - low) / step)));
      for (int k = k0; k <= k1; ++k) {
        perimeter[k] += iso_segment_length(t, q, pf, low + k * step);
      }
    }
    // Level 0 is the region's own border, where the isoline leaves the region's faces.
    const int w = std::max(1, opt.window);
    const int last =
        std::min(k_count - 1, static_cast<int>(std::floor(opt.search_fraction * k_count)));
    int best = -1;
    double best_ratio = opt.min_ratio;
    for (int k = 1 + w; k <= last; ++k) {
      if (!(perimeter[k] > 0)) continue;
      const double ratio = perimeter[k - w] / perimeter[k];
      if (ratio >= best_ratio) {
        best_ratio = ratio;
        best = k;
      }
    }
    // Up to the narrowest section just above the jump (a neck, the wrist of a limb's base),
    // within the searched share: a head or a tail narrows all the way to its tip.
    if (best >= 0)
      while (best + 1 <= last && perimeter[best + 1] > 0 && perimeter[best + 1] < perimeter[best])
        ++best;
    return best < 0 ? low : low + best * step;
  }
};

static_assert(segmentation_policy<merge_tree_segmenter>);

}  // namespace arges
