// arges/io/stl.hpp: the STL reader, ascii or binary, as CGAL's reader reads them: equal
// points merged, each point numbered in the order of its first corner. A file that starts
// with "solid " is read as ascii (tokens: solid NAME, then facets "facet ... vertex x y z
// (three times) ... endfacet", each "vertex" followed by three numbers, the words between
// them ignored, then endsolid NAME; another solid may follow); when it is not valid ascii, or
// does not start so, it is binary: an 80-byte header, a little-endian uint32 count of
// triangles and 50 bytes per triangle, the file's size exactly 84 + 50 * count.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <string_view>

#include "arges/io/mesh_soup.hpp"

namespace arges::io {

namespace detail {

// Numbers points in the order of their first corner, equal points once (an ordered map, as
// CGAL's reader: its lexicographic order of the coordinates; -0 equals 0).
class stl_points {
 public:
  explicit stl_points(mesh_soup& soup) : soup_(soup) {}
  std::size_t index(const std::array<double, 3>& p) {
    const auto [it, added] = index_.emplace(p, soup_.points.size());
    if (added) soup_.points.push_back(p);
    return it->second;
  }

 private:
  mesh_soup& soup_;
  std::map<std::array<double, 3>, std::size_t> index_;
};

inline mesh_soup parse_binary_stl(std::string_view bytes, std::string_view name) {
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  mesh_soup soup;
  stl_points points(soup);
  for (std::size_t t = 0; t < count; ++t) {
    std::vector<std::size_t> triangle(3);
    for (std::size_t k = 0; k < 3; ++k) {
      float x[3];
      std::memcpy(x, bytes.data() + 84 + 50 * t + 12 * (k + 1), sizeof x);
      if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
        read_error(name, mesh_defect::non_finite_coordinate,
                   "triangle " + std::to_string(t) + ", corner " + std::to_string(k) +
                       " has a NaN or infinite coordinate");
      triangle[k] = points.index({x[0], x[1], x[2]});
    }
    soup.polygons.push_back(std::move(triangle));
  }
  return soup;
}

inline mesh_soup parse_ascii_stl(std::string_view text, std::string_view name) {
  token_scanner s(text);
  mesh_soup soup;
  stl_points points(soup);
  auto fail = [&](const std::string& why) {
    read_error(name, mesh_defect::unreadable, at_line(s.line()) + why);
  };
  bool in_solid = false, solid_ended = false;
  for (std::string_view t = s.next(); !t.empty(); t = s.next()) {
    if (t == "solid" && !in_solid) {
      in_solid = true;
      s.skip_line();  // the name
    } else if (t == "endsolid" && in_solid) {
      in_solid = false;
      solid_ended = true;
      s.skip_line();
    } else if (t == "facet" && in_solid) {
      const auto where = [&] { return "facet " + std::to_string(soup.polygons.size()); };
      std::vector<std::size_t> triangle;
      for (t = s.next(); t != "endfacet"; t = s.next()) {
        if (t.empty()) fail("truncated file: " + where() + " has no endfacet");
        if (t == "facet" || t == "endsolid" || t == "solid")
          fail(where() + ": " + excerpt(t) + " before its endfacet");
        if (t != "vertex") continue;  // normal, its values, outer loop, endloop
        if (triangle.size() == 3) fail(where() + " has more than 3 vertices");
        std::array<double, 3> p{};
        for (double& x : p) {
          const std::string_view v = s.next();
          const auto r = parse_real<double>(v);
          if (!r) fail(where() + ": " + excerpt(v) + " is not a number");
          if (!std::isfinite(*r))
            read_error(name, mesh_defect::non_finite_coordinate,
                       at_line(s.line()) + "vertex has the coordinate " + excerpt(v));
          x = *r;
        }
        triangle.push_back(points.index(p));
      }
      if (triangle.size() != 3)
        fail(where() + " has " + std::to_string(triangle.size()) + " vertices, not 3");
      soup.polygons.push_back(std::move(triangle));
    } else {
      fail("unexpected " + excerpt(t) + (in_solid ? " in a solid" : " outside a solid"));
    }
  }
  if (soup.polygons.empty()) read_error(name, mesh_defect::empty, "no facet");
  if (in_solid || !solid_ended) fail("truncated file: no endsolid");
  return soup;
}

}  // namespace detail

/// The points and polygons (triangles) of the STL file `bytes`; errors are `invalid_mesh`
/// prefixed by `name` and name the line or the triangle.
inline mesh_soup parse_stl(std::string_view bytes, std::string_view name = {}) {
  std::uint32_t count = 0;
  if (bytes.size() >= 84) std::memcpy(&count, bytes.data() + 80, 4);
  const bool binary_size = bytes.size() >= 84 && bytes.size() == 84 + 50 * std::size_t{count};
  std::size_t start = 0;
  while (start < bytes.size() && is_space(bytes[start])) ++start;
  if (start == bytes.size()) read_error(name, mesh_defect::empty, "the file has no data");
  const std::string_view rest = bytes.substr(start);
  if (rest.size() > 5 && rest.substr(0, 5) == "solid" && is_space(rest[5])) {
    try {
      return detail::parse_ascii_stl(bytes, name);
    } catch (const invalid_mesh&) {
      if (!binary_size) throw;  // a binary file whose header starts with "solid " is binary
    }
  }
  if (!binary_size)
    read_error(name, mesh_defect::unreadable,
               bytes.size() < 84 ? "a binary STL file of " + std::to_string(bytes.size()) +
                                       " bytes, less than its 84-byte header"
                                 : "a binary STL file whose header announces " +
                                       std::to_string(count) + " triangles, " +
                                       std::to_string(84 + 50 * std::size_t{count}) +
                                       " bytes, has " + std::to_string(bytes.size()) + " bytes");
  return detail::parse_binary_stl(bytes, name);
}

}  // namespace arges::io
