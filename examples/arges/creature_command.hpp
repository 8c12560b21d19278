// examples/arges/creature_command.hpp: `arges creature`, a generated test shape as a file.
#pragma once

#include <CGAL/IO/polygon_soup_io.h>

#include <arges/cgal/generate/creature.hpp>
#include <arges/cgal/io.hpp>
#include <arges/segmentation/seg_file.hpp>
#include <cctype>
#include <filesystem>
#include <sstream>
#include <string>

#include "cli.hpp"

namespace arges::cli {

inline constexpr const char* creature_usage =
    "arges creature OUT [--limbs K] [--bend RADIANS] [--vertices N] [--jitter X] [--seed S] "
    "[creature options] [--labels OUT.seg]";

inline constexpr const char* creature_help = R"(

Writes a generated creature, a closed manifold body with limbs bent at a knee, each limb's
length and direction changed at random from the seed, to OUT (.off, .obj, .ply or .stl by its
extension); --labels also writes its ground-truth part of each face (0 = body, 1..K = limbs)
in the .seg format. The same options give the same mesh, bit for bit.
Creature options (cgal/creature.hpp):
)";

inline int run_creature(int argc, char** argv) {
  const auto help = [] {
    return wrapped_usage(creature_usage) + creature_help +
           options_help(describe_options(creature_options{})) + exit_status_help();
  };
  return run_command("creature", creature_usage, argc, argv, help, [](arguments& args) {
    // Each value within the range creature_options declares for its field.
    creature_options o;
    apply_typed(o, take_declared(args, describe_options(o)));
    const auto labels = args.option("--labels");
    const auto pos = args.positional();
    if (pos.size() != 1) throw usage_error("creature takes one output file");
    std::string ext = std::filesystem::path(pos[0]).extension().string();
    for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (ext != ".off" && ext != ".obj" && ext != ".ply" && ext != ".stl")
      throw usage_error("OUT is a .off, .obj, .ply or .stl file, not " + pos[0]);
    if (labels) refuse_input_as_output("--labels", *labels, {{"the output", pos[0]}});
    // The options are all make_creature reads: an option out of its range is a usage error.
    const creature c = [&] {
      try {
        return make_creature(o);
      } catch (const invalid_argument& e) {
        throw usage_error(e.what());
      }
    }();
    std::vector<cgal_point> points;
    for (Eigen::Index v = 0; v < c.mesh.V.rows(); ++v)
      points.emplace_back(c.mesh.V(v, 0), c.mesh.V(v, 1), c.mesh.V(v, 2));
    std::vector<std::vector<std::size_t>> faces;
    for (Eigen::Index f = 0; f < c.mesh.F.rows(); ++f)
      faces.push_back({static_cast<std::size_t>(c.mesh.F(f, 0)),
                       static_cast<std::size_t>(c.mesh.F(f, 1)),
                       static_cast<std::size_t>(c.mesh.F(f, 2))});
    // As CGAL's write_polygon_soup writes each format (PLY and STL binary).
    write_file_atomically(
        pos[0],
        [&](std::ostream& out) {
          const auto np = CGAL::parameters::stream_precision(17);
          if (ext == ".ply" || ext == ".stl") CGAL::IO::set_mode(out, CGAL::IO::BINARY);
          const bool written = ext == ".off"   ? CGAL::IO::write_OFF(out, points, faces, np)
                               : ext == ".obj" ? CGAL::IO::write_OBJ(out, points, faces, np)
                               : ext == ".ply" ? CGAL::IO::write_PLY(out, points, faces, np)
                                               : CGAL::IO::write_STL(out, points, faces, np);
          if (!written) throw std::runtime_error("cannot write " + pos[0]);
        },
        "the creature");
    if (labels)
      write_file_atomically(
          *labels, [&](std::ostream& seg) { write_seg(seg, c.labels); }, "its labels (--labels)");
    std::printf("%s: creature with %d limbs, %zu vertices, %zu faces\n", pos[0].c_str(), o.limbs,
                points.size(), faces.size());
    return exit_ok;
  });
}

}  // namespace arges::cli
