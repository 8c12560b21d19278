// tests/skip.hpp: how a test case whose data is missing says so, and where the PSB is.
//
// ARGES_SKIP(reason...) prints "ARGES-SKIPPED: reason" and leaves the test case; ctest reports
// the case as skipped, not passed (tests/CMakeLists.txt: SKIP_REGULAR_EXPRESSION). Call it
// before the case's first assertion: ctest's skip status takes precedence over a failure in
// the same run, so a skip after a failed check would hide the failure.
#pragma once

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#define ARGES_SKIP(...)                    \
  do {                                     \
    MESSAGE("ARGES-SKIPPED: ", __VA_ARGS__); \
    return;                                \
  } while (false)

namespace arges::test {

/// The folder holding the unpacked Princeton Segmentation Benchmark (labels.tsv, off/, seg/), or
/// an empty path when the build was configured without it (scripts/test sets it when
/// ../shared/data/psb exists) or when it is not unpacked there (no off/ or seg/).
inline std::filesystem::path psb_folder() {
  const std::filesystem::path folder = std::string(ARGES_PSB_DIR);
  std::error_code ignored;
  if (folder.empty() || !std::filesystem::is_directory(folder / "off", ignored) ||
      !std::filesystem::is_directory(folder / "seg", ignored))
    return {};
  return folder;
}

inline constexpr const char* psb_missing =
    "the Princeton Segmentation Benchmark is absent or not unpacked (ARGES_PSB_DIR: run its unpack)";

}  // namespace arges::test
