// examples/arges/segment_commands.hpp: `arges segment` and `arges seg-eval`.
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
#include "repair_choice.hpp"
#include "segmentation_choice.hpp"

namespace arges::cli {

/// Reads `path` and, unless `strict`, repairs it (cgal/repair.hpp); a repair is reported on
/// stderr. Throws `invalid_mesh` naming the file when the mesh is invalid and not repairable.
inline repaired_mesh read_for_segmentation(const std::filesystem::path& path, bool strict,
                                           const repair_options& options = {}) {
  if (strict) {
    repaired_mesh r;
    r.topo = read_topology(path);
    return r;
  }
  repaired_mesh r = read_repaired(path, options);
  if (r.report.changed)
    std::fprintf(stderr, "%s: %s\n", path.c_str(), r.report.to_string().c_str());
  return r;
}

inline constexpr const char* segment_usage =
    "arges segment MESH [--ply OUT.ply] [--svg OUT.svg] [--seg OUT.seg] [--strict] [--json] "
    "[--method paper|merge_tree|sdf|whole] [segmentation options] [repair options]";

inline constexpr const char* segment_help = R"(

Segments a closed triangle mesh (OFF, OBJ, PLY or STL) into its core and protrusions with the
method of Agathos et al. 2009, section 3.1, and prints the parts (faces, area share,
representative salient point) and the time of each stage.

  --ply OUT.ply   the mesh with per-face part colours (MeshLab, Blender)
  --svg OUT.svg   a picture: two orthographic views, flat shaded, coloured by part, with the
                  salient points (dots; representatives ringed yellow) and the partitioning
                  boundaries before refinement (blue)
  --seg OUT.seg   face labels in the Princeton Segmentation Benchmark's format: one line per
                  face of MESH as the file has them, in its order, 0 = core, 1..k =
                  protrusions; a face the repair removed (zero area, a dropped component)
                  takes the label of the kept face nearest to its centroid, a duplicate that
                  of its twin
  --strict        reject a mesh that is not a valid closed manifold instead of repairing it
                  (repair: flipped or duplicated faces, non-manifold edges and vertices,
                  zero-area faces, holes small against the object (repair options below),
                  extra components; what changed is reported on stderr and in --json)
  --json          one JSON object on stdout instead of the table:
                  {"mesh", "vertices", "faces", "parts": [{"label", "kind", "faces",
                   "area_fraction", "representative"}], "salient_points", "repair",
                   "timings_ms"}

No output may be the file MESH or another output (refused, exit status 2); each is written
to a temporary file renamed into place.
Segmentation options (below) of another method than --method's are refused (exit status 2).
)";

inline int run_segment(int argc, char** argv) {
  return run_command("segment", segment_usage, [&] {
    arguments args(argc, argv);
    if (printed_help(args, wrapped_usage(segment_usage) + segment_help + segmenter_options_help +
                               '\n' + repair_options_help + '\n' + exit_status_help()))
      return exit_ok;
    const offered_segmentations offered = segmentations_from(args);
    const std::vector<std::string> typed = args.taken();  // the segmentation options
    const auto method = args.option("--method");
    const auto pipeline = segmentation_named(method.value_or(std::string(default_method)), offered);
    refuse_foreign_options({method.value_or(std::string(default_method))}, method.has_value(), typed);
    const bool json = args.flag("--json");
    const bool strict = args.flag("--strict");
    bool repair_typed = false;
    const repair_options repair_opts = repair_options_from(args, repair_typed);
    if (strict && repair_typed) throw usage_error("--strict runs no repair: no repair option");
    const auto ply = args.option("--ply"), svg = args.option("--svg"), seg = args.option("--seg");
    const auto pos = args.positional();
    if (pos.size() != 1) throw usage_error("segment takes one mesh");
    input_files taken{{"the input mesh", pos[0]}};  // and each output named so far
    for (const auto& [option, out] : {std::pair{"--ply", ply}, {"--svg", svg}, {"--seg", seg}})
      if (out) {
        refuse_input_as_output(option, *out, taken);
        taken.push_back({std::string("the output of ") + option, *out});
      }
    const auto start = std::chrono::steady_clock::now();
    const repaired_mesh input = read_for_segmentation(pos[0], strict, repair_opts);
    const topology& t = input.topo;
    const double read_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const segmentation s = pipeline(t);
    if (ply) {
      std::ostringstream out;
      write_segmentation_ply(out, t, s.labels);
      write_file_atomically(*ply, out.str(), "the coloured mesh (--ply)");
    }
    if (svg) {
      std::ostringstream out;
      write_segmentation_svg(out, t, s,
                             {.title = std::filesystem::path(pos[0]).filename().string()});
      write_file_atomically(*svg, out.str(), "the picture (--svg)");
    }
    if (seg) {
      std::ostringstream out;
      write_seg(out, input_face_labels(input, s.labels));
      write_file_atomically(*seg, out.str(), "the face labels (--seg)");
    }
    if (json) {
      std::cout << "{\"mesh\": " << json_string(pos[0]) << ", \"vertices\": " << t.vertex_count()
                << ", \"faces\": " << t.face_count() << ", \"parts\": [";
      for (std::size_t i = 0; i < s.parts.size(); ++i) {
        const auto& p = s.parts[i];
        std::cout << (i ? ", " : "") << "{\"label\": " << p.label
                  << ", \"kind\": \"" << to_string(p.kind) << '"'
                  << ", \"faces\": " << p.faces << ", \"area_fraction\": " << p.area_fraction;
        if (p.label > 0)
          std::cout << ", \"representative\": " << p.representative << ", \"source\": " << p.source;
        std::cout << "}";
      }
      std::cout << "], \"salient_points\": " << s.salient.points.size()
                << ", \"groups\": " << s.salient.group_count()
                << ", \"repair\": " << input.report.to_json()
                << ", \"timings_ms\": {\"read\": " << read_ms;
      for (const auto& [stage, ms] : s.timings_ms)
        std::cout << ", " << json_string(stage) << ": " << ms;
      std::cout << "}}\n";
      return exit_ok;
    }
    std::printf("%s: %zu vertices, %zu faces, %zu salient points in %zu groups, "
                "%zu protrusions%s%s\n",
                pos[0].c_str(), t.vertex_count(), t.face_count(), s.salient.points.size(),
                s.salient.group_count(), s.protrusion_count(),
                s.body_count() ? ", a body cut at a neck" : "",
                s.handle_count() == 1 ? ", a handle" : s.handle_count() > 1 ? ", handles" : "");
    std::printf("  part  kind        faces   area  representative\n");
    for (const auto& p : s.parts)
      std::printf("  %4d  %-10s %6zu  %5.1f%%  %s\n", p.label, to_string(p.kind),
                  p.faces, 100 * p.area_fraction,
                  p.label == 0 ? "" : std::to_string(p.representative).c_str());
    std::printf("  time:  read %.1f ms", read_ms);
    for (const auto& [stage, ms] : s.timings_ms) std::printf(", %s %.1f ms", stage.c_str(), ms);
    std::printf("\n");
    return exit_ok;
  });
}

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

inline int run_seg_eval(int argc, char** argv) {
  namespace fs = std::filesystem;
  return run_command("seg-eval", seg_eval_usage, [&] {
    arguments args(argc, argv);
    const char* status_3 = ",\n3 done, but some meshes skipped (listed on stderr)";
    if (printed_help(args, wrapped_usage(seg_eval_usage) + seg_eval_help + segmenter_options_help +
                               '\n' + repair_options_help + '\n' + exit_status_help(status_3)))
      return exit_ok;
    const offered_segmentations offered = segmentations_from(args);
    const std::vector<std::string> typed = args.taken();  // the segmentation options
    const auto method = args.option("--method");
    const std::vector<std::string> methods = comma_list("--method", method.value_or(std::string(default_method)));
    const auto labels_dir = args.option("--labels");
    // With --labels no method runs: --method and the segmentation options would be ignored.
    if (labels_dir && (method || !typed.empty()))
      throw usage_error("--labels scores the .seg files of " + *labels_dir +
                        ": no segmentation runs, so " + (method ? "--method" : typed[0]) +
                        " has no effect");
    refuse_foreign_options(methods, method.has_value(), typed);
    const bool json = args.flag("--json");
    const bool strict = args.flag("--strict");
    bool repair_typed = false;
    const repair_options repair_opts = repair_options_from(args, repair_typed);
    if (strict && repair_typed) throw usage_error("--strict runs no repair: no repair option");
    const auto threads = args.option("--threads");
    const auto limit = args.option("--limit");
    const auto half = args.option("--half");
    if (half && *half != "odd" && *half != "even")
      throw usage_error("--half is odd or even, not " + *half);
    const auto thread_count = threads ? number<std::size_t>("--threads", *threads, thread_range) : 0;
    const auto per_class_limit = limit ? number<int>("--limit", *limit, 1) : 0;
    std::vector<std::string> classes;
    if (const auto list = args.option("--classes")) classes = comma_list("--classes", *list);
    const auto pos = args.positional();
    if (pos.size() != 1) throw usage_error("seg-eval takes one folder");
    const fs::path dir = pos[0];
    // The labels file of the retrieval commands (retrieval/labels.hpp): the same format, the
    // same checks. A mesh's human segmentations are in seg/<its file's stem>/.
    struct item {
      fs::path mesh;
      std::string name, cls;
    };
    std::vector<item> items;
    std::map<std::string, int> per_class;
    for (const labelled_mesh& m : read_labels(dir / "labels.tsv")) {
      if (!classes.empty() && std::find(classes.begin(), classes.end(), m.label) == classes.end())
        continue;
      if (limit && per_class[m.label] >= per_class_limit) continue;
      if (half) {
        // The number in the file's name (PSB: off/N.off); a name without one is in neither.
        const std::string stem = m.path.stem().string();
        const auto digit = stem.find_last_of("0123456789");
        if (digit == std::string::npos) continue;
        if (((stem[digit] - '0') % 2 == 1) != (*half == "odd")) continue;
      }
      ++per_class[m.label];
      items.push_back({m.path, m.path.stem().string(), m.label});
    }
    for (const auto& c : classes)
      if (!per_class.contains(c))
        throw std::runtime_error((dir / "labels.tsv").string() + ": no mesh of the class \"" + c +
                                 "\" (--classes)");
    std::optional<tbb::global_control> control;
    if (threads) control.emplace(tbb::global_control::max_allowed_parallelism, thread_count);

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
    std::vector<method_scores> results;
    const auto evaluate = [&](const std::string& name) {
      const auto pipeline = segmentation_named(name, offered);
      method_scores r;
      r.name = labels_dir ? "labels" : name;
      std::vector<std::optional<segmentation_scores>> scores(items.size());
      std::vector<std::string> errors(items.size());
      std::vector<double> seconds(items.size());
      std::vector<std::size_t> protrusions(items.size(), 0);
      progress_bar bar("seg-eval " + name);
      std::atomic<std::size_t> done = 0;
      tbb::parallel_for(std::size_t{0}, items.size(), [&](std::size_t i) {
        try {
          const auto start = std::chrono::steady_clock::now();
          const repaired_mesh input = read_for_segmentation(items[i].mesh, strict, repair_opts);
          const topology& t = input.topo;
          // Label files have a label per face of the mesh file, carried to the repaired mesh.
          const std::size_t file_faces =
              input.face_of_input.empty() ? t.face_count() : input.face_of_input.size();
          const auto read_labels_of_file = [&](const fs::path& f) {
            return repaired_face_labels(input, read_seg(f, file_faces));
          };
          std::vector<int> labels;
          if (labels_dir) {
            labels = read_labels_of_file(fs::path(*labels_dir) / (items[i].name + ".seg"));
            protrusions[i] = labels.empty() ? 0 : static_cast<std::size_t>(*std::max_element(
                                                      labels.begin(), labels.end()));
          } else {
            segmentation s = pipeline(t);
            protrusions[i] = s.protrusion_count();  // nor a body cut at a neck nor a handle
            labels = std::move(s.labels);
          }
          seconds[i] =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          std::vector<std::vector<int>> humans;
          std::vector<fs::path> files;
          for (const auto& e : fs::directory_iterator(dir / "seg" / items[i].name))
            files.push_back(e.path());
          std::sort(files.begin(), files.end());
          for (const auto& f : files) humans.push_back(read_labels_of_file(f));
          scores[i] = score_against_references(t, labels, humans);
        } catch (const std::exception& e) {
          errors[i] = e.what();
        }
        bar.update(++done, items.size());
      });
      bar.finish();

      std::map<std::string, std::vector<segmentation_scores>> by_class;
      std::vector<segmentation_scores> meshes;
      for (std::size_t i = 0; i < items.size(); ++i) {
        if (!scores[i]) {
          ++r.failed;
          std::fprintf(stderr, "seg-eval: skipped %s: %s\n", items[i].mesh.c_str(),
                       errors[i].c_str());
          continue;
        }
        by_class[items[i].cls].push_back(*scores[i]);
        ++r.counts[items[i].cls][protrusions[i]];
        meshes.push_back(*scores[i]);
        auto& [n, sec] = r.class_time[items[i].cls];
        ++n;
        sec += seconds[i];
        r.seconds += seconds[i];
      }
      for (const auto& [cls, v] : by_class) r.classes[cls] = mean_scores(v);
      // Over all meshes: the mean of every mesh's figure (classes have equal sizes in the PSB).
      r.meshes = meshes.size();
      if (!meshes.empty()) r.all = mean_scores(meshes);
      results.push_back(std::move(r));
    };
    for (const auto& m : methods) evaluate(m);

    const auto per_mesh = [](std::size_t n, double seconds) {
      return n ? seconds / static_cast<double>(n) : 0.0;
    };
    const auto cd = [](const segmentation_scores& s) {
      return s.cut_discrepancy ? *s.cut_discrepancy : NAN;
    };
    std::size_t skipped = 0;
    for (const auto& r : results) skipped += r.failed;
    if (json) {
      const auto obj = [&](const segmentation_scores& s, std::size_t n, double seconds,
                           const std::map<std::size_t, std::size_t>* counts = nullptr) {
        std::ostringstream o;
        o << "{\"RI\": " << s.rand_index << ", \"HD\": " << s.hamming
          << ", \"Rm\": " << s.hamming_rm << ", \"Rf\": " << s.hamming_rf
          << ", \"GCE\": " << s.gce << ", \"LCE\": " << s.lce << ", \"CD\": ";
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
      };
      if (results.size() > 1) std::cout << "{\"methods\": {";
      for (std::size_t m = 0; m < results.size(); ++m) {
        const auto& r = results[m];
        if (results.size() > 1) std::cout << (m ? ", " : "") << json_string(r.name) << ": ";
        std::cout << "{\"all\": " << obj(r.all, r.meshes, r.seconds) << ", \"classes\": {";
        bool first = true;
        for (const auto& [cls, s] : r.classes) {
          const auto& [n, sec] = r.class_time.at(cls);
          std::cout << (first ? "" : ", ") << json_string(cls) << ": "
                    << obj(s, n, sec, &r.counts.at(cls));
          first = false;
        }
        std::cout << "}, \"meshes\": " << r.meshes << ", \"skipped\": " << r.failed
                  << ", \"seconds_per_mesh\": " << per_mesh(r.meshes, r.seconds) << "}";
      }
      std::cout << (results.size() > 1 ? "}}\n" : "\n");
      return skipped ? exit_skipped : exit_ok;
    }
    // Per class, one row per method (the layout of arges eval), then the overall rows.
    std::printf("%-12s %-8s %6s %6s %6s %6s %6s %6s %6s %6s %8s\n", "class", "method", "meshes",
                "RI", "HD", "Rm", "Rf", "GCE", "LCE", "CD", "s/mesh");
    const auto row = [&](const std::string& label, const std::string& name,
                         const segmentation_scores& s, std::size_t n, double seconds) {
      std::printf("%-12s %-8s %6zu %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %8.2f\n",
                  label.c_str(), name.c_str(), n, s.rand_index, s.hamming, s.hamming_rm,
                  s.hamming_rf, s.gce, s.lce, cd(s), per_mesh(n, seconds));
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
      row(classes.empty() && !half ? "all" : "selected", r.name, r.all, r.meshes, r.seconds);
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
                  labels_dir ? "reading one mesh and its labels"
                             : "reading and segmenting one mesh",
                  threads ? threads->c_str() : "as many as cores");
    return skipped ? exit_skipped : exit_ok;
  });
}

}  // namespace arges::cli
