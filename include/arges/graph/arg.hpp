// arges/graph/arg.hpp: the attributed relational graph of a segmented object (paper, 3.2).
//
// A star: node 0 is the core (the paper's "fixed" node), nodes 1..k the protrusions ("normal"
// nodes), and one edge from the core to each protrusion. Each node carries unary attributes,
// each edge binary attributes; their types come from the attribute policy
// (cgal/attributes/mpeg7.hpp, cgal/attributes/crsp.hpp, or a user's own). Because the graph is a
// star, the binary attributes of protrusion i (the attributes of its edge to the core) are stored
// with the node: binary[i], with binary[0] (the core has no edge to itself) value-initialised.
//
// An attribute type is either `std::array<double, N>`, `std::vector<double>`, or `no_binary`
// (for policies without binary attributes); `write`/`read` serialise any of them.
#pragma once

#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <string>
#include <istream>
#include <ostream>
#include <vector>

#include "arges/error.hpp"

namespace arges {

/// The role of a node in EMD matching (eqs. 4-5): the core is fixed, protrusions are normal,
/// and `deleted` marks the padding nodes the smaller graph receives.
enum class node_kind : std::uint8_t { fixed, normal, deleted };

/// The binary attribute type of a policy with none (CRSP, section 3.2).
struct no_binary {
  bool operator==(const no_binary&) const = default;
};

namespace detail {
template <class T>
inline constexpr bool is_double_array = false;
template <std::size_t N>
inline constexpr bool is_double_array<std::array<double, N>> = true;
}  // namespace detail

/// A type of attributes an `arg` stores, `write`/`read` serialise and the ground distances
/// compare value by value: `std::array<double, N>` or `std::vector<double>`.
template <class T>
concept unary_attributes = detail::is_double_array<T> || std::same_as<T, std::vector<double>>;

/// A type of binary attributes: `unary_attributes`, or `no_binary` for a policy without.
template <class T>
concept binary_attributes = unary_attributes<T> || std::same_as<T, no_binary>;

/// An ARG: `unary[0]` is the core, `unary[i]` (i >= 1) protrusion i, `binary[i]` the
/// attributes of the edge from the core to protrusion i. Invariant: both have the same size,
/// at least 1. `whole`, a graph attribute: empty, or the attributes of the whole object
/// unsegmented (one value), which a database that fuses the part distance with a global one
/// compares (retrieval/fusion.hpp); the EMD of two ARGs does not look at it. `area`: empty
/// (unknown: an ARG of a database file before version 7), or one value per node, the share of
/// the object's surface area that node's part covers (`build_arg` records it); the EMD with
/// node weights from the areas reads it (matching/weighted_arg_distance.hpp), the paper's does not.
template <unary_attributes Unary, binary_attributes Binary>
struct arg {
  using unary_type = Unary;
  using binary_type = Binary;

  std::vector<Unary> unary;
  std::vector<Binary> binary;
  std::vector<Unary> whole;
  std::vector<double> area{};

  std::size_t node_count() const { return unary.size(); }
  std::size_t protrusion_count() const { return unary.empty() ? 0 : unary.size() - 1; }
  node_kind kind(std::size_t node) const {
    return node == 0 ? node_kind::fixed : node_kind::normal;
  }

  bool operator==(const arg&) const = default;
};

namespace detail {

template <class T>
struct attribute_io;

// A stored attribute must be finite: a NaN would make every distance to it NaN and the
// ranking it sorts meaningless.
inline void check_finite(const double* x, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(x[i]))
      throw format_error("ARG: attribute value " + std::to_string(i) + " is " +
                         (std::isnan(x[i]) ? "NaN" : "infinite"));
}

template <std::size_t N>
struct attribute_io<std::array<double, N>> {
  static void write(std::ostream& out, const std::array<double, N>& a) {
    out.write(reinterpret_cast<const char*>(a.data()), sizeof(double) * N);
  }
  static void read(std::istream& in, std::array<double, N>& a) {
    in.read(reinterpret_cast<char*>(a.data()), sizeof(double) * N);
    if (in) check_finite(a.data(), N);
  }
  static void print(std::ostream& out, const std::array<double, N>& a) {
    out << '[';
    for (std::size_t i = 0; i < N; ++i) out << (i ? ", " : "") << a[i];
    out << ']';
  }
};

template <>
struct attribute_io<std::vector<double>> {
  static void write(std::ostream& out, const std::vector<double>& a) {
    const auto n = static_cast<std::uint32_t>(a.size());
    out.write(reinterpret_cast<const char*>(&n), sizeof n);
    out.write(reinterpret_cast<const char*>(a.data()),
              static_cast<std::streamsize>(sizeof(double) * n));
  }
  static void read(std::istream& in, std::vector<double>& a) {
    std::uint32_t n = 0;
    in.read(reinterpret_cast<char*>(&n), sizeof n);
    // A corrupt length must not allocate gigabytes: attributes are at most a few thousand values.
    if (!in || n > (1u << 20))
      throw format_error("ARG: corrupt attribute length " + std::to_string(n));
    a.resize(n);
    in.read(reinterpret_cast<char*>(a.data()), static_cast<std::streamsize>(sizeof(double) * n));
    if (in) check_finite(a.data(), n);
  }
  static void print(std::ostream& out, const std::vector<double>& a) {
    out << '[';
    for (std::size_t i = 0; i < a.size(); ++i) out << (i ? ", " : "") << a[i];
    out << ']';
  }
};

template <>
struct attribute_io<no_binary> {
  static void write(std::ostream&, const no_binary&) {}
  static void read(std::istream&, no_binary&) {}
  static void print(std::ostream& out, const no_binary&) { out << "[]"; }
};

}  // namespace detail

/// What a stream of `write` holds after the nodes, each value with the fields of those before:
/// the formats of earlier arges, which database files of versions 5 (`nodes`) and 6 (`whole`)
/// hold.
enum class arg_fields : std::uint8_t { nodes, whole, area };

/// Writes `g` in binary (native endianness): node count (uint32), then per node its unary and
/// binary attributes, then the count of `whole` (uint8, 0 or 1) and its attributes, then the
/// count of `area` (uint32, 0 or the node count) and its values (doubles).
template <class U, class B>
void write(std::ostream& out, const arg<U, B>& g) {
  const auto n = static_cast<std::uint32_t>(g.node_count());
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  for (std::size_t i = 0; i < g.node_count(); ++i) {
    detail::attribute_io<U>::write(out, g.unary[i]);
    detail::attribute_io<B>::write(out, g.binary[i]);
  }
  if (g.whole.size() > 1)
    throw invalid_argument("ARG: " + std::to_string(g.whole.size()) +
                           " whole-object attributes, not 0 or 1");
  if (!g.area.empty() && g.area.size() != g.node_count())
    throw invalid_argument("ARG: " + std::to_string(g.area.size()) + " area shares for " +
                           std::to_string(g.node_count()) + " nodes");
  const auto w = static_cast<std::uint8_t>(g.whole.size());
  out.write(reinterpret_cast<const char*>(&w), sizeof w);
  for (const U& u : g.whole) detail::attribute_io<U>::write(out, u);
  const auto a = static_cast<std::uint32_t>(g.area.size());
  out.write(reinterpret_cast<const char*>(&a), sizeof a);
  out.write(reinterpret_cast<const char*>(g.area.data()),
            static_cast<std::streamsize>(sizeof(double) * a));
}

/// Reads what `write` wrote; throws `format_error` on a truncated or corrupt stream (an area
/// share that is negative or not finite is corrupt). `fields` reads the format of an earlier
/// arges, which ended after them (see `arg_fields`); the fields it lacks are left empty.
template <class U, class B>
void read(std::istream& in, arg<U, B>& g, arg_fields fields = arg_fields::area) {
  std::uint32_t n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  // An object has at most a few dozen parts; a larger count is corruption, not data.
  if (!in || n == 0 || n > 4096) throw format_error("ARG: corrupt node count " + std::to_string(n));
  g.unary.assign(n, U{});
  g.binary.assign(n, B{});
  for (std::size_t i = 0; i < n; ++i) {
    detail::attribute_io<U>::read(in, g.unary[i]);
    detail::attribute_io<B>::read(in, g.binary[i]);
  }
  if (!in) throw format_error("ARG: truncated after " + std::to_string(n) + " nodes announced");
  g.whole.clear();
  g.area.clear();
  if (fields < arg_fields::whole) return;
  std::uint8_t w = 0;
  in.read(reinterpret_cast<char*>(&w), sizeof w);
  if (!in || w > 1) throw format_error("ARG: corrupt whole-object count " + std::to_string(w));
  g.whole.assign(w, U{});
  for (U& u : g.whole) detail::attribute_io<U>::read(in, u);
  if (!in) throw format_error("ARG: truncated in its whole-object attributes");
  if (fields < arg_fields::area) return;
  std::uint32_t a = 0;
  in.read(reinterpret_cast<char*>(&a), sizeof a);
  if (!in || (a != 0 && a != n))
    throw format_error("ARG: corrupt area count " + std::to_string(a) + " for " +
                       std::to_string(n) + " nodes");
  g.area.assign(a, 0.0);
  in.read(reinterpret_cast<char*>(g.area.data()), static_cast<std::streamsize>(sizeof(double) * a));
  if (!in) throw format_error("ARG: truncated in its area shares");
  for (std::size_t i = 0; i < a; ++i)
    if (!(g.area[i] >= 0) || !std::isfinite(g.area[i]))
      throw format_error("ARG: corrupt area share " + std::to_string(g.area[i]) + " of node " +
                         std::to_string(i));
}

/// Prints `g` one node per line: "0 core u=[...]", "1 protrusion u=[...] b=[...]" (and
/// " area=S" when its area shares are known), then
/// "whole u=[...]" when it has whole-object attributes.
template <class U, class B>
std::ostream& operator<<(std::ostream& out, const arg<U, B>& g) {
  for (std::size_t i = 0; i < g.node_count(); ++i) {
    out << i << (i == 0 ? " core u=" : " protrusion u=");
    detail::attribute_io<U>::print(out, g.unary[i]);
    if (i > 0) {
      out << " b=";
      detail::attribute_io<B>::print(out, g.binary[i]);
    }
    if (!g.area.empty()) out << " area=" << g.area[i];
    out << '\n';
  }
  for (const U& u : g.whole) {
    out << "whole u=";
    detail::attribute_io<U>::print(out, u);
    out << '\n';
  }
  return out;
}

}  // namespace arges
