// arges/segmentation/seg_file.ipp: the definitions of seg_file.hpp. Included by seg_file.hpp when
// header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <cctype>
#include <charconv>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>

#include "arges/segmentation/seg_file.hpp"

namespace arges {

namespace detail {

ARGES_INLINE void check_seg_labels(std::span<const int> labels) {
  for (std::size_t f = 0; f < labels.size(); ++f)
    if (labels[f] < 0)
      throw invalid_argument("write_seg: face " + std::to_string(f) + " has the negative label " +
                             std::to_string(labels[f]) + "; .seg segment numbers are 0-based");
}

}  // namespace detail

ARGES_INLINE std::vector<int> read_seg(std::istream& in, const std::string& name,
                                       std::optional<std::size_t> face_count) {
  std::vector<int> labels;
  std::string line;
  std::size_t number = 0, blank_at = 0;
  while (std::getline(in, line)) {
    ++number;
    std::string_view s(line);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    if (s.empty()) {
      if (blank_at == 0) blank_at = number;
      continue;
    }
    if (blank_at != 0)
      throw format_error(name + ":" + std::to_string(blank_at) + ": blank line before the end");
    int value = -1;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (error != std::errc{} || end != s.data() + s.size() || value < 0)
      throw format_error(name + ":" + std::to_string(number) +
                         ": expected a non-negative integer segment number, got '" +
                         std::string(s) + "'");
    labels.push_back(value);
  }
  if (in.bad()) throw format_error(name + ": read error after line " + std::to_string(number));
  if (face_count && labels.size() != *face_count)
    throw format_error(name + ": " + std::to_string(labels.size()) + " labels for a mesh of " +
                       std::to_string(*face_count) + " faces (one line per face)");
  return labels;
}

ARGES_INLINE std::vector<int> read_seg(const std::filesystem::path& path,
                                       std::optional<std::size_t> face_count) {
  std::ifstream in(path);
  if (!in) throw format_error(path.string() + ": cannot open for reading");
  return read_seg(in, path.string(), face_count);
}

ARGES_INLINE void write_seg(std::ostream& out, std::span<const int> labels) {
  detail::check_seg_labels(labels);  // first, so that a bad label leaves nothing half written
  for (int l : labels) out << l << '\n';
}

ARGES_INLINE void write_seg(const std::filesystem::path& path, std::span<const int> labels) {
  std::ostringstream out;
  write_seg(out, labels);  // checks the labels before the file is touched
  write_file_atomically(path, out.str(), "the .seg file");
}

}  // namespace arges
