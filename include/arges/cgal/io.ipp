// arges/cgal/io.ipp: the definitions of cgal/io.hpp (CGAL's readers, the one-pass OFF parser,
// the diagnosis of a file CGAL's readers refuse). Included by io.hpp when header-only, by
// src/cgal_compiled.cpp otherwise.
#pragma once

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>

#include "arges/cgal/io.hpp"

namespace arges {

namespace detail {

[[noreturn]] ARGES_CGAL_INLINE void read_error(const std::filesystem::path& path, mesh_defect d,
                                               const std::string& where_and_why) {
  const std::string prefix = path.empty() ? "" : path.string() + ": ";
  throw invalid_mesh(d, prefix + to_string(d) + ": " + where_and_why);
}

// The lines of a text file with their numbers, comments ('#' to the end of the line) and
// blank lines skipped, each split into whitespace-separated tokens.
class line_scanner {
 public:
  explicit line_scanner(std::string text) : text_(std::move(text)) {}
  bool next(std::vector<std::string_view>& tokens) {
    tokens.clear();
    while (pos_ < text_.size() && tokens.empty()) {
      ++line_;
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string::npos) end = text_.size();
      std::string_view l(text_.data() + pos_, end - pos_);
      pos_ = end + 1;
      l = l.substr(0, l.find('#'));
      std::size_t i = 0;
      while (i < l.size()) {
        while (i < l.size() && std::isspace(static_cast<unsigned char>(l[i]))) ++i;
        const std::size_t b = i;
        while (i < l.size() && !std::isspace(static_cast<unsigned char>(l[i]))) ++i;
        if (i > b) tokens.push_back(l.substr(b, i - b));
      }
    }
    return !tokens.empty();
  }
  std::size_t line() const { return line_; }

 private:
  std::string text_;
  std::size_t pos_ = 0, line_ = 0;
};

// A token of the input as an error message quotes it: at most 16 bytes, printable ASCII as
// it is, any other byte as \xNN, "..." when cut, in single quotes. A binary file read as text
// yields one token of hundreds of raw bytes; the message stays one short, printable line.
ARGES_CGAL_INLINE std::string excerpt(std::string_view t, std::size_t max_bytes) {
  std::string out = "'";
  for (std::size_t i = 0; i < t.size() && i < max_bytes; ++i) {
    const auto c = static_cast<unsigned char>(t[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\' && c != '\'') {
      out += static_cast<char>(c);
    } else {
      static constexpr char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (t.size() > max_bytes) out += "...";
  return out + "'";
}

ARGES_CGAL_INLINE std::optional<double> parse_number(std::string_view t) {
  const std::string s(t);
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || s.empty()) return std::nullopt;
  return x;
}

ARGES_CGAL_INLINE std::optional<long long> parse_integer(std::string_view t) {
  const std::string s(t);
  char* end = nullptr;
  const long long x = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size() || s.empty()) return std::nullopt;
  return x;
}

ARGES_CGAL_INLINE std::string at_line(std::size_t line) {
  return "line " + std::to_string(line) + ": ";
}

// Checks the coordinates of a vertex line; `first` is the index of the first coordinate.
ARGES_CGAL_INLINE void check_vertex_line(const std::filesystem::path& path, const line_scanner& s,
                                         const std::vector<std::string_view>& tk, std::size_t first,
                                         std::size_t v) {
  const std::string where = at_line(s.line()) + "vertex " + std::to_string(v);
  if (tk.size() < first + 3)
    read_error(path, mesh_defect::unreadable,
               where + " has " + std::to_string(tk.size() - first) + " coordinates, not 3");
  for (std::size_t k = first; k < first + 3; ++k) {
    const auto x = parse_number(tk[k]);
    if (!x)
      read_error(path, mesh_defect::unreadable, where + ": " + excerpt(tk[k]) + " is not a number");
    if (!std::isfinite(*x))
      read_error(path, mesh_defect::non_finite_coordinate,
                 where + " has the coordinate " + excerpt(tk[k]));
  }
}

// Why CGAL's OFF reader failed, with the line; returns when the scan finds nothing wrong.
ARGES_CGAL_INLINE void diagnose_off(const std::filesystem::path& path, std::string text) {
  line_scanner s(std::move(text));
  std::vector<std::string_view> tk;
  if (!s.next(tk)) read_error(path, mesh_defect::empty, "the file has no data");
  if (tk[0] != "OFF") {
    if (tk[0].size() > 3 && tk[0].substr(tk[0].size() - 3) == "OFF") return;  // COFF, NOFF...
    read_error(path, mesh_defect::unreadable,
               at_line(s.line()) + "expected the keyword OFF, found " + excerpt(tk[0]));
  }
  std::size_t first = 1;
  if (tk.size() == 1) {
    if (!s.next(tk))
      read_error(path, mesh_defect::unreadable, "truncated file: no counts after OFF");
    first = 0;
  }
  std::optional<long long> nv, nf;
  if (tk.size() >= first + 2) nv = parse_integer(tk[first]), nf = parse_integer(tk[first + 1]);
  if (!nv || !nf || *nv < 0 || *nf < 0)
    read_error(path, mesh_defect::unreadable,
               at_line(s.line()) + "expected the vertex, face and edge counts");
  const auto vertices = static_cast<std::size_t>(*nv), faces = static_cast<std::size_t>(*nf);
  const std::string announced = "the header announces " + std::to_string(vertices) +
                                " vertices and " + std::to_string(faces) + " faces";
  for (std::size_t v = 0; v < vertices; ++v) {
    if (!s.next(tk))
      read_error(path, mesh_defect::unreadable,
                 "truncated file: " + announced + ", the file ends at line " +
                     std::to_string(s.line()) + " after " + std::to_string(v) + " vertices");
    check_vertex_line(path, s, tk, 0, v);
  }
  for (std::size_t f = 0; f < faces; ++f) {
    if (!s.next(tk))
      read_error(path, mesh_defect::unreadable,
                 "truncated file: " + announced + ", the file ends at line " +
                     std::to_string(s.line()) + " after " + std::to_string(f) + " faces");
    const std::string where = at_line(s.line()) + "face " + std::to_string(f);
    const auto n = parse_integer(tk[0]);
    if (!n || *n < 1 || tk.size() < static_cast<std::size_t>(*n) + 1)
      read_error(path, mesh_defect::unreadable,
                 where + ": expected a vertex count and as many indices");
    for (std::size_t k = 1; k <= static_cast<std::size_t>(*n); ++k) {
      const auto i = parse_integer(tk[k]);
      if (!i)
        read_error(path, mesh_defect::unreadable,
                   where + ": " + excerpt(tk[k]) + " is not an index");
      if (*i < 0 || static_cast<std::size_t>(*i) >= vertices)
        read_error(
            path, mesh_defect::index_out_of_range,
            where + " names vertex " + std::to_string(*i) + " of " + std::to_string(vertices));
    }
  }
}

// Why CGAL's OBJ reader failed, with the line; returns when the scan finds nothing wrong.
ARGES_CGAL_INLINE void diagnose_obj(const std::filesystem::path& path, std::string text) {
  line_scanner s(std::move(text));
  std::vector<std::string_view> tk;
  std::size_t vertices = 0, faces = 0;
  struct reference {
    std::size_t line, face;
    long long index;
  };
  std::vector<reference> refs;
  while (s.next(tk)) {
    if (tk[0] == "v") {
      check_vertex_line(path, s, tk, 1, vertices++);
    } else if (tk[0] == "f") {
      for (std::size_t k = 1; k < tk.size(); ++k) {
        const auto i = parse_integer(tk[k].substr(0, tk[k].find('/')));
        if (!i || *i == 0)
          read_error(path, mesh_defect::unreadable,
                     at_line(s.line()) + "face " + std::to_string(faces) + ": " + excerpt(tk[k]) +
                         " is not an index");
        // Negative indices count back from the last vertex read so far.
        refs.push_back({s.line(), faces, *i > 0 ? *i - 1 : static_cast<long long>(vertices) + *i});
      }
      ++faces;
    }
  }
  if (vertices == 0 && faces == 0) read_error(path, mesh_defect::empty, "the file has no data");
  for (const auto& r : refs)
    if (r.index < 0 || static_cast<std::size_t>(r.index) >= vertices)
      read_error(path, mesh_defect::index_out_of_range,
                 at_line(r.line) + "face " + std::to_string(r.face) + " names vertex " +
                     std::to_string(r.index) + " (0-based) of " + std::to_string(vertices));
}

// CGAL's STL reader merges equal points through an ordered map, which a NaN corrupts (it
// compares equal to everything): the coordinates are checked before CGAL sees them.
ARGES_CGAL_INLINE void check_stl_coordinates(const std::filesystem::path& path,
                                             const std::string& bytes) {
  std::uint32_t count = 0;
  if (bytes.size() >= 84) std::memcpy(&count, bytes.data() + 80, 4);
  if (bytes.size() >= 84 && bytes.size() == 84 + 50 * std::size_t{count}) {
    for (std::size_t t = 0; t < count; ++t)
      for (std::size_t k = 0; k < 3; ++k) {
        float x[3];
        std::memcpy(x, bytes.data() + 84 + 50 * t + 12 * (k + 1), sizeof x);
        if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
          read_error(path, mesh_defect::non_finite_coordinate,
                     "triangle " + std::to_string(t) + ", corner " + std::to_string(k) +
                         " has a NaN or infinite coordinate");
      }
    return;
  }
  line_scanner s(bytes);
  std::vector<std::string_view> tk;
  while (s.next(tk))
    if (tk[0] == "vertex" && tk.size() >= 4)
      for (std::size_t k = 1; k < 4; ++k)
        if (const auto x = parse_number(tk[k]); x && !std::isfinite(*x))
          read_error(path, mesh_defect::non_finite_coordinate,
                     at_line(s.line()) + "vertex has the coordinate " + excerpt(tk[k]));
}

ARGES_CGAL_INLINE std::string extension_of(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// A polygon's fan from its first vertex when the polygon is convex (every corner turns the
// same way as the polygon's Newell normal); an empty result otherwise.
ARGES_CGAL_INLINE std::vector<std::array<std::size_t, 3>> convex_fan(
    const std::vector<cgal_point>& points, const std::vector<std::size_t>& p) {
  const std::size_t n = p.size();
  auto at = [&](std::size_t k) {
    const auto& q = points[p[k % n]];
    return Eigen::Vector3d(q.x(), q.y(), q.z());
  };
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < n; ++k) normal += at(k).cross(at(k + 1));
  for (std::size_t k = 0; k < n; ++k)
    if (!((at(k + 1) - at(k)).cross(at(k + 2) - at(k + 1)).dot(normal) > 0)) return {};
  std::vector<std::array<std::size_t, 3>> fan;
  for (std::size_t k = 1; k + 1 < n; ++k) fan.push_back({p[0], p[k], p[k + 1]});
  return fan;
}

}  // namespace detail

ARGES_CGAL_INLINE polygon_soup read_polygon_soup(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    detail::read_error(path, mesh_defect::unreadable, "no such file");
  const std::string ext = detail::extension_of(path);
  if (ext != ".off" && ext != ".obj" && ext != ".ply" && ext != ".stl")
    detail::read_error(
        path, mesh_defect::unreadable,
        "unknown format " + detail::excerpt(ext) + " (arges reads .off, .obj, .ply, .stl)");
  if (fs::file_size(path, ec) == 0) detail::read_error(path, mesh_defect::empty, "empty file");

  polygon_soup s;
  const std::string name = path.string();
  bool ok = false;
  // Quiet: the PLY reader prints by default; the reasons of a failure are found below.
  const auto quiet = CGAL::parameters::verbose(false);
  if (ext == ".off") ok = CGAL::IO::read_OFF(name, s.points, s.polygons, quiet);
  if (ext == ".obj") ok = CGAL::IO::read_OBJ(name, s.points, s.polygons, quiet);
  if (ext == ".ply") ok = CGAL::IO::read_PLY(name, s.points, s.polygons, quiet);
  if (ext == ".stl") {
    std::ifstream in(path, std::ios::binary);
    detail::check_stl_coordinates(
        path, std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
    ok = CGAL::IO::read_STL(name, s.points, s.polygons, quiet);
  }
  if (!ok && (ext == ".off" || ext == ".obj")) {
    std::ifstream in(path, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (ext == ".off") detail::diagnose_off(path, std::move(text));
    if (ext == ".obj") detail::diagnose_obj(path, std::move(text));
  }
  if (!ok)
    detail::read_error(path, mesh_defect::unreadable,
                       "CGAL's " + ext.substr(1) + " reader failed on a malformed file");

  if (s.points.empty() || s.polygons.empty())
    detail::read_error(path, mesh_defect::empty,
                       "no vertex or no face: the file holds " + std::to_string(s.points.size()) +
                           " vertices and " + std::to_string(s.polygons.size()) + " faces");
  // Binary PLY and STL carry raw floats: NaN passes their readers.
  for (std::size_t v = 0; v < s.points.size(); ++v) {
    const auto& p = s.points[v];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
      std::ostringstream o;
      o << "vertex " << v << " is (" << p.x() << ", " << p.y() << ", " << p.z() << ")";
      detail::read_error(path, mesh_defect::non_finite_coordinate, o.str());
    }
  }
  for (std::size_t f = 0; f < s.polygons.size(); ++f) {
    for (std::size_t i : s.polygons[f])
      if (i >= s.points.size())
        detail::read_error(path, mesh_defect::index_out_of_range,
                           "face " + std::to_string(f) + " names vertex " + std::to_string(i) +
                               " of " + std::to_string(s.points.size()));
  }
  return s;
}

ARGES_CGAL_INLINE eigen_mesh triangulate(const polygon_soup& soup,
                                         const std::filesystem::path& path) {
  std::vector<std::array<std::size_t, 3>> triangles;
  triangles.reserve(soup.polygons.size());
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const auto& p = soup.polygons[f];
    if (p.size() < 3)
      detail::read_error(
          path, mesh_defect::degenerate_face,
          "face " + std::to_string(f) + " has " + std::to_string(p.size()) + " vertices");
    if (p.size() == 3) {
      triangles.push_back({p[0], p[1], p[2]});
      continue;
    }
    const auto fan = detail::convex_fan(soup.points, p);
    if (fan.empty())
      detail::read_error(path, mesh_defect::unreadable,
                         "face " + std::to_string(f) + " is a polygon of " +
                             std::to_string(p.size()) +
                             " vertices that is not convex (arges triangulates convex ones)");
    triangles.insert(triangles.end(), fan.begin(), fan.end());
  }
  eigen_mesh m;
  m.V.resize(static_cast<Eigen::Index>(soup.points.size()), 3);
  for (std::size_t v = 0; v < soup.points.size(); ++v) {
    const auto& p = soup.points[v];
    m.V.row(static_cast<Eigen::Index>(v)) << p.x(), p.y(), p.z();
  }
  m.F.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t f = 0; f < triangles.size(); ++f)
    for (int k = 0; k < 3; ++k)
      m.F(static_cast<Eigen::Index>(f), k) = static_cast<int>(triangles[f][k]);
  return m;
}

namespace detail {

// The common OFF file in one pass: "OFF", the counts, one vertex of 3 finite coordinates per
// line, one triangle "3 a b c" (indices in range) per line, nothing else (no comment, no
// colour, no other header). Numbers by std::from_chars, correctly rounded as CGAL's stream
// reader: the same doubles. Anything else gives nullopt, and the caller reads the file with
// CGAL's reader, whose errors the diagnosis explains.
ARGES_CGAL_INLINE std::optional<eigen_mesh> parse_triangle_off(std::string_view text) {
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
  long long counts[3];
  for (long long& c : counts) {
    skip_space();
    const auto r = std::from_chars(p, end, c);
    if (r.ec != std::errc() || c < 0) return std::nullopt;
    p = r.ptr;
  }
  if (!at_line_end() || counts[0] == 0 || counts[1] == 0 ||
      counts[0] > std::numeric_limits<int>::max() || counts[1] > std::numeric_limits<int>::max())
    return std::nullopt;
  eigen_mesh m;
  const auto nv = static_cast<Eigen::Index>(counts[0]), nf = static_cast<Eigen::Index>(counts[1]);
  // Row-major reading into the column-major matrices: through a buffer.
  std::vector<double> xyz(static_cast<std::size_t>(3 * nv));
  for (double& x : xyz) {
    skip_space();
    const auto r = std::from_chars(p, end, x);
    if (r.ec != std::errc() || !std::isfinite(x)) return std::nullopt;
    p = r.ptr;
  }
  std::vector<int> tri(static_cast<std::size_t>(3 * nf));
  for (Eigen::Index f = 0; f < nf; ++f) {
    skip_space();
    int n = 0;
    auto r = std::from_chars(p, end, n);
    if (r.ec != std::errc() || n != 3) return std::nullopt;
    p = r.ptr;
    for (int k = 0; k < 3; ++k) {
      while (p < end && blank(*p)) ++p;
      int i = 0;
      r = std::from_chars(p, end, i);
      if (r.ec != std::errc() || i < 0 || i >= nv) return std::nullopt;
      p = r.ptr;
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

ARGES_CGAL_INLINE std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string text;
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size <= 0) return text;
  text.resize(static_cast<std::size_t>(size));
  in.seekg(0);
  in.read(text.data(), size);
  if (!in) text.clear();
  return text;
}

// The triangle mesh of a common OFF file (`parse_triangle_off`), nullopt for anything else,
// another format included.
ARGES_CGAL_INLINE std::optional<eigen_mesh> read_common_off(const std::filesystem::path& path) {
  if (extension_of(path) != ".off") return std::nullopt;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  const std::string text = file_bytes(path);
  if (text.empty()) return std::nullopt;
  return parse_triangle_off(text);
}

}  // namespace detail

ARGES_CGAL_INLINE eigen_mesh read_mesh(const std::filesystem::path& path) {
  if (auto m = detail::read_common_off(path)) return std::move(*m);
  return triangulate(read_polygon_soup(path), path);
}

ARGES_CGAL_INLINE topology read_topology(const std::filesystem::path& path) {
  const eigen_mesh m = read_mesh(path);
  try {
    return make_topology(m);
  } catch (const invalid_mesh& e) {
    throw invalid_mesh(e.defect(), path.string() + ": " + e.what());
  }
}

ARGES_CGAL_INLINE CGAL::Surface_mesh<cgal_point> read_surface_mesh(
    const std::filesystem::path& path) {
  const eigen_mesh m = read_mesh(path);
  try {
    validate(m);
  } catch (const invalid_mesh& e) {
    throw invalid_mesh(e.defect(), path.string() + ": " + e.what());
  }
  return to_surface_mesh(m);
}

}  // namespace arges
