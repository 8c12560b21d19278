// A segmentation without `parameters()`: a database rejects it by the concept
// `segmentation_policy`, where it is named. Built twice by tests/CMakeLists.txt: as is it
// compiles; with ARGES_BREAK it must fail, naming the concept.
#include <arges/retrieval/database.hpp>

#include <string>
#include <string_view>

struct segmentation {
  static constexpr std::string_view name = "mine";
#ifndef ARGES_BREAK
  std::string parameters() const { return ""; }
#endif
  arges::segmentation operator()(const arges::topology&) const { return {}; }
};

struct policy {
  using unary_type = std::array<double, 1>;
  using binary_type = arges::no_binary;
  static constexpr std::string_view name = "one";
  std::string parameters() const { return ""; }
  unary_type delete_unary() const { return {}; }
  unary_type unary(const arges::part_geometry&, const arges::object_geometry&) const { return {}; }
  binary_type binary(const arges::part_geometry&, const arges::part_geometry&,
                     const arges::object_geometry&) const {
    return {};
  }
};

arges::database<policy, segmentation> db;
