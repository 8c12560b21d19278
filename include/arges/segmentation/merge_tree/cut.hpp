// arges/segmentation/merge_tree/cut.hpp: where each limb is cut, a contour per limb.
//
// `jump` (the default): sweep the limb's region in levels of pf from its meeting up; the cut
// is at the limb's base, where the cross-section has shrunk from the body's to the limb's
// (the jump, then the lowest level close to the limb's section, bisected, so that it does not
// move with the grid). A limb that ends in a blade (a fish's fluke, an airplane's wing) is
// cut at the blade's neck instead, where people cut it. `saddle`: at the meeting level. The
// levels are anchored at the body's size, not at the tip, which a hole may lower. `paper`:
// the paper's core approximation, boundaries and refinement on the limbs' maxima (they then
// replace the passes after this one). docs/merge-tree.md, "The cut".
// Definitions: cut.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/parameters.hpp"
#include "arges/segmentation/merge_tree/state.hpp"

namespace arges {

/// Where a limb is cut (merge_tree/cut.hpp).
enum class limb_cut { saddle, jump, paper };

inline const char* to_string(limb_cut c) {
  return c == limb_cut::saddle ? "saddle" : c == limb_cut::jump ? "jump" : "paper";
}
/// Sets `c` from its name; false when `text` names none.
inline bool from_string(std::string_view text, limb_cut& c) {
  return enum_from_string(text, c, {limb_cut::saddle, limb_cut::jump, limb_cut::paper});
}

namespace merge_tree {

/// A boundary per limb region (st.s.boundaries); lap "cut". With cut=paper, the paper's
/// stages to the labels instead (laps "core", "boundary", "refine", "labels").
struct cut {
  struct options {
    limb_cut cut = limb_cut::jump;  // saddle, jump or paper
    double step = 0.03;             // the sweep's levels apart: ratio of the least pf (0: `steps`)
    int steps = 16;                 // step 0: levels from the saddle to the tip, count
    int window = 2;                 // the jump: a level against the one this many levels below
    double search_fraction = 0.6;   // the jump: within this lower ratio of the sweep
    double min_ratio = 1.5;         // the jump: the least ratio of the two sections' perimeters
    double base_tolerance = 1.2;    // the base: a section at most this ratio of the limb's
    bool narrowest = false;         // the cut: the narrowest level above the jump instead
    double blade = 1.5;             // a blade: its widest section this ratio of its neck (0: off)
    double blade_aspect = 0.3;      // ... and flat: its loops' aspect ratio below this
    double blade_reach = 0.55;      // ... its neck within this lower ratio of the sweep
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("cut", o.cut,
            option_spec{.help = "where a limb is cut: its saddle, its base above the jump, or the "
                                "paper's stages"});
      visit("step", o.step,
            option_spec{
                .range = {0.001, 1, true},
                .unit = "share of the least pf",
                .help = "the sweep's levels apart (0: `steps` levels from the saddle to the tip)"});
      visit("steps", o.steps,
            option_spec{.range = {1, 1000},
                        .unit = "levels",
                        .help = "with step 0, the sweep's levels from the saddle to the tip"});
      visit("window", o.window,
            option_spec{.range = {1, 64},
                        .unit = "levels",
                        .help = "the jump compares a level with the one this many below"});
      visit("search_fraction", o.search_fraction,
            option_spec{.range = {0, 1},
                        .unit = "share of the sweep",
                        .help = "the jump is looked for over this lower share of the sweep"});
      visit("min_ratio", o.min_ratio,
            option_spec{.range = {1, 100},
                        .unit = "ratio of perimeters",
                        .help = "the least perimeter ratio that counts as a jump"});
      visit("base_tolerance", o.base_tolerance,
            option_spec{.range = {1, 100},
                        .unit = "ratio of sections",
                        .help = "the cut: the lowest section at most this times the limb's"});
      visit("narrowest", o.narrowest,
            option_spec{.help = "the cut: the narrowest level above the jump instead of the base"});
      visit("blade", o.blade,
            option_spec{.range = {0, 100},
                        .unit = "ratio of lengths",
                        .help = "a limb ending in a blade this many times its neck's length is cut "
                                "at the neck (0: never)"});
      visit(
          "blade_aspect", o.blade_aspect,
          option_spec{
              .range = {0, 1},
              .unit = "ratio of widths",
              .help = "a blade is flat: its widest section's width over its length is below this"});
      visit("blade_reach", o.blade_reach,
            option_spec{.range = {0, 1},
                        .unit = "share of the sweep",
                        .help = "the blade's neck lies within this lower share of the sweep"});
    }
  };
  options opt{};

  /// Tells the passes before it whether the paper's stages replace theirs (st.paper).
  void prepare(state& st) const { st.paper = opt.cut == limb_cut::paper; }
  void operator()(state& st) const;
};

namespace detail {

// The perimeters of the level sets of pf in one limb's region, levels low + k step apart.
struct sweep {
  double low = 0, step = 0;
  int count = 0;
  int last = 0;                   // the highest level the jump is looked for at
  std::vector<double> perimeter;  // per level
  std::vector<index_t> faces;     // the region's faces
};

// The sweep of region g from `low` (its meeting) to `high` (its tip).
void sweep_region(const state& st, const cut::options& opt, int g, double low, double high,
                  sweep& out);
// The level of the jump (its section at least `min_ratio` smaller than `window` levels below),
// -1 when none.
int jump_level(const sweep& w, const cut::options& opt);
// The level of a blade's neck above the jump `best`, when the limb ends in a blade.
std::optional<double> blade_neck(const state& st, const sweep& w, const cut::options& opt, int g,
                                 int best);
// The limb's base below the jump `best`, bisected between two levels.
double limb_base(const state& st, const sweep& w, const cut::options& opt, int best);
// The level where region g is cut, `low` when no rule applies.
double cut_level(const state& st, const cut::options& opt, int g, double low, double high,
                 sweep& w);
// The boundary of region g at `level`, at its saddle when no loop separates it there.
partition_boundary limb_boundary(const state& st, int g, double low, double level);
// cut=paper: the paper's stages on the limbs as groups of salient points, to the labels.
void paper_stages(state& st);

}  // namespace detail

}  // namespace merge_tree
}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/segmentation/merge_tree/cut.ipp"
#endif
