// arges/retrieval/database_file.hpp: the binary file of a retrieval database
// (retrieval/database.hpp).
//
// Layout (integers little-endian as on every platform arges targets, doubles IEEE 754; a
// string is its uint32 length then its bytes):
//   magic            8 bytes "ARGESDB\0"
//   version          uint32 (database_file_version)
//   byte order       uint32 0x01020304 as written, so a foreign byte order is detected
//   policy name      string ("mpeg7")
//   policy params    string (the policy's `parameters()`)
//   segmentation     string, its name ("paper", "sdf", "whole")
//   segm. params     string (the segmentation's `parameters()`)
//   repair params    string (`database::repair_parameters()`: how the tool repaired the
//                    meshes, cgal/repair.hpp `repair_options::parameters()`, or "strict")
//   labels file      string (`database::labels_file()`: the file the objects were indexed
//                    from, where their meshes are found; may be empty)
//   fusion           string (`database::fusion().parameters()`, retrieval/fusion.hpp: its
//                    weight and scales)
//   objects          uint64 n, then per object: name, class (strings), ordinal (uint64),
//                    its mesh file's fingerprint, its ARG (graph/arg.hpp `write`, with its
//                    whole attributes and the area shares of its nodes)
//   skipped meshes   uint64 m, then per mesh: name, class, reason (strings), ordinal (uint64),
//                    its mesh file's fingerprint
// A fingerprint (mesh_fingerprint.hpp) is a uint8, 1 when known, then the file's
// size and the FNV-1a hash of its bytes (uint64 each; 0 when unknown).
//   checksum         uint64 FNV-1a of every byte before it
// A file that is truncated, corrupt (checksum), of another version or byte order, or built with
// another attribute or segmentation policy, or other parameters, is a `format_error` whose
// message starts with the path and says which. `save_database` writes a temporary file next to
// the target and renames it into place, so an interrupted save leaves the previous file intact.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <streambuf>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "arges/atomic_file.hpp"
#include "arges/error.hpp"
#include "arges/graph/arg.hpp"
#include "arges/parameters.hpp"
#include "arges/retrieval/database.hpp"

namespace arges {

/// The version `save_database` writes and the only one `load_database` reads; re-index files
/// of another. Version 1 had no segmentation fields (every database was "paper"). Version 2
/// wrote the policies' parameters in forms their `from_parameters` do not all read back (the
/// paper's band as "band=low,high"; sdf without min_area_fraction when it was 0; crsp's
/// outer_radius at 6 decimals). Version 3 had no repair parameters. Version 4 had no labels
/// file; it is still read (the labels file is then unknown). Version 5 had no fusion and no
/// whole attributes in its ARGs; it is still read (a database that does not fuse). Version 6
/// had no area shares in its ARGs (`arg::area`); it is still read, its ARGs' areas unknown
/// (empty), so that node weights other than uniform refuse it (database::set_node_weights:
/// re-index it). Version 7 had no mesh fingerprints; it is still read, its fingerprints
/// unknown (a changed file of a name present is then not noticed: re-index to record them).
/// Version 8 recorded some options under other keys than their fields' names (B, grouping,
/// lambda, coefficients), and its merge-tree texts may lack the keys of rules added while it
/// was written; it is still read, its keys renamed and the absent merge-tree keys given the
/// values they meant then as it loads (`detail::upgrade_recorded_parameters`), its objects and
/// distances unchanged. Version 9 had no heat-kernel histogram in the whole attributes of
/// crsp+profile (`hks_weight`); it is still read, as hks_weight 0.
inline constexpr std::uint32_t database_file_version = 10;
inline constexpr std::uint32_t oldest_database_file_version = 4;

/// The policies a database file was built with.
struct database_header {
  std::uint32_t version = 0;
  std::string policy_name;
  std::string policy_parameters;
  std::string segmentation_name;
  std::string segmentation_parameters;
  std::string repair_parameters;
  std::string labels_file;
  std::string fusion_parameters;  // `global_fusion::parameters()`; empty before version 6
};

namespace detail {

inline constexpr char database_magic[8] = {'A', 'R', 'G', 'E', 'S', 'D', 'B', '\0'};
inline constexpr std::uint32_t byte_order_mark = 0x01020304;

template <class T>
void put(std::ostream& out, const T& x) {
  out.write(reinterpret_cast<const char*>(&x), sizeof x);
}
inline void put_string(std::ostream& out, const std::string& s) {
  put(out, static_cast<std::uint32_t>(s.size()));
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}
inline void put_fingerprint(std::ostream& out, const std::optional<mesh_fingerprint>& f) {
  put(out, static_cast<std::uint8_t>(f ? 1 : 0));
  put(out, f ? f->size : std::uint64_t{0});
  put(out, f ? f->hash : std::uint64_t{0});
}

// Bounds-checked reading of a file's bytes: every failure names the file and what was read.
class byte_reader {
 public:
  byte_reader(std::string_view bytes, const std::filesystem::path& file)
      : bytes_(bytes), file_(file) {}

  template <class T>
  T get(const char* what) {
    T x;
    need(sizeof x, what);
    std::memcpy(&x, bytes_.data() + at_, sizeof x);
    at_ += sizeof x;
    return x;
  }
  std::string get_string(const char* what) {
    const auto n = get<std::uint32_t>(what);
    need(n, what);
    std::string s(bytes_.substr(at_, n));
    at_ += n;
    return s;
  }
  std::size_t offset() const { return at_; }
  void skip(std::size_t n) { at_ += n; }
  std::string_view rest() const { return bytes_.substr(at_); }
  std::optional<mesh_fingerprint> get_fingerprint(const char* what) {
    const auto known = get<std::uint8_t>(what);
    const mesh_fingerprint f{get<std::uint64_t>(what), get<std::uint64_t>(what)};
    if (known > 1)
      fail(std::string(what) + ": a flag of " + std::to_string(known) + ", not 0 or 1");
    if (!known) return std::nullopt;
    return f;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw format_error(file_.string() + ": " + what + " (at byte " + std::to_string(at_) + ")");
  }

 private:
  void need(std::size_t n, const char* what) const {
    if (bytes_.size() - at_ < n) fail(std::string("truncated file: ") + what + " is cut off");
  }
  std::string_view bytes_;
  std::filesystem::path file_;
  std::size_t at_ = 0;
};

// A read-only stream buffer over bytes in memory (the ARG reader takes an istream).
class memory_buffer : public std::streambuf {
 public:
  explicit memory_buffer(std::string_view bytes) {
    char* b = const_cast<char*>(bytes.data());  // never written: no put area
    setg(b, b, b + bytes.size());
  }
  std::size_t consumed() const { return static_cast<std::size_t>(gptr() - eback()); }
};

inline std::string read_whole_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw format_error(file.string() + ": cannot open the database file");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The recorded parameters of a file of version `h.version` given today's meanings: the one
// place where what older files recorded is known, each version's changes in order. Today a
// text without a key means today's default for it (a file of this version records every key),
// so the keys an older file lacked are added with the values they meant then; values and the
// order of the keys recorded stay as they were.
//   before 9: some options were recorded under another key than their field's name (B,
//             grouping, lambda, coefficients): renamed. A merge-tree text lacking a key was
//             recorded before that key's rule existed (every rule below came before version 9),
//             so the rule is off or has its old default there: fallback, blade, neck, wall,
//             handles, smoothing (the mesh's own angles) and crease 0; step 0 (`steps` levels)
//             with narrowest; neck_narrowing 0 (any) with neck_persistence 1. The keys are
//             merge_tree_segmenter's, the pipeline that wrote such files.
//   before 10: crsp+profile's whole attributes had no heat-kernel histogram: hks_weight 0.
inline void upgrade_recorded_parameters(database_header& h) {
  struct renamed {
    std::string_view policy, from, to;
  };
  const auto rename = [](std::string& text, std::string_view policy, const auto& table) {
    std::string out;
    for (auto& [key, value] : parameter_pairs(text)) {
      for (const renamed& r : table)
        if (r.policy == policy && r.from == key) key = std::string(r.to);
      out += (out.empty() ? "" : " ") + key + "=" + value;
    }
    text = out;
  };
  // A key absent from a text (`when`) means `key=value` for each of its keys also absent.
  struct meant {
    std::string_view when, key, value;
  };
  const auto add_absent = [](std::string& text, const auto& table) {
    const auto pairs = parameter_pairs(text);
    const auto absent = [&](std::string_view key) {
      return std::none_of(pairs.begin(), pairs.end(),
                          [&](const auto& p) { return p.first == key; });
    };
    for (const meant& m : table)
      if (absent(m.when) && absent(m.key))
        text += (text.empty() ? "" : " ") + std::string(m.key) + "=" + std::string(m.value);
  };

  if (h.version < 9) {
    static constexpr renamed segmentation[] = {
        {"paper", "B", "base_vertices"},
        {"merge_tree", "B", "base_vertices"},
        {"paper", "grouping", "linkage"},
        {"sdf", "lambda", "smoothing_lambda"},
    };
    static constexpr renamed attributes[] = {
        {"crsp", "coefficients", "kept"},
        {"crsp+profile", "coefficients", "kept"},
        {"crsp+profile+edges", "coefficients", "kept"},
    };
    rename(h.segmentation_parameters, h.segmentation_name, segmentation);
    rename(h.policy_parameters, h.policy_name, attributes);
    static constexpr meant merge_tree[] = {
        {"fallback", "fallback", "0"},
        {"step", "step", "0"},
        {"step", "narrowest", "1"},
        {"blade", "blade", "0"},
        {"neck", "neck", "0"},
        {"neck_narrowing", "neck_narrowing", "0"},
        {"neck_narrowing", "neck_persistence", "1"},
        {"wall", "wall", "0"},
        {"handles", "handles", "0"},
        {"smoothing", "smoothing", "0"},
        {"crease", "crease", "0"},
    };
    if (h.segmentation_name == "merge_tree") add_absent(h.segmentation_parameters, merge_tree);
  }
  if (h.version < 10 && h.policy_name.starts_with("crsp+profile")) {
    static constexpr meant intrinsic[] = {{"hks_weight", "hks_weight", "0"}};
    add_absent(h.policy_parameters, intrinsic);
  }
}

// The header and the checked payload reader of a whole file's bytes.
inline database_header read_database_header(byte_reader& r, std::string_view bytes) {
  if (bytes.size() < sizeof database_magic ||
      std::memcmp(bytes.data(), database_magic, sizeof database_magic) != 0)
    r.fail("not an arges database (bad magic)");
  r.skip(sizeof database_magic);
  database_header h;
  h.version = r.get<std::uint32_t>("the version");
  if (h.version < oldest_database_file_version || h.version > database_file_version)
    r.fail("database file version " + std::to_string(h.version) + ", this arges reads " +
           std::to_string(oldest_database_file_version) + " to " +
           std::to_string(database_file_version));
  if (r.get<std::uint32_t>("the byte order mark") != byte_order_mark)
    r.fail("written on a machine of another byte order");
  if (bytes.size() < r.offset() + sizeof(std::uint64_t))
    r.fail("truncated file: no checksum");
  const std::string_view body = bytes.substr(0, bytes.size() - sizeof(std::uint64_t));
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + body.size(), sizeof stored);
  if (fnv1a(body) != stored) r.fail("corrupt or truncated file: checksum mismatch");
  h.policy_name = r.get_string("the policy name");
  h.policy_parameters = r.get_string("the policy parameters");
  h.segmentation_name = r.get_string("the segmentation name");
  h.segmentation_parameters = r.get_string("the segmentation parameters");
  h.repair_parameters = r.get_string("the repair parameters");
  if (h.version >= 5) h.labels_file = r.get_string("the labels file");
  if (h.version >= 6) h.fusion_parameters = r.get_string("the fusion");
  try {
    upgrade_recorded_parameters(h);
  } catch (const invalid_argument& e) {
    r.fail(std::string("the recorded parameters: ") + e.what());
  }
  return h;
}

}  // namespace detail

/// The version and policies of the database file `file`, after checking its magic,
/// version, byte order and checksum. Throws `format_error` naming the file.
inline database_header read_database_header(const std::filesystem::path& file) {
  const std::string bytes = detail::read_whole_file(file);
  detail::byte_reader r(bytes, file);
  return detail::read_database_header(r, bytes);
}

/// Writes `db` to `file` (see the header comment), through a temporary file renamed into place.
/// Throws `format_error` naming the file when it cannot be written.
template <attribute_policy P, segmentation_policy S>
void save_database(const database<P, S>& db, const std::filesystem::path& file) {
  std::ostringstream out(std::ios::binary);
  out.write(detail::database_magic, sizeof detail::database_magic);
  detail::put(out, database_file_version);
  detail::put(out, detail::byte_order_mark);
  detail::put_string(out, std::string(P::name));
  detail::put_string(out, db.policy().parameters());
  detail::put_string(out, std::string(S::name));
  detail::put_string(out, db.segmentation().parameters());
  detail::put_string(out, db.repair_parameters());
  detail::put_string(out, db.labels_file().string());
  detail::put_string(out, db.fusion().parameters());
  detail::put(out, static_cast<std::uint64_t>(db.size()));
  for (const auto& e : db.entries()) {
    detail::put_string(out, e.name);
    detail::put_string(out, e.label);
    detail::put(out, e.ordinal);
    detail::put_fingerprint(out, db.fingerprint(e.name));
    write(out, e.graph);
  }
  detail::put(out, static_cast<std::uint64_t>(db.skipped().size()));
  for (const auto& s : db.skipped()) {
    detail::put_string(out, s.name);
    detail::put_string(out, s.label);
    detail::put_string(out, s.reason);
    detail::put(out, s.ordinal);
    detail::put_fingerprint(out, db.fingerprint(s.name));
  }
  std::string bytes = std::move(out).str();
  const std::uint64_t sum = detail::fnv1a(bytes);
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);

  write_file_atomically(file, bytes, "the database file");
}

namespace detail {
/// Whether `recorded`, a file's parameter text, describes `policy`: the same text, or, for a
/// policy that rebuilds itself from its text (`from_parameters`), the text of the rebuilt one
/// (earlier files recorded doubles at 17 digits, "0.40000000000000002" for today's "0.4").
template <class P>
bool same_parameters(const std::string& recorded, const P& policy) {
  const std::string current = policy.parameters();
  if (recorded == current) return true;
  if constexpr (requires { P::from_parameters(recorded); }) {
    try {
      return P::from_parameters(recorded).parameters() == current;
    } catch (const invalid_argument&) {
      return false;
    }
  }
  return false;
}
}  // namespace detail

/// Reads the database file `file` built with an attribute policy of type P and a segmentation
/// of type S whose `parameters()` equal those of `policy` and `segmentation`. Throws
/// `format_error` naming the file when it is truncated, corrupt, of another version, or of
/// other policies or parameters.
template <attribute_policy P, segmentation_policy S = default_segmentation>
database<P, S> load_database(const std::filesystem::path& file, P policy = {},
                             S segmentation = {}) {
  const std::string bytes = detail::read_whole_file(file);
  detail::byte_reader r(bytes, file);
  const database_header h = detail::read_database_header(r, bytes);
  if (h.policy_name != P::name || !detail::same_parameters(h.policy_parameters, policy))
    r.fail("built with the attributes " + h.policy_name + " (" + h.policy_parameters +
           "), not " + std::string(P::name) + " (" + policy.parameters() + ")");
  if (h.segmentation_name != S::name ||
      !detail::same_parameters(h.segmentation_parameters, segmentation))
    r.fail("built with the segmentation " + h.segmentation_name + " (" +
           h.segmentation_parameters + "), not " + std::string(S::name) + " (" +
           segmentation.parameters() + ")");
  global_fusion fusion;
  try {
    fusion = global_fusion::from_parameters(h.fusion_parameters);
  } catch (const invalid_argument& x) {
    r.fail(std::string("the fusion: ") + x.what());
  }
  database<P, S> db(std::move(policy), std::move(segmentation), fusion);
  db.set_repair_parameters(h.repair_parameters);
  db.set_labels_file(h.labels_file);
  // The checksum matched, so what follows is what save_database wrote, unless a writer of
  // another build wrote it: everything stays bounds-checked.
  const auto n = r.get<std::uint64_t>("the object count");
  for (std::uint64_t i = 0; i < n; ++i) {
    typename database<P, S>::entry e;
    e.name = r.get_string("an object name");
    e.label = r.get_string("an object class");
    e.ordinal = r.get<std::uint64_t>("an object ordinal");
    const auto mesh_file = h.version >= 8 ? r.get_fingerprint("an object's mesh fingerprint")
                                          : std::nullopt;
    const std::string_view rest = r.rest();
    detail::memory_buffer buffer(rest.substr(0, rest.size() - sizeof(std::uint64_t)));
    std::istream in(&buffer);
    try {
      read(in, e.graph,
           h.version >= 7   ? arg_fields::area
           : h.version >= 6 ? arg_fields::whole
                            : arg_fields::nodes);
    } catch (const format_error& x) {
      r.fail("object " + std::to_string(i) + " (\"" + e.name + "\"): " + x.what());
    }
    r.skip(buffer.consumed());
    const std::string name = e.name;
    try {
      db.add(std::move(e));
    } catch (const invalid_argument& x) {
      r.fail(x.what());
    }
    if (mesh_file) db.set_fingerprint(name, *mesh_file);
  }
  const auto m = r.get<std::uint64_t>("the skipped count");
  for (std::uint64_t i = 0; i < m; ++i) {
    skipped_mesh s;
    s.name = r.get_string("a skipped name");
    s.label = r.get_string("a skipped class");
    s.reason = r.get_string("a skipped reason");
    s.ordinal = r.get<std::uint64_t>("a skipped ordinal");
    const auto mesh_file = h.version >= 8 ? r.get_fingerprint("a skipped mesh's fingerprint")
                                          : std::nullopt;
    const std::string name = s.name;
    try {
      db.add_skipped(std::move(s));
    } catch (const invalid_argument& x) {
      r.fail(x.what());
    }
    if (mesh_file) db.set_fingerprint(name, *mesh_file);
  }
  if (r.rest().size() != sizeof(std::uint64_t)) r.fail("trailing bytes before the checksum");
  return db;
}

}  // namespace arges
