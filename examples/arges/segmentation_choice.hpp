// examples/arges/segmentation_choice.hpp: the segmentation options of the commands that
// segment (segment, seg-eval, index, query, match). The policies come by name from the library
// (arges/cgal/policies.hpp), their options from their declarations (parameters.hpp): a flag is
// "--" + an option's key with '_' -> '-', and sets that option of the chosen method (of each
// chosen method that declares it, seg-eval's list); an option no chosen method declares is
// refused. docs/tool.md lists them.
#pragma once

#include <arges/cgal/policies.hpp>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "cli.hpp"

namespace arges::cli {

using arges::offered_segmentations;

/// The method the commands run without --method (arges/cgal/policies.hpp; docs/results.md says
/// why).
inline constexpr std::string_view default_method = default_segmentation_name;

/// A usage error for a name that is no offered segmentation's.
inline void check_segmentation_name(std::string_view name) {
  try {
    arges::with_segmentation_type(name, [](auto) {});
  } catch (const unknown_policy& e) {
    throw usage_error(e.what());
  }
}

/// The library's `with_segmentation_type`, an unknown name a usage error.
template <class F>
decltype(auto) with_segmentation_type(std::string_view name, F&& f) {
  check_segmentation_name(name);
  return arges::with_segmentation_type(name, std::forward<F>(f));
}

/// The options the policy `p` declares, its values as the defaults.
template <class Policy>
std::vector<option_description> declarations_of(const Policy& p) {
  std::vector<option_description> out;
  for_each_options_struct(p, [&](const auto& opt) {
    const auto d = describe_options(opt);
    out.insert(out.end(), d.begin(), d.end());
  });
  return out;
}

/// `s` with the options of `typed` that it declares set on it (a usage error naming the flag
/// for a value it does not take).
template <class S>
S with_typed(S s, const typed_options& typed) {
  for_each_options_struct(s, [&](auto& opt) { apply_typed(opt, typed); });
  return s;
}

/// The names of the offered methods that declare the option `key`.
inline std::vector<std::string> methods_declaring(std::string_view key) {
  std::vector<std::string> out;
  std::apply(
      [&](const auto&... s) {
        ((has_option(s, key) ? (void)out.emplace_back(s.name) : void()), ...);
      },
      offered_segmentations{});
  return out;
}

/// The segmentation options typed in `args`, taken from it: the flags of every offered
/// method's options. A value that no method declaring it takes is a usage error here; one that
/// the chosen method does not take, when the method's options are set (`with_typed`).
inline typed_options take_segmentation_options(arguments& args) {
  std::vector<option_description> known;
  std::apply(
      [&](const auto&... s) {
        (([&] {
           const auto d = declarations_of(s);
           known.insert(known.end(), d.begin(), d.end());
         }()),
         ...);
      },
      offered_segmentations{});
  typed_options typed = take_declared(args, known);
  for (const auto& t : typed) {
    std::optional<usage_error> refused;
    bool taken = false;
    std::apply(
        [&](const auto&... s) {
          (([&] {
             if (taken || !has_option(s, t.key)) return;
             try {
               (void)with_typed(s, {t});
               taken = true;
             } catch (const usage_error& e) {
               if (!refused) refused = e;
             }
           }()),
           ...);
        },
        offered_segmentations{});
    if (!taken && refused) throw *refused;
  }
  return typed;
}

/// The `parameters()` of the method named `name` with the options `typed` set on `base`'s
/// (default: the method's defaults).
inline std::string parameters_named(std::string_view name, const typed_options& typed,
                                    std::string_view base = {}) {
  return with_segmentation_type(name, [&]<class S>(std::type_identity<S>) {
    return with_typed(base.empty() ? S{} : S::from_parameters(base), typed).parameters();
  });
}

/// The method named `name` with the options `typed`, as a function of the topology.
inline std::function<segmentation(const topology&)> segmentation_named(std::string_view name,
                                                                       const typed_options& typed) {
  return with_segmentation_type(name, [&]<class S>(std::type_identity<S>) {
    return std::function<segmentation(const topology&)>(with_typed(S{}, typed));
  });
}

/// The first option of `typed` that none of the methods `methods` declares, with a method that
/// does: an option a run of those methods would ignore. Empty when there is none.
inline std::optional<std::pair<std::string, std::string>> foreign_option(
    const std::vector<std::string>& methods, const typed_options& typed) {
  for (const auto& t : typed) {
    const auto declaring = methods_declaring(t.key);
    bool ours = false;
    for (const auto& m : methods)
      ours = ours || std::find(declaring.begin(), declaring.end(), m) != declaring.end();
    if (!ours) return std::pair{t.flag, declaring.front()};
  }
  return std::nullopt;
}

/// Refuses (a usage error) the first option of `typed` that belongs to none of `methods`
/// (`foreign_option`), which a run would ignore; `chosen`: whether --method was given (if not,
/// the message calls the method the default).
inline void refuse_foreign_options(const std::vector<std::string>& methods, bool chosen,
                                   const typed_options& typed) {
  for (const auto& m : methods) check_segmentation_name(m);  // names checked first
  const auto foreign = foreign_option(methods, typed);
  if (!foreign) return;
  std::string names;
  for (const auto& m : methods) names += (names.empty() ? "" : ", ") + m;
  throw usage_error((methods.size() > 1 ? "the segmentations " : "the segmentation ") + names +
                    (chosen ? "" : " (the default --method)") +
                    (methods.size() > 1 ? " have" : " has") + " no option " + foreign->first +
                    " (an option of --method " + foreign->second + ")");
}

/// The segmentation options of the commands' --help, from the declarations.
inline std::string segmentation_options_help() {
  std::string out =
      "segmentation options (docs/tool.md): the options of the methods, each from its\n"
      "declaration; a flag sets the option of that name of the chosen method\n"
      "  --method paper|merge_tree|sdf|whole   the parts: merge_tree (default: one part per\n"
      "                         persistent maximum of pf, segmentation/merge_tree.hpp), the\n"
      "                         paper's segmentation (section 3.1), CGAL's shape diameter\n"
      "                         function segmentation, or one part, the whole object; seg-eval\n"
      "                         takes a list (--method paper,sdf) and scores each in the same "
      "run\n";
  std::apply(
      [&](const auto&... s) {
        (([&] {
           const auto d = declarations_of(s);
           if (!d.empty()) out += options_help(d, s.name);
         }()),
         ...);
      },
      offered_segmentations{});
  return out;
}

}  // namespace arges::cli
