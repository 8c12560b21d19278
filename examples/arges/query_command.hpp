// examples/arges/query_command.hpp: `arges query`, the objects of a database nearest to a mesh
// (docs/tool.md).
#pragma once

#include "retrieval_common.hpp"

namespace arges::cli {

inline constexpr const char* query_usage =
    "arges query DB MESH [-k 10] [--json] [--html OUT.html [--labels LABELS]] "
    "[--amplifier power|coefficient] [--node-weights R] [--threads N] [--strict]";

// The text of `arges query --help`.
inline std::string query_help() {
  return std::string(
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
      "  --threads N       worker threads (default: all cores)\n" +
      exit_status_help();
}

namespace detail {

// The command line of `arges query`, read and checked.
struct query_options {
  std::size_t k = 10, threads = 0;
  node_weights weights;
  bool json = false, strict = false;
  std::optional<std::filesystem::path> html, labels;
  std::string amplifier, db_file, mesh;
};

inline query_options read_query_options(arguments& args) {
  query_options o;
  if (const auto v = args.last("-k")) o.k = positive("-k", *v);
  if (const auto v = args.last("--node-weights"))
    o.weights = node_weights_named("--node-weights", *v);
  o.json = args.flags("--json");
  o.strict = args.flags("--strict");
  o.html = path_option(args.last("--html"));
  o.labels = path_option(args.last("--labels"));
  o.amplifier = args.last("--amplifier").value_or("power");
  o.threads = thread_count(args.last("--threads"));
  const std::vector<std::string> positional = args.positional();
  if (positional.size() != 2) throw usage_error("wants a database and a mesh");
  if (o.labels && !o.html) throw usage_error("--labels is for the pictures of --html");
  if (o.html) {
    input_files inputs{{"the database", positional[0]}, {"the query mesh", positional[1]}};
    if (o.labels) inputs.push_back({"the labels file", *o.labels});
    refuse_input_as_output("--html", *o.html, inputs);
  }
  o.db_file = positional[0];
  o.mesh = positional[1];
  return o;
}

// The query, its mesh `t` segmented as `s` into the graph `g`, and its answers: what a query
// prints and pictures.
template <class Arg>
struct query_result {
  const topology& t;
  const segmentation& s;
  const Arg& g;
  std::vector<match> answers;
  query_stats stats;
  double build_ms = 0, query_ms = 0;
};

// The page of --html: the query and its answers pictured, by the ground distance `d`.
template <class Database, class Arg, class D>
void write_query_page(const query_options& o, const Database& db, const std::string& method,
                      const query_result<Arg>& q, const D& d) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<page_cell> cells(1);
  cells[0].heading = "query";
  cells[0].name = std::filesystem::path(o.mesh).filename().string();
  cells[0].object = draw_segmented(q.t, q.s, page_cells);
  const mesh_finder finder(o.labels ? *o.labels : db.labels_file());
  for (auto& c :
       answer_cells(db, finder, q.g, q.answers, d, mesh_reading::recorded(db.repair_parameters())))
    cells.push_back(std::move(c));
  const std::size_t bytes = write_file_atomically(
      *o.html,
      [&](std::ostream& page) {
        write_page_head(page, o.mesh + ": " + std::to_string(q.answers.size()) + " nearest of " +
                                  std::to_string(db.size()));
        page << "<p class=\"note\">" << xml_text(o.db_file) << ": " << xml_text(method) << ", "
             << o.amplifier << " amplifier; the query has " << q.g.protrusion_count()
             << " protrusions.</p>\n";
        write_cells(page, cells, "q");
        write_page_tail(page);
      },
      "the page (--html)");
  std::cerr << "page: " << o.html->string() << " (" << bytes / 1024 << " KiB, " << std::fixed
            << std::setprecision(2) << seconds_since(t0) << " s)\n";
}

// The answers as --json has them.
template <class Database, class Arg>
void print_query_json(const query_options& o, const Database& db, const query_result<Arg>& q) {
  std::cout << "{\"query\": " << json_string(o.mesh) << ", \"parts\": " << q.g.node_count()
            << ", \"results\": [";
  for (std::size_t i = 0; i < q.answers.size(); ++i) {
    const auto& e = db[q.answers[i].index];
    std::cout << (i ? ", " : "") << "{\"rank\": " << i + 1 << ", \"name\": " << json_string(e.name)
              << ", \"class\": " << json_string(e.label) << ", \"distance\": "
              << std::setprecision(9) << q.answers[i].distance << "}";
  }
  std::cout << "], \"matched\": " << q.stats.matched << ", \"time_ms\": {\"graph\": "
            << std::setprecision(4) << q.build_ms << ", \"query\": " << q.query_ms << "}}\n";
}

// The same as a table, the times on stderr.
template <class Database, class Arg>
void print_query_text(const query_options& o, const Database& db, const std::string& method,
                      const query_result<Arg>& q) {
  std::cout << o.mesh << ": " << q.g.protrusion_count() << " protrusions; " << q.answers.size()
            << " nearest of " << db.size() << " (" << method << ", " << o.amplifier
            << ", node weights " << o.weights.name() << ")\n";
  std::cout << "rank    distance  class             name\n";
  for (std::size_t i = 0; i < q.answers.size(); ++i) {
    const auto& e = db[q.answers[i].index];
    std::cout << std::setw(4) << i + 1 << "  " << std::setw(10) << std::fixed
              << std::setprecision(6) << q.answers[i].distance << "  " << std::left
              << std::setw(16) << e.label << "  " << e.name << std::right << '\n';
  }
  std::cerr << std::fixed << std::setprecision(1) << "graph " << q.build_ms << " ms, query "
            << std::setprecision(3) << q.query_ms << " ms (" << q.stats.matched << " of "
            << q.stats.objects << " objects matched in full, the others ruled out by their "
            << "sketches' bounds)\n";
}

// The query of `o.mesh` against the database `db`, of header `h`: its mesh repaired,
// segmented and described as DB's objects were (its recorded repair options), then ranked.
template <class Database>
int query_database(const query_options& o, Database& db, const database_header& h) {
  set_weights(db, o.weights, o.db_file);
  const auto t0 = std::chrono::steady_clock::now();
  const topology t =
      read_input(o.mesh, o.strict, mesh_reading::recorded(db.repair_parameters()).repair);
  const arges::segmentation s = db.segmentation()(t);
  const auto g = object_arg(t, s, db.policy(), db.fusion().fuses());
  query_result<decltype(g)> q{t, s, g, {}, {}, 1000 * seconds_since(t0)};
  const std::string method = method_name(h);
  return with_amplifier(o.amplifier, [&]<class A>(A) {
    const auto t1 = std::chrono::steady_clock::now();
    const auto d = policy_ground_distance<A>(db.policy());
    q.answers = db.query(g, o.k, d, &q.stats);
    q.query_ms = 1000 * seconds_since(t1);
    if (o.html) write_query_page(o, db, method, q, d);
    if (o.json)
      print_query_json(o, db, q);
    else
      print_query_text(o, db, method, q);
    return 0;
  });
}

}  // namespace detail

/// `arges query`: the objects of a database nearest to a mesh.
inline int run_query(int argc, char** argv) {
  return run_command("query", query_usage, argc, argv, query_help, [](arguments& args) {
    const detail::query_options o = detail::read_query_options(args);
    const auto limit = detail::thread_limit(o.threads);
    const database_header h = read_database_header(o.db_file);
    return detail::with_policies(o.db_file, h, [&]<class P, class S>(P policy, S segmentation) {
      database<P, S> db = load_database<P, S>(o.db_file, policy, segmentation);
      return detail::query_database(o, db, h);
    });
  });
}

}  // namespace arges::cli
