// examples/arges/holes_command.hpp: `arges holes`, a labelled collection with seeded holes
// (generate/holes.hpp): the test data of the hole repair, written to a folder.
#pragma once

#include <tbb/parallel_for.h>

#include <arges/cgal/io.hpp>
#include <arges/cgal/repair.hpp>
#include <arges/generate/holes.hpp>
#include <arges/retrieval/labels.hpp>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"

namespace arges::cli {

inline constexpr const char* holes_usage =
    "arges holes LABELS OUTDIR [--seed S] [--holes MIN-MAX] [--edges MIN-MAX] [--max-area X]";

inline constexpr const char* holes_help = R"(

Cuts seeded holes into every mesh of a labels file (repaired into a closed manifold first,
as the other commands do) and writes the holed meshes as OFF files under OUTDIR, with the
labels file OUTDIR/labels.tsv (the same classes) and OUTDIR/holes.tsv (per mesh: its holes'
sites, boundary edges, faces and area shares). Each hole is a geodesic disc centred at a
limb tip, on a limb or on the body (generate/holes.hpp), bounded by MIN-MAX boundary edges
(--edges, default 6-60) or, first, by an area of X of the surface (--max-area, default
0.025) or by the depth of a hemisphere (an area of twice a flat disc's with its boundary's
length: a hole, not a limb cut off); MIN-MAX holes per mesh (--holes, default 1-4). Mesh i
(0-based, in LABELS' order) is cut with the seed S * 1000003 + i (--seed, default 1): the
same options give the same files. OUTDIR may not be LABELS' folder, nor any output one of the
files read (refused, exit status 2).
)";

namespace detail {

inline std::pair<std::size_t, std::size_t> range_option(const std::string& option,
                                                        const std::string& text) {
  const auto dash = text.find('-');
  if (dash == std::string::npos) throw usage_error(option + " wants MIN-MAX, not " + text);
  const auto lo = number<std::size_t>(option, text.substr(0, dash), 0);
  const auto hi = number<std::size_t>(option, text.substr(dash + 1), lo);
  return {lo, hi};
}

inline void write_off(const std::filesystem::path& file, const eigen_mesh& m) {
  std::filesystem::create_directories(file.parent_path());
  write_file_atomically(
      file,
      [&](std::ostream& out) {
        out << std::setprecision(17) << "OFF\n" << m.V.rows() << ' ' << m.F.rows() << " 0\n";
        for (Eigen::Index v = 0; v < m.V.rows(); ++v)
          out << m.V(v, 0) << ' ' << m.V(v, 1) << ' ' << m.V(v, 2) << '\n';
        for (Eigen::Index f = 0; f < m.F.rows(); ++f)
          out << "3 " << m.F(f, 0) << ' ' << m.F(f, 1) << ' ' << m.F(f, 2) << '\n';
      },
      "a holed mesh");
}

// The command line of `arges holes`, read and checked.
struct holes_options {
  hole_options holes;
  std::uint64_t seed = 1;
  std::filesystem::path labels_file, out_dir;
};

inline holes_options read_holes_options(arguments& args) {
  holes_options o;
  if (const auto v = args.option("--seed")) o.seed = number<std::uint64_t>("--seed", *v);
  if (const auto v = args.option("--holes")) {
    const auto [lo, hi] = range_option("--holes", *v);
    o.holes.min_holes = static_cast<int>(lo);
    o.holes.max_holes = static_cast<int>(hi);
  }
  if (const auto v = args.option("--edges")) {
    const auto [lo, hi] = range_option("--edges", *v);
    o.holes.min_edges = std::max<std::size_t>(lo, 3);
    o.holes.max_edges = hi;
  }
  if (const auto v = args.option("--max-area"))
    o.holes.max_area_fraction = number<double>("--max-area", *v, 0.0);
  const auto pos = args.positional();
  if (pos.size() != 2) throw usage_error("holes takes a labels file and an output folder");
  o.labels_file = pos[0];
  o.out_dir = pos[1];
  return o;
}

// The paths, relative to the output folder, of the holed meshes of `items` (an OFF file each
// where its mesh is relative to the labels file); a usage error when an output would be one of
// the files read or OUTDIR the labels file's folder.
inline std::vector<std::string> holed_paths(const holes_options& o,
                                            const std::vector<labelled_mesh>& items) {
  namespace fs = std::filesystem;
  const fs::path folder = o.labels_file.parent_path();
  if (same_file(o.out_dir, folder.empty() ? fs::path(".") : folder))
    throw usage_error("OUTDIR " + o.out_dir.string() + " is the folder of " +
                      o.labels_file.string() + ": the holed meshes would replace its meshes");
  input_files inputs{{"the labels file", o.labels_file}};
  for (const auto& m : items) inputs.push_back({"the mesh", m.path});
  std::vector<std::string> paths(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    fs::path rel = items[i].path.lexically_relative(folder);
    rel.replace_extension(".off");
    paths[i] = rel.generic_string();
    refuse_input_as_output("OUTDIR", o.out_dir / rel, inputs);
  }
  for (const char* name : {"labels.tsv", "holes.tsv"})
    refuse_input_as_output("OUTDIR", o.out_dir / name, inputs);
  return paths;
}

// Cuts the holes into each mesh of `items` (in parallel), writes it to its path of `paths` and
// returns its row of holes.tsv.
inline std::vector<std::string> cut_and_write(const holes_options& o,
                                              const std::vector<labelled_mesh>& items,
                                              const std::vector<std::string>& paths) {
  std::vector<std::string> rows(items.size());
  tbb::parallel_for(std::size_t{0}, items.size(), [&](std::size_t i) {
    // Repaired first (PSB 351 has zero-area faces): the holes are cut into a closed mesh.
    const topology t = read_repaired(items[i].path).topo;
    hole_options oi = o.holes;
    oi.seed = o.seed * 1000003 + i;
    const holed_mesh h = cut_holes(t, oi);
    write_off(o.out_dir / paths[i], h.mesh);
    std::ostringstream row;
    row << std::setprecision(4) << paths[i] << '\t' << h.holes.size() << '\t';
    for (std::size_t k = 0; k < h.holes.size(); ++k)
      row << (k ? ";" : "") << to_string(h.holes[k].site) << ':' << h.holes[k].boundary_edges
          << ':' << h.holes[k].faces << ':' << h.holes[k].area_fraction;
    rows[i] = row.str();
  });
  return rows;
}

}  // namespace detail

inline int run_holes(int argc, char** argv) {
  const auto help = [] { return wrapped_usage(holes_usage) + holes_help + exit_status_help(); };
  return run_command("holes", holes_usage, argc, argv, help, [](arguments& args) {
    const detail::holes_options o = detail::read_holes_options(args);
    const auto items = read_labels(o.labels_file);
    const std::vector<std::string> paths = detail::holed_paths(o, items);
    const std::vector<std::string> rows = detail::cut_and_write(o, items, paths);
    std::filesystem::create_directories(o.out_dir);
    write_file_atomically(
        o.out_dir / "labels.tsv",
        [&](std::ostream& l) {
          l << "path\tclass\n";
          for (std::size_t i = 0; i < items.size(); ++i)
            l << paths[i] << '\t' << items[i].label << '\n';
        },
        "the labels file");
    write_file_atomically(
        o.out_dir / "holes.tsv",
        [&](std::ostream& s) {
          s << "path\tholes\tsite:boundary_edges:faces:area_fraction\n";
          for (const auto& row : rows) s << row << '\n';
        },
        "the holes file");
    std::printf("%s: %zu meshes with holes\n", o.out_dir.c_str(), items.size());
    return exit_ok;
  });
}

}  // namespace arges::cli
