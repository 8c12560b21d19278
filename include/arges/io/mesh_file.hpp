// arges/io/mesh_file.hpp: a mesh file read by arges's own readers (off.hpp, obj.hpp, ply.hpp,
// stl.hpp), the format chosen by the extension. Every failure is an `invalid_mesh` whose
// message starts with the path: the readers' own, and any other exception of reading (memory
// exhausted, a length beyond a container's) turned into one.
#pragma once

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <limits>
#include <new>
#include <string>
#include <string_view>
#include <utility>

#include "arges/io/mesh_soup.hpp"
#include "arges/io/obj.hpp"
#include "arges/io/off.hpp"
#include "arges/io/ply.hpp"
#include "arges/io/stl.hpp"

namespace arges::io {

/// The extension of `path`, lower case (".off").
inline std::string extension_of(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// `read()`, with any exception but an arges::error thrown as an `invalid_mesh` (unreadable)
/// that names `path`: reading a mesh fails with a message that says which file.
template <class F>
decltype(auto) reading(const std::filesystem::path& path, F&& read) {
  try {
    return std::forward<F>(read)();
  } catch (const error&) {
    throw;
  } catch (const std::bad_alloc&) {
    read_error(path.string(), mesh_defect::unreadable, "not enough memory to read the file");
  } catch (const std::exception& e) {
    read_error(path.string(), mesh_defect::unreadable,
               std::string("the file cannot be read (") + e.what() + ")");
  }
}

/// The bytes of the file `path`; empty when it cannot be read.
inline std::string file_bytes(const std::filesystem::path& path) {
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

/// The points and polygons of `bytes`, a file of the format `extension` (".off", ".obj",
/// ".ply", ".stl"), errors prefixed by `name`; at least one point and one polygon, every
/// index in range, every coordinate finite, counts within an int.
inline mesh_soup parse_mesh(std::string_view bytes, std::string_view extension,
                            std::string_view name = {}) {
  mesh_soup s;
  if (extension == ".off") s = parse_off(bytes, name);
  else if (extension == ".obj") s = parse_obj(bytes, name);
  else if (extension == ".ply") s = parse_ply(bytes, name);
  else if (extension == ".stl") s = parse_stl(bytes, name);
  else
    read_error(name, mesh_defect::unreadable,
               "unknown format " + excerpt(extension) + " (arges reads .off, .obj, .ply, .stl)");
  if (s.points.empty() || s.polygons.empty())
    read_error(name, mesh_defect::empty,
               "no vertex or no face: the file holds " + std::to_string(s.points.size()) +
                   " vertices and " + std::to_string(s.polygons.size()) + " faces");
  constexpr std::size_t max_count = std::numeric_limits<int>::max();
  if (s.points.size() > max_count || s.polygons.size() > max_count)
    read_error(name, mesh_defect::unreadable,
               std::to_string(s.points.size()) + " vertices and " +
                   std::to_string(s.polygons.size()) + " faces: more than arges indexes (" +
                   std::to_string(max_count) + ")");
  return s;
}

/// The bytes of the mesh file `path`, read once. Throws `invalid_mesh` ("<path>: <defect>:
/// ...") when the file is missing, empty or cannot be read.
inline std::string read_mesh_bytes(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  const std::string name = path.string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) read_error(name, mesh_defect::unreadable, "no such file");
  if (fs::file_size(path, ec) == 0) read_error(name, mesh_defect::empty, "empty file");
  std::string bytes = reading(path, [&] { return file_bytes(path); });
  if (bytes.empty()) read_error(name, mesh_defect::unreadable, "the file cannot be read");
  return bytes;
}

/// The points and polygons of the mesh file `path` (OFF, OBJ, PLY or STL by the extension,
/// case-insensitive). Throws `invalid_mesh` ("<path>: <defect>: ...") when the file is
/// missing, empty, of an unknown format, malformed or truncated, or has an index out of range
/// or a NaN or infinite coordinate.
inline mesh_soup read_mesh_soup(const std::filesystem::path& path) {
  const std::string bytes = read_mesh_bytes(path);
  return reading(path, [&] { return parse_mesh(bytes, extension_of(path), path.string()); });
}

}  // namespace arges::io
