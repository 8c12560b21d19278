// arges/segmentation/merge_tree/upgrade.hpp: the one place where parameters recorded by an
// older arges are read with the behaviour of their time. A rule added later records its key;
// a text without the key was made before the rule, and the rule is off (or has its old
// default) in the options it reads into. A database file's version does not tell: the keys
// came in without a new file version, and from_parameters receives the recorded text alone.
#pragma once

#include <algorithm>
#include <string_view>
#include <type_traits>

#include "arges/parameters.hpp"
#include "arges/segmentation/merge_tree/crease.hpp"
#include "arges/segmentation/merge_tree/cut.hpp"
#include "arges/segmentation/merge_tree/handles.hpp"
#include "arges/segmentation/merge_tree/limbs.hpp"
#include "arges/segmentation/merge_tree/neck.hpp"
#include "arges/segmentation/merge_tree/stages.hpp"
#include "arges/segmentation/merge_tree/wall.hpp"

namespace arges::merge_tree {

namespace detail {
// `o` as the options of one pass, null when its pipeline has not that pass.
template <class Base, class Options>
Base* options_as(Options& o) {
  if constexpr (std::is_base_of_v<Base, Options>)
    return &o;
  else
    return nullptr;
}
}  // namespace detail

/// Sets in `o` (a pipeline's options, the defaults) the behaviour of the time before each key
/// absent from the recorded, non-empty `text`: without `fallback` no fallback; without `step`
/// `steps` levels and the narrowest; without `neck` no neck; without `neck_narrowing` none and
/// the limbs' persistence; without `wall` no wall; without `handles` no handles; without
/// `smoothing` the mesh's own angles; without `blade` no blades; without `crease` no crease
/// rule. The rules of passes `o` has not are skipped.
template <class Options>
void upgrade_recorded_parameters(std::string_view text, Options& o) {
  if (text.empty()) return;
  const auto pairs = parameter_pairs(text);
  const auto absent = [&](std::string_view key) {
    return std::none_of(pairs.begin(), pairs.end(), [&](const auto& p) { return p.first == key; });
  };
  if (auto* l = detail::options_as<limbs::options>(o); l && absent("fallback")) l->fallback = 0;
  if (auto* c = detail::options_as<cut::options>(o); c && absent("step")) {
    c->step = 0;
    c->narrowest = true;
  }
  if (auto* c = detail::options_as<cut::options>(o); c && absent("blade")) c->blade = 0;
  if (auto* n = detail::options_as<neck::options>(o); n && absent("neck")) n->neck = 0;
  if (auto* n = detail::options_as<neck::options>(o); n && absent("neck_narrowing")) {
    n->neck_narrowing = 0;
    n->neck_persistence = 1;
  }
  if (auto* w = detail::options_as<wall::options>(o); w && absent("wall")) w->wall = 0;
  if (auto* h = detail::options_as<handles::options>(o); h && absent("handles")) h->handles = 0;
  if (auto* m = detail::options_as<min_cut::options>(o); m && absent("smoothing"))
    m->katz_tal.smoothing = 0;
  if (auto* c = detail::options_as<crease::options>(o); c && absent("crease")) c->crease = 0;
}

}  // namespace arges::merge_tree
