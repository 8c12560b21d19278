// Tests of the retrieval database (arges/retrieval/database.hpp), its file
// (retrieval/database_file.hpp) and the labels files (retrieval/labels.hpp), on generated
// creatures written as OFF files together with a broken mesh.
#include <doctest/doctest.h>

#include <tbb/global_control.h>

#include <arges/cgal/attributes/crsp.hpp>
#include <arges/cgal/attributes/crsp_profile.hpp>
#include <arges/cgal/policies.hpp>
#include <arges/cgal/attributes/mpeg7.hpp>
#include <arges/cgal/generate/creature.hpp>
#include <arges/cgal/io.hpp>
#include <arges/cgal/repair.hpp>
#include <arges/cgal/sdf_segmentation.hpp>
#include <arges/matching/weighted_arg_distance.hpp>
#include <arges/retrieval/database.hpp>
#include <arges/retrieval/database_file.hpp>
#include <arges/retrieval/fusion.hpp>
#include <arges/retrieval/labels.hpp>
#include <arges/retrieval/measures.hpp>
#include <arges/segmentation/merge_tree.hpp>
#include <arges/segmentation/whole_object.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "shapes.hpp"
#include "skip.hpp"

using namespace arges;
namespace fs = std::filesystem;

namespace {

using mpeg7_db = database<attributes::mpeg7>;

void write_off(const fs::path& file, const eigen_mesh& m) {
  std::ofstream out(file);
  out << "OFF\n" << m.V.rows() << ' ' << m.F.rows() << " 0\n";
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
    out << m.V(v, 0) << ' ' << m.V(v, 1) << ' ' << m.V(v, 2) << '\n';
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    out << "3 " << m.F(f, 0) << ' ' << m.F(f, 1) << ' ' << m.F(f, 2) << '\n';
}

// A folder with six creatures of two kinds (two and four limbs), a file that is not a closed
// mesh (an open tetrahedron) and labels.tsv listing all seven, the broken one fourth.
struct collection {
  fs::path folder;
  std::vector<labelled_mesh> items;

  collection() {
    folder = fs::temp_directory_path() / ("arges_test_retrieval_" + std::to_string(::getpid()));
    fs::create_directories(folder / "m");
    std::ofstream tsv(folder / "labels.tsv");
    tsv << "path\tclass\n";
    int n = 0;
    auto add = [&](int limbs, double bend, unsigned seed) {
      const std::string name = "m/c" + std::to_string(n++) + ".off";
      const creature c = make_creature(
          {.limbs = limbs, .bend = bend, .jitter = 0.1, .vertices = 1200, .seed = seed});
      write_off(folder / name, c.mesh);
      tsv << name << '\t' << (limbs == 2 ? "biped" : "quadruped") << '\n';
    };
    add(2, 0.0, 1);
    add(4, 0.0, 2);
    add(2, 0.4, 3);
    {
      std::ofstream broken(folder / "m/broken.off");
      broken << "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n";
      tsv << "m/broken.off\tquadruped\n";
    }
    add(4, 0.4, 4);
    add(2, 0.2, 5);
    add(4, 0.2, 6);
    tsv.close();
    items = read_labels(folder / "labels.tsv");
  }
  ~collection() {
    std::error_code ignored;
    fs::remove_all(folder, ignored);
  }
};

const collection& shared_collection() {
  static const collection c;
  return c;
}

// The database of the whole collection, built once.
const mpeg7_db& shared_database() {
  static const mpeg7_db db = [] {
    mpeg7_db d;
    d.add_meshes(shared_collection().items, read_topology);
    return d;
  }();
  return db;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void write_bytes(const fs::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

// Rewrites `file`, which save_database wrote for `db` (MPEG-7, not fused), as the older
// `version` wrote it: 7 had no mesh fingerprint after each ordinal (of the objects and of the
// skipped meshes); 6 had no area shares after each ARG's whole attributes either; 5 had no fusion
// after the labels file and no whole count after each ARG either; 4 had no labels file either.
void rewrite_as_version(const fs::path& file, const mpeg7_db& db, std::uint32_t version) {
  std::string bytes = read_bytes(file);
  bytes.resize(bytes.size() - sizeof(std::uint64_t));  // the checksum
  std::size_t at = 16;                                  // magic, version, byte order mark
  const auto string_size = [&] {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + at, sizeof n);
    return sizeof n + n;
  };
  // The policy, its parameters, the segmentation, its parameters, the repair parameters.
  for (int field = 0; field < 5; ++field) at += string_size();
  if (version < 5) bytes.erase(at, string_size());  // the labels file
  else at += string_size();
  if (version < 6) bytes.erase(at, string_size());  // the fusion
  else at += string_size();
  at += sizeof(std::uint64_t);  // the object count
  for (std::size_t i = 0; i < db.size(); ++i) {
    at += string_size();  // name
    at += string_size();  // class
    at += sizeof(std::uint64_t);  // ordinal
    constexpr std::size_t fingerprint = 1 + 2 * sizeof(std::uint64_t);
    if (version < 8) bytes.erase(at, fingerprint);
    else at += fingerprint;
    // MPEG-7's ARG: the node count, then 4 unary and 3 binary doubles a node.
    at += sizeof(std::uint32_t) + db[i].graph.node_count() * 7 * sizeof(double);
    REQUIRE(bytes[at] == 0);  // no whole attributes
    if (version < 6) bytes.erase(at, 1);
    else at += 1;
    // The area shares: their count, then a double a node.
    std::uint32_t areas = 0;
    std::memcpy(&areas, bytes.data() + at, sizeof areas);
    REQUIRE(areas == db[i].graph.node_count());
    if (version < 7) bytes.erase(at, sizeof areas + areas * sizeof(double));
    else at += sizeof areas + areas * sizeof(double);
  }
  at += sizeof(std::uint64_t);  // the skipped count
  for (std::size_t i = 0; i < db.skipped().size(); ++i) {
    for (int field = 0; field < 3; ++field) at += string_size();  // name, class, reason
    at += sizeof(std::uint64_t);                                   // ordinal
    if (version < 8) bytes.erase(at, 1 + 2 * sizeof(std::uint64_t));
  }
  std::memcpy(bytes.data() + 8, &version, sizeof version);
  const std::uint64_t sum = detail::fnv1a(bytes);
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  write_bytes(file, bytes);
}

// `db` saved to `file` as the older `version` wrote it (rewrite_as_version), loaded back:
// the file says its version, every object is db's (without its area shares before version 7)
// and no fingerprint is known.
mpeg7_db loaded_as_version(const mpeg7_db& db, const fs::path& file, std::uint32_t version) {
  save_database(db, file);
  rewrite_as_version(file, db, version);
  CHECK(read_database_header(file).version == version);
  mpeg7_db old = load_database<attributes::mpeg7>(file);
  REQUIRE(old.size() == db.size());
  for (std::size_t i = 0; i < db.size(); ++i) {
    auto e = db[i];
    if (version < 7) e.graph.area.clear();
    CHECK(old[i] == e);
    CHECK_FALSE(old.fingerprint(e.name));
  }
  CHECK(std::ranges::equal(old.skipped(), db.skipped()));
  return old;
}

// MPEG-7 attributes recorded with other parameters, and a policy of another name.
struct mpeg7_other_parameters : attributes::mpeg7 {
  std::string parameters() const { return "other"; }
};
struct renamed_mpeg7 : attributes::mpeg7 {
  static constexpr std::string_view name = "renamed";
};

// The same object computed twice: the same name, class, ordinal and parts, and attributes
// within 1e-9. Not bit for bit: two runs of object_arg on the same file differ in the last bits
// of some attributes (seen with mpeg7; reported to the owners of segmentation and graph).
bool same_object(const mpeg7_db::entry& a, const mpeg7_db::entry& b) {
  if (a.name != b.name || a.label != b.label || a.ordinal != b.ordinal ||
      a.graph.node_count() != b.graph.node_count())
    return false;
  auto close = [](const auto& x, const auto& y) {
    for (std::size_t k = 0; k < x.size(); ++k)
      if (!(std::abs(x[k] - y[k]) <= 1e-9)) return false;
    return true;
  };
  for (std::size_t i = 0; i < a.graph.node_count(); ++i)
    if (!close(a.graph.unary[i], b.graph.unary[i]) || !close(a.graph.binary[i], b.graph.binary[i]))
      return false;
  return true;
}

template <class F>
std::string format_error_of(F&& f) {
  try {
    f();
  } catch (const format_error& e) {
    return e.what();
  }
  return "";
}

// The chance level of NN and FT: a uniformly random ranking puts at each rank an object of
// the query's class with probability (C - 1) / (N - 1), C its class size, N the collection's
// size, so E[NN] = E[FT] = (C - 1) / (N - 1), averaged here over the queries as the measures
// are (classes of one object excluded, as evaluate_rankings does).
double random_ranking_expectation(const std::vector<std::string>& labels) {
  std::map<std::string, double> size;
  for (const auto& l : labels) ++size[l];
  const double n = static_cast<double>(labels.size());
  double sum = 0;
  int queries = 0;
  for (const auto& l : labels)
    if (size[l] > 1) {
      sum += (size[l] - 1) / (n - 1);
      ++queries;
    }
  return sum / queries;
}

// The same chance level measured: the library's evaluate_rankings on `trials` shuffled
// rankings, averaged.
retrieval_scores shuffled_rankings_scores(const std::vector<std::string>& labels, int trials) {
  std::mt19937 rng(12345);
  const std::size_t n = labels.size();
  retrieval_scores mean;
  for (int t = 0; t < trials; ++t) {
    std::vector<std::vector<index_t>> rankings(n);
    for (std::size_t q = 0; q < n; ++q) {
      for (std::size_t o = 0; o < n; ++o)
        if (o != q) rankings[q].push_back(static_cast<index_t>(o));
      std::shuffle(rankings[q].begin(), rankings[q].end(), rng);
    }
    const retrieval_scores s = evaluate_rankings(rankings, labels).all;
    mean.nn += s.nn / trials;
    mean.ft += s.ft / trials;
    mean.st += s.st / trials;
  }
  return mean;
}

// Generated creatures of four kinds that differ by limb count (2, 4, 6 long thin limbs) and by
// limb shape (4 short thick limbs on a flatter body), five poses of each: 10% jitter of each
// limb's length and direction with a seed per pose, each mesh rotated and scaled at random
// (shapes.hpp: transformed), and the knees bent by `bend_step` times the pose (0 to 4 steps).
// About 1500 vertices each, written as OFF files and listed kind after kind within each pose
// (a ranking by file order finds nothing).
struct creature_zoo {
  fs::path folder;
  std::vector<labelled_mesh> items;
  static constexpr int kinds = 4, poses = 5;

  explicit creature_zoo(double bend_step) {
    folder = fs::temp_directory_path() /
             ("arges_test_zoo_" + std::to_string(::getpid()) + "_" + std::to_string(bend_step));
    fs::create_directories(folder);
    struct kind {
      const char* name;
      creature_options base;
    };
    const kind all[kinds] = {
        {"two-thin", {.limbs = 2, .limb_length = 1.8, .limb_radius = 0.18}},
        {"four-thin", {.limbs = 4, .limb_length = 1.8, .limb_radius = 0.18}},
        {"six-thin", {.limbs = 6, .limb_length = 1.8, .limb_radius = 0.18}},
        {"four-thick",
         {.limbs = 4, .body_axes = {1.3, 1.0, 0.7}, .limb_length = 0.7, .limb_radius = 0.4}},
    };
    for (int p = 0; p < poses; ++p)
      for (int k = 0; k < kinds; ++k) {
        creature_options o = all[k].base;
        o.bend = bend_step * p;
        o.jitter = 0.1;
        o.vertices = 1500;
        o.seed = static_cast<unsigned>(100 * k + p + 1);
        const creature c = make_creature(o);
        const std::string name = std::string(all[k].name) + "-" + std::to_string(p) + ".off";
        write_off(folder / name,
                  test::transformed(c.mesh, 0.5 + 0.4 * p, static_cast<unsigned>(7 + 13 * p + k)));
        items.push_back({name, folder / name, all[k].name});
      }
  }
  ~creature_zoo() {
    std::error_code ignored;
    fs::remove_all(folder, ignored);
  }
};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}


}  // namespace

TEST_CASE("TSV and .cla labels files are read, resolved against their folder, checked") {
  const fs::path dir =
      fs::temp_directory_path() / ("arges_test_labels_" + std::to_string(::getpid()));
  fs::create_directories(dir / "off");
  write_bytes(dir / "a.tsv", "path\tclass\r\nx/1.off\tHuman\n\nx/2.off\tCup\n");
  const auto tsv = read_labels(dir / "a.tsv");
  REQUIRE(tsv.size() == 2);
  CHECK(tsv[0].name == "x/1.off");
  CHECK(tsv[0].path == dir / "x/1.off");
  CHECK(tsv[0].label == "Human");
  CHECK(tsv[1].label == "Cup");

  write_bytes(dir / "off/7.off", "");
  write_bytes(dir / "b.cla", "PSB 1\n2 3\n\nHuman 0 2\n1\n7\n\nCup 0 1\n12\n");
  const auto cla = read_labels(dir / "b.cla");
  REQUIRE(cla.size() == 3);
  CHECK(cla[1].name == "7");
  CHECK(cla[1].path == dir / "off/7.off");
  CHECK(cla[2].label == "Cup");

  write_bytes(dir / "c.tsv", "file\tlabel\na\tb\n");
  CHECK(format_error_of([&] { read_labels(dir / "c.tsv"); }).find("c.tsv: line 1") !=
        std::string::npos);
  write_bytes(dir / "d.tsv", "path\tclass\nno-tab-here\n");
  CHECK(format_error_of([&] { read_labels(dir / "d.tsv"); }).find("d.tsv: line 2") !=
        std::string::npos);
  write_bytes(dir / "e.cla", "PSB 1\n1 3\nHuman 0 2\n1\n2\n");
  CHECK(format_error_of([&] { read_labels(dir / "e.cla"); }).find("announces 3") !=
        std::string::npos);
  write_bytes(dir / "f.cla", "PSB 1\n1 2\nHuman 0 2\n1\n");
  CHECK(format_error_of([&] { read_labels(dir / "f.cla"); }).find("f.cla") != std::string::npos);
  CHECK_THROWS_AS(read_labels(dir / "missing.tsv"), format_error);
  fs::remove_all(dir);
}

TEST_CASE("the PSB's labels.tsv and psb.cla name the same meshes in the same classes") {
  const fs::path psb = test::psb_folder();
  if (psb.empty()) ARGES_SKIP(test::psb_missing);
  const auto psb_tsv = read_labels(psb / "labels.tsv");
  const auto psb_cla = read_labels(psb / "psb.cla");
  REQUIRE(psb_tsv.size() == 380);
  REQUIRE(psb_cla.size() == 380);
  for (std::size_t i = 0; i < 380; ++i) {
    CHECK(psb_tsv[i].label == psb_cla[i].label);
    CHECK(fs::equivalent(psb_tsv[i].path, psb_cla[i].path));
  }
}

TEST_CASE("a broken mesh is skipped and reported by name with its reason, and the others are indexed") {
  const auto& c = shared_collection();
  mpeg7_db db;
  const build_report r = db.add_meshes(c.items, read_topology);
  CHECK(r.requested == 7);
  CHECK(r.indexed == 6);
  REQUIRE(r.skipped.size() == 1);
  CHECK(r.skipped[0].name == "m/broken.off");
  CHECK(r.skipped[0].reason.find("broken.off") != std::string::npos);
  CHECK(r.skipped[0].reason.find("open") != std::string::npos);
  REQUIRE(db.size() == 6);
  REQUIRE(db.skipped().size() == 1);
  // Input order, whatever order the threads finished in.
  const std::vector<std::string> names{"m/c0.off", "m/c1.off", "m/c2.off",
                                       "m/c3.off", "m/c4.off", "m/c5.off"};
  for (std::size_t i = 0; i < 6; ++i) CHECK(db[i].name == names[i]);
  CHECK(db[1].label == "quadruped");
  // One node per part of the default segmentation of the mesh (the merge tree), and the
  // segmentation finds limbs on these creatures (more than the core alone).
  for (std::size_t i = 0; i < db.size(); ++i) {
    const auto& item = *std::find_if(c.items.begin(), c.items.end(),
                                     [&](const labelled_mesh& m) { return m.name == db[i].name; });
    const segmentation s = segment(read_topology(item.path));
    CAPTURE(db[i].name);
    CHECK(db[i].graph.node_count() == s.parts.size());
    CHECK(db[i].graph.node_count() == std::set<int>(s.labels.begin(), s.labels.end()).size());
    CHECK(db[i].graph.node_count() > 1);
  }
}

TEST_CASE("parameters are recorded in their shortest text, and 17-digit records still match") {
  const std::string text = segmenter<>{}.parameters();
  CHECK(text.find(" radius_area_factor=0.005 ") != std::string::npos);
  CHECK(text.find("000000") == std::string::npos);  // no "0.0050000000000000001"
  // An earlier file's text: every double at 17 significant digits.
  std::string old;
  for (const auto& [key, value] : parameter_pairs(text)) {
    std::string v = value;
    if (v.find('.') != std::string::npos) {
      std::ostringstream o;
      o.precision(17);
      o << std::stod(v);
      v = o.str();
    }
    old += (old.empty() ? "" : " ") + key + "=" + v;
  }
  REQUIRE(old.find("radius_area_factor=0.0050000000000000001") != std::string::npos);
  CHECK(detail::same_parameters(old, segmenter<>{}));
  segmenter<> other;
  other.boundary.opt.delta = 0.41;
  CHECK_FALSE(detail::same_parameters(old, other));
  CHECK_FALSE(detail::same_parameters(old + " clusters=5", segmenter<>{}));  // not an option
}

namespace {
// The header of a file of `version` recording `name` with `text` in the field `field`
// (segmentation_parameters or policy_parameters), as it reads after the upgrade.
std::string upgraded_field(std::uint32_t version, std::string name, std::string text,
                           std::string database_header::*field_name, std::string database_header::*field) {
  database_header h;
  h.version = version;
  h.*field_name = std::move(name);
  h.*field = std::move(text);
  detail::upgrade_recorded_parameters(h);
  return h.*field;
}
}  // namespace

TEST_CASE("a version-8 merge-tree text lacking a key has its old meaning, a version-9 one today's default") {
  // A file of version 8 recorded before the keys fallback, step, neck, ... existed: its keys are
  // renamed (B) and the absent ones get the values they meant then, as the file is read.
  const auto upgraded = [](std::uint32_t version, std::string name, std::string text) {
    return upgraded_field(version, std::move(name), std::move(text),
                          &database_header::segmentation_name, &database_header::segmentation_parameters);
  };
  const merge_tree_segmenter today;
  const auto old = merge_tree_segmenter::from_parameters(
      upgraded(8, "merge_tree", "B=64 persistence=0.15"));
  CHECK(old.opt.base_vertices == 64);
  CHECK(old.opt.persistence == 0.15);
  CHECK(old.opt.fallback == 0);
  CHECK(old.opt.step == 0);  // `steps` levels
  CHECK(old.opt.narrowest);
  CHECK(old.opt.blade == 0);
  CHECK(old.opt.neck == 0);
  CHECK(old.opt.neck_narrowing == 0);
  CHECK(old.opt.neck_persistence == 1);
  CHECK(old.opt.wall == 0);
  CHECK(old.opt.handles == 0);
  CHECK(old.opt.katz_tal.smoothing == 0);  // the mesh's own angles
  CHECK(old.opt.crease == 0);
  // The keys recorded keep their values, the companions of an absent key too.
  const auto necked = merge_tree_segmenter::from_parameters(
      upgraded(8, "merge_tree", "base_vertices=64 step=0.03 neck=2 neck_persistence=0.7"));
  CHECK(necked.opt.step == 0.03);
  CHECK(necked.opt.narrowest == today.opt.narrowest);
  CHECK(necked.opt.neck == 2);
  CHECK(necked.opt.neck_narrowing == 0);
  CHECK(necked.opt.neck_persistence == 0.7);
  // A text of today's version lacking those keys means today's defaults: nothing is added.
  CHECK(upgraded(9, "merge_tree", "base_vertices=64 persistence=0.15") ==
        "base_vertices=64 persistence=0.15");
  const auto now = merge_tree_segmenter::from_parameters("base_vertices=64 persistence=0.15");
  CHECK(now.opt.fallback == today.opt.fallback);
  CHECK(now.opt.step == today.opt.step);
  CHECK(now.opt.neck_narrowing == today.opt.neck_narrowing);
  CHECK(now.opt.neck_persistence == today.opt.neck_persistence);
  CHECK(now.opt.katz_tal.smoothing == today.opt.katz_tal.smoothing);
  CHECK(now.opt.crease == today.opt.crease);
  CHECK(now.opt.blade > 0);
  // A version-8 text that records every key is left as recorded; other segmentations get no
  // merge-tree keys.
  CHECK(upgraded(8, "merge_tree", today.parameters()) == today.parameters());
  CHECK(upgraded(8, "sdf", "lambda=0.3") == "smoothing_lambda=0.3");
}

TEST_CASE("a crsp+profile text before version 10 had no heat-kernel histogram: hks_weight 0") {
  const auto upgraded = [](std::uint32_t version, std::string name, std::string text) {
    return upgraded_field(version, std::move(name), std::move(text), &database_header::policy_name,
                          &database_header::policy_parameters);
  };
  CHECK(upgraded(9, "crsp+profile", "profile_weight=120") == "profile_weight=120 hks_weight=0");
  CHECK(upgraded(9, "crsp+profile+edges", "edge_weight=100") == "edge_weight=100 hks_weight=0");
  CHECK(upgraded(9, "crsp+profile", "hks_weight=3") == "hks_weight=3");
  CHECK(upgraded(9, "crsp", "spheres=8") == "spheres=8");
  // Today's text lacking the key means today's default.
  CHECK(upgraded(10, "crsp+profile", "profile_weight=120") == "profile_weight=120");
  CHECK(attributes::crsp_profile::from_parameters(upgraded(9, "crsp+profile", "")).opt.hks_weight == 0);
  CHECK(attributes::crsp_profile::from_parameters("").opt.hks_weight > 0);
}

TEST_CASE("a database file round trips, and bad files are format errors naming the file") {
  const auto& c = shared_collection();
  const auto& db = shared_database();
  const fs::path file = c.folder / "db.arges";
  save_database(db, file);
  CHECK_FALSE(fs::exists(fs::path(file.string() + ".tmp" + std::to_string(::getpid()))));
  const mpeg7_db back = load_database<attributes::mpeg7>(file);
  REQUIRE(back.size() == db.size());
  for (std::size_t i = 0; i < db.size(); ++i) {
    CHECK(back[i] == db[i]);
    REQUIRE(db.fingerprint(db[i].name));
    CHECK(back.fingerprint(db[i].name) == db.fingerprint(db[i].name));
  }
  REQUIRE(back.skipped().size() == 1);
  CHECK(back.skipped()[0] == db.skipped()[0]);
  CHECK(back.fingerprint("m/broken.off") == fingerprint_file(c.folder / "m/broken.off"));
  const database_header h = read_database_header(file);
  CHECK(h.version == database_file_version);
  CHECK(h.policy_name == "mpeg7");
  CHECK(h.policy_parameters == attributes::mpeg7{}.parameters());
  CHECK(h.segmentation_name == "merge_tree");  // the default segmentation
  CHECK(h.segmentation_parameters == default_segmentation{}.parameters());

  const std::string bytes = read_bytes(file);
  const fs::path bad = c.folder / "bad.arges";
  // Truncated at every length (the file is small): never a crash, always a named format error.
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    write_bytes(bad, bytes.substr(0, n));
    const std::string what = format_error_of([&] { load_database<attributes::mpeg7>(bad); });
    CHECK_MESSAGE(what.find(bad.string()) == 0, "truncated at ", n, ": ", what);
  }
  // One flipped byte anywhere.
  for (std::size_t n = 0; n < bytes.size(); n += 7) {
    std::string corrupt = bytes;
    corrupt[n] = static_cast<char>(corrupt[n] ^ 0x5a);
    write_bytes(bad, corrupt);
    const std::string what = format_error_of([&] { load_database<attributes::mpeg7>(bad); });
    CHECK_MESSAGE(what.find(bad.string()) == 0, "flipped byte ", n, ": ", what);
  }
  write_bytes(bad, bytes.substr(0, 40) + "x" + bytes.substr(40));
  CHECK(format_error_of([&] { load_database<attributes::mpeg7>(bad); }).find("checksum") !=
        std::string::npos);
  CHECK(format_error_of([&] { load_database<attributes::mpeg7>(c.folder / "labels.tsv"); })
            .find("bad magic") != std::string::npos);
  std::string other_version = bytes;
  other_version[8] = static_cast<char>(database_file_version + 1);  // a version of the future
  write_bytes(bad, other_version);
  CHECK(format_error_of([&] { load_database<attributes::mpeg7>(bad); })
            .find("version " + std::to_string(database_file_version + 1)) != std::string::npos);
  // Mismatched attribute policy: other parameters, other name.
  CHECK(format_error_of([&] { load_database<mpeg7_other_parameters>(file); })
            .find("not mpeg7 (other)") != std::string::npos);
  CHECK(format_error_of([&] { load_database<renamed_mpeg7>(file); }).find("not renamed") !=
        std::string::npos);
  // Mismatched segmentation: another policy, or the paper's with other options.
  CHECK(format_error_of([&] { load_database<attributes::mpeg7, whole_object>(file); })
            .find("built with the segmentation merge_tree") != std::string::npos);
  CHECK(format_error_of([&] { load_database<attributes::mpeg7, segmenter<>>(file); })
            .find("not paper") != std::string::npos);
  merge_tree_segmenter fewer_steps;
  fewer_steps.opt.steps = 3;
  CHECK(format_error_of([&] { load_database(file, attributes::mpeg7{}, fewer_steps); })
            .find("steps=3") != std::string::npos);
  CHECK(format_error_of([&] { load_database<attributes::mpeg7>(c.folder / "none.arges"); })
            .find("cannot open") != std::string::npos);
}

TEST_CASE("a database file records its labels file, and a version-4 file without it still loads") {
  const auto& c = shared_collection();
  mpeg7_db db = shared_database();
  const fs::path labels = fs::absolute(c.folder / "labels.tsv");
  db.set_labels_file(labels);
  const fs::path file = c.folder / "with_labels.arges";
  save_database(db, file);
  CHECK(read_database_header(file).labels_file == labels.string());
  CHECK(load_database<attributes::mpeg7>(file).labels_file() == labels);
  CHECK(merge<attributes::mpeg7>(std::vector{db, shared_database()}).labels_file() == labels);

  // The same database as version 4 wrote it: no labels file after the repair parameters.
  CHECK(loaded_as_version(db, file, 4).labels_file().empty());
}

TEST_CASE("a version-7 file, before fingerprints, loads without them and computes nothing again") {
  const auto& c = shared_collection();
  mpeg7_db old = loaded_as_version(shared_database(), c.folder / "v7.arges", 7);
  const build_report r = old.add_meshes(c.items, read_topology);
  CHECK(r.already_present == c.items.size());
  CHECK(r.changed.empty());
}

TEST_CASE("a mesh given again with another file or class is computed again, never kept stale") {
  const auto& c = shared_collection();
  const fs::path folder = c.folder / "again";
  fs::create_directories(folder);
  const auto copy = [&](const std::string& from, const std::string& to) {
    fs::copy_file(c.folder / from, folder / to, fs::copy_options::overwrite_existing);
  };
  copy("m/c0.off", "a.off");
  copy("m/c1.off", "b.off");
  copy("m/broken.off", "x.off");
  const auto items = [&](const std::string& class_of_a) {
    return std::vector<labelled_mesh>{{"a.off", folder / "a.off", class_of_a},
                                      {"b.off", folder / "b.off", "quadruped"},
                                      {"x.off", folder / "x.off", "quadruped"}};
  };
  mpeg7_db db;
  REQUIRE(db.add_meshes(items("biped"), read_topology).indexed == 2);
  const auto before = db[1];  // b.off

  // Another mesh under the same name (c1's file as a.off), and the broken one mended.
  copy("m/c1.off", "a.off");
  copy("m/c3.off", "x.off");
  const build_report r = db.add_meshes(items("biped"), read_topology);
  REQUIRE(r.changed.size() == 2);
  CHECK(r.changed[0].name == "a.off");
  CHECK(r.changed[0].reason.find("its mesh file changed") != std::string::npos);
  CHECK(r.changed[1].name == "x.off");
  CHECK(r.indexed == 2);
  CHECK(r.already_present == 1);
  REQUIRE(db.size() == 3);
  CHECK(db.skipped().empty());
  // a.off is now c1's mesh: the same graph as b.off, which was not computed again.
  CHECK(same_object({"b.off", "quadruped", 1, db[0].graph}, before));
  CHECK(db[1] == before);
  CHECK(db.fingerprint("a.off") == fingerprint_file(folder / "b.off"));

  // A file that cannot be read now (a disk not mounted) is no change: the object stays.
  fs::rename(folder / "b.off", folder / "b.moved");
  const build_report gone = db.add_meshes(items("biped"), read_topology);
  CHECK(gone.changed.empty());
  CHECK(gone.already_present == 3);
  CHECK(db[1] == before);
  fs::rename(folder / "b.moved", folder / "b.off");

  // Another class: computed again under it.
  const build_report k = db.add_meshes(items("quadruped"), read_topology);
  REQUIRE(k.changed.size() == 1);
  CHECK(k.changed[0].reason == "its class changed (biped, now quadruped)");
  CHECK(db[0].label == "quadruped");
  CHECK(db.add_meshes(items("quadruped"), read_topology).changed.empty());

  // Saved and loaded, the fingerprints stay; merged with a database of other files, refused.
  const fs::path file = folder / "again.arges";
  save_database(db, file);
  const mpeg7_db back = load_database<attributes::mpeg7>(file);
  CHECK(back.fingerprint("a.off") == db.fingerprint("a.off"));
  mpeg7_db other = back;
  other.set_fingerprint("a.off", {1, 2});
  CHECK(merge<attributes::mpeg7>(std::vector{back, back}).fingerprint("a.off") ==
        db.fingerprint("a.off"));
  CHECK_THROWS_WITH_AS(merge<attributes::mpeg7>(std::vector{back, other}),
                       doctest::Contains("different mesh files"), invalid_argument);
  fs::remove_all(folder);
}

TEST_CASE("an exception of any kind from one mesh is a skip naming it, the others indexed") {
  const auto& c = shared_collection();
  const auto read = [&](const fs::path& p) -> topology {
    if (p.filename() == "c1.off") throw std::bad_alloc();
    if (p.filename() == "c2.off") throw std::length_error("vector::_M_default_append");
    if (p.filename() == "c3.off") throw 42;  // not even a std::exception
    return read_topology(p);
  };
  mpeg7_db db;
  const build_report r = db.add_meshes(c.items, read);
  CHECK(r.indexed == 3);
  REQUIRE(r.skipped.size() == 4);
  CHECK(r.skipped[0].name == "m/c1.off");
  CHECK(r.skipped[0].reason.find("out of memory") != std::string::npos);
  CHECK(r.skipped[1].name == "m/c2.off");
  CHECK(r.skipped[1].reason.find("_M_default_append") != std::string::npos);
  CHECK(r.skipped[2].name == "m/broken.off");
  CHECK(r.skipped[3].name == "m/c3.off");
  CHECK(r.skipped[3].reason.find("unknown type") != std::string::npos);
}

TEST_CASE("a build stopped by build_options::stop keeps the meshes finished, and resumes") {
  const auto& c = shared_collection();
  const auto& full = shared_database();
  mpeg7_db db;
  std::atomic<int> asked{0};
  std::size_t batches = 0;
  // One batch of every mesh: the two started before the stop are kept all the same.
  const build_report r = db.add_meshes(
      c.items, read_topology,
      {.save_every = 100, .on_batch = [&] { ++batches; }, .stop = [&] { return asked++ >= 2; }});
  CHECK(r.stopped);
  CHECK(batches == 1);
  CHECK(r.indexed + r.skipped.size() == 2);
  CHECK(db.size() + db.skipped().size() == 2);
  const build_report rest = db.add_meshes(c.items, read_topology);
  CHECK_FALSE(rest.stopped);
  CHECK(rest.already_present == 2);
  REQUIRE(db.size() == full.size());
  for (std::size_t i = 0; i < db.size(); ++i) CHECK(db[i] == full[i]);
}

TEST_CASE("indexing again computes nothing new, and a stopped run resumes to the same database") {
  const auto& c = shared_collection();
  const auto& full = shared_database();
  const fs::path file = c.folder / "resume.arges";
  {
    // A run stopped after its first save: two meshes done.
    mpeg7_db db;
    const std::span<const labelled_mesh> all(c.items);
    db.add_meshes(all.first(2), read_topology, {.save_every = 2});
    save_database(db, file);
  }
  mpeg7_db db = load_database<attributes::mpeg7>(file);
  std::size_t saves = 0;
  const build_report r = db.add_meshes(c.items, read_topology, {
      .save_every = 2, .on_batch = [&] { save_database(db, file); ++saves; }});
  CHECK(r.already_present == 2);
  CHECK(r.indexed == 4);
  CHECK(r.skipped.size() == 1);
  CHECK(saves == 3);
  REQUIRE(db.size() == full.size());
  for (std::size_t i = 0; i < db.size(); ++i) CHECK(same_object(db[i], full[i]));

  mpeg7_db again = load_database<attributes::mpeg7>(file);
  std::size_t progress = 0;
  const build_report r2 =
      again.add_meshes(c.items, read_topology, {.on_progress = [&](auto, auto) { ++progress; }});
  CHECK(r2.indexed == 0);
  CHECK(r2.skipped.empty());
  CHECK(r2.already_present == 7);
  REQUIRE(r2.skipped_before.size() == 1);
  CHECK(r2.skipped_before[0].name == "m/broken.off");
  CHECK(progress == 0);
}

TEST_CASE("merging shards gives the database of a single run") {
  const auto& c = shared_collection();
  const auto& full = shared_database();
  std::vector<mpeg7_db> shards(3);
  for (std::size_t s = 0; s < 3; ++s) {
    std::vector<labelled_mesh> items;
    std::vector<std::uint64_t> ordinals;
    for (std::size_t i = s; i < c.items.size(); i += 3) {
      items.push_back(c.items[i]);
      ordinals.push_back(i);
    }
    shards[s].add_meshes(items, read_topology, {}, ordinals);
  }
  // Reverse order of the shards, and one shard given twice: still the single run.
  const std::vector<mpeg7_db> parts{shards[2], shards[0], shards[1], shards[0]};
  const mpeg7_db merged = merge<attributes::mpeg7>(parts);
  REQUIRE(merged.size() == full.size());
  for (std::size_t i = 0; i < full.size(); ++i) CHECK(same_object(merged[i], full[i]));
  REQUIRE(merged.skipped().size() == 1);
  CHECK(merged.skipped()[0] == full.skipped()[0]);

  mpeg7_db clash;
  auto e = full[0];
  e.label = "other";
  clash.add(e);
  const std::vector<mpeg7_db> clashing{full, clash};
  CHECK_THROWS_AS(merge<attributes::mpeg7>(clashing), invalid_argument);
}

TEST_CASE("the distance matrix is symmetric, deterministic at 1 and 2 threads, and ranks queries") {
  const auto& db = shared_database();
  Eigen::MatrixXd one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = db.distance_matrix();
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = db.distance_matrix();
  }
  const auto n = static_cast<Eigen::Index>(db.size());
  REQUIRE(one.rows() == n);
  CHECK((one.array() == two.array()).all());
  CHECK((one.array() == one.transpose().array()).all());
  CHECK((one.diagonal().array() == 0).all());
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      if (i != j) CHECK(one(i, j) > 0);  // different creatures, never at distance 0

  // Each object's query finds itself first at distance 0, then the others as its matrix row.
  const auto power = policy_ground_distance<amplify::power>(db.policy());
  for (std::size_t q = 0; q < db.size(); ++q) {
    const auto answers = db.query(db[q].graph, db.size());
    REQUIRE(answers.size() == db.size());
    CHECK(answers[0].index == q);  // its own object first, strictly nearer than any other
    CHECK(answers[0].distance == 0);
    for (std::size_t k = 0; k < answers.size(); ++k) {
      // The matrix solves each pair once, as (i, j) with i < j: d(q, o) and d(o, q) may differ
      // in the last bits.
      CHECK(answers[k].distance == doctest::Approx(one(static_cast<Eigen::Index>(q),
                                                       static_cast<Eigen::Index>(answers[k].index)))
                                       .epsilon(1e-12));
      if (k > 0) CHECK(answers[k - 1].distance <= answers[k].distance);
    }
    std::set<std::size_t> listed;
    for (const auto& a : answers) listed.insert(a.index);
    CHECK(listed.size() == db.size());  // every object once
    // The first k of a query are the first k of the whole ranking.
    const auto top3 = db.query(db[q].graph, 3, power);
    REQUIRE(top3.size() == 3);
    for (std::size_t k = 0; k < 3; ++k) CHECK(top3[k].index == answers[k].index);
  }
  // The other reading of eq. 4 gives other distances between different objects.
  const auto coefficient = policy_ground_distance<amplify::coefficient>(db.policy());
  const Eigen::MatrixXd c = db.distance_matrix(coefficient);
  CHECK((c.array() != one.array()).any());
  CHECK(db.query(db[0].graph, 2).size() == 2);
  CHECK(db.query(db[0].graph, 100).size() == db.size());
}

TEST_CASE("the global CRSP baseline: one node per object, ranked by the descriptors' L1 distance") {
  const auto& c = shared_collection();
  database<attributes::crsp, whole_object> db;
  db.add_meshes(c.items, read_topology);
  REQUIRE(db.size() == 6);
  const topology t = read_topology(c.items[0].path);
  const auto whole = build_arg(t, std::vector<int>(t.face_count(), 0), attributes::crsp{});
  CHECK(db[0].graph == whole);  // the descriptor of the whole surface, nothing else
  for (const auto& e : db.entries()) CHECK(e.graph.node_count() == 1);

  const Eigen::MatrixXd d = db.distance_matrix();
  const auto l1 = [&](std::size_t i, std::size_t j) {
    double sum = 0;
    for (std::size_t k = 0; k < db[i].graph.unary[0].size(); ++k)
      sum += std::abs(db[i].graph.unary[0][k] - db[j].graph.unary[0][k]);
    return sum;
  };
  for (std::size_t q = 0; q < db.size(); ++q) {
    // Each distance is the amplified L1 distance (one fixed node, weight 1: eqs. 3-5) ...
    for (std::size_t o = 0; o < db.size(); ++o)
      if (o != q)
        CHECK(d(static_cast<Eigen::Index>(q), static_cast<Eigen::Index>(o)) ==
              doctest::Approx(amplify::power{}.matched(l1(q, o))).epsilon(1e-12));
    // ... so the ranking is the L1 ranking.
    std::vector<std::size_t> by_l1(db.size());
    std::iota(by_l1.begin(), by_l1.end(), std::size_t{0});
    std::stable_sort(by_l1.begin(), by_l1.end(),
                     [&](std::size_t a, std::size_t b) { return l1(q, a) < l1(q, b); });
    const auto answers = db.query(db[q].graph, db.size());
    for (std::size_t k = 0; k < answers.size(); ++k) CHECK(answers[k].index == by_l1[k]);
  }

  // The file records the segmentation; another segmentation refuses it.
  const fs::path file = c.folder / "global.arges";
  save_database(db, file);
  CHECK(read_database_header(file).segmentation_name == "whole");
  const auto back = load_database<attributes::crsp, whole_object>(file);
  REQUIRE(back.size() == db.size());
  for (std::size_t i = 0; i < db.size(); ++i) CHECK(back[i] == db[i]);
  CHECK(format_error_of([&] { load_database<attributes::crsp>(file); })
            .find("built with the segmentation whole") != std::string::npos);
}

TEST_CASE("a database over CGAL's SDF parts: one node per SDF segment, the same on every run") {
  const auto& c = shared_collection();
  const std::vector<labelled_mesh> two(c.items.begin(), c.items.begin() + 2);
  database<attributes::mpeg7, sdf_segmenter> db, again;
  db.add_meshes(two, read_topology);
  again.add_meshes(two, read_topology);
  REQUIRE(db.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    const topology t = read_topology(two[i].path);
    CHECK(db[i].graph.node_count() == sdf_segmenter{}(t).parts.size());
    CHECK(db[i].graph == again[i].graph);
  }
  const Eigen::MatrixXd d = db.distance_matrix();
  CHECK(d(0, 1) > 0);
}

namespace {

// The creatures of `creature_zoo(bend_step)` indexed with CRSP and with MPEG-7 attributes (the
// paper's segmentation), each distance matrix evaluated by the library's measures, and the
// chance level computed and measured on shuffled rankings.
struct zoo_retrieval {
  retrieval_evaluation crsp, mpeg7;
  double chance = 0;
  double seconds = 0;

  explicit zoo_retrieval(double bend_step) {
    const auto t0 = std::chrono::steady_clock::now();
    const creature_zoo zoo(bend_step);
    const std::size_t n = zoo.items.size();
    database<attributes::crsp, segmenter<>> c;
    REQUIRE(c.add_meshes(zoo.items, read_topology).indexed == n);
    database<attributes::mpeg7, segmenter<>> m;
    REQUIRE(m.add_meshes(zoo.items, read_topology).indexed == n);
    // The segmentation finds every limb: one node per limb plus the core.
    for (std::size_t i = 0; i < n; ++i) {
      const std::string& kind = c[i].label;
      const std::size_t limbs = kind.starts_with("two") ? 2 : kind.starts_with("six") ? 6 : 4;
      CAPTURE(c[i].name);
      CHECK(c[i].graph.node_count() == limbs + 1);
      CHECK(m[i].graph.node_count() == limbs + 1);
    }
    const auto labels = c.labels();
    REQUIRE(labels == m.labels());
    chance = random_ranking_expectation(labels);
    // (C - 1) / (N - 1) with C = 5, N = 20; shuffled rankings measure the same.
    CHECK(chance == doctest::Approx(4.0 / 19.0));
    const retrieval_scores shuffled = shuffled_rankings_scores(labels, 400);
    CHECK(shuffled.nn == doctest::Approx(chance).epsilon(0.1));
    CHECK(shuffled.ft == doctest::Approx(chance).epsilon(0.1));
    crsp = evaluate_retrieval(c.distance_matrix(), labels);
    mpeg7 = evaluate_retrieval(m.distance_matrix(), labels);
    CHECK(crsp.queries == static_cast<int>(n));
    CHECK(mpeg7.queries == static_cast<int>(n));
    seconds = seconds_since(t0);
    MESSAGE(n << " creatures, knees bent by " << bend_step << " per pose: EMD-CRSP NN "
              << crsp.all.nn << ", FT " << crsp.all.ft << "; EMD-MPEG7 NN " << mpeg7.all.nn
              << ", FT " << mpeg7.all.ft << "; random ranking NN = FT = " << chance
              << " (shuffled: NN " << shuffled.nn << ", FT " << shuffled.ft << "); " << seconds
              << " s");
    for (const auto& [kind, s] : crsp.classes)
      MESSAGE(kind << ": CRSP NN " << s.nn << ", FT " << s.ft << "; MPEG-7 NN "
                   << mpeg7.classes.at(kind).nn << ", FT " << mpeg7.classes.at(kind).ft);
  }
};

}  // namespace

TEST_CASE("creatures of four kinds, straight limbs in five poses: each finds its kind first") {
  const zoo_retrieval z(0.0);
  // Measured: CRSP NN 1, FT 0.91; MPEG-7 NN 1, FT 0.97; chance 0.21.
  CHECK(z.crsp.all.nn == 1.0);
  CHECK(z.crsp.all.ft >= z.chance + 0.5);
  CHECK(z.mpeg7.all.nn >= 0.9);
  CHECK(z.mpeg7.all.ft >= z.chance + 0.5);
}

TEST_CASE("creatures of four kinds, knees bent up to 0.6 rad: MPEG-7 keeps the kinds, CRSP less") {
  // A bent knee changes the shape of the limb's part itself (the segmentation does not cut at
  // the knee), which CRSP describes and MPEG-7's few attributes hardly see.
  const zoo_retrieval z(0.15);
  // Measured: CRSP NN 0.65, FT 0.72; MPEG-7 NN 1, FT 0.97; chance 0.21.
  CHECK(z.crsp.all.nn >= 0.45);
  CHECK(z.crsp.all.ft >= z.chance + 0.3);
  CHECK(z.mpeg7.all.nn >= 0.9);
  CHECK(z.mpeg7.all.ft >= z.chance + 0.5);
}

TEST_CASE("a PSB subset of three articulated and two rigid classes: retrieval far above chance") {
  const fs::path psb = test::psb_folder();
  if (psb.empty()) ARGES_SKIP(test::psb_missing);
  const auto t0 = std::chrono::steady_clock::now();
  // Fixed, not tuned: the first eight meshes of Human, Plier and Fish (articulated) and of
  // Airplane and Bearing (rigid), by mesh number; 40 meshes of 1.7k to 15k vertices.
  std::set<int> chosen;
  for (const int first : {1, 201, 221, 61, 341})
    for (int k = 0; k < 8; ++k) chosen.insert(first + k);
  std::vector<labelled_mesh> items;
  for (const auto& i : read_labels(psb / "labels.tsv"))
    if (chosen.contains(std::stoi(i.path.stem().string()))) items.push_back(i);
  REQUIRE(items.size() == chosen.size());
  const auto read = [](const fs::path& p) { return read_repaired(p).topo; };
  // The tool's defaults (arges index): the paper's segmentation, meshes repaired.
  database<attributes::crsp> crsp;
  database<attributes::mpeg7> mpeg7;
  REQUIRE(crsp.add_meshes(items, read).skipped.empty());
  REQUIRE(mpeg7.add_meshes(items, read).skipped.empty());
  const auto labels = crsp.labels();
  const double chance = random_ranking_expectation(labels);
  CHECK(chance == doctest::Approx(7.0 / 39.0));  // (C - 1) / (N - 1)
  const retrieval_evaluation c = evaluate_retrieval(crsp.distance_matrix(), labels);
  const retrieval_evaluation m = evaluate_retrieval(mpeg7.distance_matrix(), labels);
  MESSAGE("on " << crsp.size() << " PSB meshes: EMD-CRSP NN " << c.all.nn << ", FT " << c.all.ft
                << "; EMD-MPEG7 NN " << m.all.nn << ", FT " << m.all.ft
                << "; random ranking NN = FT = " << chance << "; " << seconds_since(t0) << " s");
  for (const auto& [kind, s] : c.classes)
    MESSAGE(kind << ": CRSP NN " << s.nn << ", FT " << s.ft << "; MPEG-7 NN "
                 << m.classes.at(kind).nn << ", FT " << m.classes.at(kind).ft);
  CHECK(c.queries == static_cast<int>(items.size()));
  // Measured: CRSP NN 1, FT 0.75; MPEG-7 NN 0.75, FT 0.51; chance 0.18 (7/39). The floors are
  // well below (all 380 meshes: CRSP NN 0.88, FT 0.56; MPEG-7 NN 0.80, FT 0.37) and far above
  // chance.
  CHECK(c.all.nn >= 0.75);
  CHECK(c.all.ft >= chance + 0.3);
  CHECK(m.all.nn >= 0.5);
  CHECK(m.all.ft >= chance + 0.15);
}

namespace {

// A policy of long attributes in blocks (no geometry: ARGs are generated), whose queries the
// database prunes by the sketches' bounds (retrieval/block_sketch.hpp, retrieval/sketch_index.hpp).
struct blocky_attributes {
  static constexpr std::size_t blocks = 12, size = 16, whole_blocks = blocks;
  using unary_type = std::vector<double>;
  using binary_type = no_binary;
  using norm_type = norm::l1;
  static constexpr std::string_view name = "blocky";
  std::string parameters() const { return ""; }
  unary_type delete_unary() const { return unary_type(blocks * size, 0.0); }
  unary_type unary(const part_geometry&, const object_geometry&) const { return {}; }
  binary_type binary(const part_geometry&, const part_geometry&, const object_geometry&) const {
    return {};
  }
  std::vector<std::uint32_t> sketch_blocks() const {
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < blocks * size; ++i) out.push_back(static_cast<std::uint32_t>(i / size));
    return out;
  }
};
static_assert(sketched_policy<blocky_attributes>);

// The same, its whole attributes longer than a part's with blocks of their own (as
// crsp+profile's with the heat-kernel histogram appended).
struct blocky_with_whole : blocky_attributes {
  static constexpr std::size_t whole_blocks = blocks + 6;
  unary_type whole_unary(const part_geometry&, const object_geometry&) const { return {}; }
  std::vector<std::uint32_t> whole_sketch_blocks() const {
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < whole_blocks * size; ++i) out.push_back(static_cast<std::uint32_t>(i / size));
    return out;
  }
};
static_assert(whole_attribute_policy<blocky_with_whole>);

// The ground distance of eqs. 4-5 as a plain functor: the database cannot bound it, so it
// matches every object.
struct unbounded_l1 {
  arg_ground_distance<amplify::power, norm::l1> d;
  double core_cost(const std::vector<double>& u, const std::vector<double>& v) const {
    return d.core_cost(u, v);
  }
  double protrusion_cost(const std::vector<double>& u, const no_binary& b,
                         const std::vector<double>& v, const no_binary& c) const {
    return d.protrusion_cost(u, b, v, c);
  }
  double delete_cost(const std::vector<double>& u) const { return d.delete_cost(u); }
};

}  // namespace

namespace {
// A query pruned by the sketches against the full scan, on 2000 objects of 40 classes, the
// database fused with the objects' whole attributes at `weight`.
template <class Policy = blocky_attributes>
void check_pruned_queries(double weight) {
  CAPTURE(weight);
  using db_type = database<Policy, whole_object>;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u01(0, 1);
  std::lognormal_distribution<double> noise(0, 0.15);
  std::uniform_int_distribution<int> parts(0, 6);
  // 40 prototypes, 50 noisy copies of each: classes of near objects, as a large collection has.
  // Their own: the parts are those of the test without fusion.
  std::mt19937_64 whole_rng(4);
  std::lognormal_distribution<double> whole_noise(0, 0.15);
  std::vector<typename db_type::arg_type> prototypes(40);
  const auto values = [&](std::mt19937_64& r, std::size_t blocks = Policy::blocks) {
    std::vector<double> u;
    for (std::size_t b = 0; b < blocks; ++b) {
      const double level = 10 * u01(r);
      for (std::size_t k = 0; k < blocky_attributes::size; ++k) u.push_back(level * u01(r));
    }
    return u;
  };
  for (auto& g : prototypes) {
    const int n = 1 + parts(rng);
    for (int i = 0; i < n; ++i) {
      g.unary.push_back(values(rng));
      g.binary.push_back({});
    }
    g.whole.push_back(values(whole_rng, Policy::whole_blocks));
  }
  const auto copy = [&](const typename db_type::arg_type& g) {
    auto out = g;
    for (auto& u : out.unary)
      for (double& x : u) x *= noise(rng);
    for (double& x : out.whole[0]) x *= whole_noise(whole_rng);
    return out;
  };
  // The fusion set halfway: the first objects' whole sketches are made then, the others' as
  // they are added.
  db_type db;
  for (std::size_t j = 0; j < 2000; ++j) {
    if (j == 1000) db.set_fusion({.weight = weight});
    db.add({std::to_string(j), std::to_string(j % 40), j, copy(prototypes[j % 40])});
  }
  db.calibrate_fusion();
  CHECK(db.fusion().fuses() == (weight > 0));
  const auto d = policy_ground_distance(db.policy());
  const unbounded_l1 full{d};
  std::size_t matched = 0, asked = 0;
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(threads));
    for (std::size_t q = 0; q < 12; ++q) {
      const auto g = copy(prototypes[q * 7 % 40]);
      // 300: more answers than the first objects matched (128), so t must be right.
      for (std::size_t k : {std::size_t{1}, std::size_t{5}, std::size_t{60}, std::size_t{300}}) {
        CAPTURE(threads);
        CAPTURE(q);
        CAPTURE(k);
        query_stats pruned_stats, full_stats;
        const auto pruned = db.query(g, k, d, &pruned_stats);
        const auto all = db.query(g, k, full, &full_stats);
        CHECK(full_stats.matched == db.size());
        REQUIRE(pruned.size() == k);
        REQUIRE(all.size() == k);
        for (std::size_t i = 0; i < k; ++i) {
          CHECK(pruned[i].index == all[i].index);
          CHECK(pruned[i].distance == all[i].distance);
        }
        matched += pruned_stats.matched;
        asked += pruned_stats.objects;
      }
    }
  }
  // The bounds rule most objects out unmatched: 18.6% matched without fusion, 27.6% fused (the
  // whole attributes' noise, independent value by value, is averaged out of their sketches).
  MESSAGE("matched in full: ", matched, " of ", asked);
  CHECK(matched < (weight > 0 ? asked / 2 : asked / 4));
  // k >= size: everything, in order; k = 0: nothing.
  CHECK(db.query(prototypes[0], db.size(), d).size() == db.size());
  CHECK(db.query(prototypes[0], 0, d).empty());
}
}  // namespace

TEST_CASE("a query pruned by the sketches gives the full scan's answers, bit for bit") {
  check_pruned_queries(0);
}

TEST_CASE("fused with whole attributes, a pruned query still gives the full scan's answers") {
  check_pruned_queries(0.7);
}

TEST_CASE("whole attributes longer than a part's, in blocks of their own: still the full scan's answers") {
  check_pruned_queries<blocky_with_whole>(0.7);
}

TEST_CASE("fuse_distances: each distance in units of its mean, the weight the global one's share") {
  Eigen::MatrixXd p(3, 3), g(3, 3);
  p << 0, 1, 2, 1, 0, 3, 2, 3, 0;  // mean 2
  g << 0, 40, 10, 40, 0, 10, 10, 10, 0;  // mean 20
  const Eigen::MatrixXd d = fuse_distances(p, g, 0.5);
  CHECK(d(0, 1) == doctest::Approx(1 / 2.0 + 0.5 * 40 / 20.0));
  CHECK(d(0, 2) == doctest::Approx(2 / 2.0 + 0.5 * 10 / 20.0));
  CHECK(d(1, 1) == 0);
  // Units of their own means: scaling either matrix changes nothing.
  CHECK((fuse_distances(7 * p, 0.01 * g, 0.5) - d).cwiseAbs().maxCoeff() < 1e-12);
  // Weight 0: the parts alone, in units of their mean; the ranking of row 0 flips with weight.
  CHECK((fuse_distances(p, g, 0) - p / 2).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(fuse_distances(p, g, 0)(0, 1) < fuse_distances(p, g, 0)(0, 2));
  CHECK(fuse_distances(p, g, 100)(0, 1) > fuse_distances(p, g, 100)(0, 2));
  CHECK_THROWS_AS(fuse_distances(p, g, -1), invalid_argument);
  CHECK_THROWS_AS(fuse_distances(p, Eigen::MatrixXd::Zero(3, 3), 1), invalid_argument);
  CHECK_THROWS_AS(fuse_distances(p, Eigen::MatrixXd::Zero(2, 2), 1), invalid_argument);
}

TEST_CASE("a database that fuses: whole attributes, its own scales, the fused ranking") {
  const auto& c = shared_collection();
  mpeg7_db fused({}, {}, {.weight = 0.5});
  fused.add_meshes(c.items, read_topology);
  const mpeg7_db& parts = shared_database();
  REQUIRE(fused.size() == parts.size());
  for (std::size_t i = 0; i < fused.size(); ++i) {
    CHECK(fused[i].graph.whole.size() == 1);
    CHECK(parts[i].graph.whole.empty());  // a database that does not fuse computes none
    CHECK(fused[i].graph.unary == parts[i].graph.unary);
  }
  // The scales are the mean part and whole distances of different objects (all pairs of 6).
  const auto d = policy_ground_distance(fused.policy());
  const Eigen::MatrixXd p = parts.distance_matrix(), g = fused.whole_distance_matrix(d);
  CHECK(fused.fusion().part_scale == doctest::Approx(detail::off_diagonal_mean(p)));
  CHECK(fused.fusion().whole_scale == doctest::Approx(detail::off_diagonal_mean(g)));
  CHECK(g.maxCoeff() > 0);
  // Its distances are those of fuse_distances on the two matrices, to the bit with its scales.
  const Eigen::MatrixXd f = fused.distance_matrix();
  CHECK((f - p.binaryExpr(g, fused.fusion())).cwiseAbs().maxCoeff() == 0);
  CHECK((f - fuse_distances(p, g, 0.5)).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((f - p).cwiseAbs().maxCoeff() > 0.01);
  // One pair's distance is the matrix's entry, to the bit, in either order.
  for (std::size_t i = 0; i < fused.size(); ++i)
    for (std::size_t j = 0; j < fused.size(); ++j)
      CHECK(fused.distance(i, j, d) == f(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
  CHECK_THROWS_AS((void)fused.distance(0, fused.size(), d), invalid_argument);
  // A query of a mesh, described as the database builds its objects, ranks by those distances.
  const topology t = read_topology(c.items[0].path);
  const auto q = fused.describe(t);
  REQUIRE(q.whole.size() == 1);
  const auto answers = fused.query(q, fused.size());
  CHECK(answers.front().index == 0);
  for (const auto& a : answers)
    CHECK(a.distance == doctest::Approx(f(0, static_cast<Eigen::Index>(a.index))).epsilon(1e-9));
  // Without whole attributes: refused, for a query and for an object.
  CHECK_THROWS_AS(fused.query(parts[0].graph, 3), invalid_argument);
  auto e = parts[1];
  e.name = "no whole";
  CHECK_THROWS_AS(fused.add(e), invalid_argument);
  CHECK_FALSE(fused.contains("no whole"));
  mpeg7_db plain = parts;
  CHECK_THROWS_AS(plain.set_fusion({.weight = 0.5}), invalid_argument);
  CHECK_THROWS_AS(mpeg7_db({}, {}, {.weight = -1}), invalid_argument);
  CHECK_THROWS_AS(mpeg7_db({}, {}, {.weight = 1, .part_scale = 0}), invalid_argument);

  // The file keeps the fusion and the whole attributes.
  const fs::path file = c.folder / "fused.arges";
  save_database(fused, file);
  const mpeg7_db loaded = load_database<attributes::mpeg7>(file);
  CHECK(loaded.fusion().parameters() == fused.fusion().parameters());
  REQUIRE(loaded.size() == fused.size());
  for (std::size_t i = 0; i < fused.size(); ++i) CHECK(loaded[i] == fused[i]);
  CHECK((loaded.distance_matrix() - f).cwiseAbs().maxCoeff() == 0);

  // Shards merged are calibrated again: the scales of a single run.
  mpeg7_db a({}, {}, {.weight = 0.5}), b({}, {}, {.weight = 0.5});
  std::vector<labelled_mesh> first(c.items.begin(), c.items.begin() + 3),
      second(c.items.begin() + 3, c.items.end());
  a.add_meshes(first, read_topology);
  b.add_meshes(second, read_topology, {}, std::vector<std::uint64_t>{3, 4, 5, 6});
  CHECK(a.fusion().part_scale != fused.fusion().part_scale);
  const mpeg7_db joined = merge<attributes::mpeg7>(std::vector{a, b});
  CHECK(joined.fusion().parameters() == fused.fusion().parameters());
  CHECK_THROWS_AS(merge<attributes::mpeg7>(std::vector{a, mpeg7_db(shared_database())}),
                  invalid_argument);
}

TEST_CASE("a version-5 file, before fusion, loads as a database that does not fuse") {
  const fs::path file = shared_collection().folder / "v5.arges";
  CHECK_FALSE(loaded_as_version(shared_database(), file, 5).fusion().fuses());
}

TEST_CASE("node weights from areas: recorded shares, a version-6 file refused by name, full "
          "scans, the fusion's own part scale") {
  const auto& c = shared_collection();
  const mpeg7_db& db = shared_database();
  // Each ARG records its parts' shares of the surface: the segmentation's area fractions.
  const topology t = read_topology(c.items[0].path);
  const segmentation s = default_segmentation{}(t);
  const auto g = db.describe(t);
  REQUIRE(g.area.size() == s.parts.size());
  for (std::size_t i = 0; i < s.parts.size(); ++i)
    CHECK(g.area[i] == doctest::Approx(s.parts[i].area_fraction).epsilon(1e-12));
  CHECK(std::accumulate(g.area.begin(), g.area.end(), 0.0) == doctest::Approx(1).epsilon(1e-12));

  // Under area weights the matrix is the weighted EMD's, and a query its row, scanning all.
  mpeg7_db area = db;
  const node_weights w = node_weights::from_name("area");
  area.set_weights(w);
  const auto d = policy_ground_distance(area.policy());
  const Eigen::MatrixXd m = area.distance_matrix();
  CHECK(m(0, 1) == weighted_arg_distance(db[0].graph, db[1].graph, d, w).distance);
  CHECK((m - db.distance_matrix()).cwiseAbs().maxCoeff() > 1e-3);
  query_stats stats;
  const auto answers = area.query(g, 3, d, &stats);
  CHECK(stats.matched == area.size());
  for (const auto& a : answers)
    CHECK(a.distance == weighted_arg_distance(g, area[a.index].graph, d, w).distance);
  // Back to uniform: the paper's distances, to the bit.
  area.set_weights({});
  CHECK((area.distance_matrix() - db.distance_matrix()).cwiseAbs().maxCoeff() == 0);

  // A version-6 file loads, its ARGs without areas; area weights then name an object.
  const fs::path file = c.folder / "v6.arges";
  mpeg7_db old = loaded_as_version(db, file, 6);
  CHECK(old.distance_matrix() == db.distance_matrix());
  const std::string named = old[0].name + " has no area";
  CHECK_THROWS_WITH_AS(old.set_weights(w), doctest::Contains(named.c_str()), invalid_argument);
  CHECK(old.weights().uniform());
  auto no_area = g;
  no_area.area.clear();
  area.set_weights(w);
  CHECK_THROWS_WITH_AS(area.query(no_area, 3), doctest::Contains("the query has no area"),
                       invalid_argument);
  // Merged with a file of areas: refused, naming both.
  CHECK_THROWS_WITH_AS(merge<attributes::mpeg7>(std::vector{old, mpeg7_db(db)}),
                       doctest::Contains("re-index the older one"), invalid_argument);

  // A database that fuses keeps the recorded (uniform) scales and applies its own part scale
  // under area weights: the mean of the weighted part distances.
  mpeg7_db fused({}, {}, {.weight = 0.5});
  fused.add_meshes(c.items, read_topology);
  const global_fusion recorded = fused.fusion();
  fused.set_weights(w);
  CHECK(fused.fusion().parameters() == recorded.parameters());
  CHECK(fused.applied_fusion().part_scale == doctest::Approx(detail::off_diagonal_mean(m)));
  CHECK(fused.applied_fusion().whole_scale == recorded.whole_scale);
  fused.set_weights({});
  CHECK(fused.applied_fusion().parameters() == recorded.parameters());
}

TEST_CASE("two bodies of one topology in three poses each: the default database finds the body first") {
  // Four-legged creatures whose legs differ by 20 % in thickness, knees bent 0, 0.6 and 1.2 rad:
  // the parts' CRSP sees the pose as much as the body, the whole surface's heat-kernel
  // histogram (crsp+profile's hks_weight) the body and not the pose.
  using db_type = database<attributes::crsp_profile>;
  const auto run = [](const attributes::crsp_profile& policy) {
    db_type db(policy, {}, {.weight = default_global_weight});
    std::size_t i = 0;
    for (const double radius : {0.25, 0.30})
      for (const double bend : {0.0, 0.6, 1.2}) {
        const auto c = make_creature({.limbs = 4, .limb_radius = radius, .bend = bend, .vertices = 2500});
        const topology t = make_topology(c.mesh);
        db.add({"body " + std::to_string(radius) + " bend " + std::to_string(bend),
                std::to_string(radius), i++, db.describe(t)});
      }
    db.calibrate_fusion();
    return evaluate_retrieval(db.distance_matrix(), db.labels());
  };
  const auto today = run({});
  attributes::crsp_profile without;
  without.opt.hks_weight = 0;
  const auto before = run(without);
  MESSAGE("nearest neighbour of its own body: " << today.all.nn << " (without the heat-kernel "
          "histogram: " << before.all.nn << "); first tier " << today.all.ft << " (" << before.all.ft << ")");
  // Measured: NN 1, FT 0.75 (without the histogram: NN 1, FT 0.67; with hard bins, before
  // the linear ones, FT 1).
  CHECK(today.all.nn == 1.0);
  CHECK(today.all.ft > before.all.ft);
}
