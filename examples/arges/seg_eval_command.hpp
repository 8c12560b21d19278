// examples/arges/seg_eval_command.hpp: `arges seg-eval`, the segmentation scored against the
// human segmentations of a folder laid out like the Princeton Segmentation Benchmark
// (docs/tool.md, docs/results.md).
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
#include "segment_command.hpp"
#include "repair_choice.hpp"
#include "segmentation_choice.hpp"

namespace arges::cli {

inline constexpr const char* seg_eval_usage =
    "arges seg-eval DIR [--method paper,sdf] [--labels LDIR] [--classes LIST] [--json] "
    "[--threads N] [--limit N] [--half odd|even] [--strict] [segmentation options] "
    "[repair options]";

inline constexpr const char* seg_eval_help = R"(

Scores segmentations against the human segmentations of a folder laid out like the Princeton
Segmentation Benchmark: DIR/labels.tsv (path<TAB>class), DIR/off/N.off, DIR/seg/N/N_K.seg.
Each mesh is segmented (or, with --labels, its labels are read from LDIR/N.seg, so any other
algorithm's output can be scored) and scored against every human segmentation of it, as the
benchmark's evaluator does (Chen, Golovinskiy and Funkhouser 2009): Rand Index error (RI),
Hamming distance (HD) with its missing (Rm) and false-alarm (Rf) rates, global and local
consistency errors (GCE, LCE), and Cut Discrepancy (CD, in units of the mesh's average
radius). Lower is better. Averaged over a mesh's humans, then per class, then over all meshes.
Prints per class one row per method (--method paper,sdf runs both on the same meshes), with
the time per mesh of each, then per class and method the distribution of protrusion counts
("count: meshes"; in --json, "protrusions": {"count": meshes}; a body cut at a neck and a
handle are not counted; with --labels, the highest label). The human segmentations (and
--labels files) have a label per face of the mesh file; a mesh the repair changed is scored
with them carried to its faces (a face the repair made takes the label of its nearest face).

  --labels LDIR  score LDIR/N.seg instead of segmenting (a row named labels; --method and the
                 segmentation options are refused with it)
  --json         one JSON object: {"all": {...}, "classes": {NAME: {...}}, "meshes": N,
                 "seconds_per_mesh": X}; with several methods {"methods": {NAME: {...}}}
  --threads N    meshes segmented in parallel (default: all cores); results do not depend on it
  --limit N      only the first N meshes of each class (a quick look)
  --classes LIST only the meshes of these classes (comma-separated), e.g. the articulated ones
  --half H       only the meshes whose file number is odd or even (H): one half of every PSB
                 class, for two-fold cross-validation of the segmentation options
  --strict       skip invalid meshes instead of repairing them (see arges segment --help)

Segmentation options (below) of none of the --method list's methods are refused (exit status 2).
)";

namespace detail {

// The command line of `arges seg-eval`, read and checked.
struct seg_eval_options {
  typed_options typed;  // the segmentation options
  std::vector<std::string> methods;
  std::optional<std::string> labels_dir, threads, limit, half;
  bool json = false;
  mesh_reading reading;
  std::size_t thread_count = 0;
  int per_class_limit = 0;
  std::vector<std::string> classes;
  std::filesystem::path dir;
};

inline seg_eval_options read_seg_eval_options(arguments& args) {
  seg_eval_options o;
  o.typed = take_segmentation_options(args);
  const auto method = args.option("--method");
  o.methods = comma_list("--method", method.value_or(std::string(default_method)));
  o.labels_dir = args.option("--labels");
  // With --labels no method runs: --method and the segmentation options would be ignored.
  if (o.labels_dir && (method || !o.typed.empty()))
    throw usage_error("--labels scores the .seg files of " + *o.labels_dir +
                      ": no segmentation runs, so " + (method ? "--method" : o.typed[0].flag) +
                      " has no effect");
  refuse_foreign_options(o.methods, method.has_value(), o.typed);
  o.json = args.flag("--json");
  o.reading = mesh_reading_from(args);
  o.threads = args.option("--threads");
  o.limit = args.option("--limit");
  o.half = args.option("--half");
  if (o.half && *o.half != "odd" && *o.half != "even")
    throw usage_error("--half is odd or even, not " + *o.half);
  o.thread_count = thread_count(o.threads);
  o.per_class_limit = o.limit ? number<int>("--limit", *o.limit, 1) : 0;
  if (const auto list = args.option("--classes")) o.classes = comma_list("--classes", *list);
  const auto pos = args.positional();
  if (pos.size() != 1) throw usage_error("seg-eval takes one folder");
  o.dir = pos[0];
  return o;
}

// A mesh to score: its file, its name (the file's stem, its human segmentations' folder in
// seg/) and its class.
struct seg_eval_item {
  std::filesystem::path mesh;
  std::string name, cls;
};

// The meshes of the folder `o.dir` that `o` chooses (its classes, limit and half), read from
// its labels file as the retrieval commands read theirs (retrieval/labels.hpp).
inline std::vector<seg_eval_item> seg_eval_items(const seg_eval_options& o) {
  std::vector<seg_eval_item> items;
  std::map<std::string, int> per_class;
  for (const labelled_mesh& m : read_labels(o.dir / "labels.tsv")) {
    if (!o.classes.empty() && std::find(o.classes.begin(), o.classes.end(), m.label) == o.classes.end())
      continue;
    if (o.limit && per_class[m.label] >= o.per_class_limit) continue;
    if (o.half) {
      // The number in the file's name (PSB: off/N.off); a name without one is in neither.
      const std::string stem = m.path.stem().string();
      const auto digit = stem.find_last_of("0123456789");
      if (digit == std::string::npos) continue;
      if (((stem[digit] - '0') % 2 == 1) != (*o.half == "odd")) continue;
    }
    ++per_class[m.label];
    items.push_back({m.path, m.path.stem().string(), m.label});
  }
  for (const auto& c : o.classes)
    if (!per_class.contains(c))
      throw std::runtime_error((o.dir / "labels.tsv").string() + ": no mesh of the class \"" + c +
                               "\" (--classes)");
  return items;
}

// One mesh scored: against its human segmentations, or why not (`error`).
struct mesh_score {
  std::optional<segmentation_scores> scores;
  std::string error;
  double seconds = 0;           // reading and segmenting it (or reading its labels)
  std::size_t protrusions = 0;  // with --labels, the highest label
};

// The mesh `item` segmented by `pipeline` (or its labels read from `o.labels_dir`) and scored
// against every human segmentation of it.
inline mesh_score score_mesh(const seg_eval_options& o, const seg_eval_item& item,
                             const std::function<segmentation(const topology&)>& pipeline) {
  namespace fs = std::filesystem;
  mesh_score r;
  try {
    const auto start = std::chrono::steady_clock::now();
    const repaired_mesh input = read_for_segmentation(item.mesh, o.reading.strict, o.reading.repair);
    const topology& t = input.topo;
    // Label files have a label per face of the mesh file, carried to the repaired mesh.
    const std::size_t file_faces =
        input.face_of_input.empty() ? t.face_count() : input.face_of_input.size();
    const auto read_labels_of_file = [&](const fs::path& f) {
      return repaired_face_labels(input, read_seg(f, file_faces));
    };
    std::vector<int> labels;
    if (o.labels_dir) {
      labels = read_labels_of_file(fs::path(*o.labels_dir) / (item.name + ".seg"));
      r.protrusions = labels.empty() ? 0
                                     : static_cast<std::size_t>(
                                           *std::max_element(labels.begin(), labels.end()));
    } else {
      segmentation s = pipeline(t);
      r.protrusions = s.protrusion_count();  // nor a body cut at a neck nor a handle
      labels = std::move(s.labels);
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::vector<std::vector<int>> humans;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(o.dir / "seg" / item.name))
      files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) humans.push_back(read_labels_of_file(f));
    r.scores = score_against_references(t, labels, humans);
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

// One method's scores: per class and over all meshes, with the time per mesh of each.
struct method_scores {
  std::string name;
  std::map<std::string, segmentation_scores> classes;
  std::map<std::string, std::pair<std::size_t, double>> class_time;  // meshes, seconds
  std::map<std::string, std::map<std::size_t, std::size_t>> counts;   // protrusions: meshes
  segmentation_scores all;
  std::size_t meshes = 0, failed = 0;
  double seconds = 0;
};

// The scores of the method `name` over `items`, the meshes in parallel; a mesh that fails is
// skipped, said on stderr.
inline method_scores evaluate_method(const seg_eval_options& o,
                                     const std::vector<seg_eval_item>& items,
                                     const std::string& name) {
  const auto pipeline = segmentation_named(name, o.typed);
  method_scores r;
  r.name = o.labels_dir ? "labels" : name;
  std::vector<mesh_score> scored(items.size());
  progress_bar bar("seg-eval " + name);
  std::atomic<std::size_t> done = 0;
  tbb::parallel_for(std::size_t{0}, items.size(), [&](std::size_t i) {
    scored[i] = score_mesh(o, items[i], pipeline);
    bar.update(++done, items.size());
  });
  bar.finish();
  std::map<std::string, std::vector<segmentation_scores>> by_class;
  std::vector<segmentation_scores> meshes;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const mesh_score& m = scored[i];
    if (!m.scores) {
      ++r.failed;
      std::fprintf(stderr, "seg-eval: skipped %s: %s\n", items[i].mesh.c_str(), m.error.c_str());
      continue;
    }
    by_class[items[i].cls].push_back(*m.scores);
    ++r.counts[items[i].cls][m.protrusions];
    meshes.push_back(*m.scores);
    auto& [n, sec] = r.class_time[items[i].cls];
    ++n;
    sec += m.seconds;
    r.seconds += m.seconds;
  }
  for (const auto& [cls, v] : by_class) r.classes[cls] = mean_scores(v);
  // Over all meshes: the mean of every mesh's figure (classes have equal sizes in the PSB).
  r.meshes = meshes.size();
  if (!meshes.empty()) r.all = mean_scores(meshes);
  return r;
}

inline double per_mesh(std::size_t n, double seconds) {
  return n ? seconds / static_cast<double>(n) : 0.0;
}

// The scores `s` of `n` meshes as --json has them, with their protrusion `counts` if given.
inline std::string seg_scores_json(const segmentation_scores& s, std::size_t n, double seconds,
                                   const std::map<std::size_t, std::size_t>* counts = nullptr) {
  std::ostringstream o;
  o << "{\"RI\": " << s.rand_index << ", \"HD\": " << s.hamming << ", \"Rm\": " << s.hamming_rm
    << ", \"Rf\": " << s.hamming_rf << ", \"GCE\": " << s.gce << ", \"LCE\": " << s.lce
    << ", \"CD\": ";
  if (s.cut_discrepancy)
    o << *s.cut_discrepancy;
  else
    o << "null";
  o << ", \"meshes\": " << n << ", \"seconds_per_mesh\": " << per_mesh(n, seconds);
  if (counts) {
    o << ", \"protrusions\": {";
    bool first = true;
    for (const auto& [k, meshes] : *counts) {
      o << (first ? "" : ", ") << '"' << k << "\": " << meshes;
      first = false;
    }
    o << "}";
  }
  o << "}";
  return o.str();
}

// The methods' scores as --json has them.
inline void print_seg_eval_json(const std::vector<method_scores>& results) {
  if (results.size() > 1) std::cout << "{\"methods\": {";
  for (std::size_t m = 0; m < results.size(); ++m) {
    const auto& r = results[m];
    if (results.size() > 1) std::cout << (m ? ", " : "") << json_string(r.name) << ": ";
    std::cout << "{\"all\": " << seg_scores_json(r.all, r.meshes, r.seconds) << ", \"classes\": {";
    bool first = true;
    for (const auto& [cls, s] : r.classes) {
      const auto& [n, sec] = r.class_time.at(cls);
      std::cout << (first ? "" : ", ") << json_string(cls) << ": "
                << seg_scores_json(s, n, sec, &r.counts.at(cls));
      first = false;
    }
    std::cout << "}, \"meshes\": " << r.meshes << ", \"skipped\": " << r.failed
              << ", \"seconds_per_mesh\": " << per_mesh(r.meshes, r.seconds) << "}";
  }
  std::cout << (results.size() > 1 ? "}}\n" : "\n");
}

// The same as tables: per class one row per method (the layout of arges eval), the overall
// rows, the protrusion counts, then what each row's time is.
inline void print_seg_eval_text(const seg_eval_options& o, const std::vector<method_scores>& results) {
  std::printf("%-12s %-8s %6s %6s %6s %6s %6s %6s %6s %6s %8s\n", "class", "method", "meshes",
              "RI", "HD", "Rm", "Rf", "GCE", "LCE", "CD", "s/mesh");
  const auto row = [&](const std::string& label, const std::string& name,
                       const segmentation_scores& s, std::size_t n, double seconds) {
    std::printf("%-12s %-8s %6zu %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %8.2f\n",
                label.c_str(), name.c_str(), n, s.rand_index, s.hamming, s.hamming_rm,
                s.hamming_rf, s.gce, s.lce, s.cut_discrepancy ? *s.cut_discrepancy : NAN,
                per_mesh(n, seconds));
  };
  std::set<std::string> names;
  for (const auto& r : results)
    for (const auto& [cls, s] : r.classes) names.insert(cls);
  for (const auto& cls : names) {
    for (const auto& r : results)
      if (r.classes.contains(cls)) {
        const auto& [n, sec] = r.class_time.at(cls);
        row(cls, r.name, r.classes.at(cls), n, sec);
      }
    if (results.size() > 1) std::printf("\n");
  }
  for (const auto& r : results)
    row(o.classes.empty() && !o.half ? "all" : "selected", r.name, r.all, r.meshes, r.seconds);
  std::printf("\n%-12s %-8s  protrusions: meshes\n", "class", "method");
  for (const auto& cls : names)
    for (const auto& r : results)
      if (r.counts.contains(cls)) {
        std::string dist;
        for (const auto& [k, meshes] : r.counts.at(cls))
          dist += (dist.empty() ? "" : ", ") + std::to_string(k) + ": " + std::to_string(meshes);
        std::printf("%-12s %-8s  %s\n", cls.c_str(), r.name.c_str(), dist.c_str());
      }
  for (const auto& r : results)
    std::printf("%s: %zu meshes scored, %zu skipped; s/mesh is the wall time of %s, %s at a "
                "time\n",
                r.name.c_str(), r.meshes, r.failed,
                o.labels_dir ? "reading one mesh and its labels" : "reading and segmenting one mesh",
                o.threads ? o.threads->c_str() : "as many as cores");
}

}  // namespace detail

inline int run_seg_eval(int argc, char** argv) {
  const auto help = [] {
    return wrapped_usage(seg_eval_usage) + seg_eval_help + segmentation_options_help() + '\n' +
           repair_options_help() + '\n' +
           exit_status_help(",\n3 done, but some meshes skipped (listed on stderr)");
  };
  return run_command("seg-eval", seg_eval_usage, argc, argv, help, [](arguments& args) {
    const detail::seg_eval_options o = detail::read_seg_eval_options(args);
    const std::vector<detail::seg_eval_item> items = detail::seg_eval_items(o);
    std::optional<tbb::global_control> control;
    if (o.threads) control.emplace(tbb::global_control::max_allowed_parallelism, o.thread_count);
    std::vector<detail::method_scores> results;
    for (const auto& m : o.methods) results.push_back(detail::evaluate_method(o, items, m));
    std::size_t skipped = 0;
    for (const auto& r : results) skipped += r.failed;
    if (o.json)
      detail::print_seg_eval_json(results);
    else
      detail::print_seg_eval_text(o, results);
    return skipped ? exit_skipped : exit_ok;
  });
}

}  // namespace arges::cli
