// examples/arges/eval_command.hpp: `arges eval`, the Princeton Shape Benchmark measures of
// databases side by side (docs/tool.md, docs/results.md).
#pragma once

#include "retrieval_common.hpp"

namespace arges::cli {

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
  return cli::run_command("eval", eval_usage, [&] {
    cli::arguments args(argc, argv);
    if (cli::printed_help(args, help + cli::exit_status_help())) return cli::exit_ok;
    const bool json = args.flags("--json"), pr_classes = args.flags("--pr-classes");
    std::vector<node_weights> rules;
    for (const auto& v : args.all("--node-weights"))
      for (const auto& r : cli::comma_list("--node-weights", v))
        rules.push_back(detail::node_weights_named("--node-weights", r));
    const std::optional<std::string> half = args.last("--half");
    std::vector<double> fuse_weights;
    for (const auto& v : args.all("--fuse-weight"))
      for (const auto& w : cli::comma_list("--fuse-weight", v))
        fuse_weights.push_back(cli::number<double>("--fuse-weight", w, detail::fusion_weight_range()));
    std::optional<std::filesystem::path> html, labels;
    if (const auto v = args.last("--html")) html = *v;
    if (const auto v = args.last("--labels")) labels = *v;
    const std::optional<std::string> pr = args.last("--pr");
    const std::string amplifier = args.last("--amplifier").value_or("power");
    std::size_t threads = 0;
    if (const auto v = args.last("--threads"))
      threads = cli::number<std::size_t>("--threads", *v, cli::thread_range);
    std::vector<std::string> classes;
    if (const auto v = args.last("--classes")) classes = cli::comma_list("--classes", *v);
    const std::vector<std::string> files = args.positional();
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
      const std::size_t bytes = write_file_atomically(
          *html,
          [&](std::ostream& page) {
            write_page_head(page, "Retrieval: " + detail::joined(files));
            page << "<h2>Precision and recall</h2>\n";
            write_precision_recall_svg(page, method_curves, "precision-recall");
            for (const auto& r : results) {
              page << "<h2>" << xml_text(r.method) << "</h2>\n<p class=\"note\">"
                   << xml_text(r.file) << " (" << xml_text(r.indexed_as) << "): " << r.ev.queries
                   << " queries</p>\n";
              write_scores_table(page, r.ev);
              page << r.worst_queries;
            }
            write_page_tail(page);
          },
          "the page (--html)");
      std::cerr << "page: " << html->string() << " (" << bytes / 1024 << " KiB, "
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

}  // namespace arges::cli
