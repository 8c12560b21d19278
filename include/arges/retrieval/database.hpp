// arges/retrieval/database.hpp: a collection of objects, one ARG each, ranked against a query by
// the EMD of their ARGs (paper, section 4).
//
//   arges::database<arges::attributes::mpeg7> db;   // the paper's parts, MPEG-7 attributes
//   auto report = db.add_meshes(arges::read_labels("labels.tsv"), arges::read_topology);
//   auto best = db.query(g, 10);                     // ranked (index, distance), best first
//   Eigen::MatrixXd d = db.distance_matrix();        // every pair, for evaluate_retrieval
//
// Each object has a name (its key: the path as written in the labels file), a class label, an
// ordinal (its position in the labels file) and its ARG. Objects are kept sorted by (ordinal,
// name), so a database built in shards and merged equals the one built in a single run.
//
// Two policies make a database: the attributes (`attribute_policy`, graph/build_arg.hpp) and the
// segmentation (`segmentation_policy`, segmentation/segmenter.hpp): the merge tree by default
// (`default_segmentation`, segmentation/segment.hpp), the paper's `segmenter<>`, `sdf_segmenter`
// (cgal/sdf_segmentation.hpp) for CGAL's parts, or `whole_object`
// (segmentation/whole_object.hpp) for one global descriptor per object:
//
//   arges::database<arges::attributes::crsp, arges::whole_object> global;   // no parts
//
// A third, a value: the fusion of the part distance with a global one (`global_fusion`,
// retrieval/fusion.hpp; none by default, 0.2 in the tool's default):
//
//   arges::database<arges::attributes::crsp_profile> fused({}, {}, {.weight = 0.2});
//
// Building segments each mesh with the database's segmentation and builds its ARG with its
// attribute policy (graph/build_arg.hpp), in parallel over meshes (oneTBB); the
// results do not depend on the number of threads or on the order in which they finish. A mesh
// whose reading, validation, segmentation or ARG fails is recorded in `skipped()` with the
// reason, and the build goes on. Meshes whose name is already present (indexed or skipped) are
// not computed again, so a stopped build resumes where its last save left it, unless their
// class or their file (its size and content hash, `mesh_fingerprint`) changed: then they are
// computed again, never kept stale under a new class.
//
// Distances: the EMD of eq. 3 with the ground distance of eqs. 4-5
// (matching/arg_ground_distance.hpp), its delete-node attributes from the policy, its norm L2
// (MPEG-7) or L1 (CRSP, the policy named "crsp"), or the policy's own `norm_type` when it declares
// one; solved by `assignment`, exact for the paper's uniform weights. A database whose third
// policy, `global_fusion` (retrieval/fusion.hpp), has a weight fuses that distance with the ground
// distance of the two objects' whole attributes (`arg::whole`, their core cost): each ARG it builds
// then holds them, and every object it is given must. A query of a policy with `sketch_blocks()`
// (CRSP, the default crsp+profile) matches in full only the objects that lower bounds from their
// sketches cannot rule out (retrieval/sketch_index.hpp), with the answers of matching all.
// Node weights, a choice of the moment rather than of the file (`set_weights`,
// matching/weighted_arg_distance.hpp): the paper's uniform ones by default, or the parts' areas,
// which the ARGs of database files from version 7 hold; a query under them matches every
// object (the sketches bound the uniform distance only), and a database that fuses measures
// its part scale under them. Queries and the
// distance matrix run in parallel with one EMD workspace per thread; each distance is computed
// by the same code whatever the thread, so the results are deterministic, and ties rank by
// object index.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <functional>
#include <optional>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "arges/error.hpp"
#include "arges/graph/build_arg.hpp"
#include "arges/matching/arg_ground_distance.hpp"
#include "arges/matching/policy_ground_distance.hpp"
#include "arges/matching/weighted_arg_distance.hpp"
#include "arges/mesh/topology.hpp"
#include "arges/retrieval/block_sketch.hpp"
#include "arges/retrieval/fusion.hpp"
#include "arges/retrieval/labels.hpp"
#include "arges/retrieval/mesh_fingerprint.hpp"
#include "arges/retrieval/object_arg.hpp"
#include "arges/retrieval/prefetch.hpp"
#include "arges/retrieval/sketch_index.hpp"
#include "arges/segmentation/segment.hpp"
#include "arges/segmentation/segmenter.hpp"
#include "arges/segmentation/whole_object.hpp"

namespace arges {

/// A mesh the database could not index, and why (the exception's message).
struct skipped_mesh {
  std::string name;
  std::string label;
  std::uint64_t ordinal = 0;
  std::string reason;
  bool operator==(const skipped_mesh&) const = default;
};

/// One ranked answer of a query: the object's index in the database and its distance.
struct match {
  std::size_t index = 0;
  double distance = 0;
};

/// Keeps the first `k` of `m` (all when k >= m.size()), best first: by distance, ties by index.
inline void keep_nearest(std::vector<match>& m, std::size_t k) {
  k = std::min(k, m.size());
  std::partial_sort(m.begin(), m.begin() + static_cast<std::ptrdiff_t>(k), m.end(),
                    [](const match& a, const match& b) {
                      return a.distance < b.distance ||
                             (a.distance == b.distance && a.index < b.index);
                    });
  m.resize(k);
}

/// What one query did: the objects it matched in full (the others were ruled out by the
/// lower bound of their sketches, retrieval/block_sketch.hpp).
struct query_stats {
  std::size_t objects = 0;  // in the database
  std::size_t matched = 0;  // whose full distance was computed
};

namespace detail {
template <class D, class Norm>
inline constexpr bool sketch_bounds = false;
template <class A, class Norm>
inline constexpr bool sketch_bounds<arg_ground_distance<A, Norm>, Norm> = true;
}  // namespace detail

/// Options of `database::add_meshes`.
struct build_options {
  std::size_t save_every = 32;  // meshes between two calls of `on_batch` (a resumable save)
  // Called with (done, total) after each mesh, from worker threads (must be thread-safe).
  std::function<void(std::size_t, std::size_t)> on_progress{};
  // Called after each batch of `save_every` meshes, on the calling thread.
  std::function<void()> on_batch{};
  // Asked before each mesh, from worker threads (must be thread-safe): true starts no more
  // meshes; those finished are kept (and `on_batch` called), and the build returns `stopped`.
  std::function<bool()> stop{};
};

/// What one `add_meshes` call did.
struct build_report {
  std::size_t requested = 0;                // meshes given
  std::size_t already_present = 0;          // not computed: indexed or skipped before
  std::size_t indexed = 0;                  // newly indexed
  std::vector<skipped_mesh> skipped;        // newly skipped, in the order of the input
  std::vector<skipped_mesh> skipped_before; // given again, skipped by an earlier run
  std::vector<skipped_mesh> changed;  // given again with another class or mesh file (the reason
                                      // says which): computed again, counted above
  bool stopped = false;                     // `build_options::stop` ended it early
};

/// A retrieval database over the attribute policy `Policy` and the segmentation policy
/// `Segmentation` (see the header comment).
template <attribute_policy Policy, segmentation_policy Segmentation = default_segmentation>
class database {
  static_assert(!declares_sketch_blocks<Policy> || sketched_policy<Policy>,
                "the policy's sketch_blocks() must return std::vector<std::uint32_t> "
                "(sketched_policy, retrieval/block_sketch.hpp)");

 public:
  using policy_type = Policy;
  using segmentation_type = Segmentation;
  using arg_type = arg<typename Policy::unary_type, typename Policy::binary_type>;

  /// An indexed object.
  struct entry {
    std::string name;
    std::string label;
    std::uint64_t ordinal = 0;
    arg_type graph;
    bool operator==(const entry&) const = default;
  };

  /// Throws `invalid_argument` for a `fusion` that `global_fusion::checked` refuses.
  explicit database(Policy policy = {}, Segmentation segmentation = {},
                    global_fusion fusion = {})
      : policy_(std::move(policy)),
        segmentation_(std::move(segmentation)),
        fusion_(global_fusion::checked(fusion)),
        sketches_(make_sketches(policy_)),
        whole_sketches_(make_whole_sketches(policy_)) {}

  const Policy& policy() const { return policy_; }
  const Segmentation& segmentation() const { return segmentation_; }
  /// How the part distance is fused with the whole objects' (retrieval/fusion.hpp).
  const global_fusion& fusion() const { return fusion_; }
  /// Changes the fusion's weight or scales; throws `invalid_argument` for one that
  /// `global_fusion::checked` refuses, or one that fuses when an object has no whole attributes.
  void set_fusion(const global_fusion& f) {
    if (f.fuses())
      for (const auto& e : entries_) check_whole(e.name, e.graph);
    const bool was = fusion_.fuses();
    fusion_ = global_fusion::checked(f);
    apply_weights_to_fusion(policy_ground_distance(policy_));
    if constexpr (prunes)
      if (was != fusion_.fuses()) {
        whole_sketches_ = make_whole_sketches(policy_);
        if (fusion_.fuses())
          for (std::size_t i = 0; i < entries_.size(); ++i)
            whole_sketches_.insert(i, whole_node(entries_[i].graph));
      }
  }
  /// Sets the fusion's scales to the mean part and whole distances under `d` between
  /// different objects of the database: all pairs of up to `calibration_objects` objects spread
  /// evenly over it (by index), so that the cost stays bounded in a large database. Scales of
  /// 1 when there are fewer than 2 objects or a mean is 0. Deterministic. `add_meshes` and
  /// `merge` call it when the database fuses; a database filled by `add` needs it called.
  /// The part scale is that of the paper's uniform weights, which the file records; under
  /// other `weights()` the one `applied_fusion()` holds is measured under them too.
  template <class D>
    requires arg_node_distance<D, typename Policy::unary_type, typename Policy::binary_type>
  void calibrate_fusion(const D& d) {
    global_fusion f = fusion_;
    f.part_scale = f.whole_scale = 1;
    if (entries_.size() >= 2) {
      const auto scale = [](double mean) { return mean > 0 && std::isfinite(mean) ? mean : 1.0; };
      f.part_scale = scale(mean_part_distance(d, node_weights{}));
      f.whole_scale =
          scale(detail::off_diagonal_mean(pair_matrix(calibration_pick(), whole_cost(d))));
    }
    fusion_ = f;
    apply_weights_to_fusion(d);
  }
  void calibrate_fusion() { calibrate_fusion(policy_ground_distance(policy_)); }
  /// The objects `calibrate_fusion` measures at most.
  static constexpr std::size_t calibration_objects = 400;

  /// The node weights of the EMD (matching/weighted_arg_distance.hpp): uniform (the paper's), the
  /// default, or from the parts' areas. Not recorded in the file: chosen per query or
  /// evaluation.
  const node_weights& weights() const { return weights_; }
  /// Sets the node weights; throws `invalid_argument` naming an object without area shares
  /// (`arg::area`: a database file before version 7) when `w` needs them, and then changes
  /// nothing. When the database fuses, measures the part scale of `applied_fusion()` under
  /// `w` (as `calibrate_fusion` does, with the policy's ground distance).
  void set_weights(const node_weights& w) {
    if (w == weights_) return;
    if (!w.uniform())
      for (const auto& e : entries_) check_area(e.name, e.graph, w);
    weights_ = w;
    apply_weights_to_fusion(policy_ground_distance(policy_));
  }
  /// The fusion `distance` applies: `fusion()`, its part scale measured under `weights()`
  /// when they are not uniform (the part distances of other weights have another mean).
  const global_fusion& applied_fusion() const { return applied_fusion_; }

  /// The ARG of a mesh as the database builds its objects' (`object_arg` with its segmentation
  /// and attributes, and the whole attributes when it fuses): what `query` takes.
  arg_type describe(const topology& t) const {
    return object_arg(t, segmentation_, policy_, fusion_.fuses());
  }

  /// The distance of the ARGs `g` and `h` under the ground distance `d`: their EMD under the
  /// database's `weights()`, fused with the ground distance of their whole attributes when the
  /// database fuses (`applied_fusion()`; then both must have them). `ws`, an EMD workspace,
  /// is reused from call to call.
  template <class D>
    requires arg_node_distance<D, typename Policy::unary_type, typename Policy::binary_type>
  double distance(const arg_type& g, const arg_type& h, const D& d,
                  weighted_arg_workspace<>& ws) const {
    const double parts = weighted_arg_distance(g, h, d, weights_, ws).distance;
    if (!fusion_.fuses()) return parts;
    return applied_fusion_(parts, d.core_cost(g.whole.at(0), h.whole.at(0)));
  }
  std::size_t size() const { return entries_.size(); }
  std::span<const entry> entries() const { return entries_; }
  const entry& operator[](std::size_t i) const { return entries_[i]; }
  std::span<const skipped_mesh> skipped() const { return skipped_; }

  /// How the meshes were made valid before segmentation, as the caller says (the tool: its
  /// repair options, cgal/repair.hpp); recorded in the file, empty by default.
  const std::string& repair_parameters() const { return repair_parameters_; }
  void set_repair_parameters(std::string p) { repair_parameters_ = std::move(p); }
  /// The labels file the objects were indexed from (its absolute path), where pictures of the
  /// answers find their meshes (`read_labels` resolves the names); empty when unknown.
  const std::filesystem::path& labels_file() const { return labels_file_; }
  void set_labels_file(std::filesystem::path p) { labels_file_ = std::move(p); }

  /// True when an object or a skipped mesh is called `name`.
  bool contains(const std::string& name) const { return names_.contains(name); }

  /// The fingerprint of the mesh file of the object or skipped mesh `name`, when recorded
  /// (`add_meshes` records it; files before version 8 did not).
  std::optional<mesh_fingerprint> fingerprint(const std::string& name) const {
    const auto it = fingerprints_.find(name);
    return it == fingerprints_.end() ? std::nullopt : std::optional(it->second);
  }
  /// Records the fingerprint of the mesh file of `name`; `invalid_argument` when absent.
  void set_fingerprint(const std::string& name, const mesh_fingerprint& f) {
    if (!contains(name))
      throw invalid_argument("database: no object or skipped mesh called \"" + name + "\"");
    fingerprints_[name] = f;
  }

  /// Removes the objects and skipped meshes named `names` and their fingerprints, the
  /// sketches rebuilt once; returns how many of the names were present.
  std::size_t remove(std::span<const std::string> names) {
    std::set<std::string, std::less<>> gone;
    for (const auto& name : names)
      if (names_.erase(name)) {
        fingerprints_.erase(name);
        gone.insert(name);
      }
    std::erase_if(skipped_, [&](const skipped_mesh& s) { return gone.contains(s.name); });
    if (std::erase_if(entries_, [&](const entry& e) { return gone.contains(e.name); }) == 0)
      return gone.size();
    if constexpr (prunes) {
      sketches_ = make_sketches(policy_);
      whole_sketches_ = make_whole_sketches(policy_);
      for (std::size_t i = 0; i < entries_.size(); ++i) {
        sketches_.insert(i, entries_[i].graph);
        if (fusion_.fuses()) whole_sketches_.insert(i, whole_node(entries_[i].graph));
      }
    }
    return gone.size();
  }
  /// Removes the object or skipped mesh `name` and its fingerprint; false when absent.
  bool remove(const std::string& name) { return remove(std::span(&name, 1)) == 1; }

  /// Adds an indexed object; throws `invalid_argument` when its name is present, when the
  /// database fuses and its ARG has no whole attributes, or when its `weights()` need area
  /// shares and it has none (then nothing is added).
  void add(entry e) {
    if (fusion_.fuses()) check_whole(e.name, e.graph);
    check_area(e.name, e.graph, weights_);
    claim(e.name);
    const auto at = std::upper_bound(entries_.begin(), entries_.end(), e, entry_before);
    if constexpr (prunes) {
      const auto i = static_cast<std::size_t>(at - entries_.begin());
      sketches_.insert(i, e.graph);
      if (fusion_.fuses()) whole_sketches_.insert(i, whole_node(e.graph));
    }
    entries_.insert(at, std::move(e));
  }

  /// Records a mesh that could not be indexed; throws `invalid_argument` when its name is present.
  void add_skipped(skipped_mesh s) {
    claim(s.name);
    const auto at = std::upper_bound(skipped_.begin(), skipped_.end(), s, skipped_before);
    skipped_.insert(at, std::move(s));
  }

  /// Indexes the meshes of `items` whose name is not present: `read(path)` gives the validated
  /// `topology` (e.g. `read_topology`, cgal/io.hpp), then `object_arg` with the database's
  /// segmentation and attributes. Item i has ordinal
  /// `first_ordinal + i` unless `ordinals` gives one per item. Parallel over meshes (oneTBB,
  /// the ambient thread limit); the database changes only on the calling thread, between
  /// batches. A failing mesh (any exception) is skipped with its message as the reason.
  /// Each mesh's file fingerprint (`fingerprint_file`) is recorded. A name already present is
  /// computed again, replacing what was recorded (`build_report::changed`), when its class
  /// differs or its file's fingerprint differs from the recorded one; otherwise, and when its
  /// file cannot be read now (an object is never lost to a missing disk), it is not computed.
  template <class Read>
    requires std::invocable<const Read&, const std::filesystem::path&>
  build_report add_meshes(std::span<const labelled_mesh> items, const Read& read,
                          const build_options& options = {},
                          std::span<const std::uint64_t> ordinals = {}) {
    if (!ordinals.empty() && ordinals.size() != items.size())
      throw invalid_argument("database::add_meshes: " + std::to_string(ordinals.size()) +
                             " ordinals for " + std::to_string(items.size()) + " meshes");
    build_report report;
    report.requested = items.size();
    std::vector<std::size_t> todo;
    std::map<std::string, std::size_t> seen;
    for (std::size_t i = 0; i < items.size(); ++i)
      if (!seen.emplace(items[i].name, i).second)
        throw invalid_argument("database::add_meshes: \"" + items[i].name +
                               "\" is listed twice");
    std::map<std::string, const std::string*> recorded;  // the class of each name present
    for (const auto& e : entries_) recorded.emplace(e.name, &e.label);
    for (const auto& s : skipped_) recorded.emplace(s.name, &s.label);
    std::vector<std::optional<mesh_fingerprint>> files(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      const labelled_mesh& item = items[i];
      files[i] = fingerprint_file(item.path);
      const std::uint64_t ordinal = ordinals.empty() ? i : ordinals[i];
      if (const auto it = recorded.find(item.name); it != recorded.end()) {
        const auto was = fingerprint(item.name);
        std::string why;
        if (*it->second != item.label)
          why = "its class changed (" + *it->second + ", now " + item.label + ")";
        else if (was && files[i] && *was != *files[i])
          why = "its mesh file changed (" + std::to_string(was->size) + " bytes, now " +
                std::to_string(files[i]->size) +
                (was->size == files[i]->size ? ", another content" : "") + ")";
        if (why.empty()) {
          ++report.already_present;
          for (const auto& s : skipped_)
            if (s.name == item.name) report.skipped_before.push_back(s);
          continue;
        }
        report.changed.push_back({item.name, item.label, ordinal, std::move(why)});
      }
      todo.push_back(i);
    }
    recorded.clear();  // its pointers are into what remove() erases
    std::vector<std::string> changed_names;
    for (const auto& c : report.changed) changed_names.push_back(c.name);
    remove(changed_names);
    const std::size_t batch = std::max<std::size_t>(1, options.save_every);
    std::atomic<std::size_t> done{0};
    struct outcome {
      arg_type graph;
      std::string error;
      bool ok = false;
      bool run = false;  // not started: the build was stopped
    };
    std::atomic<bool> stopping{false};
    for (std::size_t start = 0; start < todo.size(); start += batch) {
      const std::size_t stop = std::min(todo.size(), start + batch);
      std::vector<outcome> results(stop - start);
      tbb::parallel_for(tbb::blocked_range<std::size_t>(start, stop, 1), [&](const auto& r) {
        for (std::size_t k = r.begin(); k != r.end(); ++k) {
          auto& o = results[k - start];
          if (stopping || (options.stop && options.stop())) {
            stopping = true;
            continue;
          }
          o.run = true;
          try {
            o.graph = describe(read(items[todo[k]].path));
            o.ok = true;
          } catch (const std::bad_alloc&) {
            o.error = "out of memory reading or segmenting the mesh (std::bad_alloc)";
          } catch (const std::exception& e) {
            o.error = e.what();
          } catch (...) {
            o.error = "an exception of unknown type reading or segmenting the mesh";
          }
          const std::size_t d = ++done;
          if (options.on_progress) options.on_progress(d, todo.size());
        }
      });
      for (std::size_t k = start; k < stop; ++k) {
        const std::size_t i = todo[k];
        const std::uint64_t ordinal = ordinals.empty() ? i : ordinals[i];
        auto& o = results[k - start];
        if (!o.run) continue;
        if (o.ok) {
          add({items[i].name, items[i].label, ordinal, std::move(o.graph)});
          ++report.indexed;
        } else {
          skipped_mesh s{items[i].name, items[i].label, ordinal, std::move(o.error)};
          report.skipped.push_back(s);
          add_skipped(std::move(s));
        }
        fingerprints_[items[i].name] = files[i].value_or(unreadable_file);
      }
      const bool last = stopping || stop == todo.size();
      if (last && fusion_.fuses() && report.indexed > 0) calibrate_fusion();
      if (options.on_batch) options.on_batch();
      if (stopping) {
        report.stopped = true;
        break;
      }
    }
    return report;
  }

  /// The `k` objects nearest to `g` (all when k >= size()), best first, ties by index, by
  /// `distance` under the ground distance `d` (an `arg_node_distance`; default:
  /// `policy_ground_distance(policy())`). When the database fuses, `g` must have whole
  /// attributes (`describe` gives them), and under `weights()` from areas its area shares:
  /// otherwise `invalid_argument`.
  /// Parallel scan. When the policy gives `sketch_blocks()` (`sketched_policy`: CRSP and the
  /// default crsp+profile), `d` is the paper's ground distance with the policy's norm and the
  /// weights are uniform (the sketches bound that EMD only: other weights match every object),
  /// the scan first bounds every distance from below by the objects' sketches
  /// (retrieval/block_sketch.hpp) and matches in full only the objects whose bound does not exceed
  /// the k-th best distance found so far, in increasing order of their bounds: the same answers,
  /// to the bit, as matching all. `stats`, if given, receives how many were matched.
  template <class D>
    requires arg_node_distance<D, typename Policy::unary_type, typename Policy::binary_type>
  std::vector<match> query(const arg_type& g, std::size_t k, const D& d,
                           query_stats* stats = nullptr) const {
    if (fusion_.fuses()) check_whole("the query", g);
    check_area("the query", g, weights_);
    k = std::min(k, entries_.size());
    if (stats) *stats = {entries_.size(), k == 0 ? 0 : entries_.size()};
    if (k == 0) return {};
    if constexpr (prunes && detail::sketch_bounds<D, sketch_norm>) {
      // The sketches hold their delete norms against the policy's u_delete.
      const auto del = policy_.delete_unary();
      const auto ours = detail::attribute_values(del);
      const auto theirs = d.delete_values(ours.size());
      if (k < entries_.size() && weights_.uniform() && std::ranges::equal(ours, theirs))
        return pruned_query(g, k, d, stats);
    }
    std::vector<match> all(entries_.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i].index = i;
    matches(g, d, all);
    keep_nearest(all, k);
    return all;
  }

  std::vector<match> query(const arg_type& g, std::size_t k, query_stats* stats = nullptr) const {
    return query(g, k, policy_ground_distance(policy_), stats);
  }

  /// The n x n matrix of `distance`s between all objects (n = size()), symmetric with a zero
  /// diagonal: each pair i < j is solved once, in parallel over rows; under the ground distance
  /// `d` (an `arg_node_distance`; default: `policy_ground_distance(policy())`).
  template <class D>
    requires arg_node_distance<D, typename Policy::unary_type, typename Policy::binary_type>
  Eigen::MatrixXd distance_matrix(const D& d) const {
    return pair_matrix(all_objects(), [&](const arg_type& g, const arg_type& h, auto& ws) {
      return distance(g, h, d, ws);
    });
  }

  Eigen::MatrixXd distance_matrix() const {
    return distance_matrix(policy_ground_distance(policy_));
  }

  /// `distance_matrix(d)(i, j)` to the bit, without the matrix: the pair solved as the matrix
  /// solves it (the object of the lower index first), 0 when i == j. Throws `invalid_argument`
  /// for an index out of range.
  template <class D>
    requires arg_node_distance<D, typename Policy::unary_type, typename Policy::binary_type>
  double distance(std::size_t i, std::size_t j, const D& d) const {
    if (i >= size() || j >= size())
      throw invalid_argument("database::distance: object " + std::to_string(std::max(i, j)) +
                             " of a database of " + std::to_string(size()));
    if (i == j) return 0;
    weighted_arg_workspace<> ws;
    return distance(entries_[std::min(i, j)].graph, entries_[std::max(i, j)].graph, d, ws);
  }

  /// The n x n matrix of the global distances of `distance`'s fusion: the core costs under `d`
  /// of the objects' whole attributes, with a zero diagonal. Throws `invalid_argument` when an
  /// object has none. `fusion()` of `distance_matrix` with the weight 0 and this matrix is
  /// `distance_matrix`, to the bit: the parts and the global distances of any weight.
  template <class D>
    requires arg_node_distance<D, typename Policy::unary_type, typename Policy::binary_type>
  Eigen::MatrixXd whole_distance_matrix(const D& d) const {
    for (const auto& e : entries_) check_whole(e.name, e.graph);
    return pair_matrix(all_objects(), whole_cost(d));
  }

  /// The class labels of the objects, in index order (for `evaluate_retrieval`).
  std::vector<std::string> labels() const {
    std::vector<std::string> out;
    out.reserve(entries_.size());
    for (const auto& e : entries_) out.push_back(e.label);
    return out;
  }

 private:
  using sketch_norm = policy_norm_t<Policy>;
  static constexpr bool prunes =
      sketched_policy<Policy> && (std::same_as<sketch_norm, norm::l1> ||
                                  std::same_as<sketch_norm, norm::l2>);
  // The sketches' index (a placeholder, empty, when the policy has none); the binary values it
  // compares: all of a fixed-size type, none of a vector (of unknown size: leaving them out
  // lowers the bounds, which stay bounds).
  using sketch_type = sketch_index<std::conditional_t<prunes, sketch_norm, norm::l1>>;
  static constexpr std::size_t binary_values = [] {
    using B = typename Policy::binary_type;
    if constexpr (detail::is_double_array<B>) return std::tuple_size_v<B>;
    return std::size_t{0};
  }();
  static sketch_type make_sketches(const Policy& policy) {
    if constexpr (prunes) {
      const auto del = policy.delete_unary();
      return sketch_type(block_sketch<sketch_norm>(policy.sketch_blocks()),
                         detail::attribute_values(del), binary_values);
    } else {
      return {};
    }
  }
  // The sketches of the whole attributes (a core only, so no delete node): blocks of the
  // policy's `whole_sketch_blocks` when it has them (whole_attribute_policy).
  static sketch_type make_whole_sketches(const Policy& policy) {
    if constexpr (!prunes) {
      return {};
    } else if constexpr (requires { policy.whole_sketch_blocks(); }) {
      return sketch_type(block_sketch<sketch_norm>(policy.whole_sketch_blocks()), {}, binary_values);
    } else {
      return make_sketches(policy);
    }
  }

  // The full distance from `g` to the object of each `m[i].index`, i >= from, in parallel.
  template <class D>
  void matches(const arg_type& g, const D& d, std::vector<match>& m, std::size_t from = 0) const {
    tbb::enumerable_thread_specific<weighted_arg_workspace<>> workspaces;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(from, m.size(), 64), [&](const auto& r) {
      auto& ws = workspaces.local();
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        // The nodes of each object are an allocation of their own (prefetch.hpp).
        if (i + detail::prefetch_ahead < r.end()) {
          const arg_type& next = entries_[m[i + detail::prefetch_ahead].index].graph;
          detail::prefetch(std::span(next.unary));
          detail::prefetch(std::span(next.binary));
        }
        m[i].distance = distance(g, entries_[m[i].index].graph, d, ws);
      }
    });
  }

  // The symmetric matrix, zero diagonal, of cost(g, h, ws) over the pairs of `objects` (indices
  // into entries_), each pair i < j once, in parallel over rows; every entry in its own slot,
  // so the same at any thread count.
  template <class Cost>
  Eigen::MatrixXd pair_matrix(std::span<const std::size_t> objects, const Cost& cost) const {
    const auto n = static_cast<Eigen::Index>(objects.size());
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
    tbb::enumerable_thread_specific<weighted_arg_workspace<>> workspaces;
    tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, n, 1), [&](const auto& r) {
      auto& ws = workspaces.local();
      for (Eigen::Index i = r.begin(); i != r.end(); ++i)
        for (Eigen::Index j = i + 1; j < n; ++j) {
          const double x = cost(entries_[objects[static_cast<std::size_t>(i)]].graph,
                                entries_[objects[static_cast<std::size_t>(j)]].graph, ws);
          m(i, j) = x;
          m(j, i) = x;
        }
    });
    return m;
  }
  std::vector<std::size_t> all_objects() const {
    std::vector<std::size_t> out(entries_.size());
    std::iota(out.begin(), out.end(), std::size_t{0});
    return out;
  }
  // The two terms of `distance`: the parts' EMD under node weights `w`, and the core cost of
  // the whole attributes (0 when either has none, as `calibrate_fusion` may meet before the
  // database fuses).
  template <class D>
  static auto parts_cost(const D& d, const node_weights& w) {
    return [&d, &w](const arg_type& g, const arg_type& h, weighted_arg_workspace<>& ws) {
      return weighted_arg_distance(g, h, d, w, ws).distance;
    };
  }
  template <class D>
  static auto whole_cost(const D& d) {
    return [&d](const arg_type& g, const arg_type& h, weighted_arg_workspace<>&) {
      return g.whole.empty() || h.whole.empty() ? 0.0 : d.core_cost(g.whole[0], h.whole[0]);
    };
  }

  // The objects calibrate_fusion measures: up to calibration_objects spread evenly by index.
  std::vector<std::size_t> calibration_pick() const {
    const std::size_t n = entries_.size(), m = std::min(n, calibration_objects);
    std::vector<std::size_t> pick(m);
    for (std::size_t i = 0; i < m; ++i) pick[i] = i * n / m;
    return pick;
  }
  // The mean part distance under `d` and node weights `w` between different objects of
  // calibration_pick() (at least 2).
  template <class D>
  double mean_part_distance(const D& d, const node_weights& w) const {
    return detail::off_diagonal_mean(pair_matrix(calibration_pick(), parts_cost(d, w)));
  }
  // applied_fusion_ from fusion_: its part scale measured under d and weights_ when they are
  // not uniform and the database fuses (as calibrate_fusion measures fusion_'s).
  template <class D>
  void apply_weights_to_fusion(const D& d) {
    applied_fusion_ = fusion_;
    if (weights_.uniform() || !fusion_.fuses() || entries_.size() < 2) return;
    const double mean = mean_part_distance(d, weights_);
    if (mean > 0 && std::isfinite(mean)) applied_fusion_.part_scale = mean;
  }

  // query() with the sketches' lower bounds (see there); 0 < k < size().
  template <class D>
  std::vector<match> pruned_query(const arg_type& g, std::size_t k, const D& d,
                                  query_stats* stats) const {
    const std::size_t n = entries_.size();
    // t: the k-th best distance matched so far. A bound above it rules its object out; the
    // margin covers the rounding of sums taken in another order than the full norm's.
    double t = std::numeric_limits<double>::infinity();
    std::vector<double> bound(n);
    const auto ruled_out = [&](std::size_t i) {
      return bound[i] > t + 1e-9 * std::max(1.0, std::abs(t));
    };
    std::vector<match> found;  // matched in full
    const auto match_more = [&](std::span<const std::size_t> objects) {
      const std::size_t from = found.size();
      for (std::size_t i : objects) found.push_back({i, 0});
      matches(g, d, found, from);
      std::vector<match> best = found;
      keep_nearest(best, k);
      if (best.size() == k) t = best.back().distance;
    };
    const auto by_bound = [&](std::size_t a, std::size_t b) {
      return bound[a] < bound[b] || (bound[a] == bound[b] && a < b);
    };
    // Objects matched at a time (in parallel): a few per core in a large database, fewer in a
    // small one, where each round's t rules out more of the rest.
    const std::size_t chunk = std::clamp<std::size_t>(n / 256, 16, 128);
    sketches_.bounds(g, d, bound);
    if (fusion_.fuses()) {
      // The fusion grows with both distances, so the fusion of their bounds is a bound.
      std::vector<double> whole(n);
      whole_sketches_.bounds(whole_node(g), d, whole);
      for (std::size_t i = 0; i < n; ++i) bound[i] = applied_fusion_(bound[i], whole[i]);
    }
    // The first objects by bound set t; then the others whose bound is within t, in order of
    // their bounds, a chunk at a time, as t falls.
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    const std::size_t first = std::min(n, std::max(k, chunk));
    std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(first - 1),
                     order.end(), by_bound);
    match_more({order.data(), first});
    std::vector<std::size_t> left;
    for (std::size_t j = first; j < order.size(); ++j)
      if (!ruled_out(order[j])) left.push_back(order[j]);
    std::sort(left.begin(), left.end(), by_bound);
    for (std::size_t at = 0; at < left.size() && !ruled_out(left[at]); at += chunk)
      match_more({left.data() + at, std::min(chunk, left.size() - at)});
    if (stats) stats->matched = found.size();
    keep_nearest(found, k);
    return found;
  }

  static bool entry_before(const entry& a, const entry& b) {
    return a.ordinal < b.ordinal || (a.ordinal == b.ordinal && a.name < b.name);
  }
  static bool skipped_before(const skipped_mesh& a, const skipped_mesh& b) {
    return a.ordinal < b.ordinal || (a.ordinal == b.ordinal && a.name < b.name);
  }
  // Throws `invalid_argument` unless `g`, of the object `what`, has its whole attributes.
  static void check_whole(const std::string& what, const arg_type& g) {
    if (g.whole.size() != 1)
      throw invalid_argument("database: " + what +
                             " has no whole-object attributes (arg::whole), which a database "
                             "that fuses compares (object_arg with whole, database::describe)");
  }
  // Throws `invalid_argument` unless `g`, of the object `what`, has the area shares that the
  // node weights `w` need (none for uniform weights).
  static void check_area(const std::string& what, const arg_type& g, const node_weights& w) {
    if (!w.uniform() && g.area.size() != g.node_count())
      throw invalid_argument("database: " + what +
                             " has no area shares of its parts (arg::area, recorded from "
                             "database files of version 7), which node weights \"" + w.name() +
                             "\" need; re-index it with this arges");
  }
  // The one-node ARG of g's whole attributes, its core: its bound bounds their core cost.
  static arg_type whole_node(const arg_type& g) {
    return {{g.whole.at(0)}, {typename Policy::binary_type{}}, {}, {}};
  }
  void claim(const std::string& name) {
    if (!names_.emplace(name).second)
      throw invalid_argument("database: an object called \"" + name + "\" is already present");
  }

  Policy policy_;
  Segmentation segmentation_;
  global_fusion fusion_;
  node_weights weights_;
  global_fusion applied_fusion_ = fusion_;  // fusion_, its part scale under weights_
  std::vector<entry> entries_;
  sketch_type sketches_;  // the objects' sketches, in entries_' order (when the policy prunes)
  sketch_type whole_sketches_;  // those of their whole attributes (whole_node), when it fuses
  std::vector<skipped_mesh> skipped_;
  std::set<std::string> names_;
  std::map<std::string, mesh_fingerprint> fingerprints_;  // of the names present, when known
  std::string repair_parameters_;
  std::filesystem::path labels_file_;
};

/// Joins databases of the same policies (the shards of `arges index --shard`): their objects and
/// skipped meshes, kept in (ordinal, name) order. An object present in two of them with the same
/// class and ARG (and mesh fingerprint, where both have one) is kept once; with different ones
/// it is an `invalid_argument` naming it. A name
/// indexed in one and skipped in another keeps the indexed object. Objects with area shares
/// (`arg::area`, files from version 7) and objects without (older files) do not mix: an
/// `invalid_argument` naming one of each, as node weights from areas could not rank the join.
/// `merge<P>(parts)` or `merge<P, S>(parts)`: the policies are named, so a vector converts.
template <attribute_policy P, segmentation_policy S = default_segmentation>
database<P, S> merge(std::type_identity_t<std::span<const database<P, S>>> parts) {
  if (parts.empty()) throw invalid_argument("merge: no database to merge");
  database<P, S> out(parts.front().policy(), parts.front().segmentation(),
                     parts.front().fusion());
  for (const auto& db : parts)
    if (db.fusion().weight != out.fusion().weight)
      throw invalid_argument("merge: databases of different fusion weights (" +
                             shortest_text(out.fusion().weight) + ", " +
                             shortest_text(db.fusion().weight) + ")");
  out.set_repair_parameters(parts.front().repair_parameters());
  // Shards of one labels file share it; of several, the first one's is kept.
  out.set_labels_file(parts.front().labels_file());
  for (const auto& db : parts)
    if (db.repair_parameters() != out.repair_parameters())
      throw invalid_argument("merge: databases of different repair parameters (\"" +
                             out.repair_parameters() + "\", \"" + db.repair_parameters() + "\")");
  std::map<std::string, const typename database<P, S>::entry*> indexed;
  const typename database<P, S>::entry* with_area = nullptr;
  const typename database<P, S>::entry* without_area = nullptr;
  for (const auto& db : parts)
    for (const auto& e : db.entries()) {
      (e.graph.area.empty() ? without_area : with_area) = &e;
      if (with_area && without_area)
        throw invalid_argument("merge: \"" + with_area->name + "\" has the area shares of its " +
                               "parts and \"" + without_area->name + "\" none (a database " +
                               "file before version 7): re-index the older one");
      const auto [at, fresh] = indexed.emplace(e.name, &e);
      if (fresh) {
        out.add(e);
      } else if (at->second->label != e.label || !(at->second->graph == e.graph)) {
        throw invalid_argument("merge: \"" + e.name +
                               "\" is in two databases with different classes or ARGs");
      }
      if (const auto f = db.fingerprint(e.name)) {
        if (const auto g = out.fingerprint(e.name); g && *g != *f)
          throw invalid_argument("merge: \"" + e.name +
                                 "\" is in two databases from different mesh files");
        out.set_fingerprint(e.name, *f);
      }
    }
  for (const auto& db : parts)
    for (const auto& s : db.skipped())
      if (!out.contains(s.name)) {
        out.add_skipped(s);
        if (const auto f = db.fingerprint(s.name)) out.set_fingerprint(s.name, *f);
      }
  if (out.fusion().fuses()) out.calibrate_fusion();  // the scales of the joined objects
  return out;
}

}  // namespace arges
