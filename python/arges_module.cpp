// python/arges_module.cpp: the Python module `arges` (pybind11): read and repair meshes,
// segment them, build ARGs, compare them, and the retrieval database of the `arges` tool, with
// numpy arrays in and out. Policies are chosen by name from the library's registry
// (arges/cgal/policies.hpp), which the tool asks too, and options by the names their
// declarations give them (options.hpp: `min_area_fraction=0.01` is the tool's
// `--min-area-fraction 0.01`), so a database file built here and one built by `arges index` are
// the same file. Long calls release the GIL
// and stop on Ctrl-C (interrupt.hpp).
#include <pybind11/functional.h>
#include <pybind11/eval.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <tbb/global_control.h>

#include <atomic>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "arges/cgal/generate/creature.hpp"
#include "arges/retrieval/fusion.hpp"
#include "arges/retrieval/labels.hpp"
#include "arges/retrieval/measures.hpp"
#include "arges/segmentation/scores.hpp"
#include "arges/segmentation/seg_file.hpp"
#include "arrays.hpp"
#include "interrupt.hpp"
#include "policies.hpp"

namespace arges::python {
namespace {

namespace fs = std::filesystem;
using namespace pybind11::literals;

// The segmentation named `method` with the keyword arguments `options` set on the options it
// declares (options.hpp); a keyword it does not declare is refused, naming the method that
// does, if any.
std::function<segmentation(const topology&)> pipeline_from(const std::string& method,
                                                           const keyword_options& options,
                                                           const char* who) {
  return with_segmentation_type(method, [&]<class S>(std::type_identity<S>) {
    S s;
    refuse_left(set_policy_options(s, options, who), who, method);
    return std::function<segmentation(const topology&)>(s);
  });
}

// The attribute policy P with the keyword arguments `options` set on it, checked as
// `from_parameters` checks a recorded one (crsp: grid >= bandwidth).
template <class P>
P attributes_from(const keyword_options& options, const char* who) {
  P p;
  refuse_left(set_policy_options(p, options, who), who);
  return P::from_parameters(p.parameters());
}

// The ambient thread limit of one call: all cores for 0.
std::unique_ptr<tbb::global_control> thread_limit(std::size_t threads) {
  if (threads == 0) return nullptr;
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                               threads);
}

// How `index` reports its progress: a callable as given; None, a tqdm bar when tqdm is installed
// (on a terminal; tqdm keeps quiet elsewhere), else nothing; False, nothing. The bar is a
// callable object too: bar(done, total) moves it, close() ends it.
py::object progress_reporter(const py::object& progress, std::size_t total) {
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
  py::exec(R"(
class _Bar:
    def __init__(self):
        self.bar = tqdm(total=total, unit="mesh", desc="index", disable=None)
    def __call__(self, done, total):
        self.bar.total = total
        self.bar.update(done - self.bar.n)
    def close(self):
        self.bar.close()
bar = _Bar()
)", scope);
  return scope["bar"];
}

topology topology_of(const py::handle& v, const py::handle& f) {
  const eigen_mesh m = mesh_from(v, f);
  py::gil_scoped_release release;
  return make_topology(m);
}

py::dict report_dict(const repair_report& r) {
  return py::module_::import("json").attr("loads")(r.to_json());
}

// ---- reading ----

py::tuple read_mesh(const fs::path& path, bool repair, const py::kwargs& options) {
  if (!fs::exists(path))
    throw fs::filesystem_error("read_mesh", path,
                               std::make_error_code(std::errc::no_such_file_or_directory));
  repair_options opts;
  const keyword_options given = option_pairs(options);
  refuse_left(set_struct_options(opts, given, "read_mesh"), "read_mesh");
  if (!repair && !given.empty())
    throw invalid_argument("read_mesh: repair=False runs no repair: no repair option");
  if (!repair) {
    eigen_mesh m;
    {
      py::gil_scoped_release release;
      (void)read_topology(path);  // the validation, its message naming the file
      m = arges::read_mesh(path);
    }
    return py::make_tuple(to_numpy(m.V), to_numpy(m.F), py::none());
  }
  repaired_mesh r;
  {
    py::gil_scoped_release release;
    r = read_repaired(path, opts);
  }
  return py::make_tuple(to_numpy(r.mesh.V), to_numpy(r.mesh.F), report_dict(r.report));
}

// ---- segmentation ----

// What `segment` returns: the labels and the parts, as `arges segment --json` prints them.
struct segmentation_result {
  py::array_t<std::int32_t> labels;
  py::list parts;
  std::size_t salient_points = 0, groups = 0, protrusions = 0;
  py::dict timings_ms;
  std::size_t part_count() const { return parts.size(); }
  std::size_t protrusion_count() const { return protrusions; }
};

segmentation_result segment(const py::handle& v, const py::handle& f, const std::string& method,
                            const py::kwargs& options) {
  const auto pipeline = pipeline_from(method, option_pairs(options), "segment");
  const topology t = topology_of(v, f);
  const segmentation s = run_interruptible([&] { return pipeline(t); });
  segmentation_result out;
  out.labels = to_numpy(s.labels);
  out.protrusions = s.protrusion_count();
  for (const auto& p : s.parts) {
    py::dict d("label"_a = p.label, "kind"_a = to_string(p.kind),
               "faces"_a = p.faces, "area_fraction"_a = p.area_fraction);
    if (p.label > 0) {
      d["representative"] = p.representative;
      d["source"] = p.source;
    }
    out.parts.append(d);
  }
  out.salient_points = s.salient.points.size();
  out.groups = s.salient.group_count();
  for (const auto& [stage, ms] : s.timings_ms) out.timings_ms[py::str(stage)] = ms;
  return out;
}

// ---- ARGs and distances ----

// An ARG as Python holds it (the interface is abstract: pybind11 holds it by shared_ptr).
using arg_handle = std::shared_ptr<const any_arg>;

arg_handle make_arg(const py::handle& v, const py::handle& f, const py::handle& labels,
                    const std::string& attributes, const py::kwargs& options) {
  return with_attributes_type(attributes, [&]<class P>(std::type_identity<P>) {
    const P policy = attributes_from<P>(option_pairs(options), "arg");  // before the work
    const topology t = topology_of(v, f);
    const std::vector<int> l = labels_from(labels, t.face_count(), "labels");
    return run_interruptible([&] { return arg_handle(build_any_arg(t, l, policy)); });
  });
}

py::dict pair_dict(const part_pair& p) {
  const auto node = [](index_t i) -> py::object {
    if (i == part_pair::unmatched) return py::none();
    return py::int_(i);
  };
  return py::dict("a"_a = node(p.a), "b"_a = node(p.b), "flow"_a = p.flow, "cost"_a = p.cost,
                  "share"_a = p.share);
}

py::object distance(const arg_handle& g, const arg_handle& h, bool with_pairs,
                    const std::string& amplifier, const std::string& weights) {
  const node_weights w = node_weights::from_name(weights);
  std::pair<double, std::optional<correspondence>> r;
  {
    py::gil_scoped_release release;
    r = g->distance(*h, with_pairs, amplifier, w);
  }
  if (!with_pairs) return py::float_(r.first);
  py::list matched, deleted;
  for (const auto& p : r.second->matched) matched.append(pair_dict(p));
  for (const auto& p : r.second->deleted) deleted.append(pair_dict(p));
  return py::make_tuple(r.first, py::dict("distance"_a = r.second->distance,
                                          "matched"_a = matched, "deleted"_a = deleted));
}

// ---- scores ----

py::dict scores_dict(const segmentation_scores& s) {
  return py::dict("rand_index"_a = s.rand_index, "hamming"_a = s.hamming,
                  "hamming_rm"_a = s.hamming_rm, "hamming_rf"_a = s.hamming_rf, "gce"_a = s.gce,
                  "lce"_a = s.lce,
                  "cut_discrepancy"_a = s.cut_discrepancy ? py::object(py::float_(*s.cut_discrepancy))
                                                          : py::object(py::none()));
}

py::dict score_segmentation(const py::handle& v, const py::handle& f, const py::handle& test,
                            const py::handle& reference) {
  const topology t = topology_of(v, f);
  const std::vector<int> tl = labels_from(test, t.face_count(), "test");
  std::vector<std::vector<int>> refs;
  if (py::isinstance<py::array>(reference)) {
    refs.push_back(labels_from(reference, t.face_count(), "reference"));
  } else {
    for (const auto& r : reference.cast<py::sequence>())
      refs.push_back(labels_from(r, t.face_count(), "reference"));
    if (refs.empty()) throw invalid_argument("score_segmentation: no reference");
  }
  segmentation_scores s;
  {
    py::gil_scoped_release release;
    s = score_against_references(t, tl, refs);
  }
  return scores_dict(s);
}

py::dict retrieval_dict(const retrieval_scores& raw) {
  const retrieval_scores s = percent(raw);
  return py::dict("NN"_a = s.nn, "FT"_a = s.ft, "ST"_a = s.st, "E"_a = s.e, "DCG"_a = s.dcg);
}

py::dict evaluation_dict(const retrieval_evaluation& ev) {
  py::dict classes, class_queries;
  for (const auto& [c, s] : ev.classes) classes[py::str(c)] = retrieval_dict(s);
  for (const auto& [c, q] : ev.class_queries) class_queries[py::str(c)] = q;
  py::list pr;
  for (const auto& p : ev.pr_curve) pr.append(py::make_tuple(p.recall, p.precision));
  return py::dict("all"_a = retrieval_dict(ev.all), "classes"_a = classes,
                  "class_queries"_a = class_queries, "queries"_a = ev.queries,
                  "excluded"_a = ev.excluded, "pr_curve"_a = pr);
}

py::dict evaluate_matrix(const py::handle& d, const std::vector<std::string>& labels,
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

// ---- the database ----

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

  static py_database open(const fs::path& file) {
    if (!fs::exists(file))
      throw fs::filesystem_error("Database.open", file,
                                 std::make_error_code(std::errc::no_such_file_or_directory));
    std::unique_ptr<any_database> db;
    {
      py::gil_scoped_release release;
      db = load_any_database(file);
    }
    return py_database(std::move(db));
  }

  void save(const fs::path& file) const {
    check_idle();
    py::gil_scoped_release release;
    db_->save(file);
  }

  py::dict index(const py::object& paths, const py::object& labels, const py::object& names,
                 std::size_t threads, const py::object& progress, std::size_t save_every,
                 const py::object& save_to) {
    std::vector<labelled_mesh> items;
    std::vector<std::uint64_t> ordinals;
    fs::path labels_file;
    if (py::isinstance<py::str>(paths) || py::isinstance(paths, py::module_::import("os").attr("PathLike"))) {
      if (!labels.is_none() || !names.is_none())
        throw invalid_argument("index(LABELS_FILE) takes no labels or names: the file has them");
      labels_file = paths.cast<fs::path>();
      items = read_labels(labels_file);
    } else {
      const auto p = paths.cast<std::vector<fs::path>>();
      const auto l = labels.cast<std::vector<std::string>>();
      if (l.size() != p.size())
        throw invalid_argument("index: " + std::to_string(p.size()) + " paths and " +
                               std::to_string(l.size()) + " labels");
      std::vector<std::string> n;
      if (names.is_none())
        for (const auto& x : p) n.push_back(x.string());
      else
        n = names.cast<std::vector<std::string>>();
      if (n.size() != p.size())
        throw invalid_argument("index: " + std::to_string(p.size()) + " paths and " +
                               std::to_string(n.size()) + " names");
      for (std::size_t i = 0; i < p.size(); ++i) items.push_back({n[i], p[i], l[i]});
    }
    for (std::size_t i = 0; i < items.size(); ++i) ordinals.push_back(i);
    check_idle();
    indexing_ = true;
    const std::unique_ptr<bool, void (*)(bool*)> idle_again(&indexing_, [](bool* b) { *b = false; });
    const std::optional<fs::path> file =
        save_to.is_none() ? std::nullopt : std::optional<fs::path>(save_to.cast<fs::path>());

    // Workers count what is done; the Python thread reports it (progress) and, on Ctrl-C or
    // an exception of progress, stops the build (build_options::stop): no mesh is started
    // after it, the meshes finished are kept (and saved to save_to).
    std::atomic<std::size_t> done{0}, total{items.size()};
    std::atomic<bool> stop{false};
    std::size_t reported = ~std::size_t{0};
    const py::object report = progress_reporter(progress, items.size());
    const auto limit = thread_limit(threads);
    const build_options options{
        .save_every = save_every,
        .on_progress =
            [&](std::size_t d, std::size_t t) {
              total = t;
              done = d;
            },
        .on_batch = [&] { if (file) db_->save(*file); },
        .stop = [&] { return stop.load(); }};
    const build_report r = run_interruptible(
        [&] { return db_->index(items, ordinals, labels_file, options); }, [&] { stop = true; },
        [&] {
          if (report.is_none() || done == reported) return;
          reported = done;
          report(reported, total.load());
        });
    if (!report.is_none() && py::hasattr(report, "close")) report.attr("close")();
    if (file) db_->save(*file);
    py::list skipped, skipped_before, changed;
    for (const auto& s : r.skipped) skipped.append(py::make_tuple(s.name, s.label, s.reason));
    for (const auto& s : r.skipped_before)
      skipped_before.append(py::make_tuple(s.name, s.label, s.reason));
    for (const auto& s : r.changed) changed.append(py::make_tuple(s.name, s.label, s.reason));
    return py::dict("requested"_a = r.requested, "already_present"_a = r.already_present,
                    "indexed"_a = r.indexed, "skipped"_a = skipped,
                    "skipped_before"_a = skipped_before, "changed"_a = changed);
  }

  // The topology of a query mesh, repaired with the database's repair options as `arges query`
  // repairs its mesh.
  topology query_topology(const py::handle& v, const py::handle& f) const {
    check_idle();
    const std::string repair_text = db_->header().repair_parameters;
    const eigen_mesh m = mesh_from(v, f);
    py::gil_scoped_release release;
    if (repair_text == "strict") return make_topology(m);
    return std::move(arges::repair(m, repair_text.empty()
                                          ? repair_options{}
                                          : repair_options::from_parameters(repair_text))
                         .topo);
  }

  arg_handle describe(const py::handle& v, const py::handle& f) const {
    const topology t = query_topology(v, f);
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
    check_idle();
    const node_weights w = node_weights::from_name(weights);
    const auto limit = thread_limit(threads);
    const auto answers = run_cancellable([&] { return db_->query(*g, k, amplifier, w); });
    const auto names = db_->names(), labels = db_->labels();
    py::list out;
    for (const match& a : answers)
      out.append(py::make_tuple(names[a.index], labels[a.index], a.distance));
    return out;
  }

  py::array_t<double> distance_matrix(const std::string& amplifier, const std::string& weights,
                                      std::size_t threads) const {
    check_idle();
    const node_weights w = node_weights::from_name(weights);
    const auto limit = thread_limit(threads);
    return to_numpy(run_cancellable([&] { return db_->distance_matrix(amplifier, w); }));
  }

  py::dict evaluate(const py::object& classes, const std::string& amplifier,
                    const std::string& weights, std::size_t threads) const {
    check_idle();
    const node_weights w = node_weights::from_name(weights);
    const auto limit = thread_limit(threads);
    const std::vector<std::string> labels = db_->labels();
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
      const Eigen::MatrixXd all = db_->distance_matrix(amplifier, w);
      // Stopped: the matrix is partial and the result is discarded, so the evaluation (a
      // second or more of sorting on thousands of objects) is not run.
      if (tbb::is_current_task_group_canceling()) return retrieval_evaluation{};
      const auto n = static_cast<Eigen::Index>(keep.size());
      Eigen::MatrixXd d(n, n);
      std::vector<std::string> sub;
      for (Eigen::Index i = 0; i < n; ++i) {
        sub.push_back(labels[keep[static_cast<std::size_t>(i)]]);
        for (Eigen::Index j = 0; j < n; ++j)
          d(i, j) = all(static_cast<Eigen::Index>(keep[static_cast<std::size_t>(i)]),
                        static_cast<Eigen::Index>(keep[static_cast<std::size_t>(j)]));
      }
      return evaluate_retrieval(d, sub);
    });
    py::dict out = evaluation_dict(ev);
    out["method"] = method_name(db_->header()) + (w.uniform() ? "" : " nw=" + w.name());
    return out;
  }

  py_database merged(const std::vector<const py_database*>& others) const {
    check_idle();
    std::vector<const any_database*> parts;
    for (const auto* o : others) {
      o->check_idle();
      parts.push_back(o->db_.get());
    }
    py::gil_scoped_release release;
    return py_database(db_->merged(parts));
  }

  const any_database& db() const {
    check_idle();
    return *db_;
  }

 private:
  // Another Python thread may call a method while `index` runs with the GIL released: the
  // database is changing, so every method but index's own work refuses (the flag is read and
  // written with the GIL held).
  void check_idle() const {
    if (indexing_)
      throw invalid_argument("the database is being indexed (by another thread): wait for index()");
  }

  std::unique_ptr<any_database> db_;
  bool indexing_ = false;
};

// ---- errors ----

// The Python type of arges::invalid_mesh, a ValueError with the defect's name as `defect`.
PyObject* mesh_error_type = nullptr;

void translate_errors(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const invalid_mesh& e) {
    py::object error = py::reinterpret_borrow<py::object>(mesh_error_type)(e.what());
    error.attr("defect") = to_string(e.defect());
    PyErr_SetObject(mesh_error_type, error.ptr());
  } catch (const invalid_argument& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  } catch (const option_type_error& e) {  // a keyword argument of the wrong type
    PyErr_SetString(PyExc_TypeError, e.what());
  } catch (const format_error& e) {
    PyErr_SetString(PyExc_OSError, e.what());
  } catch (const fs::filesystem_error& e) {
    const bool missing = e.code() == std::errc::no_such_file_or_directory;
    PyErr_SetString(missing ? PyExc_FileNotFoundError : PyExc_OSError, e.what());
  } catch (const numerical_error& e) {
    PyErr_SetString(PyExc_ArithmeticError, e.what());
  }
}

// The options of every segmentation, from their declarations, for segment()'s docstring.
std::string segmentation_options_doc() {
  std::string out;
  std::apply(
      [&](const auto&... s) {
        ((out +=
          options_doc(s).empty() ? std::string() : std::string(s.name) + ":\n" + options_doc(s)),
         ...);
      },
      offered_segmentations{});
  return out;
}

// The options of every attribute set, from their declarations, for arg()'s docstring.
std::string attribute_options_doc() {
  std::string out;
  std::apply(
      [&](const auto&... p) {
        ((out +=
          options_doc(p).empty() ? std::string() : std::string(p.name) + ":\n" + options_doc(p)),
         ...);
      },
      offered_attributes{});
  return out;
}

}  // namespace
}  // namespace arges::python

PYBIND11_MODULE(arges, m) {
  namespace py = pybind11;
  using namespace arges::python;
  using namespace pybind11::literals;
  m.doc() =
      "Retrieval of 3D articulated objects by their parts (Agathos et al. 2009): segment a closed\n"
      "triangle mesh into a core and protrusions, describe it by an attributed relational graph\n"
      "(ARG), compare ARGs by the Earth Mover's Distance, index and query collections. Meshes are\n"
      "numpy arrays V (n x 3 float64) and F (m x 3 int32 or int64); policies are named as the\n"
      "arges tool names them, options by their C++ fields' names (the tool's\n"
      "--min-area-fraction 0.01 is min_area_fraction=0.01), and database files are those of\n"
      "`arges index`.";
  m.attr("__version__") = "0.1.0";

  mesh_error_type = PyErr_NewExceptionWithDoc(
      "arges.MeshError",
      "A mesh arges cannot work on (not a closed, oriented 2-manifold, an index out of range,\n"
      "...); `defect` names the failed check (\"open_boundary\", \"index_out_of_range\", ...).",
      PyExc_ValueError, nullptr);
  m.attr("MeshError") = py::handle(mesh_error_type);
  py::register_exception_translator(&translate_errors);

  m.def("read_mesh", &read_mesh, "path"_a, "repair"_a = true,
        (R"(read_mesh(path, repair=True, **repair_options) -> (V, F, report)

Reads an OFF, OBJ, PLY or STL file. With repair (the default, as the arges tool), a mesh that
is not a closed manifold is repaired (flipped, duplicated and degenerate faces, non-manifold
edges and vertices, small holes, extra components) and `report` is the repair report (a dict,
as `arges segment --json` prints it: "changed", "input_defect", "holes_filled", ...); with
repair=False (the tool's --strict) the mesh is validated as it is and report is None.
V: float64 (n, 3); F: int32 (m, 3).
Raises FileNotFoundError for a missing file, MeshError for a mesh that cannot be read,
validated or repaired (its message names the file and the defect), TypeError or ValueError
for a repair option of the wrong type or out of its range.
repair_options (the fields of arges::repair_options, cgal/repair.hpp):
)" + struct_doc(arges::repair_options{}))
            .c_str());

  py::class_<segmentation_result>(m, "Segmentation",
                                  "A segmentation: per-face labels (0 = the core) and the parts.")
      .def_readonly("labels", &segmentation_result::labels,
                    "int32 array, one label per face: 0 the core, 1..k the protrusions")
      .def_readonly("parts", &segmentation_result::parts,
                    "One dict per part, as `arges segment --json`: label, kind (core, "
                    "protrusion, body or handle), faces, area_fraction, and for protrusions representative "
                    "(the salient vertex) and source")
      .def_readonly("salient_points", &segmentation_result::salient_points,
                    "The number of salient points found")
      .def_readonly("groups", &segmentation_result::groups, "The number of salient point groups")
      .def_readonly("timings_ms", &segmentation_result::timings_ms,
                    "Milliseconds per stage of the segmentation")
      .def_property_readonly("part_count", &segmentation_result::part_count,
                             "The number of parts, the core included")
      .def_property_readonly("protrusion_count", &segmentation_result::protrusion_count,
                             "The number of protrusions (the parts but the core and a body)")
      .def("__repr__", [](const segmentation_result& s) {
        return "<arges.Segmentation: " + std::to_string(s.part_count()) + " parts, " +
               std::to_string(s.labels.size()) + " faces>";
      });

  m.def("segment", &segment, "V"_a, "F"_a = py::none(), py::kw_only(), "method"_a = "merge_tree",
        (R"(segment(V, F, *, method="merge_tree", **options) -> Segmentation

Segments a closed manifold into a core and protrusions, as `arges segment MESH --method M`.
V: (n, 3) real numbers, F: (m, 3) integers (arrays of any such dtype, lists, views), or V a
mesh object with `vertices` and `faces` (trimesh, Open3D) and F omitted.
method: "merge_tree" (default: one part per persistent maximum of the protrusion function),
"paper" (the paper's section 3.1), "sdf" (CGAL's shape diameter function) or "whole".
options: the options of that method, by the names of their C++ fields (the tool's flags are
these names with '-' for '_': base_vertices=64 is --base-vertices 64), each of its field's
type (an int for an integer, an int or a float for a number, a bool, a str for a choice):
a TypeError otherwise, a ValueError out of its range. An option of another method is a
ValueError, as in the tool. The GIL is released; Ctrl-C raises KeyboardInterrupt when the
segmentation returns. Raises MeshError when V, F is not a valid closed manifold (read_mesh
repairs files), ValueError on a bad array or option.
)" + segmentation_options_doc())
            .c_str());

  py::class_<any_arg, std::shared_ptr<any_arg>>(
      m, "ARG",
      "An attributed relational graph: node 0 the core, nodes 1..k the protrusions, with the "
      "attribute policy that built it.")
      .def_property_readonly("attributes", &any_arg::attributes,
                             "The attribute policy's name (mpeg7, crsp, profile, crsp+profile)")
      .def_property_readonly("parameters", &any_arg::parameters,
                             "The attribute policy's parameters, as a database file records them")
      .def_property_readonly("node_count", &any_arg::node_count, "Nodes, the core included")
      .def_property_readonly(
          "protrusion_count", [](const any_arg& g) { return g.node_count() - 1; },
          "Nodes but the core")
      .def_property_readonly(
          "unary",
          [](const any_arg& g) {
            py::list out;
            for (const auto& u : g.unary())
              out.append(py::array_t<double>(static_cast<py::ssize_t>(u.size()), u.data()));
            return out;
          },
          "The unary attributes of each node (a float64 array per node)")
      .def_property_readonly(
          "binary",
          [](const any_arg& g) {
            py::list out;
            for (const auto& b : g.binary())
              out.append(py::array_t<double>(static_cast<py::ssize_t>(b.size()), b.data()));
            return out;
          },
          "The binary attributes of each node's edge to the core (empty arrays for the core and "
          "for policies without)")
      .def("__eq__", [](const any_arg& a, const any_arg& b) { return a.equals(b); },
           "Same policy, parameters and attributes")
      .def("__repr__", [](const any_arg& g) {
        return "<arges.ARG: " + g.attributes() + ", " + std::to_string(g.node_count()) +
               " nodes>";
      });

  m.def("arg", &make_arg, "V"_a, "F"_a, "labels"_a, py::kw_only(), "attributes"_a = "crsp+profile",
        (R"(arg(V, F, labels, *, attributes="crsp+profile", **attribute_options) -> ARG

The ARG of the segmentation `labels` (one int per face, 0 the core) of the mesh V, F.
attributes: "crsp+profile" (default, as the tool), "crsp", "mpeg7", "profile" or
"crsp+profile+edges";
attribute_options: the policy's options by the names of their C++ fields, as
`arges index --attribute-options` takes them (spheres=16, bandwidth=8 for crsp;
profile_weight=0.5 for crsp+profile, ...), set on the defaults, typed as segment()'s. The GIL
is released.
)" + attribute_options_doc())
            .c_str());

  m.def("distance", &distance, "g"_a, "h"_a, "correspondence"_a = false,
        "amplifier"_a = "power", "node_weights"_a = "uniform",
        R"(distance(g, h, correspondence=False, amplifier="power", node_weights="uniform") -> float | (float, dict)

The Earth Mover's Distance between two ARGs of the same attributes (eq. 3), under the ground
distance of their policy (eqs. 4-5, amplifier "power" or "coefficient" as `arges query
--amplifier`) with node weights "uniform" (the paper), "area", "sqrt_area" or "area^E" (as
`arges query --node-weights`). With correspondence=True (uniform weights only), also the
part pairs of the match (arges::correspond):
{"distance", "matched": [{"a", "b", "flow", "cost", "share"}, ...], "deleted": [...]}, a or b
None for a part matched to a delete node. Raises ValueError for ARGs of different attributes.)");

  m.def("score_segmentation", &score_segmentation, "V"_a, "F"_a, "test"_a, "reference"_a,
        R"(score_segmentation(V, F, test, reference) -> dict

The Princeton Segmentation Benchmark's scores of the per-face labels `test` against
`reference` (one labelling, or a list of them: the mean over them, the benchmark's per-mesh
figure): rand_index (the error 1 - RI), hamming, hamming_rm, hamming_rf, gce, lce,
cut_discrepancy (None when a labelling has no cut). Lower is better.)");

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

  m.def(
      "read_seg", [](const std::filesystem::path& p) { return to_numpy(arges::read_seg(p)); },
      "path"_a, "read_seg(path) -> labels: the per-face labels of a .seg file (int32 array).");

  m.def(
      "read_labels",
      [](const std::filesystem::path& p) {
        py::list out;
        for (const auto& item : arges::read_labels(p))
          out.append(py::make_tuple(item.name, item.path.string(), item.label));
        return out;
      },
      "path"_a,
      "read_labels(path) -> [(name, path, class), ...]: a labels file as `arges index` reads it "
      "(a TSV \"path<TAB>class\" or a PSB .cla file; paths resolved against its folder).");

  m.def(
      "creature",
      [](int limbs, double bend, int vertices, double jitter, unsigned seed) {
        arges::creature_options o;
        o.limbs = limbs;
        o.bend = bend;
        o.vertices = vertices;
        o.jitter = jitter;
        o.seed = seed;
        arges::creature c;
        {
          py::gil_scoped_release release;
          c = arges::make_creature(o);
        }
        return py::make_tuple(to_numpy(c.mesh.V), to_numpy(c.mesh.F), to_numpy(c.labels));
      },
      py::kw_only(), "limbs"_a = 4, "bend"_a = 0.0, "vertices"_a = 4000, "jitter"_a = 0.0,
      "seed"_a = 1,
      "creature(*, limbs=4, bend=0.0, vertices=4000, jitter=0.0, seed=1) -> (V, F, labels)\n\n"
      "A generated closed test shape with ground-truth parts (0 the body, 1..limbs the limbs), "
      "as `arges creature`.");

  py::class_<py_database>(m, "Database",
                          "A retrieval database: objects with a class and an ARG, indexed and "
                          "queried as by `arges index` and `arges query`; its files are theirs.")
      .def(py::init<const std::string&, const std::string&, const py::object&, const py::object&,
                    bool, const py::kwargs&>(),
           py::kw_only(), "attributes"_a = "crsp+profile", "method"_a = "merge_tree",
           "attribute_options"_a = py::none(), "global_weight"_a = py::none(), "strict"_a = false,
           R"(Database(*, attributes="crsp+profile", method="merge_tree", attribute_options=None,
         global_weight=None, strict=False, **options)

An empty database, as a new `arges index -o DB` makes it: attributes and method as in
arg() and segment(); attribute_options a dict or the tool's text ("spheres=16 bandwidth=8");
global_weight the share of the global distance fused with the parts' (arges index
--global-weight; None: 0.2 with merge_tree, 0 otherwise);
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
reads it: names and classes from it; recorded as labels_file), or a list of mesh paths with `labels` their classes and
`names` their keys (default: the paths as given). An object's place is its position in the
list. A mesh that fails is recorded as skipped with the reason. A name present whose class or
mesh file (its size and content hash) changed is computed again ("changed", with the reason);
an unchanged one is not. threads: 0 for all cores;
progress: a tqdm bar on a terminal when tqdm is installed (None, the default), a callable
progress(done, total) called on the calling thread, or False for none; save_to: a file saved after every
`save_every` meshes and at the end (a stopped run started again continues).
Ctrl-C (or an exception of progress) stops the build after the meshes being computed:
KeyboardInterrupt is raised, and the database keeps every mesh finished before it (saved to
save_to): indexing again continues with the others.
Returns {"requested", "already_present", "indexed", "skipped": [(name, class, reason)],
"skipped_before", "changed"}.)")
      .def(
          "query", &py_database::query, "V"_a, "F"_a = py::none(), "k"_a = 10, py::kw_only(),
          "amplifier"_a = "power", "node_weights"_a = "uniform", "threads"_a = 0,
          R"(query(V, F, k=10, *, amplifier="power", node_weights="uniform", threads=0) -> [(name, class, distance), ...]

The k objects nearest to the mesh V, F, best first (ties by index), as `arges query DB MESH
-k K --node-weights W`: the mesh repaired with the database's repair options, segmented and
described with its policies. The GIL is released; Ctrl-C cancels the query (KeyboardInterrupt).)")
      .def("query_arg", &py_database::query_arg, "g"_a, "k"_a = 10, py::kw_only(),
           "amplifier"_a = "power", "node_weights"_a = "uniform", "threads"_a = 0,
           "query_arg(g, k=10, *, amplifier=\"power\", node_weights=\"uniform\", threads=0) -> "
           "[(name, class, distance)]: "
           "query() with an ARG already built (arg_of() or graph()).")
      .def("arg_of", &py_database::describe, "V"_a, "F"_a = py::none(),
           "arg_of(V, F) -> ARG: the mesh's ARG as the database builds its objects' (repaired, "
           "segmented and described with its policies).")
      .def("distance_matrix", &py_database::distance_matrix, py::kw_only(), "amplifier"_a = "power",
           "node_weights"_a = "uniform", "threads"_a = 0,
           "distance_matrix(*, amplifier=\"power\", node_weights=\"uniform\", threads=0) -> "
           "numpy float64 (n, n): the EMD "
           "of every pair of objects, symmetric with a zero diagonal. The GIL is released; "
           "Ctrl-C cancels it (KeyboardInterrupt).")
      .def(
          "evaluate", &py_database::evaluate, py::kw_only(), "classes"_a = py::none(),
          "amplifier"_a = "power", "node_weights"_a = "uniform", "threads"_a = 0,
          R"(evaluate(*, classes=None, amplifier="power", node_weights="uniform", threads=0) -> dict

Every object a query against the others, as `arges eval DB --json`: NN, FT, ST, E (first 32)
and DCG in percent for "all" and per class ("classes"), with "method" (EMD-CRSP+PROFILE/MT,
...), "queries", "excluded" and "pr_curve"; classes: the sub-collection of these classes only.
The GIL is released; Ctrl-C cancels it.)")
      .def(
          "graph", [](const py_database& d, std::size_t i) { return arg_handle(d.db().graph(i)); },
          "i"_a, "graph(i) -> ARG: the ARG of object i (in the order of names).")
      .def("merge", &py_database::merged, "others"_a,
           "merge(others) -> Database: this database joined with `others` (a list), as `arges "
           "merge`: the same policies and parameters, objects in labels order, an object in two "
           "with different classes or ARGs a ValueError.")
      .def("__len__", [](const py_database& d) { return d.db().size(); })
      .def_property_readonly(
          "names", [](const py_database& d) { return d.db().names(); },
          "The objects' names (their keys), in order")
      .def_property_readonly(
          "classes", [](const py_database& d) { return d.db().labels(); },
          "The objects' classes, in the order of names")
      .def_property_readonly(
          "skipped",
          [](const py_database& d) {
            py::list out;
            for (const auto& s : d.db().skipped())
              out.append(py::make_tuple(s.name, s.label, s.reason));
            return out;
          },
          "The meshes that could not be indexed: [(name, class, reason)]")
      .def_property_readonly(
          "attributes", [](const py_database& d) { return d.db().header().policy_name; },
          "The attribute policy's name")
      .def_property_readonly(
          "attribute_parameters",
          [](const py_database& d) { return d.db().header().policy_parameters; },
          "The attribute policy's parameters, as the file records them")
      .def_property_readonly(
          "method", [](const py_database& d) { return d.db().header().segmentation_name; },
          "The segmentation policy's name")
      .def_property_readonly(
          "method_parameters",
          [](const py_database& d) { return d.db().header().segmentation_parameters; },
          "The segmentation policy's parameters, as the file records them")
      .def_property_readonly(
          "labels_file", [](const py_database& d) { return d.db().header().labels_file; },
          "The labels file the objects were indexed from (absolute; empty when indexed from "
          "lists), as the file records it")
      .def_property_readonly(
          "fusion",
          [](const py_database& d) {
            const arges::global_fusion f =
                arges::global_fusion::from_parameters(d.db().header().fusion_parameters);
            return py::dict("weight"_a = f.weight, "part_scale"_a = f.part_scale,
                            "whole_scale"_a = f.whole_scale);
          },
          "How the parts' distance is fused with the global one (retrieval/fusion.hpp): "
          "{\"weight\": W, \"part_scale\": P, \"whole_scale\": G}, a distance d / P + W g / G; "
          "weight 0: the parts alone, and arges.distance() of two graphs is the database's")
      .def_property_readonly(
          "repair_parameters",
          [](const py_database& d) { return d.db().header().repair_parameters; },
          "How meshes are made valid (\"strict\": validated only), as the file records it")
      .def("__repr__", [](const py_database& d) {
        const auto h = d.db().header();
        return "<arges.Database: " + std::to_string(d.db().size()) + " objects, " +
               h.policy_name + ", " + h.segmentation_name + ">";
      });
}
