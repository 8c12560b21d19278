// examples/arges/match_command.hpp: `arges match A B`: why two objects match, the pairs of
// parts the Earth Mover's Distance's flows join (matching/correspondence.hpp), as a table, JSON or
// a picture of both objects with each pair in one colour (draw/correspondence_svg.hpp).
#pragma once

#include <arges/draw/correspondence_svg.hpp>
#include <arges/matching/correspondence.hpp>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cli.hpp"
#include "pictures.hpp"
#include "repair_choice.hpp"
#include "retrieval_common.hpp"
#include "segmentation_choice.hpp"

namespace arges::cli {

inline constexpr const char* match_usage =
    "arges match A B [--svg OUT.svg] [--json] [--db DB [--labels LABELS]] "
    "[--attributes A] [--attribute-options TEXT] [--method M] [segmentation options] "
    "[repair options] [--strict] [--amplifier power|coefficient]";

inline constexpr const char* match_help = R"(

Compares two objects by the Earth Mover's Distance between their attributed relational graphs
and says why they match: which part of A went to which part of B, each pair's ground
distance (eq. 4) and its share of the distance; parts matched to a delete node have no
counterpart.

  A, B            two mesh files (OFF, OBJ, PLY or STL), segmented with --method and its
                  options, graphs built with --attributes; or, with --db, names of DB's
                  objects (their graphs as indexed; a name that is not in DB is read as a mesh
                  file and segmented as DB's objects were)
  --db DB         take the objects, the attributes and the segmentation from DB
  --labels LABELS with --db and --svg: where DB's meshes are (default: the labels file DB was
                  indexed from)
  --svg OUT.svg   both objects side by side, each pair of parts in one colour (A's part
                  colours as in segment --svg), parts without a counterpart hatched grey, the
                  pairs listed below
  --json          {"a": {"name", "parts"}, "b": {...}, "distance", "method",
                   "matched": [{"a", "b", "flow", "ground_distance", "share"}],
                   "deleted": [...]} (a part index 0 is the core, -1 a delete node); with
                  a DB that fuses a global descriptor, "distance" is the fused one, as query
                  ranks by, and "parts_distance" the parts' EMD, which the pairs share
  --attributes A  crsp+profile (default), crsp, mpeg7 or profile (as arges index)
  --attribute-options TEXT  the attribute policy's options (as arges index)
  --amplifier X   the reading of the paper's eq. 4: power (default) or coefficient
  --strict        validate the meshes without repairing them
)";

namespace detail {

// One side of a match: its name, graph and picture.
template <class Arg>
struct match_side {
  std::string name;
  Arg graph;
  drawn_object object;
};

// Prints the pairs of `c` as a table.
inline void print_pairs(const correspondence& c) {
  std::cout << "  part A  part B    flow  ground distance   share\n";
  const auto row = [&](const part_pair& p) {
    std::cout << std::setw(8) << part_name(p.a, "-") << std::setw(8) << part_name(p.b, "-")
              << std::fixed
              << std::setprecision(4) << std::setw(8) << p.flow << std::setw(17) << p.cost
              << std::setprecision(1) << std::setw(7) << 100 * p.share << "%\n";
  };
  for (const part_pair& p : c.matched) row(p);
  for (const part_pair& p : c.deleted) row(p);
}

inline std::string pairs_json(const std::vector<part_pair>& pairs) {
  std::ostringstream o;
  o << std::setprecision(9) << '[';
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const part_pair& p = pairs[i];
    o << (i ? ", " : "") << "{\"a\": " << p.a << ", \"b\": " << p.b << ", \"flow\": " << p.flow
      << ", \"ground_distance\": " << p.cost << ", \"share\": " << p.share << '}';
  }
  o << ']';
  return o.str();
}

// The match of the sides a and b under the policy's ground distance with amplifier A, printed
// as `json` says, drawn to `svg` when given. `f`: the fusion of the database the sides come
// from (retrieval/fusion.hpp; none: the parts alone).
template <class Policy, class Arg>
int report_match(const Policy& policy, const std::string& amplifier, const std::string& method,
                 const match_side<Arg>& a, const match_side<Arg>& b, bool json,
                 const std::optional<std::filesystem::path>& svg, const global_fusion& f = {}) {
  return with_amplifier(amplifier, [&]<class A>(A) {
    const auto d = policy_ground_distance<A>(policy);
    const correspondence c = correspond(a.graph, b.graph, d, arg_distance(a.graph, b.graph, d));
    const double distance =
        f.fuses() ? f(c.distance, d.core_cost(a.graph.whole.at(0), b.graph.whole.at(0)))
                  : c.distance;
    if (svg) {
      for (const auto* side : {&a, &b})
        if (!side->object.problem.empty())
          throw format_error("cannot draw " + side->name + ": " + side->object.problem);
      write_file_atomically(
          *svg,
          [&](std::ostream& picture) {
            write_match_svg(picture, a.object.mesh, b.object.mesh, a.graph.node_count(),
                            b.graph.node_count(), c,
                            {.title_a = "A: " + a.name, .title_b = "B: " + b.name});
          },
          "the picture (--svg)");
    }
    if (json) {
      std::cout << std::setprecision(9) << "{\"a\": {\"name\": " << json_string(a.name)
                << ", \"parts\": " << a.graph.node_count() << "}, \"b\": {\"name\": "
                << json_string(b.name) << ", \"parts\": " << b.graph.node_count()
                << "}, \"distance\": " << distance;
      if (f.fuses()) std::cout << ", \"parts_distance\": " << c.distance;
      std::cout << ", \"method\": " << json_string(method)
                << ", \"amplifier\": " << json_string(amplifier)
                << ", \"matched\": " << pairs_json(c.matched)
                << ", \"deleted\": " << pairs_json(c.deleted) << "}\n";
      return 0;
    }
    std::cout << "A: " << a.name << " (" << a.graph.protrusion_count() << " protrusions), B: "
              << b.name << " (" << b.graph.protrusion_count() << " protrusions); distance "
              << std::fixed << std::setprecision(6) << distance << " (" << method << ", "
              << amplifier;
    if (f.fuses()) std::cout << "; the parts' EMD " << c.distance << ", which the pairs share";
    std::cout << ")\n";
    print_pairs(c);
    if (svg) std::cerr << "picture: " << svg->string() << '\n';
    return 0;
  });
}

// A side from a mesh file: read as `reading` says, segmented by `segment`, its graph built
// with `policy` (and its whole attributes with `whole`); `draw` when a picture is wanted.
template <class Policy, class Segmentation>
auto side_from_mesh(const std::string& path, const Segmentation& segment, const Policy& policy,
                    const mesh_reading& reading, bool draw, bool whole = false) {
  const topology t = read_input(path, reading.strict, reading.repair);
  const segmentation s = segment(t);
  match_side<decltype(object_arg(t, s, policy))> side{
      std::filesystem::path(path).filename().string(), object_arg(t, s, policy, whole), {}};
  if (draw) side.object = draw_segmented(t, s, match_picture_cells);
  return side;
}

// The command line of `arges match`, read and checked.
struct match_options {
  typed_options typed;  // the segmentation options
  bool repair_typed = false, json = false, strict = false;
  repair_options repair;
  std::optional<std::string> method, attributes, attribute_options, db_file, labels;
  std::optional<std::filesystem::path> svg;
  std::string amplifier, a, b;  // a, b: the two objects
};

inline match_options read_match_options(arguments& args) {
  match_options o;
  o.typed = take_segmentation_options(args);
  o.repair = repair_options_from(args, o.repair_typed);
  o.method = args.option("--method");
  o.attributes = args.option("--attributes");
  o.attribute_options = args.option("--attribute-options");
  o.db_file = args.option("--db");
  o.labels = args.option("--labels");
  o.svg = path_option(args.option("--svg"));
  o.amplifier = args.option("--amplifier").value_or("power");
  o.json = args.flag("--json");
  o.strict = args.flag("--strict");
  const auto pos = args.positional();
  if (pos.size() != 2) throw usage_error("match takes two objects (A B)");
  refuse_repair_with_strict(o.strict, o.repair_typed);
  if (o.labels && !o.db_file) throw usage_error("--labels is for the meshes of --db");
  if (o.svg) {
    input_files inputs{{"the object A", pos[0]}, {"the object B", pos[1]}};
    if (o.db_file) inputs.push_back({"the database", *o.db_file});
    if (o.labels) inputs.push_back({"the labels file", *o.labels});
    refuse_input_as_output("--svg", *o.svg, inputs);
  }
  o.a = pos[0];
  o.b = pos[1];
  return o;
}

// The match of two mesh files, segmented and described with the policies the command line
// names.
inline int match_meshes(const match_options& o) {
  const std::string method = o.method.value_or(std::string(default_method));
  refuse_foreign_options({method}, o.method.has_value(), o.typed);
  const database_header h =
      policies_header(o.attributes.value_or(std::string(default_attributes)), o.attribute_options,
                      method, o.typed);
  // The method as match names a run without DB: by the policies' names alone.
  database_header named;
  named.policy_name = h.policy_name;
  named.segmentation_name = h.segmentation_name;
  const mesh_reading reading{o.strict, o.repair};
  // The header is the command line's, its values checked: no error names it as a file.
  return with_policies("the command line", h, [&]<class P, class S>(P policy, S segment) {
    const bool draw = o.svg.has_value();
    const auto a = side_from_mesh(o.a, segment, policy, reading, draw);
    const auto b = side_from_mesh(o.b, segment, policy, reading, draw);
    return report_match(policy, o.amplifier, method_name(named), a, b, o.json, o.svg);
  });
}

// The match of two objects of the database `o.db_file` (its graphs, or a mesh file segmented
// and described as its objects were), with its policies; options that would change them are
// refused.
inline int match_in_database(const match_options& o) {
  if (o.method || o.attributes || o.attribute_options || !o.typed.empty() || o.repair_typed)
    throw usage_error("with --db the attributes, segmentation and repair are DB's");
  const std::string& file = *o.db_file;
  const database_header h = read_database_header(file);
  return with_policies(file, h, [&]<class P, class S>(P policy, S segmentation) {
    const database<P, S> db = load_database<P, S>(file, policy, segmentation);
    const mesh_reading reading =
        o.strict ? mesh_reading{true, {}} : mesh_reading::recorded(db.repair_parameters());
    const mesh_finder finder(o.labels ? std::filesystem::path(*o.labels) : db.labels_file());
    using side = match_side<typename database<P, S>::arg_type>;
    const auto side_of = [&](const std::string& name) {
      const auto found =
          std::ranges::find_if(db.entries(), [&](const auto& e) { return e.name == name; });
      if (found == db.entries().end()) {
        if (!std::filesystem::exists(name))
          throw format_error(file + ": no object \"" + name + "\", and no such mesh file");
        return side_from_mesh(name, db.segmentation(), db.policy(), reading, o.svg.has_value(),
                              db.fusion().fuses());
      }
      side s{found->name, found->graph, {}};
      if (o.svg) s.object = draw_entry(db, *found, finder, reading, match_picture_cells);
      return s;
    };
    return report_match(db.policy(), o.amplifier, method_name(h), side_of(o.a), side_of(o.b),
                        o.json, o.svg, db.fusion());
  });
}

}  // namespace detail

/// `arges match`: the part correspondence of two objects.
inline int run_match(int argc, char** argv) {
  const auto help = [] {
    return wrapped_usage(match_usage, "usage: ") + match_help + segmentation_options_help() +
           '\n' + repair_options_help() + '\n' + exit_status_help();
  };
  return run_command("match", match_usage, argc, argv, help, [](arguments& args) {
    const detail::match_options o = detail::read_match_options(args);
    return o.db_file ? detail::match_in_database(o) : detail::match_meshes(o);
  });
}

}  // namespace arges::cli
