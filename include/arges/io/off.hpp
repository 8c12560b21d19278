// arges/io/off.hpp: the OFF reader: "OFF" (or COFF, NOFF, STOFF and their combinations: extra
// values on a line are colours, normals or texture coordinates, ignored), a line of vertex,
// face and edge counts, one vertex per line (3 coordinates first), one face per line (a count
// n and n indices first). '#' starts a comment anywhere. The homogeneous (4OFF), n-dimensional
// (nOFF), skeleton and binary variants are refused by name.
//
// `parse_triangle_off` is a one-pass fast path for the common file: triangles only, no
// comment, no colour; it gives the same mesh as `parse_off` or declines (nullopt).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "arges/io/mesh_soup.hpp"
#include "arges/mesh/eigen_mesh.hpp"

namespace arges::io {

namespace detail {
// A value as a message quotes it: the number, or the token when it saturated.
inline std::string value_text(std::string_view token, long long value) {
  if (value == std::numeric_limits<long long>::max() ||
      value == std::numeric_limits<long long>::min())
    return excerpt(token, 24);
  return std::to_string(value);
}
}  // namespace detail

/// The points and polygons of the OFF text `text`; errors are `invalid_mesh` prefixed by `name`
/// and name the line: "m.off: unreadable: line 7: truncated file: ...".
inline mesh_soup parse_off(std::string_view text, std::string_view name = {}) {
  line_scanner s(text);
  std::vector<std::string_view> tk;
  if (!s.next(tk)) read_error(name, mesh_defect::empty, "the file has no data");
  const std::string_view keyword = tk[0];
  std::size_t prefix = 0;  // [ST][C][N]OFF
  if (keyword.substr(0, 2) == "ST") prefix += 2;
  if (keyword.substr(prefix, 1) == "C") ++prefix;
  if (keyword.substr(prefix, 1) == "N") ++prefix;
  const bool variant = keyword.size() > 3 && (keyword.ends_with("OFF") || keyword.ends_with("SKEL"));
  if (keyword.substr(prefix) != "OFF" || (tk.size() > 1 && tk[1] == "BINARY")) {
    if (variant || (tk.size() > 1 && tk[1] == "BINARY"))
      read_error(name, mesh_defect::unreadable,
                 at_line(s.line()) + "the OFF variant " +
                     excerpt(tk.size() > 1 && tk[1] == "BINARY" ? "OFF BINARY" : keyword) +
                     " is not read (arges reads ASCII OFF, COFF, NOFF, STOFF)");
    read_error(name, mesh_defect::unreadable,
               at_line(s.line()) + "expected the keyword OFF, found " + excerpt(keyword));
  }
  std::size_t first = 1;
  if (tk.size() == 1) {
    if (!s.next(tk))
      read_error(name, mesh_defect::unreadable, "truncated file: no counts after OFF");
    first = 0;
  }
  // Counts up to the largest int: an eigen_mesh indexes with int.
  constexpr long long max_count = std::numeric_limits<int>::max();
  long long counts[3] = {-1, -1, -1};
  if (tk.size() == first + 3)
    for (std::size_t k = 0; k < 3; ++k)
      counts[k] = parse_integer(tk[first + k]).value_or(-1);
  if (counts[0] < 0 || counts[1] < 0 || counts[2] < 0)
    read_error(name, mesh_defect::unreadable,
               at_line(s.line()) + "expected the vertex, face and edge counts, 3 integers");
  for (std::size_t k = 0; k < 2; ++k)
    if (counts[k] > max_count)
      read_error(name, mesh_defect::unreadable,
                 at_line(s.line()) + "the " + (k == 0 ? "vertex" : "face") + " count " +
                     detail::value_text(tk[first + k], counts[k]) + " is out of range (0 to " +
                     std::to_string(max_count) + ")");
  const auto vertices = static_cast<std::size_t>(counts[0]),
             faces = static_cast<std::size_t>(counts[1]);
  const std::string announced = "the header announces " + std::to_string(vertices) +
                                " vertices and " + std::to_string(faces) + " faces";
  mesh_soup soup;
  // Reserved as far as the bytes left can hold them ("0 0 0\n", "0\n"), not as announced.
  soup.points.reserve(std::min(vertices, s.bytes_left() / 6));
  soup.polygons.reserve(std::min(faces, s.bytes_left() / 2));
  auto truncated = [&](std::size_t read, const char* what) {
    read_error(name, mesh_defect::unreadable,
               "truncated file: " + announced + ", the file ends at line " +
                   std::to_string(s.line()) + " after " + std::to_string(read) + " " + what);
  };
  for (std::size_t v = 0; v < vertices; ++v) {
    if (!s.next(tk)) truncated(v, "vertices");
    soup.points.push_back(parse_point(tk, 0, name, [&] {
      return at_line(s.line()) + "vertex " + std::to_string(v);
    }));
  }
  for (std::size_t f = 0; f < faces; ++f) {
    if (!s.next(tk)) truncated(f, "faces");
    const auto where = [&] { return at_line(s.line()) + "face " + std::to_string(f); };
    const auto n = parse_integer(tk[0]);
    if (!n || *n < 0 || static_cast<unsigned long long>(*n) > tk.size() - 1)
      read_error(name, mesh_defect::unreadable,
                 where() + ": expected a vertex count and as many indices");
    std::vector<std::size_t> polygon(static_cast<std::size_t>(*n));
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const std::string_view t = tk[k + 1];
      const auto i = parse_integer(t);
      if (!i)
        read_error(name, mesh_defect::unreadable, where() + ": " + excerpt(t) + " is not an index");
      if (*i < 0 || static_cast<unsigned long long>(*i) >= vertices)
        read_error(name, mesh_defect::index_out_of_range,
                   where() + " names vertex " + detail::value_text(t, *i) + " of " +
                       std::to_string(vertices));
      polygon[k] = static_cast<std::size_t>(*i);
    }
    soup.polygons.push_back(std::move(polygon));
  }
  if (s.next(tk))
    read_error(name, mesh_defect::unreadable,
               at_line(s.line()) + "data after the last face: " + announced);
  return soup;
}

/// The triangle mesh of a common OFF text: "OFF", the counts, one vertex of 3 finite
/// coordinates per line, one triangle "3 a b c" (indices in range) per line, nothing else (no
/// comment, no colour, no other header). Numbers by std::from_chars, correctly rounded as
/// `parse_off` rounds them: the same doubles. nullopt for anything else, and for counts the
/// text is too short to hold, before anything is allocated.
inline std::optional<eigen_mesh> parse_triangle_off(std::string_view text) {
  if (text.find('#') != std::string_view::npos) return std::nullopt;
  const char* p = text.data();
  const char* const end = p + text.size();
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  auto skip_space = [&] {  // any whitespace, newlines included
    while (p < end && (blank(*p) || *p == '\n')) ++p;
  };
  auto at_line_end = [&] {  // only blanks, then a newline or the end
    while (p < end && blank(*p)) ++p;
    if (p == end) return true;
    if (*p != '\n') return false;
    ++p;
    return true;
  };
  skip_space();
  if (end - p < 3 || std::string_view(p, 3) != "OFF") return std::nullopt;
  p += 3;
  if (p < end && !blank(*p) && *p != '\n') return std::nullopt;  // COFF, OFF3, ...
  auto skip_blanks = [&] {  // within the line
    while (p < end && blank(*p)) ++p;
  };
  // One number, after blanks, that ends where its token ends ("1-0" and "1.5.5" are no
  // numbers of this path: parse_off refuses them by name).
  auto number = [&](auto& x) {
    skip_blanks();
    const auto r = std::from_chars(p, end, x);
    if (r.ec != std::errc() || (r.ptr < end && !blank(*r.ptr) && *r.ptr != '\n')) return false;
    p = r.ptr;
    return true;
  };
  long long counts[3];
  skip_space();
  for (long long& c : counts)
    if (!number(c) || c < 0) return std::nullopt;
  if (!at_line_end() || counts[0] == 0 || counts[1] == 0 ||
      counts[0] > std::numeric_limits<int>::max() || counts[1] > std::numeric_limits<int>::max())
    return std::nullopt;
  // A vertex line takes 6 bytes at least ("0 0 0\n"), a triangle 8 ("3 0 1 2\n").
  if (6 * counts[0] + 8 * counts[1] > end - p + 1) return std::nullopt;
  eigen_mesh m;
  const auto nv = static_cast<Eigen::Index>(counts[0]), nf = static_cast<Eigen::Index>(counts[1]);
  // Row-major reading into the column-major matrices: through a buffer.
  std::vector<double> xyz(static_cast<std::size_t>(3 * nv));
  for (std::size_t i = 0; i < xyz.size(); ++i) {
    if (i % 3 == 0) skip_space();
    if (!number(xyz[i]) || !std::isfinite(xyz[i])) return std::nullopt;
    if (i % 3 == 2 && !at_line_end()) return std::nullopt;
  }
  std::vector<int> tri(static_cast<std::size_t>(3 * nf));
  for (Eigen::Index f = 0; f < nf; ++f) {
    skip_space();
    int n = 0;
    if (!number(n) || n != 3) return std::nullopt;
    for (int k = 0; k < 3; ++k) {
      int i = 0;
      if (!number(i) || i < 0 || i >= nv) return std::nullopt;
      tri[static_cast<std::size_t>(3 * f + k)] = i;
    }
    if (!at_line_end()) return std::nullopt;
  }
  skip_space();
  if (p != end) return std::nullopt;
  m.V = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(xyz.data(), nv,
                                                                                    3);
  m.F = Eigen::Map<const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>>(tri.data(), nf, 3);
  return m;
}

}  // namespace arges::io
