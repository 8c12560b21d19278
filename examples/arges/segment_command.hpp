// examples/arges/segment_command.hpp: `arges segment`, a mesh segmented into core and
// protrusions, printed and pictured (docs/tool.md).
#pragma once

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <arges/cgal/io.hpp>
#include <arges/cgal/repair.hpp>
#include <arges/cgal/sdf_segmentation.hpp>
#include <arges/draw/ply.hpp>
#include <arges/draw/segmentation_svg.hpp>
#include <arges/retrieval/labels.hpp>
#include <arges/segmentation/scores.hpp>
#include <arges/segmentation/seg_file.hpp>
#include <arges/segmentation/segmenter.hpp>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "repair_choice.hpp"
#include "segmentation_choice.hpp"

namespace arges::cli {

/// Reads `path` and, unless `strict`, repairs it (cgal/repair.hpp); a repair is reported on
/// stderr. Throws `invalid_mesh` naming the file when the mesh is invalid and not repairable.
inline repaired_mesh read_for_segmentation(const std::filesystem::path& path, bool strict,
                                           const repair_options& options = {}) {
  if (strict) {
    repaired_mesh r;
    r.topo = read_topology(path);
    return r;
  }
  repaired_mesh r = read_repaired(path, options);
  if (r.report.changed)
    std::fprintf(stderr, "%s: %s\n", path.c_str(), r.report.to_string().c_str());
  return r;
}

inline constexpr const char* segment_usage =
    "arges segment MESH [--ply OUT.ply] [--svg OUT.svg] [--seg OUT.seg] [--strict] [--json] "
    "[--method paper|merge_tree|sdf|whole] [segmentation options] [repair options]";

inline constexpr const char* segment_help = R"(

Segments a closed triangle mesh (OFF, OBJ, PLY or STL) into its core and protrusions with the
method of Agathos et al. 2009, section 3.1, and prints the parts (faces, area share,
representative salient point) and the time of each stage.

  --ply OUT.ply   the mesh with per-face part colours (MeshLab, Blender)
  --svg OUT.svg   a picture: two orthographic views, flat shaded, coloured by part, with the
                  salient points (dots; representatives ringed yellow) and the partitioning
                  boundaries before refinement (blue)
  --seg OUT.seg   face labels in the Princeton Segmentation Benchmark's format: one line per
                  face of MESH as the file has them, in its order, 0 = core, 1..k =
                  protrusions; a face the repair removed (zero area, a dropped component)
                  takes the label of the kept face nearest to its centroid, a duplicate that
                  of its twin
  --strict        reject a mesh that is not a valid closed manifold instead of repairing it
                  (repair: flipped or duplicated faces, non-manifold edges and vertices,
                  zero-area faces, holes small against the object (repair options below),
                  extra components; what changed is reported on stderr and in --json)
  --json          one JSON object on stdout instead of the table:
                  {"mesh", "vertices", "faces", "parts": [{"label", "kind", "faces",
                   "area_fraction", "representative"}], "salient_points", "repair",
                   "timings_ms"}

No output may be the file MESH or another output (refused, exit status 2); each is written
to a temporary file renamed into place.
Segmentation options (below) of another method than --method's are refused (exit status 2).
)";

inline int run_segment(int argc, char** argv) {
  return run_command("segment", segment_usage, [&] {
    arguments args(argc, argv);
    if (printed_help(args, wrapped_usage(segment_usage) + segment_help + segmentation_options_help() +
                               '\n' + repair_options_help() + '\n' + exit_status_help()))
      return exit_ok;
    const typed_options typed = take_segmentation_options(args);
    const auto method = args.option("--method");
    const auto pipeline = segmentation_named(method.value_or(std::string(default_method)), typed);
    refuse_foreign_options({method.value_or(std::string(default_method))}, method.has_value(), typed);
    const bool json = args.flag("--json");
    const bool strict = args.flag("--strict");
    bool repair_typed = false;
    const repair_options repair_opts = repair_options_from(args, repair_typed);
    if (strict && repair_typed) throw usage_error("--strict runs no repair: no repair option");
    const auto ply = args.option("--ply"), svg = args.option("--svg"), seg = args.option("--seg");
    const auto pos = args.positional();
    if (pos.size() != 1) throw usage_error("segment takes one mesh");
    input_files taken{{"the input mesh", pos[0]}};  // and each output named so far
    for (const auto& [option, out] : {std::pair{"--ply", ply}, {"--svg", svg}, {"--seg", seg}})
      if (out) {
        refuse_input_as_output(option, *out, taken);
        taken.push_back({std::string("the output of ") + option, *out});
      }
    const auto start = std::chrono::steady_clock::now();
    const repaired_mesh input = read_for_segmentation(pos[0], strict, repair_opts);
    const topology& t = input.topo;
    const double read_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const segmentation s = pipeline(t);
    if (ply)
      write_file_atomically(
          *ply, [&](std::ostream& out) { write_segmentation_ply(out, t, s.labels); },
          "the coloured mesh (--ply)");
    if (svg)
      write_file_atomically(
          *svg,
          [&](std::ostream& out) {
            write_segmentation_svg(out, t, s,
                                   {.title = std::filesystem::path(pos[0]).filename().string()});
          },
          "the picture (--svg)");
    if (seg)
      write_file_atomically(
          *seg, [&](std::ostream& out) { write_seg(out, input_face_labels(input, s.labels)); },
          "the face labels (--seg)");
    if (json) {
      std::cout << "{\"mesh\": " << json_string(pos[0]) << ", \"vertices\": " << t.vertex_count()
                << ", \"faces\": " << t.face_count() << ", \"parts\": [";
      for (std::size_t i = 0; i < s.parts.size(); ++i) {
        const auto& p = s.parts[i];
        std::cout << (i ? ", " : "") << "{\"label\": " << p.label
                  << ", \"kind\": \"" << to_string(p.kind) << '"'
                  << ", \"faces\": " << p.faces << ", \"area_fraction\": " << p.area_fraction;
        if (p.label > 0)
          std::cout << ", \"representative\": " << p.representative << ", \"source\": " << p.source;
        std::cout << "}";
      }
      std::cout << "], \"salient_points\": " << s.salient.points.size()
                << ", \"groups\": " << s.salient.group_count()
                << ", \"repair\": " << input.report.to_json()
                << ", \"timings_ms\": {\"read\": " << read_ms;
      for (const auto& [stage, ms] : s.timings_ms)
        std::cout << ", " << json_string(stage) << ": " << ms;
      std::cout << "}}\n";
      return exit_ok;
    }
    std::printf("%s: %zu vertices, %zu faces, %zu salient points in %zu groups, "
                "%zu protrusions%s%s\n",
                pos[0].c_str(), t.vertex_count(), t.face_count(), s.salient.points.size(),
                s.salient.group_count(), s.protrusion_count(),
                s.body_count() ? ", a body cut at a neck" : "",
                s.handle_count() == 1 ? ", a handle" : s.handle_count() > 1 ? ", handles" : "");
    std::printf("  part  kind        faces   area  representative\n");
    for (const auto& p : s.parts)
      std::printf("  %4d  %-10s %6zu  %5.1f%%  %s\n", p.label, to_string(p.kind),
                  p.faces, 100 * p.area_fraction,
                  p.label == 0 ? "" : std::to_string(p.representative).c_str());
    std::printf("  time:  read %.1f ms", read_ms);
    for (const auto& [stage, ms] : s.timings_ms) std::printf(", %s %.1f ms", stage.c_str(), ms);
    std::printf("\n");
    return exit_ok;
  });
}

}  // namespace arges::cli
