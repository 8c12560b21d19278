// examples/arges/repair_choice.hpp: the repair options of the commands that read meshes
// (cgal/repair.hpp): --max-hole-perimeter, --max-hole-area, --repair-max-loss.
#pragma once

#include <arges/cgal/repair.hpp>
#include <string>

#include "cli.hpp"

namespace arges::cli {

/// The repair options of every command that reads meshes.
inline constexpr const char* repair_options_help =
    R"(Repair options (cgal/repair.hpp; refused with --strict):
  --max-hole-perimeter X  fill a hole whose boundary is at most X * sqrt(surface area) long
                          (default 1.5; the boundary zigzags along the edges); a longer opening
                          refuses the mesh, the message naming its edges and length
  --max-hole-area X       the patches together add at most X of the surface area
                          (default 0.1); more refuses the mesh
  --repair-max-loss X     a repair may remove or reshape at most X of the mesh's faces, and
                          of its area (default 0.05; zero-area faces, those of dropped
                          components, those an edge flip reshaped; not a duplicate of a kept
                          face); more refuses the mesh, saying how much would be lost
Filled holes are reported (holes filled, faces, vertices and area added, the largest hole's
boundary) on stderr and in --json.)";

/// The repair options typed in `args` (taken by name), on top of `base`; `typed` says whether
/// any was. Refused with `strict` (no repair runs).
inline repair_options repair_options_from(arguments& args, bool& typed,
                                          const repair_options& base = {}) {
  repair_options r = base;
  typed = false;
  if (const auto v = args.option("--max-hole-perimeter")) {
    r.max_hole_perimeter = number<double>("--max-hole-perimeter", *v, range_of(r, r.max_hole_perimeter).value());
    typed = true;
  }
  if (const auto v = args.option("--max-hole-area")) {
    r.max_patch_area = number<double>("--max-hole-area", *v, range_of(r, r.max_patch_area).value());
    typed = true;
  }
  if (const auto v = args.option("--repair-max-loss")) {
    r.max_loss = number<double>("--repair-max-loss", *v, range_of(r, r.max_loss).value());
    typed = true;
  }
  return r;
}

}  // namespace arges::cli
