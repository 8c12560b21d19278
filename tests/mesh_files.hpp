// tests/mesh_files.hpp: mesh files written on the fly into a folder of the test process, and
// a closed tetrahedron as OFF text, shared by the tests of the readers (test_cgal_io) and of
// the repair (test_cgal_repair).
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

namespace arges::test {

namespace fs = std::filesystem;

// A fresh folder per test process, removed at exit.
struct temp_folder {
  fs::path path;
  temp_folder() {
    path = fs::temp_directory_path() / ("arges_test_" + std::to_string(::getpid()));
    fs::create_directories(path);
  }
  ~temp_folder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

inline fs::path write_file(const std::string& name, const std::string& text) {
  static temp_folder folder;
  static std::atomic<int> counter{0};
  const fs::path p = folder.path / (std::to_string(counter++) + "_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// A closed tetrahedron, outward orientation, as OFF text with optional extra face lines.
inline const std::string tetra_points = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
inline const std::string tetra_faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

inline std::string off(std::size_t nv, std::size_t nf, const std::string& body) {
  return "OFF\n" + std::to_string(nv) + " " + std::to_string(nf) + " 0\n" + body;
}

}  // namespace arges::test
