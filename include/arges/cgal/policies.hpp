// arges/cgal/policies.hpp: the library's policies by name, the one place where a name becomes a
// type: the segmentations (paper, merge_tree, sdf, whole), the attribute sets (mpeg7, crsp,
// profile, crsp+profile, crsp+profile+edges) and the amplifiers of eq. 4 (power, coefficient).
// The `arges` tool and the Python module both choose through here, so that a database file
// records the same names and parameters whichever built it. In the cgal component because sdf
// needs CGAL.
//
// Each policy's options are those its options structs declare (parameters.hpp):
// `for_each_options_struct` visits them, so that a command line's flags, Python's keyword
// arguments and their help are made from the declarations (docs/tool.md, docs/python.md).
#pragma once

#include "arges/cgal/component.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "arges/cgal/sdf_segmentation.hpp"
#include "arges/matching/arg_ground_distance.hpp"
#include "arges/error.hpp"
#include "arges/cgal/attributes/crsp.hpp"
#include "arges/cgal/attributes/crsp_profile.hpp"
#include "arges/cgal/attributes/crsp_profile_edges.hpp"
#include "arges/graph/geodesic_profile.hpp"
#include "arges/cgal/attributes/mpeg7.hpp"
#include "arges/parameters.hpp"
#include "arges/retrieval/database_file.hpp"
#include "arges/retrieval/fusion.hpp"
#include "arges/segmentation/merge_tree.hpp"
#include "arges/segmentation/segment.hpp"
#include "arges/segmentation/segmenter.hpp"
#include "arges/segmentation/whole_object.hpp"

namespace arges {

/// A name that is no offered policy's: an `invalid_argument` whose message lists the names.
struct unknown_policy : invalid_argument {
  using invalid_argument::invalid_argument;
};

/// Every segmentation policy offered by name, one of each.
using offered_segmentations =
    std::tuple<segmenter<>, merge_tree_segmenter, sdf_segmenter, whole_object>;

/// Every attribute policy offered by name.
using offered_attributes =
    std::tuple<attributes::mpeg7, attributes::crsp, attributes::geodesic_profile,
               attributes::crsp_profile, attributes::crsp_profile_edges>;

/// The segmentation without a choice (segmentation/segment.hpp's `default_segmentation`): the
/// merge tree, one part per limb (why: docs/merge-tree.md); "paper" is the paper's procedure.
inline constexpr std::string_view default_segmentation_name = default_segmentation::name;

/// The attributes without a choice: CRSP with the geodesic profile, which adds what does not
/// change with pose to CRSP's shape (docs/experiments/attributes.md).
inline constexpr std::string_view default_attributes = attributes::crsp_profile::name;

/// The share of the global distance fused with the part distance without a choice
/// (retrieval/fusion.hpp; its choice: docs/experiments/intrinsic.md);
/// only with the default segmentation: the paper's method and whole objects do not fuse unless
/// told.
inline constexpr double default_global_weight = 0.8;
inline double default_weight_of(std::string_view segmentation) {
  return segmentation == default_segmentation_name ? default_global_weight : 0.0;
}

namespace detail {

template <class Tuple>
std::vector<std::string> names_of() {
  return [&]<class... P>(std::type_identity<std::tuple<P...>>) {
    return std::vector<std::string>{std::string(P::name)...};
  }(std::type_identity<Tuple>{});
}

}  // namespace detail

/// The names of the offered segmentations and attribute sets, in their order.
inline std::vector<std::string> segmentation_names() {
  return detail::names_of<offered_segmentations>();
}
inline std::vector<std::string> attribute_names() { return detail::names_of<offered_attributes>(); }

/// Calls f(std::type_identity<S>{}) for the offered segmentation S named `name`; throws
/// `unknown_policy` for another name.
template <class F>
decltype(auto) with_segmentation_type(std::string_view name, F&& f) {
  if (name == segmenter<>::name) return f(std::type_identity<segmenter<>>{});
  if (name == merge_tree_segmenter::name) return f(std::type_identity<merge_tree_segmenter>{});
  if (name == sdf_segmenter::name) return f(std::type_identity<sdf_segmenter>{});
  if (name == whole_object::name) return f(std::type_identity<whole_object>{});
  throw unknown_policy("the segmentation is paper, merge_tree, sdf or whole, not \"" +
                       std::string(name) + "\"");
}

/// Calls f(S) with the segmentation named `name` rebuilt from its `parameters()` `parameters`
/// (a database's record; keys absent keep their defaults). Throws `unknown_policy`, or
/// `invalid_argument` for parameters it does not read.
template <class F>
decltype(auto) with_segmentation(std::string_view name, std::string_view parameters, F&& f) {
  return with_segmentation_type(name, [&]<class S>(std::type_identity<S>) -> decltype(auto) {
    return f(S::from_parameters(parameters));
  });
}

/// Calls f(std::type_identity<P>{}) for the offered attribute policy P named `name`; throws
/// `unknown_policy` for another name.
template <class F>
decltype(auto) with_attributes_type(std::string_view name, F&& f) {
  using namespace attributes;
  if (name == mpeg7::name) return f(std::type_identity<mpeg7>{});
  if (name == crsp::name) return f(std::type_identity<crsp>{});
  if (name == geodesic_profile::name) return f(std::type_identity<geodesic_profile>{});
  if (name == crsp_profile::name) return f(std::type_identity<crsp_profile>{});
  if (name == crsp_profile_edges::name) return f(std::type_identity<crsp_profile_edges>{});
  throw unknown_policy("unknown attribute set \"" + std::string(name) +
                       "\" (mpeg7, crsp, profile, crsp+profile or crsp+profile+edges)");
}

/// Calls f(P) with the attribute policy named `name` rebuilt from its `parameters()`.
template <class F>
decltype(auto) with_attributes(std::string_view name, std::string_view parameters, F&& f) {
  return with_attributes_type(name, [&]<class P>(std::type_identity<P>) -> decltype(auto) {
    return f(P::from_parameters(parameters));
  });
}

/// Calls f with the amplifier of eq. 4 named `name` (matching/arg_ground_distance.hpp); throws
/// `unknown_policy` for another name.
template <class F>
decltype(auto) with_amplifier(std::string_view name, F&& f) {
  if (name == "power") return f(amplify::power{});
  if (name == "coefficient") return f(amplify::coefficient{});
  throw unknown_policy("the amplifier is coefficient or power, not \"" + std::string(name) + "\"");
}

/// The parameters of the attribute policy P: `base` (its `parameters()`) with the options of
/// `typed` ("key=value ...") set on them, as P writes them. Throws `invalid_argument` for a
/// key P does not have or a value it does not take.
template <class P>
std::string parameters_with(const std::string& base, std::string_view typed) {
  auto pairs = parameter_pairs(base);
  for (auto& option : parameter_pairs(typed)) {
    // No structured binding here: Clang 14 cannot capture one in a lambda.
    const auto same = [&](const auto& p) { return p.first == option.first; };
    if (const auto it = std::find_if(pairs.begin(), pairs.end(), same); it != pairs.end())
      it->second = option.second;
    else
      pairs.push_back(std::move(option));
  }
  std::string text;
  for (const auto& [key, value] : pairs) text += (text.empty() ? "" : " ") + key + "=" + value;
  return P::from_parameters(text).parameters();
}

/// Throws `format_error` naming `file` when the policies its header `h` names are not offered
/// ones (a file of another program or version).
inline void check_recorded_names(const std::filesystem::path& file, const database_header& h) {
  try {
    with_attributes_type(h.policy_name, [](auto) {});
    with_segmentation_type(h.segmentation_name, [](auto) {});
  } catch (const unknown_policy& e) {
    throw format_error(file.string() + ": " + e.what());
  }
}

/// Calls f(P, S) with the attribute and segmentation policies that the database file `file`,
/// of header `h`, was built with, rebuilt from their recorded parameters (its fusion:
/// `global_fusion::from_parameters(h.fusion_parameters)`). A name that is not offered, or a
/// recorded value that does not read or is out of its range, is a `format_error` naming the
/// file: an error in the input.
template <class F>
decltype(auto) with_recorded_policies(const std::filesystem::path& file, const database_header& h,
                                      F&& f) {
  check_recorded_names(file, h);
  const auto recorded = [&](const char* what, const auto& build) {
    try {
      return build();
    } catch (const invalid_argument& e) {
      throw format_error(file.string() + ": the recorded " + what + ": " + e.what());
    }
  };
  return with_attributes_type(h.policy_name, [&]<class P>(std::type_identity<P>) -> decltype(auto) {
    P policy =
        recorded("attribute parameters", [&] { return P::from_parameters(h.policy_parameters); });
    return with_segmentation_type(
        h.segmentation_name, [&]<class S>(std::type_identity<S>) -> decltype(auto) {
          S segmentation = recorded("segmentation parameters",
                                    [&] { return S::from_parameters(h.segmentation_parameters); });
          return f(std::move(policy), std::move(segmentation));
        });
  });
}

/// A method's name as the paper's Table 1 writes it: "EMD-CRSP" (the paper's parts),
/// "EMD-CRSP/SDF" (CGAL's parts), "CRSP global" (the whole object).
/// "+G" follows a method fused with the global distance (`weight`, default the header's).
inline std::string method_name(const database_header& h, std::optional<double> weight = {}) {
  std::string a = h.policy_name;
  for (char& c : a) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (h.segmentation_name == whole_object::name) return a + " global";
  const std::string fused =
      weight.value_or(global_fusion::from_parameters(h.fusion_parameters).weight) > 0 ? "+G" : "";
  if (h.segmentation_name == merge_tree_segmenter::name) return "EMD-" + a + "/MT" + fused;
  if (h.segmentation_name == sdf_segmenter::name)
    return "EMD-" + a + "/SDF" +
           (sdf_segmenter::from_parameters(h.segmentation_parameters).opt.min_area_fraction > 0
                ? " merged"
                : "") +
           fused;
  return "EMD-" + a + fused;
}

/// Calls f(options) for each options struct of the policy `p` (a segmentation's stages, an
/// attribute set's parts), in the order its `parameters()` records them; `for_each_option` on
/// each gives every option of the policy. `p` may be const.
template <class Policy, class F>
void for_each_options_struct(Policy& p, F&& f) {
  using P = std::remove_const_t<Policy>;
  if constexpr (std::is_same_v<P, segmenter<>>) {
    f(p.protrusion.opt), f(p.salient.opt), f(p.core.opt), f(p.boundary.opt), f(p.refine.opt);
  } else if constexpr (std::is_same_v<P, attributes::crsp_profile>) {
    f(p.shape.opt), f(p.profile.opt), f(p.opt);
  } else if constexpr (std::is_same_v<P, attributes::crsp_profile_edges>) {
    f(p.parts.shape.opt), f(p.parts.profile.opt), f(p.parts.opt), f(p.opt);
  } else if constexpr (std::is_same_v<P, whole_object> || std::is_same_v<P, attributes::mpeg7>) {
    // no options
  } else {
    f(p.opt);
  }
}

/// Whether the policy `p` declares an option of the key `key`.
template <class Policy>
bool has_option(const Policy& p, std::string_view key) {
  bool found = false;
  for_each_options_struct(p, [&](const auto& opt) {
    for_each_option(opt, [&](std::string_view k, const auto&, const option_spec&) {
      found = found || k == key;
    });
  });
  return found;
}

}  // namespace arges
