// python/database_bindings.hpp: the retrieval database (`Database`, the files of `arges index`)
// as a Python container: filled from files (`index`) or from meshes in memory (`add`,
// `add_many`), its objects by position or name (`db[0]`, `db["cat"]`, `in`, iteration,
// `del`), queried by a path, arrays or a mesh object, and its own fused distance of one pair
// (`distance`, the matrix's entry to the bit); and the retrieval scores of a distance matrix.
#pragma once

#include <pybind11/eval.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <filesystem>
#include <memory>
#include <numeric>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <system_error>
#include <utility>
#include <variant>
#include <vector>

#include "arg_bindings.hpp"
#include "arges/retrieval/fusion.hpp"
#include "arges/retrieval/labels.hpp"
#include "arges/retrieval/measures.hpp"
#include "arrays.hpp"
#include "interrupt.hpp"
#include "policies.hpp"

namespace arges::python {

// How a long call reports its progress: a callable as given; None, a tqdm bar when tqdm is
// installed (on a terminal; tqdm keeps quiet elsewhere), else nothing; False, nothing. The bar is
// a callable object too: bar(done, total) moves it, close() ends it.
inline py::object progress_reporter(const py::object& progress, std::size_t total,
                                    const char* what) {
  if (py::isinstance<py::bool_>(progress) && !progress.cast<bool>()) return py::none();
  if (!progress.is_none()) {
    if (!PyCallable_Check(progress.ptr()))
      throw invalid_argument("progress must be a callable progress(done, total), None or False");
    return progress;
  }
  py::object tqdm;
  try {
    tqdm = py::module_::import("tqdm").attr("tqdm");
  } catch (const py::error_already_set&) {
    return py::none();
  }
  const py::dict scope;
  scope["tqdm"] = tqdm;
  scope["total"] = total;
  scope["what"] = what;
  py::exec(R"(
class _Bar:
    def __init__(self):
        self.bar = tqdm(total=total, unit="mesh", desc=what, disable=None)
    def __call__(self, done, total):
        self.bar.total = total
        self.bar.update(done - self.bar.n)
    def close(self):
        self.bar.close()
bar = _Bar()
)", scope);
  return scope["bar"];
}

inline py::list skipped_list(std::span<const skipped_mesh> skipped) {
  py::list out;
  for (const auto& s : skipped) out.append(py::make_tuple(s.name, s.label, s.reason));
  return out;
}

inline py::dict retrieval_dict(const retrieval_scores& raw) {
  using namespace pybind11::literals;
  const retrieval_scores s = percent(raw);
  return py::dict("NN"_a = s.nn, "FT"_a = s.ft, "ST"_a = s.st, "E"_a = s.e, "DCG"_a = s.dcg);
}

inline py::dict evaluation_dict(const retrieval_evaluation& ev) {
  using namespace pybind11::literals;
  py::dict classes, class_queries;
  for (const auto& [c, s] : ev.classes) classes[py::str(c)] = retrieval_dict(s);
  for (const auto& [c, q] : ev.class_queries) class_queries[py::str(c)] = q;
  py::list pr;
  for (const auto& p : ev.pr_curve) pr.append(py::make_tuple(p.recall, p.precision));
  return py::dict("all"_a = retrieval_dict(ev.all), "classes"_a = classes,
                  "class_queries"_a = class_queries, "queries"_a = ev.queries,
                  "excluded"_a = ev.excluded, "pr_curve"_a = pr);
}

inline py::dict evaluate_matrix(const py::handle& d, const std::vector<std::string>& labels,
                                int e_measure_depth, int recall_levels) {
  const Eigen::MatrixXd m = matrix_from(d, "distances");
  retrieval_evaluation ev;
  {
    py::gil_scoped_release release;
    ev = evaluate_retrieval(m, labels, {.e_measure_depth = e_measure_depth,
                                        .recall_levels = recall_levels});
  }
  return evaluation_dict(ev);
}

/// A mesh `add_many` takes: arrays read already, or a file read as `index` reads it.
using mesh_input = std::variant<eigen_mesh, std::filesystem::path>;

/// One item of `add_many`'s `meshes`: a path, a (V, F) pair or a mesh object.
inline mesh_input mesh_input_from(const py::handle& item) {
  if (is_path(item)) return item.cast<std::filesystem::path>();
  if (py::isinstance<py::tuple>(item) || py::isinstance<py::list>(item)) {
    const auto pair = item.cast<py::sequence>();
    if (pair.size() != 2)
      throw invalid_argument("a mesh is a path, a (V, F) pair or a mesh object, not a sequence of " +
                             std::to_string(pair.size()));
    return mesh_from(pair[0], pair[1]);
  }
  return mesh_from(item, py::none());
}

// The Python `Database`: one `any_database`, replaced by `open`.
class py_database {
 public:
  py_database(const std::string& attributes, const std::string& method,
              const py::object& attribute_options, const py::object& global_weight, bool strict,
              const py::kwargs& options) {
    // What `arges index` does for a new database: the repair options, the segmentation
    // options (of the chosen method only) and the attribute options on the defaults.
    const keyword_options given = option_pairs(options);
    repair_options repair;
    const keyword_options rest = set_struct_options(repair, given, "Database");
    if (strict && rest.size() != given.size())
      throw invalid_argument("strict=True runs no repair: no repair option");
    database_header h;
    h.policy_name = attributes;
    h.policy_parameters = with_attributes_type(attributes, [&]<class P>(std::type_identity<P>) {
      if (py::isinstance<py::dict>(attribute_options))
        return attributes_from<P>(option_pairs(attribute_options.cast<py::dict>()), "Database")
            .parameters();
      if (attribute_options.is_none()) return P{}.parameters();
      return parameters_with<P>(P{}.parameters(), attribute_options.cast<std::string>());
    });
    h.segmentation_name = method;
    h.segmentation_parameters = with_segmentation_type(method, [&]<class S>(std::type_identity<S>) {
      S s;
      refuse_left(set_policy_options(s, rest, "Database"), "Database", method);
      return s.parameters();
    });
    h.repair_parameters = strict ? "strict" : repair.parameters();
    const double weight =
        global_weight.is_none() ? default_weight_of(method) : global_weight.cast<double>();
    if (method == whole_object::name && weight > 0)
      throw invalid_argument("global_weight is for a method with parts, not whole");
    h.fusion_parameters = global_fusion::checked({weight}).parameters();
    db_ = make_database(h);
  }
  explicit py_database(std::unique_ptr<any_database> db) : db_(std::move(db)) {}

  static py_database open(const std::filesystem::path& file) {
    if (!std::filesystem::exists(file))
      throw std::filesystem::filesystem_error(
          "Database.open", file, std::make_error_code(std::errc::no_such_file_or_directory));
    std::unique_ptr<any_database> db;
    {
      py::gil_scoped_release release;
      db = load_any_database(file);
    }
    return py_database(std::move(db));
  }

  void save(const std::filesystem::path& file) const {
    const any_database& d = ready();
    py::gil_scoped_release release;
    d.save(file);
  }

  py::dict index(const py::object& paths, const py::object& labels, const py::object& names,
                 std::size_t threads, const py::object& progress, std::size_t save_every,
                 const py::object& save_to) {
    using namespace pybind11::literals;
    std::vector<labelled_mesh> items;
    std::filesystem::path labels_file;
    if (is_path(paths)) {
      if (!labels.is_none() || !names.is_none())
        throw invalid_argument("index(LABELS_FILE) takes no labels or names: the file has them");
      labels_file = paths.cast<std::filesystem::path>();
      items = read_labels(labels_file);
    } else {
      const auto p = paths.cast<std::vector<std::filesystem::path>>();
      std::vector<std::string> n;
      if (names.is_none())
        for (const auto& x : p) n.push_back(x.string());
      else
        n = names.cast<std::vector<std::string>>();
      const auto l = classes_for(labels, p.size(), n.size(), "index", "paths");
      for (std::size_t i = 0; i < p.size(); ++i) items.push_back({n[i], p[i], l[i]});
    }
    std::vector<std::uint64_t> ordinals(items.size());
    std::iota(ordinals.begin(), ordinals.end(), std::uint64_t{0});
    idle();
    const busy guard(indexing_);
    const std::optional<std::filesystem::path> file =
        save_to.is_none() ? std::nullopt
                          : std::optional<std::filesystem::path>(
                                save_to.cast<std::filesystem::path>());

    // Workers count what is done; the Python thread reports it (progress) and, on Ctrl-C or
    // an exception of progress, stops the build (build_options::stop): no mesh is started
    // after it, the meshes finished are kept (and saved to save_to).
    progress_state state(progress, items.size(), "index");
    const auto limit = thread_limit(threads);
    const build_options options{.save_every = save_every,
                                .on_progress = state.counter(),
                                .on_batch = [&] { if (file) db_->save(*file); },
                                .stop = [&] { return state.stop.load(); }};
    const build_report r = run_interruptible(
        [&] { return db_->index(items, ordinals, labels_file, options); },
        [&] { state.stop = true; }, [&] { state.report(); });
    state.close();
    if (file) db_->save(*file);
    return py::dict("requested"_a = r.requested, "already_present"_a = r.already_present,
                    "indexed"_a = r.indexed, "skipped"_a = skipped_list(r.skipped),
                    "skipped_before"_a = skipped_list(r.skipped_before),
                    "changed"_a = skipped_list(r.changed));
  }

  void add(const std::string& name, const py::handle& v, const py::handle& f,
           const py::object& cls) {
    if (cls.is_none()) throw invalid_argument("add: cls, the object's class, is missing");
    const std::string label = classes_for(py::make_tuple(cls), 1, 1, "add", "meshes").front();
    refuse_present(name, "add");
    const arg_handle g = py::isinstance<any_arg>(v) && f.is_none() ? v.cast<arg_handle>()
                                                                     : describe(v, f);
    db_->add(name, label, *g, db_->next_ordinal());
  }

  py::dict add_many(const std::vector<std::string>& names, const py::sequence& meshes,
                    const py::object& classes, std::size_t threads, const py::object& progress) {
    using namespace pybind11::literals;
    const auto labels = classes_for(classes, meshes.size(), names.size(), "add_many", "meshes");
    std::set<std::string> seen;
    for (const auto& n : names) {
      if (!seen.insert(n).second)
        throw invalid_argument("add_many: \"" + n + "\" is named twice");
      refuse_present(n, "add_many");
    }
    std::vector<mesh_input> inputs;
    for (std::size_t i = 0; i < meshes.size(); ++i) try {
        inputs.push_back(mesh_input_from(meshes[i]));
      } catch (const invalid_argument& e) {
        throw invalid_argument("add_many: meshes[" + std::to_string(i) + "]: " + e.what());
      }
    idle();
    const busy guard(indexing_);
    // Every mesh is described in parallel, then added in the order given, on the calling
    // thread's C++ worker: the same database at any thread count. A mesh that fails is skipped
    // with its reason; Ctrl-C keeps the meshes finished.
    struct outcome {
      arg_handle graph;
      std::string error;
      bool run = false;
    };
    std::vector<outcome> out(inputs.size());
    progress_state state(progress, inputs.size(), "add_many");
    const auto count = state.counter();
    const auto limit = thread_limit(threads);
    std::vector<skipped_mesh> skipped;
    const std::size_t added = run_interruptible(
        [&] {
          std::atomic<std::size_t> done{0};
          tbb::parallel_for(std::size_t{0}, inputs.size(), [&](std::size_t i) {
            if (state.stop) return;
            out[i].run = true;
            try {
              const topology t = std::visit(
                  [&](const auto& m) {
                    if constexpr (std::is_same_v<std::decay_t<decltype(m)>, eigen_mesh>)
                      return db_->prepare(m);
                    else
                      return db_->read(m);
                  },
                  inputs[i]);
              out[i].graph = db_->describe(t);
            } catch (const std::exception& e) {
              out[i].error = e.what();
            }
            count(++done, inputs.size());
          });
          std::size_t n = 0;
          std::uint64_t ordinal = db_->next_ordinal();
          for (std::size_t i = 0; i < inputs.size(); ++i, ++ordinal) {
            if (!out[i].run) continue;
            if (out[i].graph) {
              db_->add(names[i], labels[i], *out[i].graph, ordinal);
              ++n;
            } else {
              db_->add_skipped(names[i], labels[i], out[i].error, ordinal);
              skipped.push_back({names[i], labels[i], ordinal, out[i].error});
            }
          }
          return n;
        },
        [&] { state.stop = true; }, [&] { state.report(); });
    state.close();
    return py::dict("requested"_a = inputs.size(), "indexed"_a = added,
                    "skipped"_a = skipped_list(skipped));
  }

  // The topology of a mesh given as a path (read as `index` reads its meshes) or as arrays or a
  // mesh object (repaired with the database's repair options as `arges query` repairs its mesh).
  topology topology_for(const py::handle& v, const py::handle& f) const {
    const any_database& d = idle();
    if (is_path(v) && f.is_none()) {
      const auto path = v.cast<std::filesystem::path>();
      py::gil_scoped_release release;
      return d.read(path);
    }
    const eigen_mesh m = mesh_from(v, f);
    py::gil_scoped_release release;
    return d.prepare(m);
  }

  arg_handle describe(const py::handle& v, const py::handle& f) const {
    const topology t = topology_for(v, f);
    return run_interruptible([&] { return arg_handle(db_->describe(t)); });
  }

  py::list query(const py::handle& v, const py::handle& f, std::size_t k,
                 const std::string& amplifier, const std::string& weights,
                 std::size_t threads) const {
    const auto limit = thread_limit(threads);  // the query's segmentation too
    const arg_handle g = describe(v, f);
    return query_arg(g, k, amplifier, weights, threads);
  }

  py::list query_arg(const arg_handle& g, std::size_t k, const std::string& amplifier,
                     const std::string& weights, std::size_t threads) const {
    any_database& d = ready();
    const node_weights w = node_weights::from_name(weights);
    const auto limit = thread_limit(threads);
    const auto answers = run_cancellable([&] { return d.query(*g, k, amplifier, w); });
    py::list out;
    for (const match& a : answers) {
      const auto [name, label] = d.name_and_label(a.index);
      out.append(py::make_tuple(name, label, a.distance));
    }
    return out;
  }

  double distance(const py::handle& a, const py::handle& b, const std::string& amplifier,
                  const std::string& weights) const {
    any_database& d = ready();
    const node_weights w = node_weights::from_name(weights);
    const bool graphs = py::isinstance<any_arg>(a) || py::isinstance<any_arg>(b);
    if (!graphs) {
      const std::size_t i = position(a), j = position(b);
      py::gil_scoped_release release;
      return d.distance(i, j, amplifier, w);
    }
    const auto graph = [&](const py::handle& x) {
      return py::isinstance<any_arg>(x) ? x.cast<arg_handle>() : arg_handle(d.graph(position(x)));
    };
    const arg_handle g = graph(a), h = graph(b);
    py::gil_scoped_release release;
    return d.distance(*g, *h, amplifier, w);
  }

  py::array_t<double> distance_matrix(const std::string& amplifier, const std::string& weights,
                                      std::size_t threads) const {
    any_database& d = ready();
    const node_weights w = node_weights::from_name(weights);
    const auto limit = thread_limit(threads);
    return to_numpy(run_cancellable([&] { return d.distance_matrix(amplifier, w); }));
  }

  py::dict evaluate(const py::object& classes, const std::string& amplifier,
                    const std::string& weights, std::size_t threads) const {
    any_database& d = ready();
    const node_weights w = node_weights::from_name(weights);
    const auto limit = thread_limit(threads);
    const std::vector<std::string> labels = d.labels();
    // The sub-collection of `classes`, as `arges eval --classes`: each pair's distance does
    // not depend on the others, so the rows and columns of the full matrix are its matrix.
    std::vector<std::size_t> keep;
    if (classes.is_none()) {
      for (std::size_t i = 0; i < labels.size(); ++i) keep.push_back(i);
    } else {
      const auto wanted = classes.cast<std::vector<std::string>>();
      for (const auto& c : wanted)
        if (std::find(labels.begin(), labels.end(), c) == labels.end())
          throw invalid_argument("evaluate: no object of the class \"" + c + "\"");
      for (std::size_t i = 0; i < labels.size(); ++i)
        if (std::find(wanted.begin(), wanted.end(), labels[i]) != wanted.end()) keep.push_back(i);
    }
    const retrieval_evaluation ev = run_cancellable([&] {
      const Eigen::MatrixXd all = d.distance_matrix(amplifier, w);
      // Stopped: the matrix is partial and the result is discarded, so the evaluation (a
      // second or more of sorting on thousands of objects) is not run.
      if (tbb::is_current_task_group_canceling()) return retrieval_evaluation{};
      const auto n = static_cast<Eigen::Index>(keep.size());
      Eigen::MatrixXd sub_matrix(n, n);
      std::vector<std::string> sub;
      for (Eigen::Index i = 0; i < n; ++i) {
        sub.push_back(labels[keep[static_cast<std::size_t>(i)]]);
        for (Eigen::Index j = 0; j < n; ++j)
          sub_matrix(i, j) = all(static_cast<Eigen::Index>(keep[static_cast<std::size_t>(i)]),
                                 static_cast<Eigen::Index>(keep[static_cast<std::size_t>(j)]));
      }
      return evaluate_retrieval(sub_matrix, sub);
    });
    py::dict out = evaluation_dict(ev);
    out["method"] = method_name(d.header()) + (w.uniform() ? "" : " nw=" + w.name());
    return out;
  }

  py_database merged(const std::vector<const py_database*>& others) const {
    const any_database& d = ready();
    std::vector<const any_database*> parts;
    for (const auto* o : others) parts.push_back(&o->ready());
    py::gil_scoped_release release;
    return py_database(d.merged(parts));
  }

  /// The object at `key` (a position, negative from the end, or a name) as arges.Object.
  py::object object(const py::handle& key) const {
    const std::size_t i = position(key);
    const auto [name, label] = db_->name_and_label(i);
    return py::module_::import("arges").attr("Object")(name, label, arg_handle(db_->graph(i)));
  }

  py::list objects(const py::slice& s) const {
    const any_database& d = idle();
    py::ssize_t start = 0, stop = 0, step = 0, n = 0;
    if (!s.compute(static_cast<py::ssize_t>(d.size()), &start, &stop, &step, &n))
      throw py::error_already_set();
    py::list out;
    for (py::ssize_t k = 0; k < n; ++k, start += step) out.append(object(py::int_(start)));
    return out;
  }

  bool contains(const py::handle& name) const {
    return py::isinstance<py::str>(name) && idle().find(name.cast<std::string>()).has_value();
  }

  void remove(const py::handle& key) {
    idle();
    if (py::isinstance<py::str>(key)) {
      if (!db_->remove(key.cast<std::string>())) throw py::key_error(key.cast<std::string>());
      return;
    }
    db_->remove(db_->name_and_label(position(key)).first);
  }

  /// The database, refused while `index` or `add_many` runs on another thread.
  any_database& idle() const {
    if (indexing_)
      throw invalid_argument("the database is being filled (by another thread): wait for "
                             "index() or add_many()");
    return *db_;
  }
  /// `idle()`, its fusion's scales measured after objects were added or removed: for what
  /// measures distances or records the scales.
  any_database& ready() const {
    idle().settle();
    return *db_;
  }

 private:
  // Marks the database busy for the scope of a fill that releases the GIL: every other method
  // refuses meanwhile (the flag is read and written with the GIL held).
  struct busy {
    explicit busy(bool& flag) : flag_(flag) { flag_ = true; }
    ~busy() { flag_ = false; }
    bool& flag_;
  };

  // What a fill reports: workers count (counter()), the Python thread passes the count on to
  // the progress reporter (report()) and, on Ctrl-C, sets `stop`.
  struct progress_state {
    progress_state(const py::object& progress, std::size_t count, const char* what)
        : reporter(progress_reporter(progress, count, what)), total(count) {}
    std::function<void(std::size_t, std::size_t)> counter() {
      return [this](std::size_t d, std::size_t t) {
        total = t;
        done = d;
      };
    }
    void report() {
      if (reporter.is_none() || done == reported) return;
      reported = done;
      reporter(reported, total.load());
    }
    void close() {
      if (!reporter.is_none() && py::hasattr(reporter, "close")) reporter.attr("close")();
    }
    py::object reporter;
    std::atomic<std::size_t> done{0}, total{0};
    std::atomic<bool> stop{false};
    std::size_t reported = ~std::size_t{0};
  };

  // The classes of `count` meshes: `classes` a sequence of str, one per mesh, as many as the
  // `names` given.
  static std::vector<std::string> classes_for(const py::object& classes, std::size_t count,
                                              std::size_t names, const char* who,
                                              const char* what) {
    if (classes.is_none())
      throw invalid_argument(std::string(who) + ": the classes are missing");
    std::vector<std::string> out;
    for (const auto& c : classes.cast<py::sequence>()) {
      if (!py::isinstance<py::str>(c))
        throw option_type_error(std::string(who) + ": a class is a str, not a " + type_name(c));
      out.push_back(c.cast<std::string>());
    }
    if (out.size() != count || names != count)
      throw invalid_argument(std::string(who) + ": " + std::to_string(count) + " " + what +
                             ", " + std::to_string(out.size()) + " classes and " +
                             std::to_string(names) + " names");
    return out;
  }

  void refuse_present(const std::string& name, const char* who) const {
    if (idle().contains(name))
      throw invalid_argument(std::string(who) + ": \"" + name +
                             "\" is in the database already (del db[name] first)");
  }

  // The position of the object `key`: an int (negative from the end) or a name.
  std::size_t position(const py::handle& key) const {
    const auto n = static_cast<long long>(idle().size());
    if (py::isinstance<py::str>(key)) {
      if (const auto i = db_->find(key.cast<std::string>())) return *i;
      throw py::key_error(key.cast<std::string>());
    }
    if (!py::isinstance<py::int_>(key) || py::isinstance<py::bool_>(key))
      throw option_type_error("a database's object is found by its position (int) or name "
                              "(str), not a " + type_name(key));
    long long i = key.cast<long long>();
    if (i < 0) i += n;
    if (i < 0 || i >= n)
      throw py::index_error("object " + std::to_string(key.cast<long long>()) +
                            " of a database of " + std::to_string(n));
    return static_cast<std::size_t>(i);
  }

  std::unique_ptr<any_database> db_;
  bool indexing_ = false;
};

inline void bind_retrieval(py::module_& m) {
  using namespace pybind11::literals;
  m.attr("Object") = py::module_::import("collections")
                         .attr("namedtuple")("Object", py::make_tuple("name", "class_", "arg"),
                                             "module"_a = "arges");
  m.attr("Object").attr("__doc__") =
      "An object of a Database: its name, its class and its ARG (db[i], db[name], iteration).";

  m.def("evaluate_retrieval", &evaluate_matrix, "distances"_a, "labels"_a,
        "e_measure_depth"_a = 32, "recall_levels"_a = 20,
        R"(evaluate_retrieval(distances, labels, e_measure_depth=32, recall_levels=20) -> dict

The retrieval scores of a square float64 distance matrix (row q: the distances from query q)
over the class labels: {"all": {"NN", "FT", "ST", "E", "DCG"}, "classes": {name: {...}},
"class_queries", "queries", "excluded", "pr_curve": [(recall, precision), ...]}, scores in
percent as the paper's Table 1 and `arges eval --json` print them.)");

  m.def(
      "fuse_distances",
      [](const py::handle& parts, const py::handle& whole, double weight) {
        return to_numpy(arges::fuse_distances(matrix_from(parts, "parts"),
                                              matrix_from(whole, "whole"), weight));
      },
      "parts"_a, "whole"_a, "weight"_a = 0.2,
      R"(fuse_distances(parts, whole, weight=0.2) -> numpy float64 (n, n)

The part distance fused with a global descriptor's, as `arges eval --fuse` ranks:
parts / mean(parts) + weight * whole / mean(whole), each mean over the pairs of different
objects (retrieval/fusion.hpp). `whole`: e.g. the distance matrix of a Database("crsp",
"whole") of the same objects in the same order. Raises ValueError for matrices not square of
one size, a negative weight or a mean that is not positive.)");

  const auto header = [](const py_database& d) { return d.idle().header(); };
  py::class_<py_database>(m, "Database",
                          "A retrieval database: objects with a name, a class and an ARG, "
                          "indexed and queried as by `arges index` and `arges query`; its files "
                          "are theirs. A container: len(db), db[i] or db[name] (an Object), "
                          "name in db, for obj in db, del db[name].")
      .def(py::init<const std::string&, const std::string&, const py::object&, const py::object&,
                    bool, const py::kwargs&>(),
           py::kw_only(), "attributes"_a = "crsp+profile", "method"_a = "merge_tree",
           "attribute_options"_a = py::none(), "global_weight"_a = py::none(), "strict"_a = false,
           R"(Database(*, attributes="crsp+profile", method="merge_tree", attribute_options=None,
         global_weight=None, strict=False, **options)

An empty database, as a new `arges index -o DB` makes it: attributes and method as in
arg() and segment(); attribute_options a dict or the tool's text ("spheres=16 bandwidth=8");
global_weight the share of the global distance fused with the parts' (arges index
--global-weight; None: 0.8 with merge_tree, 0 otherwise);
options: the segmentation options of `method` (segment()) and the repair options
(read_mesh()); strict=True: meshes are validated, not repaired.)")
      .def_static("open", &py_database::open, "path"_a,
                  "Database.open(path) -> Database: a database file (of arges index or save()). "
                  "Raises FileNotFoundError, or OSError for a file that is not a database.")
      .def("save", &py_database::save, "path"_a,
           "save(path): writes the database file (the format `arges` reads), through a "
           "temporary file renamed into place.")
      .def("index", &py_database::index, "paths"_a, "labels"_a = py::none(), py::kw_only(),
           "names"_a = py::none(), "threads"_a = 0, "progress"_a = py::none(), "save_every"_a = 32,
           "save_to"_a = py::none(),
           R"(index(paths, labels=None, *, names=None, threads=0, progress=None, save_every=32,
      save_to=None) -> dict

Reads (repairing as the database records), segments and describes each mesh not yet present,
in parallel over meshes, as `arges index`: `paths` a labels file (TSV or .cla, as the tool
reads it: names and classes from it; recorded as labels_file), or a list of mesh paths with
`labels` their classes and `names` their keys (default: the paths as given). An object's
place is its position in the list. A mesh that fails is recorded as skipped with the reason.
A name present whose class or mesh file (its size and content hash) changed is computed again
("changed", with the reason); an unchanged one is not. threads: 0 for all cores;
progress: a tqdm bar on a terminal when tqdm is installed (None, the default), a callable
progress(done, total) called on the calling thread, or False for none; save_to: a file saved
after every `save_every` meshes and at the end (a stopped run started again continues).
Ctrl-C (or an exception of progress) stops the build after the meshes being computed:
KeyboardInterrupt is raised, and the database keeps every mesh finished before it (saved to
save_to): indexing again continues with the others.
Returns {"requested", "already_present", "indexed", "skipped": [(name, class, reason)],
"skipped_before", "changed"}.)")
      .def("add", &py_database::add, "name"_a, "V"_a, "F"_a = py::none(), "cls"_a = py::none(),
           R"(add(name, V, F=None, cls) -> None

Adds one object from memory: V, F arrays (any real and integer dtypes), V a mesh object
with vertices and faces, V a file's path (read as index() reads it), or V an ARG of the
database's arg_of() (made elsewhere, e.g. on Dask workers: ARGs pickle); cls its class
(required, by keyword after a mesh object or a path: db.add("cat", mesh, cls="cat")). The mesh
is repaired with the database's repair options, segmented and described as index() does; it
comes after the objects present. Raises ValueError when the name is present, MeshError when
the mesh cannot be made valid. With a fused distance, the fusion's scales are measured again
over all objects before the next query, distance or save, as index() does after indexing.)")
      .def("add_many", &py_database::add_many, "names"_a, "meshes"_a, "classes"_a,
           py::kw_only(), "threads"_a = 0, "progress"_a = py::none(),
           R"(add_many(names, meshes, classes, *, threads=0, progress=None) -> dict

add() of many meshes, in parallel: `meshes` a sequence of (V, F) pairs, mesh objects or
paths, `names` and `classes` one per mesh. The objects are added in the order given, the same
at any thread count; a mesh that cannot be made valid or segmented is recorded as skipped with
the reason (db.skipped), not raised. progress and Ctrl-C as index(): the meshes finished are
kept. Returns {"requested", "indexed", "skipped": [(name, class, reason)]}.)")
      .def(
          "query", &py_database::query, "V"_a, "F"_a = py::none(), "k"_a = 10, py::kw_only(),
          "amplifier"_a = "power", "node_weights"_a = "uniform", "threads"_a = 0,
          R"(query(V, F=None, k=10, *, amplifier="power", node_weights="uniform", threads=0) -> [(name, class, distance), ...]

The k objects nearest to a mesh, best first (ties by index), as `arges query DB MESH -k K
--node-weights W`: V, F arrays or V a mesh object (repaired with the database's repair
options), or V a file's path (read as index() reads it), then segmented and described with
its policies. The GIL is released; Ctrl-C cancels the query (KeyboardInterrupt).)")
      .def("query_arg", &py_database::query_arg, "g"_a, "k"_a = 10, py::kw_only(),
           "amplifier"_a = "power", "node_weights"_a = "uniform", "threads"_a = 0,
           "query_arg(g, k=10, *, amplifier=\"power\", node_weights=\"uniform\", threads=0) -> "
           "[(name, class, distance)]: query() with an ARG already built (arg_of() or db[i].arg).")
      .def("arg_of", &py_database::describe, "V"_a, "F"_a = py::none(),
           "arg_of(V, F=None) -> ARG: the mesh's ARG (arrays, a mesh object or a path, as "
           "query() takes it) as the database builds its objects' (repaired, segmented and "
           "described with its policies).")
      .def("distance", &py_database::distance, "a"_a, "b"_a, py::kw_only(),
           "amplifier"_a = "power", "node_weights"_a = "uniform",
           R"(distance(a, b, *, amplifier="power", node_weights="uniform") -> float

The database's distance of two objects, each a position, a name or an ARG (of arg_of(), or
db[i].arg): the EMD of their parts fused with the global distance as the database ranks
(fusion). For two objects of the database it is distance_matrix()[i, j], to the bit.)")
      .def("distance_matrix", &py_database::distance_matrix, py::kw_only(),
           "amplifier"_a = "power", "node_weights"_a = "uniform", "threads"_a = 0,
           "distance_matrix(*, amplifier=\"power\", node_weights=\"uniform\", threads=0) -> "
           "numpy float64 (n, n): the distance of every pair of objects, symmetric with a zero "
           "diagonal. The GIL is released; Ctrl-C cancels it (KeyboardInterrupt).")
      .def(
          "evaluate", &py_database::evaluate, py::kw_only(), "classes"_a = py::none(),
          "amplifier"_a = "power", "node_weights"_a = "uniform", "threads"_a = 0,
          R"(evaluate(*, classes=None, amplifier="power", node_weights="uniform", threads=0) -> dict

Every object a query against the others, as `arges eval DB --json`: NN, FT, ST, E (first 32)
and DCG in percent for "all" and per class ("classes"), with "method" (EMD-CRSP+PROFILE/MT,
...), "queries", "excluded" and "pr_curve"; classes: the sub-collection of these classes only.
The GIL is released; Ctrl-C cancels it.)")
      .def(
          "graph",
          [](const py_database& d, std::size_t i) { return arg_handle(d.idle().graph(i)); },
          "i"_a, "graph(i) -> ARG: the ARG of object i (db[i].arg).")
      .def("merge", &py_database::merged, "others"_a,
           "merge(others) -> Database: this database joined with `others` (a list), as `arges "
           "merge`: the same policies and parameters, objects in labels order, an object in two "
           "with different classes or ARGs a ValueError.")
      .def("__len__", [](const py_database& d) { return d.idle().size(); })
      .def("__getitem__", &py_database::objects, "key"_a)
      .def("__getitem__", &py_database::object, "key"_a)
      .def("__contains__", &py_database::contains, "name"_a)
      .def("__delitem__", &py_database::remove, "key"_a)
      .def("__iter__",
           [](const py::object& self) {
             const py::module_ builtins = py::module_::import("builtins");
             return builtins.attr("map")(self.attr("__getitem__"),
                                         builtins.attr("range")(builtins.attr("len")(self)));
           })
      .def_property_readonly(
          "names", [](const py_database& d) { return d.idle().names(); },
          "The objects' names (their keys), in order")
      .def_property_readonly(
          "classes", [](const py_database& d) { return d.idle().labels(); },
          "The objects' classes, in the order of names")
      .def_property_readonly(
          "skipped", [](const py_database& d) { return skipped_list(d.idle().skipped()); },
          "The meshes that could not be indexed: [(name, class, reason)]")
      .def_property_readonly(
          "attributes", [=](const py_database& d) { return header(d).policy_name; },
          "The attribute policy's name")
      .def_property_readonly(
          "attribute_parameters", [=](const py_database& d) { return header(d).policy_parameters; },
          "The attribute policy's parameters, as the file records them")
      .def_property_readonly(
          "method", [=](const py_database& d) { return header(d).segmentation_name; },
          "The segmentation policy's name")
      .def_property_readonly(
          "method_parameters",
          [=](const py_database& d) { return header(d).segmentation_parameters; },
          "The segmentation policy's parameters, as the file records them")
      .def_property_readonly(
          "labels_file", [=](const py_database& d) { return header(d).labels_file; },
          "The labels file the objects were indexed from (absolute; empty when indexed from "
          "lists or memory), as the file records it")
      .def_property_readonly(
          "fusion",
          [=](const py_database& d) {
            const global_fusion f =
                global_fusion::from_parameters(d.ready().header().fusion_parameters);
            return py::dict("weight"_a = f.weight, "part_scale"_a = f.part_scale,
                            "whole_scale"_a = f.whole_scale);
          },
          "How the parts' distance is fused with the global one (retrieval/fusion.hpp): "
          "{\"weight\": W, \"part_scale\": P, \"whole_scale\": G}, a distance d / P + W g / G; "
          "weight 0: the parts alone, and arges.distance() of two graphs is the database's")
      .def_property_readonly(
          "repair_parameters", [=](const py_database& d) { return header(d).repair_parameters; },
          "How meshes are made valid (\"strict\": validated only), as the file records it")
      .def("__repr__", [=](const py_database& d) {
        const auto h = header(d);
        return "<arges.Database: " + std::to_string(d.idle().size()) + " objects, " +
               h.policy_name + ", " + h.segmentation_name + ">";
      });
}

}  // namespace arges::python
