// arges/segmentation/seg_file.hpp: face labels in the `.seg` format of the Princeton
// Segmentation Benchmark (Chen et al. 2009; the benchmark folder's README.md): one line per face, in
// face order, holding the face's segment number (a non-negative integer, 0-based). The
// benchmark's own tools and other published segmenters read and write this format.
// Definitions: seg_file.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "arges/atomic_file.hpp"
#include "arges/compiled.hpp"
#include "arges/error.hpp"

namespace arges {

namespace detail {

void check_seg_labels(std::span<const int> labels);

}  // namespace detail

/// Reads `.seg` labels from `in`; `name` names the source in messages. Surrounding blanks on a
/// line and blank lines at the end are accepted. Throws `format_error` naming `name` and the line
/// for a token that is not a non-negative integer, a blank line before the end, or, when
/// `face_count` is given, a number of labels that differs from it.
std::vector<int> read_seg(std::istream& in, const std::string& name,
                          std::optional<std::size_t> face_count = std::nullopt);

/// Reads the `.seg` file at `path` (see the stream overload); a file that cannot be opened is a
/// `format_error` naming it.
std::vector<int> read_seg(const std::filesystem::path& path,
                          std::optional<std::size_t> face_count = std::nullopt);

/// Writes `labels` (non-negative; `invalid_argument` otherwise, naming the face) to `out`, one
/// per line.
void write_seg(std::ostream& out, std::span<const int> labels);

/// Writes `labels` to the file at `path` whole or not at all (atomic_file.hpp: a temporary file
/// renamed into place); throws `format_error` naming it if it cannot be written.
void write_seg(const std::filesystem::path& path, std::span<const int> labels);

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/segmentation/seg_file.ipp"
#endif
