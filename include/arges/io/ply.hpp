// arges/io/ply.hpp: the PLY reader. The header's grammar:
//   ply
//   format ascii|binary_little_endian|binary_big_endian 1.0
//   then lines of: comment ..., obj_info ..., element NAME COUNT,
//                  property TYPE NAME, property list COUNT_TYPE TYPE NAME (after an element)
//   end_header
// with TYPE one of char uchar short ushort int uint float double int8 uint8 int16 uint16
// int32 uint32 float32 float64 (a list's count an integer type). The points are the x, y, z
// of the elements "vertex" (or "vertices"), the polygons the list "vertex_indices" (or
// "vertex_index", of integers) of the elements "face" (or "faces"), every other element and
// property read and ignored. The data must be exactly what the header announces: every value
// a whole token of its type and range (ascii) or its bytes (binary), nothing after the last
// element; a count is checked against the bytes left before anything is allocated for it.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "arges/io/mesh_soup.hpp"

namespace arges::io {

namespace detail {

struct ply_type {
  std::size_t bytes = 0;  // 0: no such type
  bool integer = false, is_signed = false;
};

inline ply_type ply_type_named(std::string_view t) {
  if (t == "char" || t == "int8") return {1, true, true};
  if (t == "uchar" || t == "uint8") return {1, true, false};
  if (t == "short" || t == "int16") return {2, true, true};
  if (t == "ushort" || t == "uint16") return {2, true, false};
  if (t == "int" || t == "int32") return {4, true, true};
  if (t == "uint" || t == "uint32") return {4, true, false};
  if (t == "float" || t == "float32") return {4, false, true};
  if (t == "double" || t == "float64") return {8, false, true};
  return {};
}

struct ply_property {
  std::string name;
  ply_type type;
  ply_type count_type;  // bytes == 0: not a list
  bool list() const { return count_type.bytes != 0; }
};

struct ply_element {
  std::string name;
  std::size_t count = 0, line = 0;
  std::vector<ply_property> properties;
};

// Where a value is, as an error message names it (built only on an error).
struct ply_place {
  const ply_element& element;
  std::size_t item;
  const ply_property& property;
  bool count = false;
  std::string text() const {
    return "element " + name_text(element.name) + " " + std::to_string(item) + ", property " +
           name_text(property.name) + (count ? " (the list's count)" : "");
  }
};

// The values of a PLY body, ascii tokens or binary bytes, one at a time.
class ply_values {
 public:
  ply_values(std::string_view body, int format, std::string_view name, std::size_t first_line)
      : body_(body), tokens_(body, first_line), format_(format), name_(name) {}

  // Throws when the bytes left cannot hold the items of `e` (a value takes 2 bytes at least
  // in ascii, a digit and a separator; its size in binary, a list that of its count).
  void check_room(const ply_element& e) const {
    std::size_t least = 0;
    for (const auto& p : e.properties)
      least += format_ == 0 ? 2 : (p.list() ? p.count_type : p.type).bytes;
    const std::size_t left = format_ == 0 ? tokens_.bytes_left() : body_.size() - at_;
    // In ascii the last value needs no separator.
    if (e.count > (left + (format_ == 0)) / least)
      read_error(name_, mesh_defect::unreadable,
                 "truncated file: line " + std::to_string(e.line) + ": the header announces " +
                     std::to_string(e.count) + " elements " + excerpt(e.name) + ", more than the " +
                     std::to_string(left) + " bytes left can hold");
  }

  // The next value of type `t`, as a double (every PLY type converts to it exactly), or throws
  // naming where it is.
  double get(const ply_type& t, const ply_place& at) {
    if (format_ == 0) {
      const std::string_view token = tokens_.next();
      if (token.empty())
        read_error(name_, mesh_defect::unreadable,
                   "truncated file: the data ends before " + at.text());
      if (t.integer) {
        const auto i = parse_integer(token);
        const long long hi = t.is_signed ? (1LL << (8 * t.bytes - 1)) - 1 : (1LL << (8 * t.bytes)) - 1;
        const long long lo = t.is_signed ? -hi - 1 : 0;
        if (!i || *i < lo || *i > hi)
          read_error(name_, mesh_defect::unreadable,
                     at_line(tokens_.line()) + at.text() + ": " + excerpt(token) +
                         " is not an integer of " + std::to_string(lo) + " to " +
                         std::to_string(hi));
        return static_cast<double>(*i);
      }
      std::optional<double> x;
      if (t.bytes == 4) {
        if (const auto f = parse_real<float>(token)) x = *f;
      } else {
        x = parse_real<double>(token);
      }
      if (!x)
        read_error(name_, mesh_defect::unreadable,
                   at_line(tokens_.line()) + at.text() + ": " + excerpt(token) + " is not a number");
      return *x;
    }
    if (body_.size() - at_ < t.bytes)
      read_error(name_, mesh_defect::unreadable,
                 "truncated file: the data ends before " + at.text());
    unsigned char b[8];
    std::memcpy(b, body_.data() + at_, t.bytes);
    at_ += t.bytes;
    const bool big = format_ == 2;
    if (big != (std::endian::native == std::endian::big)) std::reverse(b, b + t.bytes);
    auto as = [&]<class T>(T) {
      T v;
      std::memcpy(&v, b, sizeof v);
      return static_cast<double>(v);
    };
    if (!t.integer) return t.bytes == 4 ? as(float{}) : as(double{});
    switch (t.bytes) {
      case 1: return t.is_signed ? as(std::int8_t{}) : as(std::uint8_t{});
      case 2: return t.is_signed ? as(std::int16_t{}) : as(std::uint16_t{});
      default: return t.is_signed ? as(std::int32_t{}) : as(std::uint32_t{});
    }
  }

  // Throws when anything but whitespace (ascii) or anything at all (binary) follows the data.
  void check_end() {
    const bool rest = format_ == 0 ? !tokens_.next().empty() : at_ != body_.size();
    if (rest)
      read_error(name_, mesh_defect::unreadable,
                 format_ == 0 ? at_line(tokens_.line()) + "data after the elements the header announces"
                              : std::to_string(body_.size() - at_) +
                                    " bytes after the elements the header announces");
  }

 private:
  std::string_view body_;
  token_scanner tokens_;
  std::size_t at_ = 0;
  int format_;  // 0 ascii, 1 binary little endian, 2 binary big endian
  std::string_view name_;
};

}  // namespace detail

/// The points and polygons of the PLY file `bytes`; errors are `invalid_mesh` prefixed by
/// `name` and name the line or the element: "m.ply: unreadable: line 3: property before any
/// element".
inline mesh_soup parse_ply(std::string_view bytes, std::string_view name = {}) {
  using detail::ply_type_named;
  auto fail = [&](std::size_t line, const std::string& why) {
    read_error(name, mesh_defect::unreadable, at_line(line) + why);
  };
  // The header, line by line.
  std::vector<detail::ply_element> elements;
  int format = -1;
  std::size_t pos = 0, line = 0;
  bool ended = false;
  std::vector<std::string_view> tk;
  while (!ended) {
    if (pos >= bytes.size())
      read_error(name, mesh_defect::unreadable,
                 "truncated header: the file ends at line " + std::to_string(line) +
                     " before end_header");
    ++line;
    std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string_view::npos) eol = bytes.size();
    const std::string_view l = bytes.substr(pos, eol - pos);
    pos = eol + 1;
    tk.clear();
    for (std::size_t i = 0; i < l.size();) {
      while (i < l.size() && is_space(l[i])) ++i;
      const std::size_t b = i;
      while (i < l.size() && !is_space(l[i])) ++i;
      if (i > b) tk.push_back(l.substr(b, i - b));
    }
    if (line == 1) {
      if (tk.size() != 1 || tk[0] != "ply")
        fail(line, "expected the keyword ply, found " + excerpt(tk.empty() ? l : tk[0]));
      continue;
    }
    if (line == 2) {
      if (tk.size() != 3 || tk[0] != "format" || tk[2] != "1.0")
        fail(line, "expected \"format ascii|binary_little_endian|binary_big_endian 1.0\"");
      if (tk[1] == "ascii") format = 0;
      if (tk[1] == "binary_little_endian") format = 1;
      if (tk[1] == "binary_big_endian") format = 2;
      if (format < 0) fail(line, "unknown format " + excerpt(tk[1]));
      continue;
    }
    if (tk.empty()) fail(line, "a blank line in the header");
    if (tk[0] == "comment" || tk[0] == "obj_info") continue;
    if (tk[0] == "end_header" && tk.size() == 1) {
      ended = true;
    } else if (tk[0] == "element") {
      const auto n = tk.size() == 3 ? parse_integer(tk[2]) : std::nullopt;
      if (!n || *n < 0)
        fail(line, "expected \"element NAME COUNT\" with a count of 0 or more");
      elements.push_back({std::string(tk[1]), static_cast<std::size_t>(*n), line, {}});
    } else if (tk[0] == "property") {
      if (elements.empty()) fail(line, "property before any element");
      detail::ply_property p;
      const bool list = tk.size() == 5 && tk[1] == "list";
      if (!list && tk.size() != 3)
        fail(line, "expected \"property TYPE NAME\" or \"property list COUNT_TYPE TYPE NAME\"");
      p.name = tk.back();
      p.type = ply_type_named(tk[list ? 3 : 1]);
      if (p.type.bytes == 0) fail(line, "unknown type " + excerpt(tk[list ? 3 : 1]));
      if (list) {
        p.count_type = ply_type_named(tk[2]);
        if (!p.count_type.integer) fail(line, "a list count of type " + excerpt(tk[2]) + ", not an integer type");
      }
      for (const auto& q : elements.back().properties)
        if (q.name == p.name) fail(line, "a second property " + excerpt(p.name));
      elements.back().properties.push_back(std::move(p));
    } else {
      fail(line, "unknown header line " + excerpt(tk[0]));
    }
  }

  // Which elements and properties hold the mesh.
  auto is = [](const std::string& n, std::string_view a, std::string_view b) { return n == a || n == b; };
  struct role {
    int xyz[3] = {-1, -1, -1};
    int indices = -1;
  };
  std::vector<role> roles(elements.size());
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const auto& el = elements[e];
    const auto& props = el.properties;
    auto find = [&](std::string_view n) {
      for (std::size_t k = 0; k < props.size(); ++k)
        if (props[k].name == n) return static_cast<int>(k);
      return -1;
    };
    if (is(el.name, "vertex", "vertices")) {
      for (int k = 0; k < 3; ++k) {
        const char axis[2] = {static_cast<char>('x' + k), '\0'};
        const int i = find(axis);
        if (i < 0 || props[static_cast<std::size_t>(i)].list())
          fail(el.line, "the element " + excerpt(el.name) + " has no property " + axis);
        roles[e].xyz[k] = i;
      }
    } else if (is(el.name, "face", "faces")) {
      int i = find("vertex_indices");
      if (i < 0) i = find("vertex_index");
      if (i < 0 || !props[static_cast<std::size_t>(i)].list() ||
          !props[static_cast<std::size_t>(i)].type.integer)
        fail(el.line, "the element " + excerpt(el.name) +
                          " has no list of integers vertex_indices (or vertex_index)");
      roles[e].indices = i;
    }
  }

  // The data.
  detail::ply_values values(bytes.substr(std::min(pos, bytes.size())), format, name, line + 1);
  mesh_soup soup;
  std::vector<double> list;
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const auto& el = elements[e];
    if (el.properties.empty()) continue;
    // Grown as the data comes, never reserved by the header's count.
    values.check_room(el);
    const bool vertex = roles[e].xyz[0] >= 0, face = roles[e].indices >= 0;
    for (std::size_t i = 0; i < el.count; ++i) {
      std::array<double, 3> p{};
      for (std::size_t k = 0; k < el.properties.size(); ++k) {
        const auto& prop = el.properties[k];
        const detail::ply_place at{el, i, prop};
        if (!prop.list()) {
          const double x = values.get(prop.type, at);
          for (int a = 0; a < 3; ++a)
            if (vertex && roles[e].xyz[a] == static_cast<int>(k)) {
              if (!std::isfinite(x))
                read_error(name, mesh_defect::non_finite_coordinate,
                           at.text() + " is " + std::to_string(x));
              p[static_cast<std::size_t>(a)] = x;
            }
          continue;
        }
        const double n = values.get(prop.count_type, {el, i, prop, true});
        if (n < 0)
          read_error(name, mesh_defect::unreadable,
                     at.text() + ": a list of " + std::to_string(static_cast<long long>(n)) +
                         " values");
        const bool indices = face && roles[e].indices == static_cast<int>(k);
        list.clear();
        for (std::size_t j = 0; j < static_cast<std::size_t>(n); ++j) {
          const double x = values.get(prop.type, at);
          if (indices) list.push_back(x);
        }
        if (indices) {
          std::vector<std::size_t> polygon(list.size());
          for (std::size_t j = 0; j < list.size(); ++j)
            polygon[j] = list[j] < 0 ? std::numeric_limits<std::size_t>::max()
                                     : static_cast<std::size_t>(list[j]);
          soup.polygons.push_back(std::move(polygon));
        }
      }
      if (vertex) soup.points.push_back(p);
    }
  }
  values.check_end();
  for (std::size_t f = 0; f < soup.polygons.size(); ++f)
    for (std::size_t i : soup.polygons[f])
      if (i >= soup.points.size())
        read_error(name, mesh_defect::index_out_of_range,
                   "face " + std::to_string(f) + " names vertex " +
                       (i == std::numeric_limits<std::size_t>::max() ? std::string("below 0")
                                                                     : std::to_string(i)) +
                       " of " + std::to_string(soup.points.size()));
  return soup;
}

}  // namespace arges::io
