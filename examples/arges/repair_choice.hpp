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

/// A usage error when both --strict and a repair option are given: with --strict no repair
/// runs, so the option would be ignored.
inline void refuse_repair_with_strict(bool strict, bool repair_typed) {
  if (strict && repair_typed) throw usage_error("--strict runs no repair: no repair option");
}

/// How the tool reads a mesh file: repaired with these options, or validated only ("strict").
struct mesh_reading {
  bool strict = false;
  repair_options repair;
  /// As a database's meshes were read, by its recorded repair parameters.
  static mesh_reading recorded(const std::string& repair_parameters) {
    if (repair_parameters == "strict") return {true, {}};
    return {false, repair_options::from_parameters(repair_parameters)};
  }
};

/// --strict and the repair options typed in `args`, taken; a usage error with both.
inline mesh_reading mesh_reading_from(arguments& args) {
  mesh_reading r;
  r.strict = args.flag("--strict");
  bool repair_typed = false;
  r.repair = repair_options_from(args, repair_typed);
  refuse_repair_with_strict(r.strict, repair_typed);
  return r;
}

}  // namespace arges::cli
