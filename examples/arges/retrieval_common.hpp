// examples/arges/retrieval_common.hpp: what the retrieval commands (index, merge, query, eval,
// match) share: thread limits, the policies of a database by name (the library's registry,
// arges/cgal/policies.hpp, its unknown names usage errors), node weights, Ctrl-C, the
// differences between recorded and typed options, the pages' worst queries. A thin shell over
// retrieval/database.hpp, retrieval/database_file.hpp, retrieval/labels.hpp and
// retrieval/measures.hpp.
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
#include "arges/matching/arg_ground_distance.hpp"
#include "arges/cgal/attributes/mpeg7.hpp"
#include "arges/parameters.hpp"
#include "arges/retrieval/database.hpp"
#include "arges/retrieval/database_file.hpp"
#include "arges/retrieval/fusion.hpp"
#include "arges/retrieval/labels.hpp"
#include "arges/retrieval/measures.hpp"
#include "arges/cgal/attributes/crsp.hpp"
#include "arges/cgal/attributes/crsp_profile.hpp"
#include "arges/cgal/attributes/crsp_profile_edges.hpp"
#include "arges/graph/geodesic_profile.hpp"
#include "arges/segmentation/whole_object.hpp"
#include "cli.hpp"
#include "pictures.hpp"
#include "repair_choice.hpp"
#include "segmentation_choice.hpp"

namespace arges::cli {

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

// A usage error for a name that is no offered attribute set's.
inline void check_attributes_name(std::string_view name) {
  try {
    arges::with_attributes_type(name, [](auto) {});
  } catch (const unknown_policy& e) {
    throw usage_error(e.what());
  }
}

// The library's `with_attributes_type` (arges/cgal/policies.hpp), an unknown name a usage
// error, as `with_segmentation_type` (segmentation_choice.hpp) is for the segmentations.
template <class F>
decltype(auto) with_attributes_type(std::string_view name, F&& f) {
  check_attributes_name(name);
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

// The policies a command line names, as a database header records them: the attribute set
// `attributes` with the options `attribute_options` (--attribute-options) set on its defaults,
// the segmentation `method` with the options `typed`; an unknown name or a value a policy does
// not take is a usage error. A new database records them (index); match builds its graphs
// with them. Both then get the policies from the header, as from any database's.
inline database_header policies_header(const std::string& attributes,
                                       const std::optional<std::string>& attribute_options,
                                       const std::string& method, const typed_options& typed) {
  database_header h;
  h.policy_name = attributes;
  h.policy_parameters = with_attributes_type(attributes, [&]<class P>(std::type_identity<P>) {
    return with_options<P>(P{}.parameters(), attribute_options);
  });
  h.segmentation_name = method;
  h.segmentation_parameters = cli::parameters_named(method, typed);
  return h;
}

// Calls f with the attribute and segmentation policies the database file `file`, of header
// `h`, was built with (arges/cgal/policies.hpp; its fusion: `fusion_of(h)`): every retrieval
// command gets its policies by name through here.
template <class F>
int with_policies(const std::filesystem::path& file, const database_header& h, F&& f) {
  return with_recorded_policies(file, h, std::forward<F>(f));
}

using arges::method_name;  // arges/cgal/policies.hpp

// Calls f with the amplifier of eq. 4 named `name` (matching/arg_ground_distance.hpp).
template <class F>
int with_amplifier(const std::string& name, F&& f) {
  if (name != "power" && name != "coefficient")
    throw usage_error("--amplifier is coefficient or power, not \"" + name + "\"");
  return arges::with_amplifier(name, std::forward<F>(f));
}

// The node weights named `text` (matching/weighted_arg_distance.hpp), or a usage error of `option`.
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
  write_file_atomically(
      file, [&](std::ostream& out) { write_precision_recall_svg(out, curves, title); },
      "the precision-recall plot (--pr)");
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

}  // namespace arges::cli
