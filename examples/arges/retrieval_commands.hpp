// examples/arges/retrieval_commands.hpp: the retrieval commands of the `arges` tool, `index`,
// `merge`, `query` and `eval`, each `int run_<command>(int argc, char** argv)` with argv[0] the
// command's name and its arguments after it. A thin shell over retrieval/database.hpp,
// retrieval/database_file.hpp, retrieval/labels.hpp and retrieval/measures.hpp.
//
// Exit status: that of every command (cli.hpp, cli::run_command), and 3 (`index`) done, but some
// meshes were skipped (listed on stderr).
#pragma once

#include <tbb/global_control.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "arges/cgal/io.hpp"
#include "arges/cgal/policies.hpp"
#include "arges/cgal/repair.hpp"
#include "arges/cgal/sdf_segmentation.hpp"
#include "arges/draw/precision_recall_svg.hpp"
#include "arges/emd/arg_ground_distance.hpp"
#include "arges/graph/mpeg7.hpp"
#include "arges/parameters.hpp"
#include "arges/retrieval/database.hpp"
#include "arges/retrieval/database_file.hpp"
#include "arges/retrieval/fusion.hpp"
#include "arges/retrieval/labels.hpp"
#include "arges/retrieval/measures.hpp"
#include "arges/graph/crsp.hpp"
#include "arges/graph/crsp_profile.hpp"
#include "arges/graph/crsp_profile_edges.hpp"
#include "arges/graph/geodesic_profile.hpp"
#include "arges/segmentation/whole_object.hpp"
#include "cli.hpp"
#include "pictures.hpp"
#include "repair_choice.hpp"
#include "segmentation_choice.hpp"

namespace arges::tool {

namespace detail {

using cli::duration;
using cli::json_string;
using cli::progress_bar;
using cli::usage_error;

inline std::size_t positive(const std::string& option, const std::string& text) {
  return cli::number<std::size_t>(option, text, 1);
}

inline std::unique_ptr<tbb::global_control> thread_limit(std::size_t threads) {
  if (threads == 0) return nullptr;
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                               threads);
}

// The defaults of --attributes, --global-weight (arges/cgal/policies.hpp; docs/results.md and
// docs/experiments/fusion.md say why).
using arges::default_attributes;
using arges::default_global_weight;
using arges::default_weight_of;

// The range `global_fusion` declares for its weight: --global-weight's and --fuse-weight's.
inline value_range fusion_weight_range() {
  const global_fusion f;
  return range_of(f, f.weight).value();
}

// The fusion recorded in a header (none before version 6).
inline global_fusion fusion_of(const database_header& h) {
  return global_fusion::from_parameters(h.fusion_parameters);
}

// The library's `with_attributes_type` (arges/cgal/policies.hpp), an unknown name a usage
// error.
template <class F>
decltype(auto) with_policy_type(std::string_view name, F&& f) {
  try {
    arges::with_attributes_type(name, [](auto) {});
  } catch (const unknown_policy& e) {
    throw usage_error(e.what());
  }
  return arges::with_attributes_type(name, std::forward<F>(f));
}

// The `parameters()` of the attribute policy P whose parameters are `base` with the options
// of `typed` ("key=value ...", from --attribute-options) set on them; `base` when none are
// typed. A key P does not have, or a value it does not read, is a usage error.
template <class P>
std::string with_options(const std::string& base, const std::optional<std::string>& typed) {
  if (!typed) return base;
  try {
    return parameters_with<P>(base, *typed);
  } catch (const invalid_argument& e) {
    throw usage_error("--attribute-options \"" + *typed + "\": " + e.what());
  }
}

// Calls f with the attribute and segmentation policies the database file `file`, of header
// `h`, was built with (arges/cgal/policies.hpp; its fusion: `fusion_of(h)`).
template <class F>
int with_policies(const std::filesystem::path& file, const database_header& h, F&& f) {
  return with_recorded_policies(file, h, std::forward<F>(f));
}

using arges::method_name;  // arges/cgal/policies.hpp

// Calls f with the amplifier of eq. 4 named `name` (emd/arg_ground_distance.hpp).
template <class F>
int with_amplifier(const std::string& name, F&& f) {
  if (name != "power" && name != "coefficient")
    throw usage_error("--amplifier is coefficient or power, not \"" + name + "\"");
  return arges::with_amplifier(name, std::forward<F>(f));
}

// The node weights named `text` (emd/weighted_arg_distance.hpp), or a usage error of `option`.
inline node_weights node_weights_named(const std::string& option, const std::string& text) {
  try {
    return node_weights::from_name(text);
  } catch (const invalid_argument& e) {
    throw usage_error(option + ": " + e.what());
  }
}

// Sets the node weights `w` on `db`, read from `file`: an object without area shares (a file
// before version 7) is an error in the input naming the file.
template <class Database>
void set_weights(Database& db, const node_weights& w, const std::string& file) {
  try {
    db.set_weights(w);
  } catch (const invalid_argument& e) {
    throw format_error(file + ": " + e.what());
  }
}

// The help of --node-weights (query and eval).
inline constexpr const char* node_weights_help =
    "  --node-weights R  how the nodes weigh in the EMD: uniform (default: the paper, every\n"
    "                    node 1/n, n the larger node count), area (the protrusions of a graph\n"
    "                    of p keep the paper's p/n in all, shared by their area: a large part\n"
    "                    matched to a small one pays the delete cost for the excess),\n"
    "                    sqrt_area (by the square root of their area), or area^E;\n"
    "                    from areas, DB must be of version 7 (re-index an older one),\n"
    "                    queries match every object in full (the sketches bound the uniform\n"
    "                    EMD only) and a fused DB measures its part scale under R\n";

// Set by Ctrl-C (SIGINT) or SIGTERM while `arges index` runs: no mesh is started after it.
inline std::atomic<bool> interrupted{false};
extern "C" inline void on_interrupt(int) { interrupted = true; }

// Routes SIGINT and SIGTERM to `interrupted` for its lifetime, then restores the defaults.
struct interrupt_guard {
  interrupt_guard() {
    interrupted = false;
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
  }
  ~interrupt_guard() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
  }
  interrupt_guard(const interrupt_guard&) = delete;
  interrupt_guard& operator=(const interrupt_guard&) = delete;
};

inline double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// A parameter value as a user types it: a number in the shortest text that reads back to the
// same double ("0.4", not the "0.40000000000000002" earlier databases recorded), any other
// value as it is. Text without '.' or an exponent is a count, a bool or an enum: as it is,
// whatever its size.
inline std::string typed_form(const std::string& value) {
  if (value.find_first_of(".eE") == std::string::npos) return value;
  double x = 0;
  const char* const end = value.data() + value.size();
  const auto [last, ec] = std::from_chars(value.data(), end, x);
  if (ec != std::errc{} || last != end) return value;
  return shortest_text(x);
}

// The options whose values differ between `recorded` and `given`, both `parameters()` of one
// policy type (the same keys in the same order), read by parameters.hpp's `parameter_pairs`:
// "key=recorded, not given; ...", the values as typed (`typed_form`).
inline std::string differences(const std::string& recorded, const std::string& given) {
  const auto r = parameter_pairs(recorded), g = parameter_pairs(given);
  std::string out;
  for (std::size_t i = 0; i < r.size() && i < g.size(); ++i)
    if (r[i].first != g[i].first || typed_form(r[i].second) != typed_form(g[i].second))
      out += (out.empty() ? "" : "; ") + r[i].first + "=" + typed_form(r[i].second) + ", not " +
             typed_form(g[i].second);
  return out;
}

// The words separated by spaces.
inline std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

// Prints `help` with the exit status line when the arguments ask for it.
inline bool wants_help(int argc, char** argv, const std::string& help,
                       std::string_view more_exit_status = "") {
  for (int i = 1; i < argc; ++i)
    if (std::string_view(argv[i]) == "--help" || std::string_view(argv[i]) == "-h") {
      // One write: a reader that stops early (grep -q) must not cut a second one (SIGPIPE).
      std::cout << (help + cli::exit_status_help(more_exit_status)) << std::flush;
      return true;
    }
  return false;
}

// The --html section of the worst query of each class of `db` (lowest First Tier, then
// lowest DCG, then first in the database) with its first three answers by the distances `d`
// (ties by index, as queries rank), each drawn with `answer_cells`.
template <class Database, class D>
std::string worst_queries_html(const Database& db, const Eigen::MatrixXd& d,
                               const retrieval_evaluation& ev, const mesh_finder& finder,
                               const D& ground, const mesh_reading& reading) {
  constexpr std::size_t answers_shown = 3;
  std::map<std::string, std::size_t> worst;
  for (std::size_t q = 0; q < db.size(); ++q) {
    if (!ev.per_query[q]) continue;
    const auto& label = db[q].label;
    const auto it = worst.find(label);
    const auto& s = ev.per_query[q]->scores;
    if (it == worst.end()) {
      worst.emplace(label, q);
      continue;
    }
    const auto& w = ev.per_query[it->second]->scores;
    if (s.ft < w.ft || (s.ft == w.ft && s.dcg < w.dcg)) it->second = q;
  }
  std::ostringstream out;
  out << "<h3>The worst query of each class, with its first " << answers_shown
      << " answers</h3>\n";
  for (const auto& [label, q] : worst) {
    std::vector<match> answers;
    for (std::size_t j = 0; j < db.size(); ++j)
      if (j != q) answers.push_back({j, d(static_cast<Eigen::Index>(q), static_cast<Eigen::Index>(j))});
    keep_nearest(answers, answers_shown);
    const auto& scores = ev.per_query[q]->scores;
    page_cell query;
    query.heading = "query";
    query.name = db[q].name;
    query.label = label;
    query.object = draw_entry(db, db[q], finder, reading, page_cells);
    std::vector<page_cell> cells{std::move(query)};
    for (auto& c : answer_cells(db, finder, db[q].graph, answers, ground, reading))
      cells.push_back(std::move(c));
    out << "<p class=\"note\">" << xml_text(label) << ": " << xml_text(db[q].name) << ", First Tier "
        << html_number(100 * scores.ft, 1) << ", DCG " << html_number(100 * scores.dcg, 1)
        << "</p>\n";
    write_cells(out, cells, "w" + std::to_string(q));
  }
  return out.str();
}

// A usage error when `file`, the value of `option`, exists and is not an arges database (by
// its first bytes): a database's output never replaces a file of another kind.
inline void refuse_non_database(const std::string& option, const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return;
  char magic[sizeof arges::detail::database_magic] = {};
  std::ifstream in(file, std::ios::binary);
  in.read(magic, sizeof magic);
  if (!in || std::memcmp(magic, arges::detail::database_magic, sizeof magic) != 0)
    throw usage_error(option + " " + file.string() +
                      " is a file but not an arges database: it would be replaced");
}

// The precision-recall plot (draw/precision_recall_svg.hpp) written to `file`.
inline void write_pr_svg(const std::filesystem::path& file, const std::vector<precision_recall_curve>& curves,
                         const std::string& title) {
  std::ostringstream out;
  write_precision_recall_svg(out, curves, title);
  write_file_atomically(file, out.str(), "the precision-recall plot (--pr)");
}

// A mesh file as a topology: repaired (cgal/repair.hpp, what changed said on stderr), or with
// `strict` validated as it is.
inline topology read_input(const std::filesystem::path& path, bool strict,
                           const repair_options& options = {}) {
  if (strict) return read_topology(path);
  repaired_mesh r = read_repaired(path, options);
  if (r.report.changed)
    std::fprintf(stderr, "%s: %s\n", path.c_str(), r.report.to_string().c_str());
  return std::move(r.topo);
}

}  // namespace detail

inline constexpr const char* index_usage =
    "arges index LABELS -o DB [--attributes mpeg7|crsp|profile|crsp+profile|crsp+profile+edges] "
    "[--attribute-options TEXT] [--method paper|merge_tree|sdf|whole] [--global-weight W] "
    "[segmentation options] [repair options] [--threads N] [--shard I/N] [--save-every N] "
    "[--strict]";

/// `arges index`: builds or extends a database file from the meshes of a labels file.
inline int run_index(int argc, char** argv) {
  static constexpr const char* help =
      "usage: arges index LABELS -o DB [--attributes A]\n"
      "                   [--attribute-options TEXT] [--method paper|merge_tree|sdf|whole]\n"
      "                   [--global-weight W] [segmentation options] [--threads N] [--shard I/N]\n"
      "                   [--save-every N] [--strict]\n"
      "\n"
      "Segments every mesh listed in LABELS, builds its attributed relational graph and stores\n"
      "it with its class in the database file DB.\n"
      "  LABELS            a TSV file (header \"path<TAB>class\", paths relative to its folder)\n"
      "                    or a Princeton Shape Benchmark .cla file\n"
      "  -o DB             the database file; when it exists, only the meshes it lacks are\n"
      "                    computed (a stopped run started again continues), and those whose\n"
      "                    class or mesh file (recorded by size and content hash) changed,\n"
      "                    which replace what DB held for them (listed on stderr); neither\n"
      "                    LABELS nor a mesh may be DB (exit status 2)\n"
      "  --attributes A    crsp+profile (default: CRSP and the profile, graph/crsp_profile.hpp),\n"
      "                    mpeg7 or crsp (the paper's two), or profile (intrinsic: a part's\n"
      "                    area, length and area profile along the geodesic distance from its\n"
      "                    base, which do not change with pose; graph/geodesic_profile.hpp),\n"
      "                    or crsp+profile+edges (crsp+profile with MPEG-7's binary attributes\n"
      "                    of each core-part edge, graph/crsp_profile_edges.hpp); an existing\n"
      "                    DB keeps its own\n"
      "  --attribute-options TEXT  the attribute policy's options as its parameters() write\n"
      "                    them, e.g. \"spheres=16 bandwidth=8\" (crsp) or \"profile_weight=0.5\"\n"
      "                    (crsp+profile); recorded in DB, absent keys keep their defaults\n"
      "  --method M        the parts: merge_tree (default: one part per persistent maximum\n"
      "                    of pf), paper (core and protrusions, the paper's section 3.1),\n"
      "                    sdf (CGAL's shape diameter function segmentation, GPL), or whole\n"
      "                    (no parts: one global descriptor per object, e.g. the global CRSP\n"
      "                    baseline with --attributes crsp); an existing DB keeps its own\n"
      "  --global-weight W the share of a global descriptor in the distance: each object also\n"
      "                    gets the attributes of its whole surface, and distances are\n"
      "                    d / mean(d) + W g / mean(g), d the parts' EMD, g the global\n"
      "                    distance, the means over DB's objects (retrieval/fusion.hpp); default\n"
      "                    0.2 with merge_tree parts (cross-validated, README), 0 (the parts\n"
      "                    alone, as the paper) with paper and sdf; recorded in DB\n"
      "  segmentation options (below) are recorded in DB; resuming needs none of them again;\n"
      "                    those of another method than DB's (a new DB: --method) are refused\n"
      "                    (--min-part-area 0.01 with sdf: CGAL's slivers otherwise make some\n"
      "                    objects near every other)\n"
      "  --threads N       worker threads (default: all cores)\n"
      "  --shard I/N       index only the objects I, I+N, I+2N, ... (0 <= I < N) of LABELS, to\n"
      "                    split a large collection over N jobs; join them with arges merge\n"
      "  --save-every N    save DB after every N meshes (default 32)\n"
      "  --strict          skip meshes that are not valid closed manifolds instead of repairing\n"
      "                    them (repairs are reported on stderr)\n"
      "  repair options (below) or --strict are recorded in DB, as the segmentation options\n"
      "                    are; resuming needs none of them, others are refused; arges query\n"
      "                    repairs its mesh with DB's\n"
      "Ctrl-C (or SIGTERM) starts no more meshes: those finished are saved, exit status 130,\n"
      "and the same command continues.\n"
      "A mesh that cannot be read, validated or segmented, or that fails in any other way (out\n"
      "of memory), is reported with the reason and skipped; the others are indexed. A skipped\n"
      "mesh is tried again once its file changes. A progress bar is drawn on stderr when it is\n"
      "a terminal, a one-line summary is printed otherwise.\n";
  if (detail::wants_help(argc, argv,
                         std::string(help) + cli::segmentation_options_help() + '\n' +
                             cli::repair_options_help() + '\n',
                         ",\n3 done, but some meshes skipped (listed on stderr), 130 stopped by "
                         "Ctrl-C (the work done saved)"))
    return cli::exit_ok;
  return cli::run_command("index", index_usage, [&] {
    cli::arguments args(argc - 1, argv + 1);
    const cli::typed_options typed = cli::take_segmentation_options(args);
    bool repair_typed = false;
    const repair_options repair_opts = cli::repair_options_from(args, repair_typed);
    std::optional<std::string> labels, output, attributes, attribute_options, method;
    std::optional<double> global_weight;
    std::size_t threads = 0, shard = 0, shards = 1, save_every = 32;
    bool strict = false;
    while (!args.empty()) {
      const std::string a = args.take();
      if (a == "-o") output = args.value(a);
      else if (a == "--attributes") attributes = args.value(a);
      else if (a == "--attribute-options") attribute_options = args.value(a);
      else if (a == "--method") method = args.value(a);
      else if (a == "--global-weight")
        global_weight = cli::number<double>(a, args.value(a), detail::fusion_weight_range());
      else if (a == "--threads") threads = cli::number<std::size_t>(a, args.value(a), cli::thread_range);
      else if (a == "--save-every") save_every = detail::positive(a, args.value(a));
      else if (a == "--strict") strict = true;
      else if (a == "--shard") {
        const std::string v = args.value(a);
        const auto slash = v.find('/');
        if (slash == std::string::npos) throw detail::usage_error("--shard wants I/N, not " + v);
        shards = detail::positive(a, v.substr(slash + 1));
        const std::string i = v.substr(0, slash);
        shard = cli::number<std::size_t>(a, i);
        if (shard >= shards) throw detail::usage_error("--shard I/N wants 0 <= I < N, not " + v);
      } else if (!a.empty() && a[0] == '-') throw detail::usage_error("unknown option " + a);
      else if (!labels) labels = a;
      else throw detail::usage_error("one labels file only (got " + a + ")");
    }
    if (!labels) throw detail::usage_error("no labels file");
    if (!output) throw detail::usage_error("no output database (-o DB)");
    if (strict && repair_typed)
      throw detail::usage_error("--strict runs no repair: no repair option");
    const std::filesystem::path db_file = *output;
    const auto all = read_labels(*labels);
    cli::input_files inputs{{"the labels file", *labels}};
    for (const auto& m : all) inputs.push_back({"the mesh", m.path});
    cli::refuse_input_as_output("-o", db_file, inputs);
    const bool exists = std::filesystem::exists(db_file);
    database_header h;
    h.policy_name = attributes.value_or(std::string(detail::default_attributes));
    // A new DB's policy options: the defaults with those of --attribute-options set on them.
    h.policy_parameters =
        detail::with_policy_type(h.policy_name, [&]<class P>(std::type_identity<P>) {
          const std::string defaults = P{}.parameters();
          return exists ? defaults : detail::with_options<P>(defaults, attribute_options);
        });
    h.segmentation_name = method.value_or(std::string(cli::default_method));
    if (!exists) h.segmentation_parameters = cli::parameters_named(h.segmentation_name, typed);
    if (h.segmentation_name == whole_object::name && global_weight.value_or(0) > 0)
      throw detail::usage_error("--global-weight is for a method with parts, not whole");
    h.fusion_parameters =
        global_fusion{global_weight.value_or(detail::default_weight_of(h.segmentation_name))}
            .parameters();
    if (exists) {
      h = read_database_header(db_file);
      check_recorded_names(db_file, h);
      if (attributes && *attributes != h.policy_name)
        throw format_error(db_file.string() + ": built with the attributes " + h.policy_name +
                           ", not " + *attributes);
      if (attribute_options) {
        const std::string run = detail::with_policy_type(
            h.policy_name, [&]<class P>(std::type_identity<P>) {
              return detail::with_options<P>(h.policy_parameters, attribute_options);
            });
        if (const std::string d = detail::differences(h.policy_parameters, run); !d.empty())
          throw format_error(db_file.string() + ": built with the attribute options " + d +
                             " (--attribute-options " + *attribute_options + ")");
      }
      if (method && *method != h.segmentation_name)
        throw format_error(db_file.string() + ": built with the segmentation " +
                           h.segmentation_name + ", not " + *method);
      if (global_weight && *global_weight != detail::fusion_of(h).weight)
        throw format_error(db_file.string() + ": built with the global weight " +
                           shortest_text(detail::fusion_of(h).weight) + ", not " +
                           shortest_text(*global_weight) + " (--global-weight)");
      // Resuming needs no options again, so the run's are the file's with the typed ones set
      // on them; any that differs is an error, whether or not its value is the default.
      // An option of another method would be ignored: refused as the other options and
      // method that disagree with the file are, an error in the input (exit status 1).
      if (const auto f = cli::foreign_option({h.segmentation_name}, typed))
        throw format_error(db_file.string() + ": built with the segmentation " +
                           h.segmentation_name + ", which has no option " + f->first +
                           " (an option of " + f->second + ")");
      const std::string run =
          cli::parameters_named(h.segmentation_name, typed, h.segmentation_parameters);
      const std::string built = cli::parameters_named(h.segmentation_name, {}, h.segmentation_parameters);
      if (const std::string d = detail::differences(built, run); !d.empty())
        throw format_error(db_file.string() + ": built with the segmentation options " + d +
                           " (the command line: " + cli::command_line(typed) +
                           "); resuming needs none of them");
    } else {
      cli::refuse_foreign_options({h.segmentation_name}, method.has_value(), typed);  // exit 2
    }
    // The repair options are recorded like the segmentation's: a new DB takes the command
    // line's, resuming keeps the file's and refuses others.
    std::string repair_run = strict ? "strict" : repair_opts.parameters();
    if (exists) {
      if ((strict || repair_typed) && repair_run != h.repair_parameters)
        throw format_error(db_file.string() + ": built with the repair options " +
                           (h.repair_parameters.empty() ? "(none recorded)"
                                                        : h.repair_parameters) +
                           ", not " + repair_run + " (the command line); resuming needs none");
      repair_run = h.repair_parameters;
    }
    h.repair_parameters = repair_run;
    const bool run_strict = repair_run == "strict";
    const repair_options run_repair =
        run_strict ? repair_options{} : repair_options::from_parameters(repair_run);
    std::vector<labelled_mesh> items;
    std::vector<std::uint64_t> ordinals;
    for (std::size_t i = shard; i < all.size(); i += shards) {
      items.push_back(all[i]);
      ordinals.push_back(i);
    }
    const auto limit = detail::thread_limit(threads);
    return detail::with_policies(db_file, h, [&]<class P, class S>(P policy, S segmentation) {
      database<P, S> db = exists ? load_database<P, S>(db_file, policy, segmentation)
                                 : database<P, S>(policy, segmentation, detail::fusion_of(h));
      if (!exists) db.set_repair_parameters(h.repair_parameters);
      // Where pictures of the answers find the meshes (query --html); a file of an older arges
      // that recorded none learns it from the run that continues it.
      if (db.labels_file().empty()) db.set_labels_file(std::filesystem::absolute(*labels));
      detail::progress_bar bar("indexing");
      const auto start = std::chrono::steady_clock::now();
      const detail::interrupt_guard guard;  // Ctrl-C: the meshes finished are saved
      const build_report r = db.add_meshes(
          items,
          [&](const std::filesystem::path& p) {
            return detail::read_input(p, run_strict, run_repair);
          },
          {.save_every = save_every,
           .on_progress = [&](std::size_t d, std::size_t t) { bar.update(d, t); },
           .on_batch = [&] { save_database(db, db_file); },
           .stop = [] { return detail::interrupted.load(); }},
          ordinals);  // positions in the whole labels file, so that merged shards keep its order
      save_database(db, db_file);
      bar.finish();
      if (r.stopped) {
        std::cerr << db_file.string() << ": stopped; " << r.indexed << " indexed and "
                  << r.skipped.size() << " skipped in this run are saved (" << db.size()
                  << " objects); the same command continues\n";
        return cli::exit_interrupted;
      }
      const double elapsed = detail::seconds_since(start);
      for (const auto& c : r.changed)
        std::cerr << "computed again " << c.name << ": " << c.reason << '\n';
      for (const auto& s : r.skipped) std::cerr << "skipped " << s.name << ": " << s.reason << '\n';
      for (const auto& s : r.skipped_before)
        std::cerr << "skipped " << s.name << " (in an earlier run): " << s.reason << '\n';
      const std::size_t computed = r.indexed + r.skipped.size();
      std::cerr << db_file.string() << ": " << r.indexed << " indexed, " << r.skipped.size()
                << " skipped, " << r.already_present << " already present, " << r.changed.size()
                << " computed again (changed); " << db.size()
                << " objects (" << P::name << ", " << S::name;
      if (db.fusion().fuses())
        std::cerr << ", fused with the global distance at weight "
                  << shortest_text(db.fusion().weight);
      std::cerr << "); " << std::fixed
                << std::setprecision(1) << elapsed << " s";
      if (computed > 0)
        std::cerr << ", " << std::setprecision(3) << elapsed / static_cast<double>(computed)
                  << " s per mesh";
      std::cerr << '\n';
      return r.skipped.empty() && r.skipped_before.empty() ? cli::exit_ok : cli::exit_skipped;
    });
  });
}

inline constexpr const char* merge_usage = "arges merge DB... -o DB";

/// `arges merge`: joins database files (the shards of `arges index --shard`) into one.
inline int run_merge(int argc, char** argv) {
  static constexpr const char* help =
      "usage: arges merge DB... -o DB\n"
      "\n"
      "Joins database files built with the same attributes (the shards of arges index --shard)\n"
      "into one, in the order of the labels file. An object in two inputs must have the same\n"
      "class and graph (and mesh file, where both recorded it). The output may be one of the\n"
      "inputs (all are read before it is written), the way to grow a database by a shard;\n"
      "any other existing file there must be an arges database.\n";
  if (detail::wants_help(argc, argv, help)) return cli::exit_ok;
  return cli::run_command("merge", merge_usage, [&] {
    cli::arguments args(argc - 1, argv + 1);
    std::vector<std::filesystem::path> inputs;
    std::optional<std::filesystem::path> output;
    while (!args.empty()) {
      const std::string a = args.take();
      if (a == "-o") output = args.value(a);
      else if (!a.empty() && a[0] == '-') throw detail::usage_error("unknown option " + a);
      else inputs.emplace_back(a);
    }
    if (inputs.empty()) throw detail::usage_error("no database to merge");
    if (!output) throw detail::usage_error("no output database (-o DB)");
    // One of the inputs may be the output (a database grown by its shards: all are read
    // first); any other file there must be a database.
    if (std::ranges::none_of(inputs, [&](const auto& f) { return cli::same_file(*output, f); }))
      detail::refuse_non_database("-o", *output);
    const database_header first = read_database_header(inputs.front());
    const std::filesystem::path& file = inputs.front();
    return detail::with_policies(file, first, [&]<class P, class S>(P policy, S segmentation) {
      std::vector<database<P, S>> parts;
      for (const auto& f : inputs) parts.push_back(load_database<P, S>(f, policy, segmentation));
      const database<P, S> merged = merge<P, S>(parts);
      save_database(merged, *output);
      std::cerr << output->string() << ": " << merged.size() << " objects, "
                << merged.skipped().size() << " skipped meshes, from " << inputs.size()
                << " databases\n";
      return 0;
    });
  });
}

inline constexpr const char* query_usage =
    "arges query DB MESH [-k 10] [--json] [--html OUT.html [--labels LABELS]] "
    "[--amplifier power|coefficient] [--node-weights R] [--threads N] [--strict]";

/// `arges query`: the objects of a database nearest to a mesh.
inline int run_query(int argc, char** argv) {
  static const std::string help = std::string(
      "usage: arges query DB MESH [-k 10] [--json] [--html OUT.html [--labels LABELS]]\n"
      "                   [--amplifier power|coefficient] [--node-weights R] [--threads N]\n"
      "                   [--strict]\n"
      "\n"
      "Segments MESH (OFF, OBJ, PLY or STL) as DB's objects were segmented, builds its graph\n"
      "with DB's attributes and prints the k objects of DB nearest to it by the Earth Mover's\n"
      "Distance, best first: rank, distance, class, name. With CRSP attributes (the default's)\n"
      "most objects are ruled out by a lower bound of their distance and never matched in\n"
      "full; the answers are those of matching all.\n"
      "  -k K              answers wanted (default 10)\n"
      "  --json            {\"query\": MESH, \"parts\": P, \"results\": [{\"rank\": 1,\n"
      "                    \"name\": N, \"class\": C, \"distance\": D}, ...], \"matched\": M,\n"
      "                    \"time_ms\": {\"graph\": T, \"query\": T}} (M: the objects matched\n"
      "                    in full)\n"
      "  --html OUT.html   a page of pictures, one file that needs nothing else: the query\n"
      "                    coloured by part, each answer with its rank, distance, class and\n"
      "                    name, its parts in the colour of the query part each corresponds\n"
      "                    to (EMD flows; hatched: no counterpart), the pairs beside it\n"
      "  --labels LABELS   where the answers' meshes are (default: the labels file DB was\n"
      "                    indexed from, as arges index recorded it); a mesh not found gets a\n"
      "                    note in its cell\n"
      "  --strict          validate MESH without repairing it (default: DB's repair options)\n"
      "  --amplifier A     the reading of the paper's eq. 4: power (default) or coefficient\n") +
      detail::node_weights_help +
      "                    (--html pictures the part pairs of the uniform match)\n"
      "  --threads N       worker threads (default: all cores)\n";
  if (detail::wants_help(argc, argv, help)) return cli::exit_ok;
  return cli::run_command("query", query_usage, [&] {
    cli::arguments args(argc - 1, argv + 1);
    std::vector<std::string> positional;
    std::size_t k = 10, threads = 0;
    bool json = false, strict = false;
    std::string amplifier = "power";
    node_weights weights;
    std::optional<std::filesystem::path> html, labels;
    while (!args.empty()) {
      const std::string a = args.take();
      if (a == "-k") k = detail::positive(a, args.value(a));
      else if (a == "--node-weights") weights = detail::node_weights_named(a, args.value(a));
      else if (a == "--json") json = true;
      else if (a == "--html") html = args.value(a);
      else if (a == "--labels") labels = args.value(a);
      else if (a == "--amplifier") amplifier = args.value(a);
      else if (a == "--threads") threads = cli::number<std::size_t>(a, args.value(a), cli::thread_range);
      else if (a == "--strict") strict = true;
      else if (!a.empty() && a[0] == '-') throw detail::usage_error("unknown option " + a);
      else positional.push_back(a);
    }
    if (positional.size() != 2) throw detail::usage_error("wants a database and a mesh");
    if (labels && !html) throw detail::usage_error("--labels is for the pictures of --html");
    if (html) {
      cli::input_files inputs{{"the database", positional[0]},
                                          {"the query mesh", positional[1]}};
      if (labels) inputs.push_back({"the labels file", *labels});
      cli::refuse_input_as_output("--html", *html, inputs);
    }
    const auto limit = detail::thread_limit(threads);
    const database_header h = read_database_header(positional[0]);
    return detail::with_policies(positional[0], h, [&]<class P, class S>(P policy, S segmentation) {
      database<P, S> db = load_database<P, S>(positional[0], policy, segmentation);
      detail::set_weights(db, weights, positional[0]);
      const auto t0 = std::chrono::steady_clock::now();
      // The query is repaired as DB's meshes were (its recorded repair options).
      const bool recorded_strict = db.repair_parameters() == "strict";
      const repair_options repair_opts =
          recorded_strict ? repair_options{}
                          : repair_options::from_parameters(db.repair_parameters());
      const topology t = detail::read_input(positional[1], strict, repair_opts);
      const arges::segmentation s = db.segmentation()(t);
      const auto g = object_arg(t, s, db.policy(), db.fusion().fuses());
      const double build_ms = 1000 * detail::seconds_since(t0);
      return detail::with_amplifier(amplifier, [&]<class A>(A) {
        const auto t1 = std::chrono::steady_clock::now();
        const auto d = policy_ground_distance<A>(db.policy());
        query_stats stats;
        const auto answers = db.query(g, k, d, &stats);
        const double query_ms = 1000 * detail::seconds_since(t1);
        if (html) {
          const auto t2 = std::chrono::steady_clock::now();
          std::vector<page_cell> cells(1);
          cells[0].heading = "query";
          cells[0].name = std::filesystem::path(positional[1]).filename().string();
          cells[0].object = draw_segmented(t, s, page_cells);
          const mesh_finder finder(labels ? *labels : db.labels_file());
          for (auto& c : answer_cells(db, finder, g, answers, d,
                                      mesh_reading::recorded(db.repair_parameters())))
            cells.push_back(std::move(c));
          std::ostringstream page;
          write_page_head(page, positional[1] + ": " + std::to_string(answers.size()) +
                                    " nearest of " + std::to_string(db.size()));
          page << "<p class=\"note\">" << xml_text(positional[0]) << ": "
               << xml_text(detail::method_name(h)) << ", " << amplifier << " amplifier; the query has "
               << g.protrusion_count() << " protrusions.</p>\n";
          write_cells(page, cells, "q");
          write_page_tail(page);
          write_file_atomically(*html, page.str(), "the page (--html)");
          std::cerr << "page: " << html->string() << " (" << page.str().size() / 1024
                    << " KiB, " << std::fixed << std::setprecision(2)
                    << detail::seconds_since(t2) << " s)\n";
        }
        if (json) {
          std::cout << "{\"query\": " << detail::json_string(positional[1])
                    << ", \"parts\": " << g.node_count() << ", \"results\": [";
          for (std::size_t i = 0; i < answers.size(); ++i) {
            const auto& e = db[answers[i].index];
            std::cout << (i ? ", " : "") << "{\"rank\": " << i + 1
                      << ", \"name\": " << detail::json_string(e.name)
                      << ", \"class\": " << detail::json_string(e.label)
                      << ", \"distance\": " << std::setprecision(9) << answers[i].distance << "}";
          }
          std::cout << "], \"matched\": " << stats.matched
                    << ", \"time_ms\": {\"graph\": " << std::setprecision(4) << build_ms
                    << ", \"query\": " << query_ms << "}}\n";
          return 0;
        }
        std::cout << positional[1] << ": " << g.protrusion_count() << " protrusions; "
                  << answers.size() << " nearest of " << db.size() << " ("
                  << detail::method_name(h) << ", " << amplifier << ", node weights "
                  << weights.name() << ")\n";
        std::cout << "rank    distance  class             name\n";
        for (std::size_t i = 0; i < answers.size(); ++i) {
          const auto& e = db[answers[i].index];
          std::cout << std::setw(4) << i + 1 << "  " << std::setw(10) << std::fixed
                    << std::setprecision(6) << answers[i].distance << "  " << std::left
                    << std::setw(16) << e.label << "  " << e.name << std::right << '\n';
        }
        std::cerr << std::fixed << std::setprecision(1) << "graph " << build_ms << " ms, query "
                  << std::setprecision(3) << query_ms << " ms (" << stats.matched << " of "
                  << stats.objects << " objects matched in full, the others ruled out by their "
                  << "sketches' bounds)\n";
        return 0;
      });
    });
  });
}

inline constexpr const char* eval_usage =
    "arges eval DB... [--classes C1,C2,...] [--half odd|even] [--fuse-weight W[,W...]] "
    "[--node-weights R[,R...]] [--json] [--pr OUT.svg] [--pr-classes] "
    "[--html OUT.html [--labels LABELS]] [--amplifier power|coefficient] [--threads N]";

/// `arges eval`: the Princeton Shape Benchmark measures of databases side by side (the layout
/// of the paper's Table 1: per class, one row per method).
inline int run_eval(int argc, char** argv) {
  static const std::string help = std::string(
      "usage: arges eval DB... [--classes C1,C2,...] [--half odd|even]\n"
      "                  [--fuse-weight W[,W...]] [--node-weights R[,R...]] [--json]\n"
      "                  [--pr OUT.svg] [--pr-classes] [--html OUT.html [--labels LABELS]]\n"
      "                  [--amplifier power|coefficient] [--threads N]\n"
      "\n"
      "Every object of each DB is a query against all the others; prints Nearest Neighbour,\n"
      "First Tier, Second Tier, E-Measure (first 32) and DCG in percent, per class and for the\n"
      "whole collection, one row per DB: the layout of the paper's Table 1. Each DB is a method,\n"
      "named by how it was indexed: EMD-CRSP (the paper's parts), EMD-CRSP/SDF (CGAL's parts),\n"
      "CRSP global (arges index --method whole: one descriptor per object), +G when fused with\n"
      "a global descriptor (arges index --global-weight). Classes of one object are not queries.\n"
      "  --classes LIST    evaluate the sub-collection of these classes only (comma-separated),\n"
      "                    e.g. the articulated ones; every class must be in every DB\n"
      "  --half H          the objects of odd (1st, 3rd, ...) or even position within their\n"
      "                    class only: the two halves of a two-fold cross-validation\n"
      "  --fuse-weight W   ranks with the global distance's share W instead of DB's own (0: the\n"
      "                    parts alone); DB's objects must have their global descriptors (DB\n"
      "                    indexed with a --global-weight above 0). Several, comma-separated: a\n"
      "                    row per weight, keyed \"DB w=W\" in --json (to cross-validate W)\n"
      "  --json            {\"method\": M, \"all\": {\"NN\": X, \"FT\": X, \"ST\": X, \"E\": X,\n"
      "                    \"DCG\": X}, \"classes\": {NAME: {...}}, \"queries\": N,\n"
      "                    \"matrix_seconds\": T} (several DBs: an object keyed by file name)\n"
      "  --pr OUT.svg      writes the precision-recall plot: one curve per DB, or with\n"
      "                    --pr-classes one per class of the (first) DB\n"
      "  --html OUT.html   a page that needs no other file: per DB the table above, the\n"
      "                    precision-recall plot, and the worst query of each class (lowest\n"
      "                    First Tier) with its first three answers, pictured as query --html\n"
      "                    draws them\n"
      "  --labels LABELS   where the meshes are (default: the labels file each DB recorded)\n"
      "  --amplifier A     the reading of the paper's eq. 4: power (default) or coefficient\n") +
      detail::node_weights_help +
      "                    Several, comma-separated: a row per rule (and weight), keyed\n"
      "                    \"DB nw=R\" in --json; matrix_seconds is each rule's\n"
      "  --threads N       worker threads (default: all cores)\n";
  if (detail::wants_help(argc, argv, help)) return cli::exit_ok;
  return cli::run_command("eval", eval_usage, [&] {
    cli::arguments args(argc - 1, argv + 1);
    std::vector<std::string> files;
    std::optional<std::string> pr;
    std::vector<std::string> classes;
    bool json = false, pr_classes = false;
    std::size_t threads = 0;
    std::string amplifier = "power";
    std::optional<std::filesystem::path> html, labels;
    std::optional<std::string> half;
    std::vector<double> fuse_weights;
    std::vector<node_weights> rules;
    while (!args.empty()) {
      const std::string a = args.take();
      if (a == "--json") json = true;
      else if (a == "--node-weights")
        for (const auto& r : cli::comma_list(a, args.value(a)))
          rules.push_back(detail::node_weights_named(a, r));
      else if (a == "--half") half = args.value(a);
      else if (a == "--fuse-weight")
        for (const auto& w : cli::comma_list(a, args.value(a)))
          fuse_weights.push_back(cli::number<double>(a, w, detail::fusion_weight_range()));
      else if (a == "--html") html = args.value(a);
      else if (a == "--labels") labels = args.value(a);
      else if (a == "--pr") pr = args.value(a);
      else if (a == "--pr-classes") pr_classes = true;
      else if (a == "--amplifier") amplifier = args.value(a);
      else if (a == "--threads") threads = cli::number<std::size_t>(a, args.value(a), cli::thread_range);
      else if (a == "--classes") classes = cli::comma_list(a, args.value(a));
      else if (!a.empty() && a[0] == '-') throw detail::usage_error("unknown option " + a);
      else files.push_back(a);
    }
    if (files.empty()) throw detail::usage_error("no database");
    if (labels && !html) throw detail::usage_error("--labels is for the pictures of --html");
    if (half && *half != "odd" && *half != "even")
      throw detail::usage_error("--half wants odd or even, not " + *half);
    if (rules.empty()) rules.emplace_back();
    cli::input_files inputs;
    for (const auto& f : files) inputs.push_back({"the database", f});
    if (labels) inputs.push_back({"the labels file", *labels});
    if (html) {
      cli::refuse_input_as_output("--html", *html, inputs);
      inputs.push_back({"the output of --html", *html});
    }
    if (pr) cli::refuse_input_as_output("--pr", *pr, inputs);
    const auto limit = detail::thread_limit(threads);

    struct method_result {
      std::string file, method, indexed_as;
      retrieval_evaluation ev;
      std::size_t skipped = 0;
      double matrix_seconds = 0;
      std::string worst_queries;  // the --html section of the worst queries
    };
    std::vector<method_result> results;
    for (const auto& file : files) {
      const database_header h = read_database_header(file);
      detail::with_policies(file, h, [&]<class P, class S>(P policy, S segmentation) {
        database<P, S> loaded = load_database<P, S>(file, policy, segmentation);
        // The sub-collection of the chosen classes, so that only its pairs are computed.
        for (const auto& c : classes)
          if (std::ranges::none_of(loaded.entries(), [&](const auto& e) { return e.label == c; }))
            throw format_error(file + ": no object of the class \"" + c + "\"");
        database<P, S> db(policy, segmentation);
        std::map<std::string, std::size_t> position;  // within the class, from 0
        for (const auto& e : loaded.entries()) {
          const std::size_t at = position[e.label]++;
          if (half && (at % 2 == 0) != (*half == "odd")) continue;
          if (classes.empty() || std::ranges::find(classes, e.label) != classes.end()) db.add(e);
        }
        return detail::with_amplifier(amplifier, [&]<class A>(A) {
          const auto ground = policy_ground_distance<A>(db.policy());
          const std::vector<double> weights =
              fuse_weights.empty() ? std::vector<double>{loaded.fusion().weight} : fuse_weights;
          const bool fusing = std::ranges::any_of(weights, [](double w) { return w > 0; });
          const auto t0 = std::chrono::steady_clock::now();
          Eigen::MatrixXd whole;
          if (fusing) {
            try {
              whole = db.whole_distance_matrix(ground);
            } catch (const invalid_argument& e) {
              throw format_error(file + ": " + e.what() +
                                 "; index it with --global-weight above 0 to fuse");
            }
          }
          const double whole_seconds = detail::seconds_since(t0);
          for (const node_weights& rule : rules) {
            const auto t1 = std::chrono::steady_clock::now();
            detail::set_weights(db, rule, file);
            // db fuses nothing: its matrix is the parts', to be fused with the global one.
            const Eigen::MatrixXd parts = db.distance_matrix(ground);
            const double matrix_seconds = whole_seconds + detail::seconds_since(t1);
            std::cerr << file << ": distance matrix of " << db.size() << " objects, node weights "
                      << rule.name() << ", in " << std::fixed << std::setprecision(2)
                      << matrix_seconds << " s\n";
            // The fusion's scales are the whole DB's, so a sub-collection ranks as the whole
            // DB; its part scale measured under the rule (not counted in matrix_seconds).
            if (fusing) detail::set_weights(loaded, rule, file);
            for (const double w : weights) {
              global_fusion f = loaded.applied_fusion();
              f.weight = w;
              const Eigen::MatrixXd d =
                  w > 0 ? Eigen::MatrixXd(parts.binaryExpr(whole, f)) : parts;
              method_result r;
              r.file = file;
              if (weights.size() > 1) r.file += " w=" + shortest_text(w);
              if (rules.size() > 1) r.file += " nw=" + rule.name();
              r.method = detail::method_name(h, w);
              if (!rule.uniform()) r.method += " nw=" + rule.name();
              r.indexed_as = std::string(P::name) + " attributes, " + std::string(S::name) +
                             " parts, " + amplifier + " amplifier, node weights " + rule.name();
              if (w > 0)
                r.indexed_as += ", fused with the global distance at weight " + shortest_text(w);
              r.matrix_seconds = matrix_seconds;
              r.skipped = loaded.skipped().size();
              r.ev = evaluate_retrieval(d, db.labels());
              if (html)
                r.worst_queries = detail::worst_queries_html(
                    db, d, r.ev, mesh_finder(labels ? *labels : loaded.labels_file()), ground,
                    mesh_reading::recorded(loaded.repair_parameters()));
              results.push_back(std::move(r));
            }
          }
          return 0;
        });
      });
    }
    // Two DBs of the same method (e.g. other options) are told apart by their file names.
    std::map<std::string, int> rows_of;  // counted before any is renamed
    for (const auto& r : results) ++rows_of[r.method];
    for (auto& r : results)
      if (rows_of[r.method] > 1)
        r.method += " [" + std::filesystem::path(r.file).filename().string() + "]";

    if (json) {
      const auto scores_json = [](const retrieval_scores& raw) {
        const retrieval_scores s = percent(raw);
        std::ostringstream o;
        o << std::setprecision(6) << "{\"NN\": " << s.nn << ", \"FT\": " << s.ft
          << ", \"ST\": " << s.st << ", \"E\": " << s.e << ", \"DCG\": " << s.dcg << "}";
        return o.str();
      };
      if (results.size() > 1) std::cout << "{";
      for (std::size_t f = 0; f < results.size(); ++f) {
        const auto& r = results[f];
        if (results.size() > 1) std::cout << (f ? ", " : "") << detail::json_string(r.file) << ": ";
        std::cout << "{\"method\": " << detail::json_string(r.method)
                  << ", \"all\": " << scores_json(r.ev.all) << ", \"classes\": {";
        bool first = true;
        for (const auto& [c, sc] : r.ev.classes) {
          std::cout << (first ? "" : ", ") << detail::json_string(c) << ": " << scores_json(sc);
          first = false;
        }
        std::cout << "}, \"queries\": " << r.ev.queries << ", \"matrix_seconds\": "
                  << std::setprecision(4) << r.matrix_seconds << "}";
      }
      std::cout << (results.size() > 1 ? "}\n" : "\n");
    } else {
      std::size_t width = 6;
      for (const auto& r : results) width = std::max(width, r.method.size());
      for (const auto& r : results) {
        std::cout << std::left << std::setw(static_cast<int>(width)) << r.method << std::right
                  << "  " << r.file << " (" << r.indexed_as << "): " << r.ev.queries
                  << " queries";
        if (r.ev.excluded) std::cout << " (" << r.ev.excluded << " objects alone in their class)";
        if (r.skipped) std::cout << "; " << r.skipped << " meshes skipped at indexing";
        std::cout << '\n';
      }
      std::cout << '\n'
                << std::left << std::setw(16) << "class" << std::setw(static_cast<int>(width) + 2)
                << "method" << std::right << std::setw(7) << "queries" << std::setw(7) << "NN"
                << std::setw(7) << "FT" << std::setw(7) << "ST" << std::setw(7) << "E"
                << std::setw(7) << "DCG" << '\n';
      const auto row = [&](const std::string& c, const method_result& r, int queries,
                           const retrieval_scores& raw) {
        const retrieval_scores sc = percent(raw);
        std::cout << std::left << std::setw(16) << c << std::setw(static_cast<int>(width) + 2)
                  << r.method << std::right << std::setw(7) << queries << std::fixed
                  << std::setprecision(1) << std::setw(7) << sc.nn << std::setw(7) << sc.ft
                  << std::setw(7) << sc.st << std::setw(7) << sc.e << std::setw(7) << sc.dcg
                  << '\n';
      };
      std::set<std::string> names;
      for (const auto& r : results)
        for (const auto& [c, sc] : r.ev.classes) names.insert(c);
      for (const auto& c : names) {
        for (const auto& r : results)
          if (r.ev.classes.contains(c)) row(c, r, r.ev.class_queries.at(c), r.ev.classes.at(c));
        if (results.size() > 1) std::cout << '\n';
      }
      for (const auto& r : results) row(classes.empty() ? "All" : "Selected", r, r.ev.queries,
                                        r.ev.all);
    }
    std::vector<precision_recall_curve> method_curves;  // one per DB: the page's and --pr's
    for (const auto& r : results) method_curves.emplace_back(r.method, r.ev.pr_curve);
    if (html) {
      const auto t0 = std::chrono::steady_clock::now();
      std::ostringstream page;
      write_page_head(page, "Retrieval: " + detail::joined(files));
      page << "<h2>Precision and recall</h2>\n";
      write_precision_recall_svg(page, method_curves, "precision-recall");
      for (std::size_t i = 0; i < results.size(); ++i) {
        const auto& r = results[i];
        page << "<h2>" << xml_text(r.method) << "</h2>\n<p class=\"note\">" << xml_text(r.file)
             << " (" << xml_text(r.indexed_as) << "): " << r.ev.queries << " queries</p>\n";
        write_scores_table(page, r.ev);
        page << r.worst_queries;
      }
      write_page_tail(page);
      write_file_atomically(*html, page.str(), "the page (--html)");
      std::cerr << "page: " << html->string() << " (" << page.str().size() / 1024 << " KiB, "
                << std::fixed << std::setprecision(2) << detail::seconds_since(t0) << " s to write)\n";
    }
    if (pr) {
      std::vector<precision_recall_curve> curves;
      if (pr_classes)
        for (const auto& [c, curve] : results.front().ev.class_pr_curves)
          curves.emplace_back(c, curve);
      else
        curves = method_curves;
      detail::write_pr_svg(*pr, curves,
                           pr_classes ? "precision-recall, " + results.front().method
                                      : "precision-recall");
      std::cerr << "precision-recall plot: " << *pr << '\n';
    }
    return 0;
  });
}

}  // namespace arges::tool
