// python/policies.hpp: the attribute and segmentation policies chosen by name at run time from
// the library's registry (arges/cgal/policies.hpp, which the `arges` tool asks too: the same
// names, parameters and checks), behind
// two interfaces the bindings hold: `any_arg` (an ARG with its attribute policy) and
// `any_database` (a `database<P, S>` of any of the tool's policy pairs). A database file written
// by one is read by the other.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "arges/cgal/io.hpp"
#include "arges/cgal/policies.hpp"
#include "arges/cgal/repair.hpp"
#include "arges/matching/correspondence.hpp"
#include "arges/retrieval/database.hpp"
#include "arges/retrieval/database_file.hpp"
#include "options.hpp"

namespace arges::python {

/// An ARG and the attribute policy that built it (the ground distance comes from the policy).
class any_arg {
 public:
  virtual ~any_arg() = default;
  /// The policy's name and `parameters()`: two ARGs compare only when both are equal.
  virtual std::string attributes() const = 0;
  virtual std::string parameters() const = 0;
  virtual std::size_t node_count() const = 0;
  /// Node i's unary attributes, and the binary ones of its edge to the core (empty for the core
  /// and for a policy without binary attributes).
  virtual std::vector<std::vector<double>> unary() const = 0;
  virtual std::vector<std::vector<double>> binary() const = 0;
  /// The EMD to `other` under the policy's ground distance with the amplifier `amplifier` and
  /// the node weights `weights` (matching/weighted_arg_distance.hpp), and its part pairs
  /// (`correspond`, uniform weights only) when `pairs`.
  virtual std::pair<double, std::optional<correspondence>> distance(
      const any_arg& other, bool pairs, const std::string& amplifier,
      const node_weights& weights) const = 0;
  virtual bool equals(const any_arg& other) const = 0;
  /// The graph as a database file stores it (graph/arg.hpp `write`): what pickles it.
  virtual std::string bytes() const = 0;

 protected:
  void check_same(const any_arg& other) const {
    if (attributes() != other.attributes() || parameters() != other.parameters())
      throw invalid_argument("ARGs of different attributes: " + attributes() + " (" +
                             parameters() + ") and " + other.attributes() + " (" +
                             other.parameters() + ")");
  }
};

template <attribute_policy P>
class arg_of final : public any_arg {
 public:
  using graph_type = arg<typename P::unary_type, typename P::binary_type>;
  arg_of(P policy, graph_type g) : policy_(std::move(policy)), g_(std::move(g)) {}

  std::string attributes() const override { return std::string(P::name); }
  std::string parameters() const override { return policy_.parameters(); }
  std::size_t node_count() const override { return g_.node_count(); }
  const graph_type& graph() const { return g_; }
  std::vector<std::vector<double>> unary() const override { return values(g_.unary); }
  std::vector<std::vector<double>> binary() const override {
    if constexpr (std::is_same_v<typename P::binary_type, no_binary>)
      return std::vector<std::vector<double>>(g_.node_count());
    else
      return values(g_.binary);
  }
  std::pair<double, std::optional<correspondence>> distance(
      const any_arg& other, bool pairs, const std::string& amplifier,
      const node_weights& weights) const override {
    check_same(other);
    if (pairs && !weights.uniform())
      throw invalid_argument("distance: the correspondence is that of uniform node weights, not " +
                             weights.name());
    const auto& h = static_cast<const arg_of&>(other).g_;  // same name: same type
    std::pair<double, std::optional<correspondence>> out;
    arges::with_amplifier(amplifier, [&]<class A>(A) {
      const auto d = policy_ground_distance<A>(policy_);
      const emd_result r = weighted_arg_distance(g_, h, d, weights);
      out.first = r.distance;
      if (pairs) out.second = correspond(g_, h, d, r);
      return 0;
    });
    return out;
  }
  std::string bytes() const override {
    std::ostringstream out;
    write(out, g_);
    return std::move(out).str();
  }
  bool equals(const any_arg& other) const override {
    return attributes() == other.attributes() && parameters() == other.parameters() &&
           g_ == static_cast<const arg_of&>(other).g_;
  }

 private:
  template <class T>
  static std::vector<std::vector<double>> values(const std::vector<T>& attrs) {
    std::vector<std::vector<double>> out;
    for (const T& a : attrs) out.emplace_back(a.begin(), a.end());
    return out;
  }
  P policy_;
  graph_type g_;
};

/// The ARG of `labels` on `t` with the policy `policy`.
template <attribute_policy P>
std::unique_ptr<any_arg> build_any_arg(const topology& t, std::span<const int> labels,
                                       const P& policy) {
  return std::make_unique<arg_of<P>>(policy, build_arg(t, labels, policy));
}

/// The ARG of `bytes()` of an ARG of the policy `attributes` with `parameters` (checked as a
/// database file's are); `format_error` for bytes that are not one graph of that policy.
inline std::shared_ptr<any_arg> read_any_arg(const std::string& attributes,
                                             const std::string& parameters,
                                             const std::string& bytes) {
  return with_attributes_type(attributes, [&]<class P>(std::type_identity<P>) {
    typename arg_of<P>::graph_type g;
    std::istringstream in(bytes);
    read(in, g);
    if (!in || in.peek() != std::char_traits<char>::eof())
      throw format_error("a pickled ARG of " + attributes + ": " + std::to_string(bytes.size()) +
                         " bytes that are not one graph");
    return std::shared_ptr<any_arg>(
        std::make_shared<arg_of<P>>(P::from_parameters(parameters), std::move(g)));
  });
}

/// The segmentation named `method` with the keyword arguments `options` set on the options it
/// declares (options.hpp); a keyword it does not declare is refused, naming the method that
/// does, if any.
inline std::function<segmentation(const topology&)> pipeline_from(const std::string& method,
                                                                  const keyword_options& options,
                                                                  const char* who) {
  return with_segmentation_type(method, [&]<class S>(std::type_identity<S>) {
    S s;
    refuse_left(set_policy_options(s, options, who), who, method);
    return std::function<segmentation(const topology&)>(s);
  });
}

/// The attribute policy P with the keyword arguments `options` set on it, checked as
/// `from_parameters` checks a recorded one (crsp: grid >= bandwidth).
template <class P>
P attributes_from(const keyword_options& options, const char* who) {
  P p;
  refuse_left(set_policy_options(p, options, who), who);
  return P::from_parameters(p.parameters());
}

/// A mesh file as the tool's index reads it: validated with `strict`, else repaired with
/// `options` (what changed is not printed: the tool's report on stderr is left out).
inline topology read_for_index(const std::filesystem::path& path, bool strict,
                               const repair_options& options) {
  if (strict) return read_topology(path);
  return std::move(read_repaired(path, options).topo);
}

/// A database of any of the tool's policy pairs.
class any_database {
 public:
  virtual ~any_database() = default;
  /// The policies' names and parameters and the repair parameters, as the file records them.
  virtual database_header header() const = 0;
  virtual std::size_t size() const = 0;
  virtual std::vector<std::string> names() const = 0;
  virtual std::vector<std::string> labels() const = 0;
  virtual std::vector<skipped_mesh> skipped() const = 0;
  virtual std::unique_ptr<any_arg> graph(std::size_t i) const = 0;
  virtual void save(const std::filesystem::path& file) const = 0;
  /// `add_meshes` over `items` (ordinal: the position in `ordinals`), each mesh read as the
  /// tool reads it with the database's repair parameters; `labels_file`, the file the items
  /// come from (empty: none), is recorded as the tool records it, when none is.
  virtual build_report index(std::span<const labelled_mesh> items,
                             std::span<const std::uint64_t> ordinals,
                             const std::filesystem::path& labels_file,
                             const build_options& options) = 0;
  /// The ARG of `t` as the database builds its objects' (its segmentation and attributes).
  virtual std::unique_ptr<any_arg> describe(const topology& t) const = 0;
  /// `query` and `distance_matrix` under the node weights `weights`, which the database keeps
  /// until the next call (`database::set_weights`: measured again only when they change).
  virtual std::vector<match> query(const any_arg& g, std::size_t k, const std::string& amplifier,
                                   const node_weights& weights) = 0;
  virtual Eigen::MatrixXd distance_matrix(const std::string& amplifier,
                                          const node_weights& weights) = 0;
  /// `merge` of this database with `others` (the same policies and parameters).
  virtual std::unique_ptr<any_database> merged(std::span<const any_database* const> others) const = 0;

  /// A mesh given as arrays made valid as `query` makes its mesh valid (repaired with the
  /// recorded repair options, or validated when "strict"), and a mesh file read as `index`
  /// reads its meshes.
  virtual topology prepare(const eigen_mesh& m) const = 0;
  virtual topology read(const std::filesystem::path& file) const = 0;
  /// Adds the object `name` of class `label` and ARG `g` (of `describe`) with `ordinal` (its
  /// place); `invalid_argument` when the name is present or `g` is not of the database's
  /// attributes. The fusion's scales are measured again at the next `settle`.
  virtual void add(const std::string& name, const std::string& label, const any_arg& g,
                   std::uint64_t ordinal) = 0;
  /// Records a mesh that could not be added, with the reason.
  virtual void add_skipped(const std::string& name, const std::string& label,
                           const std::string& reason, std::uint64_t ordinal) = 0;
  /// The ordinal after every object's and skipped mesh's: an object added with it comes last.
  virtual std::uint64_t next_ordinal() const = 0;
  /// True when an object or a skipped mesh is called `name`.
  virtual bool contains(const std::string& name) const = 0;
  /// The position of the object `name`, if present; its name and class.
  virtual std::optional<std::size_t> find(const std::string& name) const = 0;
  virtual std::pair<std::string, std::string> name_and_label(std::size_t i) const = 0;
  /// Removes the object or skipped mesh `name`; false when absent.
  virtual bool remove(const std::string& name) = 0;
  /// After `add` or `remove`, measures the fusion's scales over the objects as `index` does
  /// after indexing (`database::calibrate_fusion`); nothing otherwise.
  virtual void settle() = 0;
  /// `distance_matrix(amplifier, weights)(i, j)` to the bit (`database::distance`), and the
  /// database's distance of two ARGs of `describe` (fused as the matrix is).
  virtual double distance(std::size_t i, std::size_t j, const std::string& amplifier,
                          const node_weights& weights) = 0;
  virtual double distance(const any_arg& g, const any_arg& h, const std::string& amplifier,
                          const node_weights& weights) = 0;
};

template <attribute_policy P, segmentation_policy S>
class database_of final : public any_database {
 public:
  explicit database_of(database<P, S> db) : db_(std::move(db)) {}

  database_header header() const override {
    database_header h;
    h.version = database_file_version;
    h.policy_name = std::string(P::name);
    h.policy_parameters = db_.policy().parameters();
    h.segmentation_name = std::string(S::name);
    h.segmentation_parameters = db_.segmentation().parameters();
    h.repair_parameters = db_.repair_parameters();
    h.labels_file = db_.labels_file().string();
    h.fusion_parameters = db_.fusion().parameters();
    return h;
  }
  std::size_t size() const override { return db_.size(); }
  std::vector<std::string> names() const override {
    std::vector<std::string> out;
    for (const auto& e : db_.entries()) out.push_back(e.name);
    return out;
  }
  std::vector<std::string> labels() const override { return db_.labels(); }
  std::vector<skipped_mesh> skipped() const override {
    return {db_.skipped().begin(), db_.skipped().end()};
  }
  std::unique_ptr<any_arg> graph(std::size_t i) const override {
    if (i >= db_.size())
      throw invalid_argument("object " + std::to_string(i) + " of a database of " +
                             std::to_string(db_.size()));
    return std::make_unique<arg_of<P>>(db_.policy(), db_[i].graph);
  }
  void save(const std::filesystem::path& file) const override { save_database(db_, file); }

  build_report index(std::span<const labelled_mesh> items,
                     std::span<const std::uint64_t> ordinals,
                     const std::filesystem::path& labels_file,
                     const build_options& options) override {
    if (db_.labels_file().empty() && !labels_file.empty())
      db_.set_labels_file(std::filesystem::absolute(labels_file));
    const std::string& repair = db_.repair_parameters();
    const bool strict = repair == "strict";
    const repair_options opts =
        strict || repair.empty() ? repair_options{} : repair_options::from_parameters(repair);
    return db_.add_meshes(
        items, [&](const std::filesystem::path& p) { return read_for_index(p, strict, opts); },
        options, ordinals);
  }
  std::unique_ptr<any_arg> describe(const topology& t) const override {
    return std::make_unique<arg_of<P>>(db_.policy(), db_.describe(t));
  }
  std::vector<match> query(const any_arg& g, std::size_t k, const std::string& amplifier,
                           const node_weights& weights) override {
    const auto& arg = graph_of(g, "query");
    db_.set_weights(weights);
    std::vector<match> out;
    arges::with_amplifier(amplifier, [&]<class A>(A) {
      out = db_.query(arg, k, policy_ground_distance<A>(db_.policy()));
      return 0;
    });
    return out;
  }
  Eigen::MatrixXd distance_matrix(const std::string& amplifier,
                                  const node_weights& weights) override {
    db_.set_weights(weights);
    Eigen::MatrixXd out;
    arges::with_amplifier(amplifier, [&]<class A>(A) {
      out = db_.distance_matrix(policy_ground_distance<A>(db_.policy()));
      return 0;
    });
    return out;
  }
  std::unique_ptr<any_database> merged(
      std::span<const any_database* const> others) const override {
    std::vector<database<P, S>> parts{db_};
    const database_header h = header();
    for (const any_database* o : others) {
      const database_header oh = o->header();
      if (oh.policy_name != h.policy_name || oh.policy_parameters != h.policy_parameters ||
          oh.segmentation_name != h.segmentation_name ||
          oh.segmentation_parameters != h.segmentation_parameters)
        throw invalid_argument("merge: databases of different policies (" + h.policy_name + ", " +
                               h.segmentation_name + " and " + oh.policy_name + ", " +
                               oh.segmentation_name + ") or parameters");
      parts.push_back(static_cast<const database_of&>(*o).db_);
    }
    return std::make_unique<database_of>(merge<P, S>(parts));
  }

  topology prepare(const eigen_mesh& m) const override {
    const std::string& repair = db_.repair_parameters();
    if (repair == "strict") return make_topology(m);
    return std::move(
        arges::repair(m, repair.empty() ? repair_options{} : repair_options::from_parameters(repair))
            .topo);
  }
  topology read(const std::filesystem::path& file) const override {
    const std::string& repair = db_.repair_parameters();
    const bool strict = repair == "strict";
    return read_for_index(file, strict,
                          strict || repair.empty() ? repair_options{}
                                                   : repair_options::from_parameters(repair));
  }
  void add(const std::string& name, const std::string& label, const any_arg& g,
           std::uint64_t ordinal) override {
    db_.add({name, label, ordinal, graph_of(g, "add")});
    stale_ = true;
  }
  void add_skipped(const std::string& name, const std::string& label, const std::string& reason,
                   std::uint64_t ordinal) override {
    db_.add_skipped({name, label, ordinal, reason});
  }
  std::uint64_t next_ordinal() const override {  // both lists are in the order of ordinals
    std::uint64_t next = 0;
    if (!db_.entries().empty()) next = db_.entries().back().ordinal + 1;
    if (!db_.skipped().empty()) next = std::max(next, db_.skipped().back().ordinal + 1);
    return next;
  }
  bool contains(const std::string& name) const override { return db_.contains(name); }
  std::optional<std::size_t> find(const std::string& name) const override {
    const auto e = db_.entries();
    for (std::size_t i = 0; i < e.size(); ++i)
      if (e[i].name == name) return i;
    return std::nullopt;
  }
  std::pair<std::string, std::string> name_and_label(std::size_t i) const override {
    return {db_[i].name, db_[i].label};
  }
  bool remove(const std::string& name) override {
    const bool removed = db_.remove(name);
    stale_ = stale_ || removed;
    return removed;
  }
  void settle() override {
    if (stale_ && db_.fusion().fuses() && db_.size() > 0) db_.calibrate_fusion();
    stale_ = false;
  }
  double distance(std::size_t i, std::size_t j, const std::string& amplifier,
                  const node_weights& weights) override {
    db_.set_weights(weights);
    return arges::with_amplifier(amplifier, [&]<class A>(A) {
      return db_.distance(i, j, policy_ground_distance<A>(db_.policy()));
    });
  }
  double distance(const any_arg& g, const any_arg& h, const std::string& amplifier,
                  const node_weights& weights) override {
    const auto& a = graph_of(g, "distance");
    const auto& b = graph_of(h, "distance");
    if (db_.fusion().fuses() && (a.whole.empty() || b.whole.empty()))
      throw invalid_argument(
          "distance: the database fuses a global distance, and an ARG without whole "
          "attributes has none: make it with the database's arg_of(), not arges.arg()");
    db_.set_weights(weights);
    weighted_arg_workspace<> ws;
    return arges::with_amplifier(amplifier, [&]<class A>(A) {
      return db_.distance(a, b, policy_ground_distance<A>(db_.policy()), ws);
    });
  }

 private:
  // The graph of `g`, which must be of the database's policy and parameters.
  const typename database<P, S>::arg_type& graph_of(const any_arg& g, const char* who) const {
    if (g.attributes() != P::name || g.parameters() != db_.policy().parameters())
      throw invalid_argument(std::string(who) + ": an ARG of the attributes " + g.attributes() +
                             " (" + g.parameters() + ") and a database of " +
                             std::string(P::name) + " (" + db_.policy().parameters() + ")");
    return static_cast<const arg_of<P>&>(g).graph();  // same name: same type
  }

  database<P, S> db_;
  bool stale_ = false;  // objects added or removed since the fusion's scales were measured
};

/// A new, empty database of the policies and repair of `h` (its names checked by the caller).
inline std::unique_ptr<any_database> make_database(const database_header& h) {
  std::unique_ptr<any_database> out;
  with_recorded_policies("(a new database)", h, [&]<class P, class S>(P policy, S seg) {
    database<P, S> db(std::move(policy), std::move(seg),
                      global_fusion::from_parameters(h.fusion_parameters));
    db.set_repair_parameters(h.repair_parameters);
    out = std::make_unique<database_of<P, S>>(std::move(db));
    return 0;
  });
  return out;
}

/// The database file `file`, read as the tool reads it.
inline std::unique_ptr<any_database> load_any_database(const std::filesystem::path& file) {
  const database_header h = read_database_header(file);
  std::unique_ptr<any_database> out;
  with_recorded_policies(file, h, [&]<class P, class S>(P policy, S seg) {
    out = std::make_unique<database_of<P, S>>(load_database<P, S>(file, policy, seg));
    return 0;
  });
  return out;
}

}  // namespace arges::python
