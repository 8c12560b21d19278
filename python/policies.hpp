// python/policies.hpp: the attribute and segmentation policies chosen by name at run time from
// the library's registry (arges/cgal/policies.hpp, which the `arges` tool asks too: the same
// names, parameters and checks), behind
// two interfaces the bindings hold: `any_arg` (an ARG with its attribute policy) and
// `any_database` (a `database<P, S>` of any of the tool's policy pairs). A database file written
// by one is read by the other.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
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
    if (g.attributes() != P::name || g.parameters() != db_.policy().parameters())
      throw invalid_argument("a query ARG of the attributes " + g.attributes() + " (" +
                             g.parameters() + ") against a database of " + std::string(P::name) +
                             " (" + db_.policy().parameters() + ")");
    const auto& arg = static_cast<const arg_of<P>&>(g).graph();  // same name: same type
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

 private:
  database<P, S> db_;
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
