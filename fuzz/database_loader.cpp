// fuzz/database_loader.cpp: libFuzzer target of the database loader as the tool calls it: the
// header (`read_database_header`), the policies it names (`with_recorded_policies`,
// arges/cgal/policies.hpp), then `load_database` with them. An input whose first byte is odd
// gets the checksum of the rest appended, so that the fuzzer reaches the objects behind the
// checksum. Any input either loads or throws an arges::error.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "arges/cgal/policies.hpp"
#include "arges/retrieval/database_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] & 1) {
    const std::uint64_t sum = arges::detail::fnv1a(bytes);
    bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  }
  // The loader reads a path: a file in memory.
  static const int fd = memfd_create("arges_fuzz_database", 0);
  if (fd < 0 || ftruncate(fd, 0) != 0 ||
      pwrite(fd, bytes.data(), bytes.size(), 0) != static_cast<ssize_t>(bytes.size()))
    std::abort();
  const std::filesystem::path file = "/proc/self/fd/" + std::to_string(fd);
  try {
    const arges::database_header h = arges::read_database_header(file);
    arges::with_recorded_policies(file, h, [&]<class P, class S>(P policy, S segmentation) {
      const auto db = arges::load_database<P, S>(file, std::move(policy), std::move(segmentation));
      return static_cast<int>(db.size() > 0);
    });
  } catch (const arges::error&) {
  }
  return 0;
}
