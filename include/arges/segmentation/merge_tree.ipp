// arges/segmentation/merge_tree.ipp: the definitions of merge_tree.hpp. Included by
// merge_tree.hpp when header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>
#include <vector>

#include "arges/geodesic/iso_contour.hpp"
#include "arges/mesh/smoothed_dihedrals.hpp"
#include "arges/segmentation/boundary.hpp"
#include "arges/segmentation/core.hpp"
#include "arges/segmentation/core_neck.hpp"
#include "arges/segmentation/cut_crease.hpp"
#include "arges/segmentation/handles.hpp"
#include "arges/segmentation/merge_tree.hpp"
#include "arges/segmentation/protrusion.hpp"
#include "arges/segmentation/superlevel_branches.hpp"
#include "arges/segmentation/thin_wall.hpp"

namespace arges {

ARGES_INLINE segmentation merge_tree_segmenter::operator()(const topology& t) const {
  check_options(opt, "merge_tree_segmenter");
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
  // Two scales (see the header comment): the body's, the least pf, and the range.
  const double floor_pf = range > 0 ? pf[branches[0].maximum] - range : 0;
  double least = std::max(opt.persistence * range, opt.min_height * floor_pf);
  // The persistent branches, by decreasing pf of their maximum.
  const auto limbs_above = [&](double threshold) {
    std::vector<int> found;
    for (std::size_t i = 0; i < branches.size(); ++i)
      if (range > 0 && branches[i].persistence >= threshold) found.push_back(static_cast<int>(i));
    return found;
  };
  std::vector<int> limbs = limbs_above(least);
  if (limbs.size() <= 1 && opt.fallback > 0) {  // no limb besides the global maximum's branch
    least = std::max(opt.fallback * range, opt.fallback_min_height * floor_pf);
    limbs = limbs_above(least);
  }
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
      const double next = m + 1 < e.size() ? pf[e[m + 1].first] : floor_pf;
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
  const auto set_salient = [&] {
    s.salient = {};
    for (int i : limbs)
      if (meet[i] >= 0) {
        s.salient.group.push_back(static_cast<int>(s.salient.points.size()));
        s.salient.points.push_back(branches[i].maximum);
        s.salient.representatives.push_back(branches[i].maximum);
      }
    s.salient.group_distance = least;  // the limbs' threshold, for inspection
  };
  set_salient();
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
    const std::vector<double> angles = katz.edge_angles(t);
    for (const auto& b : s.boundaries) s.refined.push_back(katz(t, b, angles));
    lap("refine");
    segmenter<>::assign_labels(t, s);
    lap("labels");
    return s;
  }

  // Each limb's region: its component above its meeting vertex (a search that stays on
  // vertices of smaller rank), the limbs that meet first searched first, so that a part
  // inside another's region (a finger kept apart inside an absorbing hand) keeps its own.
  std::vector<int> region_branch;  // the branch of each region, by decreasing pf of its max
  std::vector<int> region_of(n, -1);
  std::vector<index_t> r;
  const auto find_regions = [&] {
    s.core.in_core.assign(n, 1);
    region_branch.clear();
    for (int i : limbs)
      if (meet[i] >= 0) region_branch.push_back(i);
    std::vector<std::size_t> search_order(region_branch.size());
    std::iota(search_order.begin(), search_order.end(), 0);
    std::sort(search_order.begin(), search_order.end(), [&](std::size_t a, std::size_t b) {
      return rank[meet[region_branch[a]]] < rank[meet[region_branch[b]]];
    });
    std::fill(region_of.begin(), region_of.end(), -1);
    for (std::size_t g : search_order) {
      const int i = region_branch[g];
      const index_t top = branches[i].maximum, limit = rank[meet[i]];
      const int id = static_cast<int>(g);
      if (region_of[top] >= 0) continue;  // cannot happen: maxima lie in their own regions
      region_of[top] = id;
      const auto claim = [&](index_t w) {
        if (region_of[w] >= 0) return false;  // another limb's region
        region_of[w] = id;
        return true;
      };
      superlevel_component(t, rank, top, limit, claim, r);
      for (index_t v : r) s.core.in_core[v] = 0;
    }
  };
  find_regions();
  const thin_wall_options wall{opt.wall * std::sqrt(t.area), opt.wall_share, opt.wall_min_area};
  if (opt.wall > 0 && !region_branch.empty()) {
    // A region that lies against other surface over most of its area is one side of a thin
    // wall (a cup's inside against its outside, thin_wall.hpp): part of the core, not a limb.
    // A wall's side is a large share of the surface: a small limb (an ear, a tail) may lie
    // against the body over most of its area (Armadillo's, on the PSB).
    const auto side = thin_wall_sides(t, region_of, static_cast<int>(region_branch.size()), wall);
    bool dropped = false;
    for (std::size_t g = 0; g < region_branch.size(); ++g)
      if (side[g]) {
        meet[region_branch[g]] = -1;
        dropped = true;
      }
    if (dropped) {
      find_regions();
      set_salient();
    }
    lap("wall");
  }

  std::vector<double> perimeter;
  for (std::size_t g = 0; g < region_branch.size(); ++g) {
    const index_t top = s.salient.representatives[g];
    const double high = pf[top];
    const double low = pf[meet[region_branch[g]]];
    double level = low;
    if (opt.cut == limb_cut::jump && (opt.step > 0 || opt.steps > 1) && high > low)
      level = cut_level(t, pf, region_of, static_cast<int>(g), low, high, floor_pf, perimeter);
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
  const std::vector<double> angles =
      opt.refine && !s.boundaries.empty() ? katz.edge_angles(t) : std::vector<double>{};
  for (std::size_t g = 0; g < s.boundaries.size(); ++g) {
    const auto& b = s.boundaries[g];
    refined_part part;
    if (opt.refine && b.valid) {
      // The band of the paper's refinement (3.1.4: [0.9, 1.1] of the boundary's distance),
      // here in the limb's own field, pf below its tip: a band along the level sets.
      part = katz.cut(t, b.source, b.distance, opt.katz_tal.band_low * b.level,
                      opt.katz_tal.band_high * b.level, angles);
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
  // The faces of the parts so far (1), the rest being the core.
  const auto in_parts = [&] {
    std::vector<char> in_part(t.face_count(), 0);
    for (const auto& p : s.refined)
      if (p.valid)
        for (index_t f : p.faces) in_part[f] = 1;
    return in_part;
  };
  // A part found on the core after the limbs (a body, a handle): its group, represented by
  // `top`, and its faces.
  const auto add_part = [&](index_t top, std::vector<index_t> faces) {
    const int g = static_cast<int>(s.boundaries.size());
    s.salient.group.push_back(g);
    s.salient.points.push_back(top);
    s.salient.representatives.push_back(top);
    partition_boundary b;
    b.group = g;
    b.representative = b.source = top;
    s.boundaries.push_back(std::move(b));
    refined_part part;
    part.faces = std::move(faces);
    part.valid = true;
    s.refined.push_back(std::move(part));
  };
  int neck_group = -1, handle_group = -1;  // the body's group, the first handle's
  if (opt.neck > 0) {
    // The core the limbs leave, cut in two at a neck: one more part, the smaller body. Its
    // ends need `neck_persistence` of a limb's least persistence: a lens of a pair of glasses
    // can stand less above the bridge than a temple above the frame (PSB 42, 47: 0.99 of it).
    const core_neck_options neck{opt.neck, opt.neck_balance, opt.neck_narrowing};
    auto cut = core_neck(t, pf, in_parts(), opt.neck_persistence * least, neck);
    if (cut && opt.wall > 0) {
      // A vessel's inside and outside meet at its rim, a neck by its length: the two sides of
      // a thin wall are one body.
      std::vector<int> body(n, -1);
      for (index_t f : cut->faces)
        for (index_t v : t.faces[f]) body[v] = 0;
      if (thin_wall_sides(t, body, 1, wall)[0]) cut.reset();
    }
    if (cut) {
      neck_group = static_cast<int>(s.boundaries.size());
      add_part(cut->maximum, std::move(cut->faces));
    }
    lap("neck");
  }
  if (opt.crease > 0 && !s.refined.empty()) {
    // The minima rule (cut_crease.hpp): a long cut across which the surface hardly turns
    // concave is no limb's base: a fish's head, cut halfway along its convex body, is body.
    // After the neck, whose body keeps its own rule; before the handles, which are then looked
    // for on the core with the merged limbs (README: after them, Cup 0.144 against 0.130).
    // The parts the labels drop stay dropped (one that was the body beside the others could
    // be a part once a head joins the rest). A merged limb stays a node of the object's ARG
    // (`body_limbs`, segmenter.hpp's arg_labels: in the core it cost retrieval, README).
    segmenter<>::assign_labels(t, s);
    std::vector<int> group_of(s.parts.size(), -1), owner(t.face_count(), -1);
    for (std::size_t g = 0; g < s.group_label.size(); ++g)
      if (s.group_label[g] > 0) group_of[s.group_label[g]] = static_cast<int>(g);
    for (std::size_t f = 0; f < t.face_count(); ++f) owner[f] = group_of[s.labels[f]];
    const std::vector<double> own = opt.refine && opt.crease_smoothing == opt.katz_tal.smoothing
                                        ? std::vector<double>{}
                                        : smoothed_dihedrals(t, opt.crease_smoothing);
    const std::span<const double> turn = own.empty() ? std::span<const double>(angles) : own;
    const double scale = std::sqrt(t.area);
    const double band = opt.crease_band * scale;
    // A thick limb cut at its saddle (a head on a short neck) may meet the body at a crease
    // above its cut: `crease_levels` level sets of its region, evenly spaced over the lower
    // `crease_reach` of the sweep from the cut to the tip, are looked at as cuts too.
    std::vector<int> level_owner(t.face_count());
    const auto crease_above = [&](int g) {
      const double high = pf[s.salient.representatives[g]];
      const double cut = high - s.boundaries[g].level;
      for (int k = 1; k <= opt.crease_levels; ++k) {
        const double level = cut + opt.crease_reach * (high - cut) * k / opt.crease_levels;
        for (std::size_t f = 0; f < t.face_count(); ++f) {
          bool above = true;
          for (index_t v : t.faces[f]) above = above && region_of[v] == g && pf[v] > level;
          level_owner[f] = above ? 0 : -1;
        }
        if (cut_crease(t, level_owner, 0, turn, band).concavity >= opt.crease) return true;
      }
      return false;
    };
    std::vector<int> merged;
    for (std::size_t l = 1; l < group_of.size(); ++l) {
      const int g = group_of[l];
      if (g == neck_group) continue;
      const auto c = cut_crease(t, owner, g, turn, band);
      if (c.length >= opt.crease_length * scale && c.concavity < opt.crease &&
          !(g < static_cast<int>(region_branch.size()) && crease_above(g)))
        merged.push_back(g);
    }
    for (std::size_t g = 0; g < s.group_label.size(); ++g)
      if (s.group_label[g] <= 0) s.refined[g].valid = false;
    for (int g : merged) {
      s.refined[g].valid = false;
      auto& faces = s.body_limbs.emplace_back();
      for (std::size_t f = 0; f < t.face_count(); ++f)
        if (owner[f] == g) faces.push_back(static_cast<index_t>(f));
    }
    lap("crease");
  }
  if (opt.handles > 0) {
    // The handles of the core the limbs and the body leave (a cup's handle: a loop of the
    // surface, no limb of the merge tree), a part each (handles.hpp).
    const handle_options handle{opt.handles, opt.handle_ratio, opt.handle_min_area};
    handle_group = static_cast<int>(s.boundaries.size());
    for (auto& h : core_handles(t, pf, in_parts(), handle)) add_part(h.top, std::move(h.faces));
    lap("handles");
  }
  segmenter<>::assign_labels(t, s);
  if (neck_group >= 0 && s.group_label[neck_group] > 0)
    s.parts[s.group_label[neck_group]].body = true;
  for (int g = handle_group; g >= 0 && g < static_cast<int>(s.group_label.size()); ++g)
    if (s.group_label[g] > 0) s.parts[s.group_label[g]].handle = true;
  lap("labels");
  return s;
}

ARGES_INLINE double merge_tree_segmenter::cut_level(const topology& t, std::span<const double> pf,
                                                    const std::vector<int>& region_of, int g,
                                                    double low, double high, double floor_pf,
                                                    std::vector<double>& perimeter) const {
  // The levels: `steps` of them from the saddle to the tip, or, with `step`, levels `step`
  // times the body's size apart from the saddle up, which do not move when the tip does (a
  // hole there lowers it).
  int k_count = opt.steps;
  double step = (high - low) / k_count;
  if (opt.step > 0 && floor_pf > 0) {
    step = opt.step * floor_pf;
    k_count = static_cast<int>(std::clamp(std::ceil((high - low) / step), 2.0, 4096.0));
  }
  perimeter.assign(static_cast<std::size_t>(k_count), 0.0);
  // Level k = low + k step, k = 0..k_count - 1; the isoline's piece in each face of the region.
  std::vector<index_t> faces;
  for (std::size_t f = 0; f < t.face_count(); ++f) {
    const auto& q = t.faces[f];
    if (region_of[q[0]] != g || region_of[q[1]] != g || region_of[q[2]] != g) continue;
    faces.push_back(static_cast<index_t>(f));
    const double lo = std::min({pf[q[0]], pf[q[1]], pf[q[2]]});
    const double hi = std::max({pf[q[0]], pf[q[1]], pf[q[2]]});
    const int k0 = std::max(0, static_cast<int>(std::ceil((lo - low) / step)));
    const int k1 = std::min(k_count - 1, static_cast<int>(std::floor((hi - low) / step)));
    for (int k = k0; k <= k1; ++k) perimeter[k] += iso_segment_length(t, q, pf, low + k * step);
  }
  // Level 0 is the region's own border, where the isoline leaves the region's faces.
  const int w = std::max(1, opt.window);
  const int last = std::min(
      k_count - 1, static_cast<int>(std::floor(opt.search_fraction * (high - low) / step)));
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
  if (opt.blade > 0) {
    // A blade above a neck (see the header comment): the narrowest level from the jump up
    // over the lower `blade_reach` of the sweep, below a section `blade` times as long that
    // is flat.
    const int reach = std::min(k_count - 1, static_cast<int>(std::ceil(opt.blade_reach * k_count)));
    int neck = -1, widest = -1;
    for (int k = std::max(1, best); k < reach; ++k)
      if (perimeter[k] > 0 && (neck < 0 || perimeter[k] < perimeter[neck])) neck = k;
    for (int k = neck + 1; neck > 0 && k < k_count; ++k)
      if (widest < 0 || perimeter[k] > perimeter[widest]) widest = k;
    if (widest > 0 && perimeter[widest] >= opt.blade * perimeter[neck]) {
      // The widest section's loops in the region alone (pf elsewhere lowered to the region's
      // floor), their aspects weighted by length.
      std::vector<double> field(pf.begin(), pf.end());
      for (std::size_t v = 0; v < field.size(); ++v)
        if (region_of[v] != g) field[v] = low;
      double length = 0, weighted = 0;
      for (const auto& loop : iso_contours(t, field, low + widest * step)) {
        length += loop.perimeter;
        weighted += loop.perimeter * loop_aspect(loop);
      }
      if (length > 0 && weighted < opt.blade_aspect * length) return low + neck * step;
    }
  }
  if (best < 0) return low;
  if (opt.narrowest) {
    // Up to the narrowest level just above the jump (a neck, the wrist of a limb's base),
    // within the searched share: a head or a tail narrows all the way to its tip.
    while (best + 1 <= last && perimeter[best + 1] > 0 && perimeter[best + 1] < perimeter[best])
      ++best;
    return low + best * step;
  }
  // The limb's base: the section narrows between the wide level best - w and best, to the
  // limb's own section (the least there); the cut is the lowest level whose section is at
  // most `base_tolerance` times the limb's, on the grid and then by bisection between two of
  // its levels, so that it does not move with the grid.
  double limb = perimeter[best];
  for (int k = best - w + 1; k < best; ++k)
    if (perimeter[k] > 0) limb = std::min(limb, perimeter[k]);
  const auto narrow = [&](double p) { return p > 0 && p <= opt.base_tolerance * limb; };
  int j = best - w + 1;
  while (j < best && !narrow(perimeter[j])) ++j;
  double wide = low + (j - 1) * step, base = low + j * step;
  for (int i = 0; i < 10; ++i) {
    const double mid = 0.5 * (wide + base);
    double p = 0;
    for (index_t f : faces) p += iso_segment_length(t, t.faces[f], pf, mid);
    (narrow(p) ? base : wide) = mid;
  }
  return base;
}

}  // namespace arges
