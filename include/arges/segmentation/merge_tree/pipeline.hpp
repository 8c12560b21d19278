// arges/segmentation/merge_tree/pipeline.hpp: the merge-tree segmentation as a list of
// passes over one working state (state.hpp), composed at compile time like the paper's
// segmenter<> stages.
//
//   using mine = merge_tree::pipeline<merge_tree::passes<merge_tree::pf, merge_tree::min_cut,
//       merge_tree::limbs, merge_tree::cut, merge_tree::refinement, my_rule,
//       merge_tree::labels>>;                    // no wall, neck, crease or handles; a rule
//   mine seg;  seg.opt.stem = 0;                   // every pass's options, by their names
//
// A pass is a struct with an `options` struct (its fields() declare its keys, parameters.hpp)
// and `void operator()(state&) const`; it may have `void prepare(state&) const`, run before
// any pass runs. The passes run in the order of the list; `Record` is the order their keys
// are written by parameters() (the list itself unless given: the default keeps the order its
// databases recorded). The pipeline's options derive from every pass's, so a field is named
// as in its pass (`seg.opt.wall`); their names must differ across the passes.
// docs/merge-tree.md: what each pass does, and how to change, drop or add one.
#pragma once

#include <concepts>
#include <string>
#include <string_view>
#include <type_traits>

#include "arges/parameters.hpp"
#include "arges/segmentation/merge_tree/state.hpp"
#include "arges/segmentation/segmenter.hpp"

namespace arges::merge_tree {

/// A list of passes.
template <class... P>
struct passes {};

/// What a pass has (see the header comment).
template <class P>
concept pass = std::default_initializable<typename P::options> &&
    requires(const P& p, state& st, typename P::options& o) {
  P::options::fields(o, [](std::string_view, auto&, const auto&...) {});
  { p(st) } -> std::same_as<void>;
};

template <class Run, class Record = Run>
struct pipeline;

/// The passes `Run...` in their order, their keys written in the order of `Record...` (the
/// same passes).
template <pass... Run, pass... Record>
struct pipeline<passes<Run...>, passes<Record...>> {
  /// Every pass's options; fields() in the order of `Record`.
  struct options : Run::options... {
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      (Record::options::fields(part<typename Record::options>(o), visit), ...);
    }
    /// The options of pass P.
    template <class P>
    const typename P::options& of() const {
      return *this;
    }
    template <class P>
    typename P::options& of() {
      return *this;
    }

   private:
    template <class Base, class Self>
    static auto& part(Self& o) {
      if constexpr (std::is_const_v<Self>)
        return static_cast<const Base&>(o);
      else
        return static_cast<Base&>(o);
    }
  };
  static_assert(sizeof...(Run) == sizeof...(Record) &&
                    (std::is_base_of_v<typename Record::options, options> && ...),
                "Record lists the passes of Run, each once");
  options opt{};

  /// Its name in database files (segmenter.hpp, `segmentation_policy`).
  static constexpr std::string_view name = "merge_tree";
  std::string parameters() const { return parameters_of(opt); }
  /// The segmenter whose `parameters()` are `text`; absent keys keep today's defaults. A
  /// database file of an older version has the values its absent keys meant then added as it
  /// is read (retrieval/database_file.hpp, `detail::upgrade_recorded_parameters`).
  static pipeline from_parameters(std::string_view text) {
    return {options_from<options>(text, "merge_tree_segmenter")};
  }

  /// Pass P with its options.
  template <class P>
  P pass() const {
    return P{opt.template of<P>()};
  }

  /// The passes in turn; throws `invalid_argument` naming the option when one is out of its
  /// range.
  segmentation operator()(const topology& t) const {
    check_options(opt, "merge_tree_segmenter");
    state st(t);
    (prepare(pass<Run>(), st), ...);
    (run(pass<Run>(), st), ...);
    return std::move(st.s);
  }

 private:
  template <class P>
  static void prepare(const P& p, state& st) {
    if constexpr (requires { p.prepare(st); }) p.prepare(st);
  }
  template <class P>
  static void run(const P& p, state& st) {
    if (!st.done) p(st);
  }
};

}  // namespace arges::merge_tree
