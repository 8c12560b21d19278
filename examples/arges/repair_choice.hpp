// examples/arges/repair_choice.hpp: the repair options of the commands that read meshes
// (cgal/repair.hpp), their flags and help from `repair_options`' declaration (parameters.hpp).
#pragma once

#include <arges/cgal/repair.hpp>
#include <string>

#include "cli.hpp"

namespace arges::cli {

/// The repair options of every command that reads meshes, for its --help.
inline std::string repair_options_help() {
  return "Repair options (cgal/repair.hpp; refused with --strict):\n" +
         options_help(describe_options(repair_options{})) +
         "Filled holes are reported (holes filled, faces, vertices and area added, the largest\n"
         "hole's boundary) on stderr and in --json.";
}

/// The repair options typed in `args` (taken by name), on top of `base`; `typed` says whether
/// any was. Refused with `strict` (no repair runs).
inline repair_options repair_options_from(arguments& args, bool& typed,
                                          const repair_options& base = {}) {
  repair_options r = base;
  typed = apply_typed(r, take_declared(args, describe_options(repair_options{})));
  return r;
}

}  // namespace arges::cli
