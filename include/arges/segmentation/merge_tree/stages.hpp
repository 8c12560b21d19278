// arges/segmentation/merge_tree/stages.hpp: the passes every merge-tree pipeline has around
// its rules: `pf`, the protrusion function (protrusion.hpp, eq. 1: high at the tips of the
// limbs, low in the body), first; `min_cut`, the settings of the Katz-Tal minimum cut that
// the refinement, the crease rule and the paper's cut share; `labels`, the face labels and
// the parts' kinds, last. docs/merge-tree.md, "The frame".
// Definitions: stages.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include "arges/compiled.hpp"
#include "arges/parameters.hpp"
#include "arges/segmentation/merge_tree/state.hpp"
#include "arges/segmentation/refine.hpp"

namespace arges::merge_tree {

/// pf sampled from `B` base vertices (protrusion::sampled); lap "protrusion".
struct pf {
  struct options {
    int base_vertices = 64;  // pf's base vertices: count
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit(
          "base_vertices", o.base_vertices,
          option_spec{.range = {1, 1024},
                      .unit = "vertices",
                      .help = "base vertices of the sampled protrusion function (Hilaga et al.)"});
    }
  };
  options opt{};

  void operator()(state& st) const;
};

/// The minimum cut's settings (refine.hpp), into st.katz for the passes that cut; no lap.
/// The default smooths the angles 5 steps, so that a noisy scan's cut follows the crease.
struct min_cut {
  struct options {
    refine::katz_tal::options katz_tal{.smoothing = 5};  // band, eta, smoothing (refine.hpp)
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      refine::katz_tal::options::fields(o.katz_tal, visit);
    }
  };
  options opt{};

  void operator()(state& st) const { st.katz = refine::katz_tal{opt.katz_tal}; }
};

/// The face labels (segmenter<>::assign_labels) and the kinds of the parts the core passes
/// added (a body, handles); lap "labels". No options.
struct labels {
  struct options {
    template <class Self, class Visit>
    static void fields(Self&, Visit&&) {}
  };
  options opt{};

  void operator()(state& st) const;
};

}  // namespace arges::merge_tree

#ifndef ARGES_COMPILED
#include "arges/segmentation/merge_tree/stages.ipp"
#endif
