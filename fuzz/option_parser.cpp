// fuzz/option_parser.cpp: libFuzzer target of the option parsers. The first byte chooses what
// reads the rest: 0, the tool's segmentation options (`segmentations_from`) over the lines of
// the rest as command-line tokens; else the `from_parameters` of one policy (parameters.hpp's
// `parameter_text` and `options_from` underneath) over the rest as a parameter text. What
// parses must print parameters that parse back to the same; anything else must throw an
// arges::error or a usage error.
#include <arges/cgal/attributes/crsp.hpp>
#include <arges/cgal/attributes/crsp_profile.hpp>
#include <arges/cgal/attributes/crsp_profile_edges.hpp>
#include <arges/cgal/attributes/mpeg7.hpp>
#include <arges/cgal/repair.hpp>
#include <arges/graph/geodesic_profile.hpp>
#include <arges/retrieval/fusion.hpp>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "arges/segmentation_choice.hpp"

namespace {

// P's parameters parse back to themselves.
template <class P>
void round_trip(const P& p) {
  const std::string text = p.parameters();
  if (P::from_parameters(text).parameters() != text) std::abort();
}

template <class P>
void parse(std::string_view text) {
  round_trip(P::from_parameters(std::string(text)));
}

void parse_command_line(std::string_view text) {
  std::vector<std::string> tokens;
  for (std::size_t b = 0; b <= text.size();) {
    const std::size_t e = std::min(text.find('\n', b), text.size());
    tokens.emplace_back(text.substr(b, e - b));
    b = e + 1;
  }
  arges::cli::arguments args(tokens);
  const arges::cli::typed_options typed = arges::cli::take_segmentation_options(args);
  (void)args.positional();
  std::apply(
      [&](const auto&... s) {
        ((arges::cli::foreign_option({std::string(s.name)}, typed)
              ? void()
              : round_trip(arges::cli::with_typed(s, typed))),
         ...);
      },
      arges::offered_segmentations{});
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  namespace a = arges::attributes;
  try {
    switch (data[0] % 12) {
      case 0: parse_command_line(text); break;
      case 1: parse<arges::segmenter<>>(text); break;
      case 2: parse<arges::merge_tree_segmenter>(text); break;
      case 3: parse<arges::sdf_segmenter>(text); break;
      case 4: parse<arges::whole_object>(text); break;
      case 5: parse<a::mpeg7>(text); break;
      case 6: parse<a::crsp>(text); break;
      case 7: parse<a::geodesic_profile>(text); break;
      case 8: parse<a::crsp_profile>(text); break;
      case 9: parse<a::crsp_profile_edges>(text); break;
      case 10: parse<arges::global_fusion>(text); break;
      default: parse<arges::repair_options>(text); break;
    }
  } catch (const arges::error&) {
  } catch (const arges::cli::usage_error&) {
  }
  return 0;
}
