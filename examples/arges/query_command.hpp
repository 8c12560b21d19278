// examples/arges/query_command.hpp: `arges query`, the objects of a database nearest to a mesh
// (docs/tool.md).
#pragma once

#include "retrieval_common.hpp"

namespace arges::cli {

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
  return cli::run_command("query", query_usage, [&] {
    cli::arguments args(argc, argv);
    if (cli::printed_help(args, help + cli::exit_status_help())) return cli::exit_ok;
    std::size_t k = 10, threads = 0;
    if (const auto v = args.last("-k")) k = detail::positive("-k", *v);
    node_weights weights;
    if (const auto v = args.last("--node-weights"))
      weights = detail::node_weights_named("--node-weights", *v);
    const bool json = args.flags("--json"), strict = args.flags("--strict");
    std::optional<std::filesystem::path> html, labels;
    if (const auto v = args.last("--html")) html = *v;
    if (const auto v = args.last("--labels")) labels = *v;
    const std::string amplifier = args.last("--amplifier").value_or("power");
    if (const auto v = args.last("--threads"))
      threads = cli::number<std::size_t>("--threads", *v, cli::thread_range);
    const std::vector<std::string> positional = args.positional();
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
          const std::size_t bytes = write_file_atomically(
              *html,
              [&](std::ostream& page) {
                write_page_head(page, positional[1] + ": " + std::to_string(answers.size()) +
                                          " nearest of " + std::to_string(db.size()));
                page << "<p class=\"note\">" << xml_text(positional[0]) << ": "
                     << xml_text(detail::method_name(h)) << ", " << amplifier
                     << " amplifier; the query has " << g.protrusion_count()
                     << " protrusions.</p>\n";
                write_cells(page, cells, "q");
                write_page_tail(page);
              },
              "the page (--html)");
          std::cerr << "page: " << html->string() << " (" << bytes / 1024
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

}  // namespace arges::cli
