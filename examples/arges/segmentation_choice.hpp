// examples/arges/segmentation_choice.hpp: the segmentation policies the tool offers, chosen
// by name in one place for every command: `segment` and `seg-eval` with the options of the
// command line, the retrieval commands with the parameters a database file recorded.
#pragma once

#include <arges/cgal/sdf_segmentation.hpp>
#include <arges/segmentation/merge_tree.hpp>
#include <arges/segmentation/segmenter.hpp>
#include <arges/segmentation/whole_object.hpp>
#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "cli.hpp"

namespace arges::cli {

/// Every segmentation policy the tool offers, one of each.
using offered_segmentations =
    std::tuple<segmenter<>, merge_tree_segmenter, sdf_segmenter, whole_object>;

/// The method the commands run without --method: the merge tree, which measured better than
/// the paper's segmentation on the PSB's segmentation scores (Rand Index error 0.202 against
/// 0.218 on all 19 classes, limbs right on 94% of the articulated meshes against 60%) and on
/// retrieval (README); `--method paper` is the paper's procedure.
inline constexpr std::string_view default_method = merge_tree_segmenter::name;

/// Calls f(std::type_identity<S>{}) for the offered policy S named `name` (paper, merge_tree,
/// sdf, whole).
template <class F>
decltype(auto) with_segmentation_type(std::string_view name, F&& f) {
  if (name == segmenter<>::name) return f(std::type_identity<segmenter<>>{});
  if (name == merge_tree_segmenter::name) return f(std::type_identity<merge_tree_segmenter>{});
  if (name == sdf_segmenter::name) return f(std::type_identity<sdf_segmenter>{});
  if (name == whole_object::name) return f(std::type_identity<whole_object>{});
  throw usage_error("the segmentation is paper, merge_tree, sdf or whole, not \"" + std::string(name) + "\"");
}

/// Calls f with the policy named `name`, rebuilt from the `parameters` a database recorded.
template <class F>
decltype(auto) with_recorded_segmentation(std::string_view name, std::string_view parameters,
                                          F&& f) {
  return with_segmentation_type(name, [&]<class S>(std::type_identity<S>) {
    return f(S::from_parameters(parameters));
  });
}

/// The offered policy named `name`, as a function of the topology.
inline std::function<segmentation(const topology&)> segmentation_named(
    std::string_view name, const offered_segmentations& offered) {
  return with_segmentation_type(name, [&]<class S>(std::type_identity<S>) {
    return std::function<segmentation(const topology&)>(std::get<S>(offered));
  });
}

/// The options `segmentations_from` reads, for the commands' --help.
inline constexpr const char* segmenter_options_help = R"(
segmentation options (defaults: the paper's values, or the documented choice where it is silent):
  --base-vertices B      protrusion function samples (Hilaga et al.; default 64)
  --min-relative-pf X    salient points need (pf - min) / (max - min) >= X (default 0.25)
  --group-factor X       group salient points closer than X * their mean distance (0.5)
  --grouping G           transitive (default: chains of close salient points are one group)
                         or representative (a point joins the nearest representative)
  --delta D              eq. 2 weight of length against protrusion (default 0.4)
  --steps N              sweep steps over [0.9, 1.4] D_coremin (default 5)
  --rmax R               perimeter ratio that marks the boundary (default 1.3)
  --d1 X, --d2 X         the sweep runs over [(1 - d1), (1 + d2)] D_coremin (default 0.1, 0.4)
  --keep-without-jump    a sweep without a jump cuts at D_coremin instead of dropping the part
  --no-extend-below      a jump at the sweep's first step is taken as it is (the paper's
                         literal procedure) instead of looking below the interval
  --length-weighted      min-cut capacities weighted by edge length
  --method paper|merge_tree|sdf|whole   the paper's segmentation, one part per persistent
                         maximum of pf (default; segmentation/merge_tree.hpp), CGAL's shape
                         diameter function segmentation (sdf_values,
                         segmentation_from_sdf_values), or one part, the whole object; seg-eval
                         takes a list (--method paper,sdf) and scores each in the same run
  --min-height X         merge_tree: a limb's least persistence, share of the least pf (the
                         body's size; default 0.18)
  --persistence X        merge_tree: and share of pf's range (0.15)
  --absorb X             merge_tree: a limb lower than X times its elder's height above its
                         next meeting is part of the elder (an ear of a head; default 0: none)
  --stem X               merge_tree: limbs that meet a limb above a stem (a gap between its
                         meetings of X times the least pf, longer than each of them) join it:
                         a fluke's lobes, an arm's fingers (default 0.2; 0: none)
  --fallback X, --fallback-min-height Y   merge_tree: a mesh with no limb by the body's
                         size (a bust, a machine part) takes as limbs the maxima of
                         persistence X of pf's range and Y of the least pf (defaults 0.2 and
                         0.05; --fallback 0: such a mesh is a core alone)
  --nested               merge_tree: an absorbed limb stays a part too, inside its elder's
  --neck R, --neck-balance X, --neck-narrowing N, --neck-persistence P   merge_tree: cut a
                         core that is two bodies joined by a neck shorter than R sqrt(the
                         smaller body's area), that body holding X of the core, the neck at
                         most N times the body's widest section, the core's ends of P times a
                         limb's persistence (segmentation/core_neck.hpp; defaults 2, 0.25, 1,
                         0.5; --neck 0: never); the smaller body is a part of kind "body",
                         and in a database part of the core
  --wall X, --wall-share S, --wall-min-area A   merge_tree: a limb of at least A of the
                         surface with S of its area within X sqrt(area) of surface facing it
                         from outside the limb is one side of a thin wall (a cup's inside
                         against its outside) and part of the core (segmentation/thin_wall.hpp;
                         defaults 0.06, 0.7, 0.05; --wall 0: never)
  --handles N, --handle-ratio R, --handle-min-area A   merge_tree: a handle of the core (a
                         cup's, a vase's ears) is a part of kind "handle", in a database part
                         of the core: found at N levels of pf by its
                         meridian, a level set shorter than R times the level's longest that
                         does not cut the surface in two, holding A of the surface or more
                         (segmentation/handles.hpp; defaults 64, 0.3, 0.005; --handles 0: none)
  --cut saddle|jump|paper   merge_tree: cut a limb at its saddle, where its section shrinks
                         most along the sweep from the saddle to the tip (default jump), or
                         by the paper's stages (core, eq. 2 sweep without a jump kept at
                         D_coremin, Katz-Tal) on the limbs as groups of salient points
  --cut-step X, --cut-window W, --cut-search X, --cut-ratio R   merge_tree: the jump's sweep
                         levels X times the least pf apart (0.03), levels compared (2), lower
                         share searched (0.6) and least perimeter ratio (1.5); --cut-step 0
                         --cut-steps N: N levels from the saddle to the tip (16)
  --cut-base-tolerance X   merge_tree: the cut is the lowest level whose section is at most X
                         times the limb's (1.2; bisected between the sweep's levels)
  --cut-narrowest        merge_tree: cut at the narrowest level above the jump instead (the
                         previous default, with --cut-step 0)
  --blade R, --blade-aspect A, --blade-reach F   merge_tree: a limb that ends in a blade
                         (a fluke, a fin, a wing) is cut at the blade's neck: the narrowest
                         level within the lower F of the sweep, when the widest section above
                         it is R times as long and flat (the ratio of its principal widths
                         below A; a circle's is 1) (defaults 1.5, 0.3, 0.55; --blade 0: never)
  --refine, --no-refine  merge_tree: the Katz-Tal minimum cut in the band [0.9, 1.1] of the
                         limb's height below its tip around the contour, or none (the part
                         ends at the contour; default --refine)
  --refine-smoothing N   merge_tree: the minimum cut's concavities are those of the surface
                         after N smoothing steps, so that a noisy scan's cut follows the crease
                         (mesh/smoothed_dihedrals.hpp; default 5; 0: the mesh's own angles)
  --crease X, --crease-length L, --crease-band R, --crease-smoothing N   merge_tree: the
                         minima rule: a limb whose cut is at least L times sqrt(area) long and
                         across which the surface turns concave by less than X radians on
                         average, within R sqrt(area) of the cut and after N smoothing steps,
                         is body: a fish's head cut across its convex body (a leg meets the
                         body at a crease) (segmentation/cut_crease.hpp; defaults 0.25, 0.8,
                         0.04, 5; --crease 0: never). A merged limb stays a node of the
                         object's ARG (as core it cost retrieval)
  --crease-reach F, --crease-levels K   merge_tree: ... unless one of K level sets of the
                         limb's region over the lower F of its sweep above the cut turns more
                         (a thick head on a short neck, cut at its saddle; defaults 0.5, 2;
                         --crease-levels 0: none)
  --clusters K, --lambda X   sdf: CGAL's number of clusters and smoothing (defaults 5, 0.26)
  --min-part-area X      sdf: merge segments under X of the area into a neighbour (default 0)
)";

namespace detail {

// The segmentation options of `args` taken from it and set on `base`, `typed(option, method)`
// called for each one present with the name of the method it sets: the one list of the
// options and their methods.
template <class Typed>
offered_segmentations take_segmentation_options(arguments& args, offered_segmentations base,
                                                Typed&& typed) {
  auto& seg = std::get<segmenter<>>(base);
  auto& sdf = std::get<sdf_segmenter>(base);
  std::string_view method = segmenter<>::name;
  const auto option = [&](std::string_view name) {
    auto v = args.option(name);
    if (v) typed(name, method);
    return v;
  };
  const auto flag = [&](std::string_view name) {
    const bool present = args.flag(name);
    if (present) typed(name, method);
    return present;
  };
  auto& mt = std::get<merge_tree_segmenter>(base);
  // The range the options struct that holds `field` declares for it (parameters.hpp).
  const auto declared = [&](const auto& field) {
    std::optional<value_range> r;
    const auto look = [&](const auto& opt) {
      if (!r) r = range_of(opt, field);
    };
    look(seg.protrusion.opt), look(seg.salient.opt), look(seg.boundary.opt);
    look(seg.refine.opt), look(mt.opt), look(sdf.opt);
    return r.value();  // every option below sets a listed field
  };
  const auto set = [&](std::string_view name, auto& field) {
    using T = std::remove_reference_t<decltype(field)>;
    if (const auto v = option(name)) field = number<T>(name, *v, declared(field));
  };
  set("--base-vertices", seg.protrusion.opt.base_vertices);
  set("--min-relative-pf", seg.salient.opt.min_relative_pf);
  set("--group-factor", seg.salient.opt.group_factor);
  set("--delta", seg.boundary.opt.delta);
  set("--steps", seg.boundary.opt.steps);
  set("--rmax", seg.boundary.opt.r_max);
  set("--d1", seg.boundary.opt.d1);
  set("--d2", seg.boundary.opt.d2);
  if (const auto g = option("--grouping"); g && !from_string(*g, seg.salient.opt.linkage))
    throw usage_error("--grouping is transitive or representative, not " + *g);
  if (flag("--no-extend-below")) seg.boundary.opt.extend_below = false;
  if (flag("--keep-without-jump")) seg.boundary.opt.keep_without_jump = true;
  if (flag("--length-weighted")) seg.refine.opt.length_weighted = true;

  method = merge_tree_segmenter::name;
  set("--persistence", mt.opt.persistence);
  set("--min-height", mt.opt.min_height);
  set("--absorb", mt.opt.absorb);
  set("--stem", mt.opt.stem);
  set("--fallback", mt.opt.fallback);
  set("--fallback-min-height", mt.opt.fallback_min_height);
  set("--neck", mt.opt.neck);
  set("--neck-balance", mt.opt.neck_balance);
  set("--neck-narrowing", mt.opt.neck_narrowing);
  set("--neck-persistence", mt.opt.neck_persistence);
  set("--wall", mt.opt.wall);
  set("--wall-share", mt.opt.wall_share);
  set("--wall-min-area", mt.opt.wall_min_area);
  set("--handles", mt.opt.handles);
  set("--handle-ratio", mt.opt.handle_ratio);
  set("--handle-min-area", mt.opt.handle_min_area);
  if (flag("--nested")) mt.opt.nested = true;
  if (const auto c = option("--cut"); c && !from_string(*c, mt.opt.cut))
    throw usage_error("--cut is saddle, jump or paper, not " + *c);
  set("--cut-step", mt.opt.step);
  set("--cut-steps", mt.opt.steps);
  set("--cut-base-tolerance", mt.opt.base_tolerance);
  if (flag("--cut-narrowest")) mt.opt.narrowest = true;
  set("--blade", mt.opt.blade);
  set("--blade-aspect", mt.opt.blade_aspect);
  set("--blade-reach", mt.opt.blade_reach);
  set("--crease", mt.opt.crease);
  set("--crease-smoothing", mt.opt.crease_smoothing);
  set("--crease-reach", mt.opt.crease_reach);
  set("--crease-levels", mt.opt.crease_levels);
  set("--crease-length", mt.opt.crease_length);
  set("--crease-band", mt.opt.crease_band);
  set("--cut-window", mt.opt.window);
  set("--cut-search", mt.opt.search_fraction);
  set("--cut-ratio", mt.opt.min_ratio);
  set("--refine-smoothing", mt.opt.katz_tal.smoothing);
  if (flag("--refine")) mt.opt.refine = true;
  if (flag("--no-refine")) mt.opt.refine = false;

  method = sdf_segmenter::name;
  set("--clusters", sdf.opt.clusters);
  set("--lambda", sdf.opt.smoothing_lambda);
  set("--min-part-area", sdf.opt.min_area_fraction);
  return base;
}

}  // namespace detail

/// Every offered policy with the options a command line gives, set on `base` (the defaults,
/// or the policies a database was built with: `recorded_segmentations`); the options are taken
/// from `args` whichever method is chosen, so none of them is left over as unknown.
inline offered_segmentations segmentations_from(arguments& args, offered_segmentations base = {}) {
  return detail::take_segmentation_options(args, std::move(base),
                                           [](std::string_view, std::string_view) {});
}

/// The first of the segmentation options `typed` (the `taken()` of the arguments
/// `segmentations_from` read) that sets none of the methods `methods`, with the method it
/// sets: an option a run of those methods would ignore. Empty when there is none.
inline std::optional<std::pair<std::string, std::string>> foreign_option(
    const std::vector<std::string>& methods, const std::vector<std::string>& typed) {
  std::optional<std::pair<std::string, std::string>> found;
  arguments again(typed);
  detail::take_segmentation_options(again, {}, [&](std::string_view option, std::string_view m) {
    if (!found && std::find(methods.begin(), methods.end(), m) == methods.end())
      found.emplace(option, m);
  });
  return found;
}

/// Refuses (a usage error) the first segmentation option of `typed` that belongs to none of
/// `methods` (`foreign_option`), which a run would ignore; `chosen`: whether --method was given
/// (if not, the message calls the method the default).
inline void refuse_foreign_options(const std::vector<std::string>& methods, bool chosen,
                                   const std::vector<std::string>& typed) {
  for (const auto& m : methods) with_segmentation_type(m, [](auto) {});  // names checked first
  const auto foreign = foreign_option(methods, typed);
  if (!foreign) return;
  std::string names;
  for (const auto& m : methods) names += (names.empty() ? "" : ", ") + m;
  throw usage_error((methods.size() > 1 ? "the segmentations " : "the segmentation ") + names +
                    (chosen ? "" : " (the default --method)") +
                    (methods.size() > 1 ? " have" : " has") + " no option " + foreign->first +
                    " (an option of --method " + foreign->second + ")");
}

/// The offered policies, the one named `name` rebuilt from the `parameters` a database
/// recorded and the others at their defaults: what `segmentations_from` sets a resumed run's
/// options on.
inline offered_segmentations recorded_segmentations(std::string_view name,
                                                    std::string_view parameters) {
  offered_segmentations offered;
  with_recorded_segmentation(name, parameters,
                             [&]<class S>(S s) { std::get<S>(offered) = std::move(s); });
  return offered;
}

}  // namespace arges::cli
