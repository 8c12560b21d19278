// tests/test_cgal_parameters.cpp: every number option declares its range once (parameters.hpp
// `value_range`), every reader of a value holds it there, and both ends of every range run to
// completion on a small mesh.
#include <doctest/doctest.h>

#include <arges/arges.hpp>
#include <arges/cgal/attributes/crsp.hpp>
#include <arges/cgal/attributes/crsp_profile.hpp>
#include <arges/cgal/generate/creature.hpp>
#include <arges/cgal/repair.hpp>
#include <arges/cgal/sdf_segmentation.hpp>
#include <arges/graph/geodesic_profile.hpp>
#include <arges/retrieval/fusion.hpp>
#include <arges/segmentation/merge_tree.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using namespace arges;

struct number_field {
  std::string key;
  value_range range;
  bool integral;
  double type_min, type_max;  // what the field's type can hold
};

// The number fields of an options struct, with their declared ranges.
template <class Options>
std::vector<number_field> numbers_of(const Options& o) {
  std::vector<number_field> out;
  for_each_option(o, [&](std::string_view key, const auto& v, const option_spec& spec) {
    using T = std::remove_cvref_t<decltype(v)>;
    if constexpr (!std::is_enum_v<T> && !std::is_same_v<T, bool>)
      out.push_back({std::string(key), spec.range, std::is_integral_v<T>,
                     static_cast<double>(std::numeric_limits<T>::lowest()),
                     static_cast<double>(std::numeric_limits<T>::max())});
  });
  return out;
}

// `o` with the field `key` set to `x` in code, bypassing the readers.
template <class Options>
Options with_value(Options o, const std::string& key, double x) {
  for_each_option(o, [&](std::string_view k, auto& field, const option_spec&) {
    using T = std::remove_cvref_t<decltype(field)>;
    if constexpr (!std::is_enum_v<T> && !std::is_same_v<T, bool>)
      if (k == key) field = static_cast<T>(x);
  });
  return o;
}

std::string text_of(double x, bool integral) {
  return integral ? std::to_string(static_cast<long long>(x)) : shortest_text(x);
}

// For each number field of `base`: both ends of its range read from a recorded text and
// `run` completes on them; a value just past either end is refused by the text's reader (a
// database's, --attribute-options) and by `run` when set in code, naming the key.
template <class Options, class Run>
void check_every_range(const char* who, const Options& base, Run&& run) {
  const auto fields = numbers_of(base);
  REQUIRE(!fields.empty());
  for (const auto& f : fields) {
    CAPTURE(f.key);
    for (const double end : {f.range.min, f.range.max}) {
      CAPTURE(end);
      const Options o = options_from<Options>(f.key + "=" + text_of(end, f.integral), who, base);
      CHECK_NOTHROW(run(o));
    }
    for (const double past : {f.range.min - (f.integral ? 1 : 1e-6 * std::max(1.0, std::abs(f.range.min))),
                              f.range.max + (f.integral ? 1 : 1e-6 * std::max(1.0, std::abs(f.range.max)))}) {
      if (f.range.contains(past)) continue;  // 0 of a range with zero
      CAPTURE(past);
      const std::string text = f.key + "=" + text_of(past, f.integral);
      CHECK_THROWS_WITH_AS(options_from<Options>(text, who, base),
                           doctest::Contains((f.key + "=").c_str()), invalid_argument);
      if (f.type_min <= past && past <= f.type_max)  // a value the field can hold
        CHECK_THROWS_WITH_AS(run(with_value(base, f.key, past)),
                             doctest::Contains("out of range"), invalid_argument);
    }
  }
}

const creature& small_creature() {
  static const creature c = make_creature({.limbs = 3, .bend = 0.4, .vertices = 1200});
  return c;
}
const topology& small_topology() {
  static const topology t = make_topology(small_creature().mesh);
  return t;
}

}  // namespace

TEST_CASE("value_range: both ends included, 0 only when said, never NaN or infinite") {
  const value_range r{1, 10};
  CHECK(r.contains(1));
  CHECK(r.contains(10));
  CHECK_FALSE(r.contains(0.999));
  CHECK_FALSE(r.contains(0));
  CHECK_FALSE(r.contains(std::nan("")));
  CHECK(value_range{0.001, 1, true}.contains(0));
  CHECK_FALSE(value_range{}.contains(INFINITY));
  CHECK_FALSE(value_range{}.contains(std::nan("")));
  CHECK(to_string(value_range{0.001, 1, true}) == "0 or [0.001, 1]");
  CHECK(to_string(value_range{1, 64}) == "[1, 64]");
}

TEST_CASE("recorded options read exactly: integers whole, numbers finite, bools 0 or 1") {
  using opt = merge_tree_segmenter::options;
  CHECK(options_from<opt>("steps=20", "mt").steps == 20);
  for (const char* bad : {"steps=3.5", "steps=1e3", "steps=99999999999999999999", "steps=",
                          "steps=0x10", "step=nan", "step=inf", "persistence=1e400",
                          "nested=2", "nested=true", "cut=sideways"}) {
    CAPTURE(bad);
    CHECK_THROWS_AS(options_from<opt>(bad, "mt"), invalid_argument);
  }
  CHECK_THROWS_WITH_AS(options_from<opt>("handles=99999999", "mt"),
                       "parameters \"handles=99999999\": handles=99999999 is out of range "
                       "[0, 1024]",
                       invalid_argument);
  CHECK(options_from<opt>("step=0", "mt").step == 0);  // the sweep by a count of steps
  CHECK_THROWS_AS(options_from<opt>("step=0.0001", "mt"), invalid_argument);
}

TEST_CASE("every option of the merge tree, at each end of its range, segments") {
  const topology& t = small_topology();
  check_every_range("merge_tree", merge_tree_segmenter::options{},
                    [&](const merge_tree_segmenter::options& o) {
                      return merge_tree_segmenter{o}(t);
                    });
}

TEST_CASE("every option of the paper's stages, at each end of its range, segments") {
  const topology& t = small_topology();
  const segmenter<> base;
  // Each stage's options, the other stages at their defaults.
  const auto stage = [&](const char* who, auto member) {
    check_every_range(who, (base.*member).opt, [&](const auto& o) {
      auto s = base;
      (s.*member).opt = o;
      return s(t);
    });
  };
  stage("protrusion", &segmenter<>::protrusion);
  stage("salient", &segmenter<>::salient);
  stage("core", &segmenter<>::core);
  stage("boundary", &segmenter<>::boundary);
  stage("refine", &segmenter<>::refine);
}

TEST_CASE("every option of CGAL's SDF segmentation, at each end of its range, segments") {
  const topology& t = small_topology();
  check_every_range("sdf", sdf_segmenter::options{},
                    [&](const sdf_segmenter::options& o) { return sdf_segmenter{o}(t); });
}

TEST_CASE("every attribute option, at each end of its range, describes the parts") {
  const topology& t = small_topology();
  const std::vector<int>& labels = small_creature().labels;
  // One ring-count and bandwidth that admit every value of the other (grid >= bandwidth).
  check_every_range("crsp", attributes::crsp::options{.bandwidth = 1, .grid = 64},
                    [&](const auto& o) {
    return build_arg(t, labels, attributes::crsp{o});
  });
  check_every_range("profile", attributes::geodesic_profile::options{}, [&](const auto& o) {
    return build_arg(t, labels, attributes::geodesic_profile{o});
  });
  attributes::crsp_profile weighted;
  check_every_range("crsp+profile", weighted.opt, [&](const auto& o) {
    auto p = weighted;
    p.opt = o;
    return build_arg(t, labels, p);
  });
}

TEST_CASE("crsp: a grid of fewer rings than the bandwidth is refused where it is read") {
  CHECK_THROWS_WITH_AS(attributes::crsp::from_parameters("bandwidth=20 grid=10"),
                       doctest::Contains("grid=10 is below bandwidth=20"), invalid_argument);
  CHECK_THROWS_AS(attributes::crsp_profile::from_parameters("spheres=0"), invalid_argument);
  attributes::crsp zero;
  zero.opt.spheres = 0;  // set in code: refused before it divides by it
  CHECK_THROWS_AS(zero.sketch_blocks(), invalid_argument);
}

TEST_CASE("the fusion's weight and scales hold their ranges") {
  CHECK_THROWS_AS(global_fusion::from_parameters("weight=-1"), invalid_argument);
  CHECK_THROWS_AS(global_fusion::from_parameters("part_scale=0"), invalid_argument);
  CHECK_THROWS_AS(global_fusion::checked({.weight = 0.2, .whole_scale = INFINITY}),
                  invalid_argument);
  CHECK(global_fusion::from_parameters("weight=0.2 part_scale=3 whole_scale=1e-9").fuses());
}

TEST_CASE("every creature option, at each end of its range, makes a closed mesh") {
  creature_options base;
  base.vertices = 400;
  check_every_range("creature", base, [&](const creature_options& o) {
    // The largest count is not meshed here (a minute of CPU): only checked.
    if (o.vertices > 100000) return check_options(o, "creature"), 0;
    const creature c = make_creature(o);
    validate(c.mesh);
    return 0;
  });
}

TEST_CASE("an option's one declaration: name, type, range, default, unit, help") {
  // The default is the value of a default-constructed struct; the kind says the type.
  const auto boundary = describe_options(boundary::paper::options{});
  REQUIRE(boundary.size() == 7);
  CHECK(boundary[3].key == "r_max");
  CHECK(boundary[3].kind == "a number");
  CHECK(boundary[3].range == "[1, 100]");
  CHECK(boundary[3].default_value == "1.3");
  CHECK(boundary[4].key == "steps");
  CHECK(boundary[4].kind == "an integer");
  CHECK(boundary[4].is_integral);
  CHECK(boundary[6].key == "extend_below");
  CHECK((boundary[6].is_bool && boundary[6].default_value == "1" && boundary[6].range.empty()));
  CHECK(boundary[1].unit == "share of D_coremin");
  // Enums list their values from to_string/from_string.
  CHECK(enum_names<salient::grouping>() == std::vector<std::string>{"transitive", "representative"});
  CHECK(enum_names<limb_cut>() == std::vector<std::string>{"saddle", "jump", "paper"});
  const auto salient = describe_options(salient::paper::options{});
  CHECK(salient.back().key == "linkage");
  CHECK(salient.back().kind == "transitive|representative");
  CHECK(salient.back().is_enum);
  // Every option of a converted struct says what it does; keys are unique in a policy.
  const auto said = [](const auto& opt) {
    for (const auto& d : describe_options(opt)) {
      CAPTURE(d.key);
      CHECK(!d.help.empty());
    }
  };
  said(protrusion::sampled::options{}), said(salient::paper::options{});
  said(core::paper::options{}), said(boundary::paper::options{});
  said(refine::katz_tal::options{}), said(sdf_segmenter::options{});
  said(attributes::crsp::options{}), said(attributes::geodesic_profile::options{});
  said(attributes::crsp_profile::options{}), said(repair_options{}), said(creature_options{});
  said(global_fusion{}), said(merge_tree_segmenter::options{});
  const auto mt = describe_options(merge_tree_segmenter::options{});
  CHECK(mt[0].key == "base_vertices");
  CHECK(mt[1].key == "persistence");
  CHECK(mt[1].range == "[0, 1]");
  CHECK(mt[1].unit == "share of pf's range");
}
