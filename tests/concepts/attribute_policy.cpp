// An attribute policy whose unary attributes are a plain struct, not values `arg` can store
// and compare: build_arg rejects it by the concept `attribute_policy`, at the call. Built
// twice by tests/CMakeLists.txt: as is it compiles; with ARGES_BREAK it must fail, naming the
// concept.
#include <arges/graph/build_arg.hpp>

#include <array>
#include <string>
#include <string_view>

#ifdef ARGES_BREAK
struct values {
  double area = 0, length = 0;
};
#else
using values = std::array<double, 2>;
#endif

struct policy {
  using unary_type = values;
  using binary_type = arges::no_binary;
  static constexpr std::string_view name = "two";
  std::string parameters() const { return ""; }
  unary_type delete_unary() const { return {}; }
  unary_type unary(const arges::part_geometry&, const arges::object_geometry&) const { return {}; }
  binary_type binary(const arges::part_geometry&, const arges::part_geometry&,
                     const arges::object_geometry&) const {
    return {};
  }
};

void use(const arges::topology& t, std::span<const int> labels) {
  (void)arges::build_arg(t, labels, policy{});
}
