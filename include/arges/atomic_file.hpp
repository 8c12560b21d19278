// arges/atomic_file.hpp: writing a whole file so that a reader never sees it half written.
//
// The bytes go to a temporary file next to the target (same folder, so the same file system),
// which is then renamed over it: an interrupted or failed write leaves the previous file, if
// any, intact. The database files (retrieval/database_file.hpp) and every output of the tool
// are written this way.
#pragma once

#include <unistd.h>

#include <concepts>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>

#include "arges/error.hpp"

namespace arges {

/// Writes `bytes` to `file` through a temporary file renamed into place (see the header
/// comment). Throws `format_error` naming `file` and `what` (e.g. "the database file") when
/// it cannot be written; the temporary file is then removed.
inline void write_file_atomically(const std::filesystem::path& file, std::string_view bytes,
                                  const std::string& what) {
  // The process id keeps two writers of the same target off each other's temporary file.
  std::filesystem::path temporary = file;
  temporary += ".tmp" + std::to_string(::getpid());
  {
    std::ofstream f(temporary, std::ios::binary | std::ios::trunc);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    f.close();
    if (!f) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw format_error(file.string() + ": cannot write " + what + " (" + temporary.string() +
                         ")");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw format_error(file.string() + ": cannot write " + what +
                       " (renaming the temporary file into place: " + ec.message() + ")");
  }
}

/// Writes to `file`, as the function above does, what `write(out)` puts in the stream `out`
/// (text, or bytes once the stream is set to a binary format); returns how many bytes. What
/// `write` throws leaves `file` as it was.
template <class Write>
  requires std::invocable<Write&, std::ostream&>
std::size_t write_file_atomically(const std::filesystem::path& file, Write&& write,
                                  const std::string& what) {
  std::ostringstream out;
  write(static_cast<std::ostream&>(out));
  const std::string bytes = out.str();
  write_file_atomically(file, bytes, what);
  return bytes.size();
}

}  // namespace arges
