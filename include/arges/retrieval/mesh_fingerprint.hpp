// arges/retrieval/mesh_fingerprint.hpp: a mesh file's size and FNV-1a hash, by which a
// database tells that the file of one of its objects changed, and the hash itself, which the
// database file's checksum uses too (retrieval/database_file.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string_view>
#include <vector>

namespace arges {

/// A mesh file's size and the FNV-1a hash of its bytes: how a database tells that the file of
/// one of its objects changed (`database::add_meshes`).
struct mesh_fingerprint {
  std::uint64_t size = 0;
  std::uint64_t hash = 0;
  bool operator==(const mesh_fingerprint&) const = default;
};

namespace detail {

inline constexpr std::uint64_t fnv1a_basis = 14695981039346656037ull;

// The 64-bit FNV-1a hash of `bytes`, continuing from `h`.
inline std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = fnv1a_basis) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace detail

/// What a database records for a mesh file it could not read (a missing one): a file that
/// appears then has another fingerprint, so its mesh is tried again.
inline constexpr mesh_fingerprint unreadable_file{0, detail::fnv1a_basis};

/// The fingerprint of the file at `path`; nullopt when it cannot be opened (a disk not
/// mounted: that is no change of the mesh).
inline std::optional<mesh_fingerprint> fingerprint_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  mesh_fingerprint f = unreadable_file;
  std::vector<char> buffer(std::size_t{1} << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    f.size += n;
    f.hash = detail::fnv1a({buffer.data(), n}, f.hash);
  }
  return f;
}

}  // namespace arges
