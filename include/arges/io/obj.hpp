// arges/io/obj.hpp: the OBJ reader: "v x y z" vertices (values after the third ignored),
// "f i j k ..." polygons (1-based indices, negative ones counting back from the last vertex
// read, "i/t/n" read as i), the statements of the format that carry no geometry (vt, vn, o, g,
// s, usemtl, mtllib, ...) ignored, '#' comments; any other statement is refused, as CGAL's
// reader refuses it.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "arges/io/mesh_soup.hpp"

namespace arges::io {

namespace detail {
// Statements of the OBJ format without a vertex or a face (display, grouping, free-form).
inline bool ignored_obj_statement(std::string_view s) {
  static constexpr std::string_view names[] = {
      "vt",     "vn",       "vp",     "bevel",   "lod",      "ctech",      "c_interp", "usemap",
      "usemtl", "stech",    "d_interp", "mtllib", "shadow_obj", "trace_obj", "o",      "g",
      "s",      "p",        "cstype", "deg",     "step",     "bmat",       "con",      "curv",
      "curv2",  "surf",     "parm",   "trim",    "hole",     "scrv",       "sp",       "end",
      "surf_1", "q0_1",     "q1_1",   "curv2d_1", "surf_2",  "q0_2",       "q1_2",     "curv2d_2",
      "bsp",    "bzp",      "cdc",    "cdp",     "res"};
  for (std::string_view n : names)
    if (s == n) return true;
  return false;
}
}  // namespace detail

/// The points and polygons of the OBJ text `text`; errors are `invalid_mesh` prefixed by `name`
/// and name the line: "m.obj: index_out_of_range: line 8: face 3 names vertex 8 ...".
inline mesh_soup parse_obj(std::string_view text, std::string_view name = {}) {
  line_scanner s(text);
  std::vector<std::string_view> tk;
  mesh_soup soup;
  std::vector<std::size_t> face_lines;
  while (s.next(tk)) {
    if (tk[0] == "v") {
      soup.points.push_back(parse_point(tk, 1, name, [&] {
        return at_line(s.line()) + "vertex " + std::to_string(soup.points.size());
      }));
    } else if (tk[0] == "f") {
      const auto where = [&] {
        return at_line(s.line()) + "face " + std::to_string(soup.polygons.size());
      };
      std::vector<std::size_t> polygon;
      polygon.reserve(tk.size() - 1);
      const auto known = static_cast<long long>(soup.points.size());
      for (std::size_t k = 1; k < tk.size(); ++k) {
        const std::string_view t = tk[k].substr(0, tk[k].find('/'));
        const auto i = parse_integer(t);
        if (!i || *i == 0)
          read_error(name, mesh_defect::unreadable, where() + ": " + excerpt(tk[k]) + " is not an index");
        // Negative indices count back from the last vertex read so far.
        if (*i < 0 && *i < -known)
          read_error(name, mesh_defect::index_out_of_range,
                     where() + " names vertex " + excerpt(t, 24) + " with " + std::to_string(known) +
                         " vertices read so far");
        // 1-based indices up to the largest int (an eigen_mesh's index), checked at the end.
        const long long zero_based = *i > 0 ? *i - 1 : known + *i;
        polygon.push_back(zero_based < std::numeric_limits<int>::max()
                              ? static_cast<std::size_t>(zero_based)
                              : std::size_t{std::numeric_limits<int>::max()});
      }
      soup.polygons.push_back(std::move(polygon));
      face_lines.push_back(s.line());
    } else if (!detail::ignored_obj_statement(tk[0])) {
      read_error(name, mesh_defect::unreadable,
                 at_line(s.line()) + "unknown statement " + excerpt(tk[0]));
    }
  }
  if (soup.points.empty() && soup.polygons.empty())
    read_error(name, mesh_defect::empty, "the file has no data");
  for (std::size_t f = 0; f < soup.polygons.size(); ++f)
    for (std::size_t i : soup.polygons[f])
      if (i >= soup.points.size())
        read_error(name, mesh_defect::index_out_of_range,
                   at_line(face_lines[f]) + "face " + std::to_string(f) + " names vertex " +
                       (i < std::size_t{std::numeric_limits<int>::max()}
                            ? std::to_string(i) + " (0-based)"
                            : "2147483648 or more (1-based)") +
                       " of " + std::to_string(soup.points.size()));
  return soup;
}

}  // namespace arges::io
