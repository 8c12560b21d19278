// arges/segmentation/segmenter.hpp: the paper's segmentation (section 3.1) as a pipeline of
// policies: protrusion function, salient points, core approximation, partitioning
// boundaries, min-cut refinement, face labels.
//
//   arges::segmenter<> seg;                                   // the paper's stages
//   arges::segmenter<arges::protrusion::exact> exact_seg;     // swap one stage
//   arges::segmentation s = seg(topo);                        // labels + every stage's output
//
// Labels: 0 = core, 1..k = protrusions. Where two refined protrusions claim the same face,
// the smaller protrusion keeps it (the more specific part: a finger inside a hand's claim); a
// protrusion left with less than half of its faces, or without a valid boundary, is dropped
// and its faces return to the core. So is a protrusion that would leave the core without a
// face: its cut went round the body, not round a protrusion. (Dropping also the protrusions
// that hold half of the core approximation's vertices scored worse on the PSB, so it is not
// done: docs/performance.md, "Measured choices cited by the code".) Protrusions are numbered by
// decreasing pf of their representative salient point, so the numbering follows the geometry,
// not the vertex order.
#pragma once

#include <algorithm>
#include <chrono>
#include <concepts>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "arges/mesh/topology.hpp"
#include "arges/parameters.hpp"
#include "arges/segmentation/boundary.hpp"
#include "arges/segmentation/core.hpp"
#include "arges/segmentation/protrusion.hpp"
#include "arges/segmentation/refine.hpp"
#include "arges/segmentation/salient.hpp"

namespace arges {

/// What a part is: the core (label 0), a protrusion (a limb), or one of the parts the merge
/// tree finds on the core (merge_tree/neck.hpp's second body, merge_tree/handles.hpp's
/// handles), their own parts in the labels but part of the core in an object's ARG.
enum class part_kind { core, protrusion, body, handle };

/// "core", "protrusion", "body" or "handle": what the tool and the bindings print as a part's
/// kind.
inline const char* to_string(part_kind k) {
  switch (k) {
    case part_kind::core: return "core";
    case part_kind::protrusion: return "protrusion";
    case part_kind::body: return "body";
    case part_kind::handle: return "handle";
  }
  return "protrusion";
}

/// One part of a segmentation.
struct segment_part {
  int label = 0;                 // 0 = core
  std::size_t faces = 0;
  double area_fraction = 0;
  index_t representative = -1;   // protrusions: the representative salient point
  index_t source = -1;           // protrusions: the refined source
  // Set by assign_labels (core, protrusion); body and handle by the merge tree. A part past
  // the first that is no body or handle counts as a protrusion (protrusion_count, arg_labels).
  part_kind kind = part_kind::core;
};

/// The output of a segmenter: per-face labels, the parts, and every stage's output for
/// inspection and drawing. `boundaries[i]` and `refined[i]` belong to group i of `salient`;
/// `group_label[i]` is the label group i received (-1: dropped).
struct segmentation {
  std::vector<int> labels;  // per face
  std::vector<segment_part> parts;
  std::vector<double> pf;
  salient_points salient;
  core_approximation core;
  std::vector<partition_boundary> boundaries;
  std::vector<refined_part> refined;
  std::vector<int> group_label;
  // The faces of each limb the labels put in the core by the merge tree's crease rule
  // (merge_tree/crease.hpp: a fish's head): a protrusion of an object's ARG all the same (arg_labels).
  std::vector<std::vector<index_t>> body_limbs;
  std::vector<std::pair<std::string, double>> timings_ms;  // stage, milliseconds

  /// The parts of kind `k`.
  std::size_t count(part_kind k) const {
    return static_cast<std::size_t>(
        std::ranges::count_if(parts, [k](const segment_part& p) { return p.kind == k; }));
  }
  /// The protrusions: the parts besides the core, the bodies cut at a neck and the handles.
  std::size_t protrusion_count() const {
    return parts.empty() ? 0 : parts.size() - 1 - body_count() - handle_count();
  }
  /// The bodies cut at a neck (merge_tree/neck.hpp).
  std::size_t body_count() const { return count(part_kind::body); }
  /// The handles of the core (merge_tree/handles.hpp).
  std::size_t handle_count() const { return count(part_kind::handle); }
};

/// The labels an object's ARG is built from: `s.labels` with every body (a second body cut at
/// a neck) and every handle joined to the core, the protrusions numbered 1..k in their order,
/// then the body limbs k+1, k+2, ... (their faces, of the core or a handle since). The paper's
/// ARG is a star of one core and its protrusions; a body is not a protrusion of the other, and
/// as one it cost retrieval on the PSB, as did a handle; a body limb (a fish's head) in the core
/// cost retrieval too (docs/merge-tree.md).
inline std::vector<int> arg_labels(const segmentation& s) {
  std::vector<int> to(s.parts.size(), 0);
  int next = 1;
  for (std::size_t l = 1; l < s.parts.size(); ++l)
    if (s.parts[l].kind != part_kind::body && s.parts[l].kind != part_kind::handle) to[l] = next++;
  if (next == static_cast<int>(s.parts.size()) && s.body_limbs.empty()) return s.labels;
  std::vector<int> labels(s.labels.size());
  for (std::size_t f = 0; f < labels.size(); ++f) labels[f] = to[s.labels[f]];
  for (const auto& limb : s.body_limbs) {
    bool any = false;
    for (index_t f : limb)
      if (to[s.labels[f]] == 0) {
        labels[f] = next;
        any = true;
      }
    next += any;
  }
  return labels;
}

/// Records the stages of a segmentation in its `timings_ms`: `lap("stage")` adds the time since
/// the previous lap (or the timer's start) under that name.
class stage_timer {
 public:
  explicit stage_timer(segmentation& s) : s_(s) {}
  void operator()(const char* stage) {
    const auto now = clock::now();
    s_.timings_ms.emplace_back(stage,
                               std::chrono::duration<double, std::milli>(now - start_).count());
    start_ = now;
  }

 private:
  using clock = std::chrono::steady_clock;
  segmentation& s_;
  clock::time_point start_ = clock::now();
};

/// What the retrieval database (retrieval/database.hpp) asks of a segmentation policy:
///   - `S::name`: a `std::string_view` constant naming it in database file headers ("paper");
///   - `s.parameters()`: its options as a string, so that a database records how its parts
///     were made and refuses to mix two segmentations;
///   - `s(t)`: the `segmentation` of a validated topology, labels 0..k-1 all used, 0 the part
///     the ARG calls the core (fixed node, eqs. 4-5).
/// Models: `segmenter<...>` ("paper"), `whole_object` (segmentation/whole_object.hpp) and
/// `sdf_segmenter` (cgal/sdf_segmentation.hpp).
template <class S>
concept segmentation_policy = requires(const S& s, const topology& t) {
  { S::name } -> std::convertible_to<std::string_view>;
  { s.parameters() } -> std::convertible_to<std::string>;
  { s(t) } -> std::same_as<segmentation>;
};

namespace detail {

// A stage whose options list their fields (parameters.hpp): the paper's stages.
template <class Stage>
concept listed_options = requires(typename Stage::options& o) {
  Stage::options::fields(o, [](std::string_view, auto&, const auto&...) {});
};

// Checks a stage's listed options against their ranges (parameters.hpp `check_options`).
template <class Stage>
void check_stage(const Stage& s) {
  if constexpr (listed_options<Stage>) check_options(s.opt, "segmenter");
}

// A stage's options for `segmenter::parameters`: its listed fields, else its own
// `parameters()` when it has them (a stage of the user's).
template <class Stage>
void describe(std::ostream& o, const Stage& s) {
  if constexpr (listed_options<Stage>)
    write_parameters(o, s.opt);
  else if constexpr (requires { { s.parameters() } -> std::convertible_to<std::string>; })
    o << ' ' << s.parameters();
  else
    o << " (a custom stage)";
}

}  // namespace detail

/// The segmentation pipeline of section 3.1, one policy per stage.
template <protrusion_policy Protrusion = protrusion::sampled,
          salient_policy Salient = salient::paper, core_policy Core = core::paper,
          boundary_policy Boundary = boundary::paper, refine_policy Refine = refine::katz_tal>
struct segmenter {
  Protrusion protrusion{};
  Salient salient{};
  Core core{};
  Boundary boundary{};
  Refine refine{};

  /// "paper" in database files, whatever the stages: `parameters()` tells them apart.
  static constexpr std::string_view name = "paper";

  /// The stages' options ("pf=sampled base_vertices=64 ... convex_eta=0.1 length_weighted=0").
  std::string parameters() const {
    std::ostringstream o;
    if constexpr (requires { Protrusion::name; })
      o << "pf=" << Protrusion::name;
    else
      o << "pf=custom";
    detail::describe(o, protrusion);
    detail::describe(o, salient);
    detail::describe(o, core);
    detail::describe(o, boundary);
    detail::describe(o, refine);
    return o.str();
  }

  /// The segmenter whose `parameters()` are `text`, for stages that list their options (the
  /// paper's): how a database's segmentation is rebuilt from its file. Keys absent keep their
  /// defaults. Throws `invalid_argument` for another protrusion function, a key that is no
  /// stage's option, or a value that does not read.
  static segmenter from_parameters(std::string_view text)
    requires(detail::listed_options<Protrusion> && detail::listed_options<Salient> &&
             detail::listed_options<Core> && detail::listed_options<Boundary> &&
             detail::listed_options<Refine> && requires { Protrusion::name; })
  {
    parameter_text p(text);
    if (const auto pf = p.take("pf"); pf && *pf != Protrusion::name)
      throw invalid_argument("segmenter: the parameters \"" + std::string(text) +
                             "\" are of the protrusion function " + *pf + ", not " +
                             std::string(Protrusion::name));
    segmenter s;
    p.read(s.protrusion.opt);
    p.read(s.salient.opt);
    p.read(s.core.opt);
    p.read(s.boundary.opt);
    p.read(s.refine.opt);
    p.expect_all_read("segmenter");
    return s;
  }

  /// Throws `invalid_argument` naming the option when a stage's option is out of its range
  /// (parameters.hpp `check_options`).
  segmentation operator()(const topology& t) const {
    detail::check_stage(protrusion), detail::check_stage(salient), detail::check_stage(core);
    detail::check_stage(boundary), detail::check_stage(refine);
    segmentation s;
    stage_timer lap(s);
    s.pf = protrusion(t);
    lap("protrusion");
    s.salient = salient(t, s.pf);
    lap("salient");
    s.core = core(t, s.pf, s.salient);
    lap("core");
    s.boundaries = boundary(t, s.pf, s.salient, s.core);
    lap("boundary");
    for (const auto& b : s.boundaries) s.refined.push_back(refine(t, b));
    lap("refine");
    assign_labels(t, s);
    lap("labels");
    return s;
  }

  /// Face labels from the refined parts (see the header comment for the rules).
  static void assign_labels(const topology& t, segmentation& s) {
    const std::size_t nf = t.face_count();
    const std::size_t groups = s.refined.size();
    std::vector<std::size_t> order;
    for (std::size_t g = 0; g < groups; ++g)
      if (s.refined[g].valid) order.push_back(g);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return s.refined[a].faces.size() < s.refined[b].faces.size();
    });
    std::vector<int> owner(nf, -1);
    std::vector<char> kept(groups, 0);
    std::size_t unowned = nf;
    for (std::size_t g : order) {
      std::size_t free = 0;
      for (index_t f : s.refined[g].faces) free += owner[f] < 0;
      if (2 * free < s.refined[g].faces.size()) continue;  // mostly inside a smaller part
      if (free >= unowned) continue;                         // the body, not a part
      unowned -= free;
      kept[g] = 1;
      for (index_t f : s.refined[g].faces)
        if (owner[f] < 0) owner[f] = static_cast<int>(g);
    }
    // Groups are numbered by decreasing representative pf (salient.hpp): labels follow them.
    s.group_label.assign(groups, -1);
    int next = 1;
    for (std::size_t g = 0; g < groups; ++g)
      if (kept[g]) s.group_label[g] = next++;
    s.labels.assign(nf, 0);
    for (std::size_t f = 0; f < nf; ++f)
      if (owner[f] >= 0) s.labels[f] = s.group_label[owner[f]];

    s.parts.assign(static_cast<std::size_t>(next), {});
    for (int l = 0; l < next; ++l) {
      s.parts[l].label = l;
      s.parts[l].kind = l == 0 ? part_kind::core : part_kind::protrusion;
    }
    for (std::size_t f = 0; f < nf; ++f) {
      auto& p = s.parts[s.labels[f]];
      ++p.faces;
      p.area_fraction += t.face_areas[f] / t.area;
    }
    for (std::size_t g = 0; g < groups; ++g)
      if (s.group_label[g] > 0) {
        auto& p = s.parts[s.group_label[g]];
        p.representative = s.boundaries[g].representative;
        p.source = s.boundaries[g].source;
      }
  }
};

static_assert(segmentation_policy<segmenter<>>);

}  // namespace arges
