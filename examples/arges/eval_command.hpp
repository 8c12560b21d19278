// examples/arges/eval_command.hpp: `arges eval`, the Princeton Shape Benchmark measures of
// databases side by side (docs/tool.md, docs/results.md).
#pragma once

#include "retrieval_common.hpp"

namespace arges::cli {

inline constexpr const char* eval_usage =
    "arges eval DB... [--classes C1,C2,...] [--half odd|even] [--fuse-weight W[,W...]] "
    "[--node-weights R[,R...]] [--json] [--pr OUT.svg] [--pr-classes] "
    "[--html OUT.html [--labels LABELS]] [--amplifier power|coefficient] [--threads N]";

// The text of `arges eval --help`.
inline std::string eval_help() {
  return std::string(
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
      "  --threads N       worker threads (default: all cores)\n" +
      exit_status_help();
}

namespace detail {

// The command line of `arges eval`, read and checked.
struct eval_options {
  bool json = false, pr_classes = false;
  std::vector<node_weights> rules;
  std::optional<std::string> half, pr;
  std::vector<double> fuse_weights;
  std::optional<std::filesystem::path> html, labels;
  std::string amplifier;
  std::size_t threads = 0;
  std::vector<std::string> classes, files;
};

inline eval_options read_eval_options(arguments& args) {
  eval_options o;
  o.json = args.flags("--json");
  o.pr_classes = args.flags("--pr-classes");
  for (const auto& v : args.all("--node-weights"))
    for (const auto& r : comma_list("--node-weights", v))
      o.rules.push_back(node_weights_named("--node-weights", r));
  o.half = args.last("--half");
  for (const auto& v : args.all("--fuse-weight"))
    for (const auto& w : comma_list("--fuse-weight", v))
      o.fuse_weights.push_back(number<double>("--fuse-weight", w, fusion_weight_range()));
  o.html = path_option(args.last("--html"));
  o.labels = path_option(args.last("--labels"));
  o.pr = args.last("--pr");
  o.amplifier = args.last("--amplifier").value_or("power");
  o.threads = thread_count(args.last("--threads"));
  if (const auto v = args.last("--classes")) o.classes = comma_list("--classes", *v);
  o.files = args.positional();
  if (o.files.empty()) throw usage_error("no database");
  if (o.labels && !o.html) throw usage_error("--labels is for the pictures of --html");
  if (o.half && *o.half != "odd" && *o.half != "even")
    throw usage_error("--half wants odd or even, not " + *o.half);
  if (o.rules.empty()) o.rules.emplace_back();
  input_files inputs;
  for (const auto& f : o.files) inputs.push_back({"the database", f});
  if (o.labels) inputs.push_back({"the labels file", *o.labels});
  if (o.html) {
    refuse_input_as_output("--html", *o.html, inputs);
    inputs.push_back({"the output of --html", *o.html});
  }
  if (o.pr) refuse_input_as_output("--pr", *o.pr, inputs);
  return o;
}

// One row of the tables: a database ranked under one node weight rule and one fusion weight.
struct eval_result {
  std::string file, method, indexed_as;
  retrieval_evaluation ev;
  std::size_t skipped = 0;
  double matrix_seconds = 0;
  std::string worst_queries;  // the --html section of the worst queries
};

// The sub-collection of `loaded`, read from `file` with the policies `policy` and
// `segmentation`, that `o` chooses (its classes, its half), so that only its pairs are computed.
template <class P, class S>
database<P, S> chosen_objects(const database<P, S>& loaded, const P& policy,
                              const S& segmentation, const eval_options& o,
                              const std::string& file) {
  for (const auto& c : o.classes)
    if (std::ranges::none_of(loaded.entries(), [&](const auto& e) { return e.label == c; }))
      throw format_error(file + ": no object of the class \"" + c + "\"");
  database<P, S> db(policy, segmentation);
  std::map<std::string, std::size_t> position;  // within the class, from 0
  for (const auto& e : loaded.entries()) {
    const std::size_t at = position[e.label]++;
    if (o.half && (at % 2 == 0) != (*o.half == "odd")) continue;
    if (o.classes.empty() || std::ranges::find(o.classes, e.label) != o.classes.end()) db.add(e);
  }
  return db;
}

// The row of `db` (the chosen objects of `loaded`, of header `h`) ranked by the distances `d`
// under the rule `rule` and the fusion weight `w`.
template <class P, class S, class D>
eval_result eval_row(const eval_options& o, const std::string& file, const database_header& h,
                     const database<P, S>& loaded, const database<P, S>& db, const D& ground,
                     const Eigen::MatrixXd& d, const node_weights& rule, double w,
                     std::size_t weight_count) {
  eval_result r;
  r.file = file;
  if (weight_count > 1) r.file += " w=" + shortest_text(w);
  if (o.rules.size() > 1) r.file += " nw=" + rule.name();
  r.method = method_name(h, w);
  if (!rule.uniform()) r.method += " nw=" + rule.name();
  r.indexed_as = std::string(P::name) + " attributes, " + std::string(S::name) + " parts, " +
                 o.amplifier + " amplifier, node weights " + rule.name();
  if (w > 0) r.indexed_as += ", fused with the global distance at weight " + shortest_text(w);
  r.skipped = loaded.skipped().size();
  r.ev = evaluate_retrieval(d, db.labels());
  if (o.html)
    r.worst_queries = worst_queries_html(db, d, r.ev,
                                         mesh_finder(o.labels ? *o.labels : loaded.labels_file()),
                                         ground, mesh_reading::recorded(loaded.repair_parameters()));
  return r;
}

// The rows of the database `file`, of header `h`: every object a query against the others,
// one row per node weight rule and fusion weight, with the ground distance of amplifier A.
template <class A, class P, class S>
void eval_rows(const eval_options& o, const std::string& file, const database_header& h,
               database<P, S>& loaded, database<P, S>& db, std::vector<eval_result>& results) {
  const auto ground = policy_ground_distance<A>(db.policy());
  const std::vector<double> weights =
      o.fuse_weights.empty() ? std::vector<double>{loaded.fusion().weight} : o.fuse_weights;
  const bool fusing = std::ranges::any_of(weights, [](double w) { return w > 0; });
  const auto t0 = std::chrono::steady_clock::now();
  Eigen::MatrixXd whole;
  if (fusing) {
    try {
      whole = db.whole_distance_matrix(ground);
    } catch (const invalid_argument& e) {
      throw format_error(file + ": " + e.what() + "; index it with --global-weight above 0 to fuse");
    }
  }
  const double whole_seconds = seconds_since(t0);
  for (const node_weights& rule : o.rules) {
    const auto t1 = std::chrono::steady_clock::now();
    set_weights(db, rule, file);
    // db fuses nothing: its matrix is the parts', to be fused with the global one.
    const Eigen::MatrixXd parts = db.distance_matrix(ground);
    const double matrix_seconds = whole_seconds + seconds_since(t1);
    std::cerr << file << ": distance matrix of " << db.size() << " objects, node weights "
              << rule.name() << ", in " << std::fixed << std::setprecision(2) << matrix_seconds
              << " s\n";
    // The fusion's scales are the whole DB's, so a sub-collection ranks as the whole DB; its
    // part scale measured under the rule (not counted in matrix_seconds).
    if (fusing) set_weights(loaded, rule, file);
    for (const double w : weights) {
      global_fusion f = loaded.applied_fusion();
      f.weight = w;
      const Eigen::MatrixXd d = w > 0 ? Eigen::MatrixXd(parts.binaryExpr(whole, f)) : parts;
      results.push_back(eval_row(o, file, h, loaded, db, ground, d, rule, w, weights.size()));
      results.back().matrix_seconds = matrix_seconds;
    }
  }
}

// The rows of every database of `o`, two of the same method told apart by their file names.
inline std::vector<eval_result> eval_results(const eval_options& o) {
  std::vector<eval_result> results;
  for (const auto& file : o.files) {
    const database_header h = read_database_header(file);
    with_policies(file, h, [&]<class P, class S>(P policy, S segmentation) {
      database<P, S> loaded = load_database<P, S>(file, policy, segmentation);
      database<P, S> db = chosen_objects(loaded, policy, segmentation, o, file);
      return with_amplifier(o.amplifier, [&]<class A>(A) {
        eval_rows<A>(o, file, h, loaded, db, results);
        return 0;
      });
    });
  }
  std::map<std::string, int> rows_of;  // counted before any is renamed
  for (const auto& r : results) ++rows_of[r.method];
  for (auto& r : results)
    if (rows_of[r.method] > 1)
      r.method += " [" + std::filesystem::path(r.file).filename().string() + "]";
  return results;
}

// The rows as --json has them.
inline void print_eval_json(const std::vector<eval_result>& results) {
  const auto scores_json = [](const retrieval_scores& raw) {
    const retrieval_scores s = percent(raw);
    std::ostringstream o;
    o << std::setprecision(6) << "{\"NN\": " << s.nn << ", \"FT\": " << s.ft << ", \"ST\": " << s.st
      << ", \"E\": " << s.e << ", \"DCG\": " << s.dcg << "}";
    return o.str();
  };
  if (results.size() > 1) std::cout << "{";
  for (std::size_t f = 0; f < results.size(); ++f) {
    const auto& r = results[f];
    if (results.size() > 1) std::cout << (f ? ", " : "") << json_string(r.file) << ": ";
    std::cout << "{\"method\": " << json_string(r.method) << ", \"all\": " << scores_json(r.ev.all)
              << ", \"classes\": {";
    bool first = true;
    for (const auto& [c, sc] : r.ev.classes) {
      std::cout << (first ? "" : ", ") << json_string(c) << ": " << scores_json(sc);
      first = false;
    }
    std::cout << "}, \"queries\": " << r.ev.queries << ", \"matrix_seconds\": "
              << std::setprecision(4) << r.matrix_seconds << "}";
  }
  std::cout << (results.size() > 1 ? "}\n" : "\n");
}

// The rows as tables, the layout of the paper's Table 1: the methods, then per class one row
// per method, then the whole collection's (or the `selected` classes').
inline void print_eval_text(const std::vector<eval_result>& results, bool selected) {
  std::size_t width = 6;
  for (const auto& r : results) width = std::max(width, r.method.size());
  for (const auto& r : results) {
    std::cout << std::left << std::setw(static_cast<int>(width)) << r.method << std::right << "  "
              << r.file << " (" << r.indexed_as << "): " << r.ev.queries << " queries";
    if (r.ev.excluded) std::cout << " (" << r.ev.excluded << " objects alone in their class)";
    if (r.skipped) std::cout << "; " << r.skipped << " meshes skipped at indexing";
    std::cout << '\n';
  }
  std::cout << '\n'
            << std::left << std::setw(16) << "class" << std::setw(static_cast<int>(width) + 2)
            << "method" << std::right << std::setw(7) << "queries" << std::setw(7) << "NN"
            << std::setw(7) << "FT" << std::setw(7) << "ST" << std::setw(7) << "E" << std::setw(7)
            << "DCG" << '\n';
  const auto row = [&](const std::string& c, const eval_result& r, int queries,
                       const retrieval_scores& raw) {
    const retrieval_scores sc = percent(raw);
    std::cout << std::left << std::setw(16) << c << std::setw(static_cast<int>(width) + 2)
              << r.method << std::right << std::setw(7) << queries << std::fixed
              << std::setprecision(1) << std::setw(7) << sc.nn << std::setw(7) << sc.ft
              << std::setw(7) << sc.st << std::setw(7) << sc.e << std::setw(7) << sc.dcg << '\n';
  };
  std::set<std::string> names;
  for (const auto& r : results)
    for (const auto& [c, sc] : r.ev.classes) names.insert(c);
  for (const auto& c : names) {
    for (const auto& r : results)
      if (r.ev.classes.contains(c)) row(c, r, r.ev.class_queries.at(c), r.ev.classes.at(c));
    if (results.size() > 1) std::cout << '\n';
  }
  for (const auto& r : results) row(selected ? "Selected" : "All", r, r.ev.queries, r.ev.all);
}

// The page of --html: per database its table, the precision-recall plot of `curves` and the
// worst queries.
inline void write_eval_page(const eval_options& o, const std::vector<eval_result>& results,
                            const std::vector<precision_recall_curve>& curves) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t bytes = write_file_atomically(
      *o.html,
      [&](std::ostream& page) {
        write_page_head(page, "Retrieval: " + joined(o.files));
        page << "<h2>Precision and recall</h2>\n";
        write_precision_recall_svg(page, curves, "precision-recall");
        for (const auto& r : results) {
          page << "<h2>" << xml_text(r.method) << "</h2>\n<p class=\"note\">" << xml_text(r.file)
               << " (" << xml_text(r.indexed_as) << "): " << r.ev.queries << " queries</p>\n";
          write_scores_table(page, r.ev);
          page << r.worst_queries;
        }
        write_page_tail(page);
      },
      "the page (--html)");
  std::cerr << "page: " << o.html->string() << " (" << bytes / 1024 << " KiB, " << std::fixed
            << std::setprecision(2) << seconds_since(t0) << " s to write)\n";
}

// The plot of --pr: `curves`, one per database, or with --pr-classes one per class of the
// first.
inline void write_eval_pr(const eval_options& o, const std::vector<eval_result>& results,
                          const std::vector<precision_recall_curve>& curves) {
  std::vector<precision_recall_curve> drawn;
  if (o.pr_classes)
    for (const auto& [c, curve] : results.front().ev.class_pr_curves) drawn.emplace_back(c, curve);
  else
    drawn = curves;
  write_pr_svg(*o.pr, drawn,
               o.pr_classes ? "precision-recall, " + results.front().method : "precision-recall");
  std::cerr << "precision-recall plot: " << *o.pr << '\n';
}

}  // namespace detail

/// `arges eval`: the Princeton Shape Benchmark measures of databases side by side (the layout
/// of the paper's Table 1: per class, one row per method).
inline int run_eval(int argc, char** argv) {
  return run_command("eval", eval_usage, argc, argv, eval_help, [](arguments& args) {
    const detail::eval_options o = detail::read_eval_options(args);
    const auto limit = detail::thread_limit(o.threads);
    const std::vector<detail::eval_result> results = detail::eval_results(o);
    if (o.json)
      detail::print_eval_json(results);
    else
      detail::print_eval_text(results, !o.classes.empty());
    std::vector<precision_recall_curve> method_curves;  // one per DB: the page's and --pr's
    for (const auto& r : results) method_curves.emplace_back(r.method, r.ev.pr_curve);
    if (o.html) detail::write_eval_page(o, results, method_curves);
    if (o.pr) detail::write_eval_pr(o, results, method_curves);
    return 0;
  });
}

}  // namespace arges::cli
