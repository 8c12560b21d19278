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

namespace detail {

// The command line of `arges segment`, read and checked.
struct segment_options {
  std::function<segmentation(const topology&)> pipeline;  // the method and its options
  bool json = false;
  mesh_reading reading;
  std::optional<std::string> ply, svg, seg;  // the outputs
  std::string mesh;
};

inline segment_options read_segment_options(arguments& args) {
  segment_options o;
  const typed_options typed = take_segmentation_options(args);
  const auto method = args.option("--method");
  const std::string name = method.value_or(std::string(default_method));
  o.pipeline = segmentation_named(name, typed);
  refuse_foreign_options({name}, method.has_value(), typed);
  o.json = args.flag("--json");
  o.reading = mesh_reading_from(args);
  o.ply = args.option("--ply");
  o.svg = args.option("--svg");
  o.seg = args.option("--seg");
  const auto pos = args.positional();
  if (pos.size() != 1) throw usage_error("segment takes one mesh");
  input_files taken{{"the input mesh", pos[0]}};  // and each output named so far
  for (const auto& [option, out] : {std::pair{"--ply", o.ply}, {"--svg", o.svg}, {"--seg", o.seg}})
    if (out) {
      refuse_input_as_output(option, *out, taken);
      taken.push_back({std::string("the output of ") + option, *out});
    }
  o.mesh = pos[0];
  return o;
}

// The files --ply, --svg and --seg ask for, of the mesh `input` segmented as `s`.
inline void write_segment_outputs(const segment_options& o, const repaired_mesh& input,
                                  const segmentation& s) {
  const topology& t = input.topo;
  if (o.ply)
    write_file_atomically(
        *o.ply, [&](std::ostream& out) { write_segmentation_ply(out, t, s.labels); },
        "the coloured mesh (--ply)");
  if (o.svg)
    write_file_atomically(
        *o.svg,
        [&](std::ostream& out) {
          write_segmentation_svg(out, t, s,
                                 {.title = std::filesystem::path(o.mesh).filename().string()});
        },
        "the picture (--svg)");
  if (o.seg)
    write_file_atomically(
        *o.seg, [&](std::ostream& out) { write_seg(out, input_face_labels(input, s.labels)); },
        "the face labels (--seg)");
}

// The segmentation `s` of the mesh file `mesh`, read as `input` in `read_ms`, as --json has it.
inline void print_segment_json(const std::string& mesh, const repaired_mesh& input,
                               const segmentation& s, double read_ms) {
  const topology& t = input.topo;
  std::cout << "{\"mesh\": " << json_string(mesh) << ", \"vertices\": " << t.vertex_count()
            << ", \"faces\": " << t.face_count() << ", \"parts\": [";
  for (std::size_t i = 0; i < s.parts.size(); ++i) {
    const auto& p = s.parts[i];
    std::cout << (i ? ", " : "") << "{\"label\": " << p.label << ", \"kind\": \""
              << to_string(p.kind) << '"' << ", \"faces\": " << p.faces
              << ", \"area_fraction\": " << p.area_fraction;
    if (p.label > 0)
      std::cout << ", \"representative\": " << p.representative << ", \"source\": " << p.source;
    std::cout << "}";
  }
  std::cout << "], \"salient_points\": " << s.salient.points.size()
            << ", \"groups\": " << s.salient.group_count()
            << ", \"repair\": " << input.report.to_json() << ", \"timings_ms\": {\"read\": " << read_ms;
  for (const auto& [stage, ms] : s.timings_ms) std::cout << ", " << json_string(stage) << ": " << ms;
  std::cout << "}}\n";
}

// The same as a table.
inline void print_segment_text(const std::string& mesh, const topology& t, const segmentation& s,
                               double read_ms) {
  std::printf("%s: %zu vertices, %zu faces, %zu salient points in %zu groups, "
              "%zu protrusions%s%s\n",
              mesh.c_str(), t.vertex_count(), t.face_count(), s.salient.points.size(),
              s.salient.group_count(), s.protrusion_count(),
              s.body_count() ? ", a body cut at a neck" : "",
              s.handle_count() == 1 ? ", a handle" : s.handle_count() > 1 ? ", handles" : "");
  std::printf("  part  kind        faces   area  representative\n");
  for (const auto& p : s.parts)
    std::printf("  %4d  %-10s %6zu  %5.1f%%  %s\n", p.label, to_string(p.kind), p.faces,
                100 * p.area_fraction, p.label == 0 ? "" : std::to_string(p.representative).c_str());
  std::printf("  time:  read %.1f ms", read_ms);
  for (const auto& [stage, ms] : s.timings_ms) std::printf(", %s %.1f ms", stage.c_str(), ms);
  std::printf("\n");
}

}  // namespace detail

inline int run_segment(int argc, char** argv) {
  const auto help = [] {
    return wrapped_usage(segment_usage) + segment_help + segmentation_options_help() + '\n' +
           repair_options_help() + '\n' + exit_status_help();
  };
  return run_command("segment", segment_usage, argc, argv, help, [](arguments& args) {
    const detail::segment_options o = detail::read_segment_options(args);
    const auto start = std::chrono::steady_clock::now();
    const repaired_mesh input = read_for_segmentation(o.mesh, o.reading.strict, o.reading.repair);
    const double read_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const segmentation s = o.pipeline(input.topo);
    detail::write_segment_outputs(o, input, s);
    if (o.json)
      detail::print_segment_json(o.mesh, input, s, read_ms);
    else
      detail::print_segment_text(o.mesh, input.topo, s, read_ms);
    return exit_ok;
  });
}

}  // namespace arges::cli
