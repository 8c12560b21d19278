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
/// ../shared/data/psb exists).
inline std::filesystem::path psb_folder() { return std::string(ARGES_PSB_DIR); }

inline constexpr const char* psb_missing =
    "the Princeton Segmentation Benchmark is absent (ARGES_PSB_DIR is empty)";

}  // namespace arges::test
