// python/options.hpp: keyword arguments set on a policy's options by their declarations
// (parameters.hpp): the keyword is the C++ field's name, the value of the field's type (an int
// for an integer, an int or a float for a number, a bool for a bool, a str naming an enum's
// value), else a TypeError (ValueError for a value out of the declared range or an unknown
// name) naming the keyword. docs/python.md.
#pragma once

#include <pybind11/pybind11.h>

#include <arges/cgal/policies.hpp>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace arges::python {

namespace py = pybind11;

/// A keyword argument of the wrong Python type: a TypeError.
struct option_type_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The Python type's name of `value` ("str", "float").
inline std::string type_name(const py::handle& value) {
  return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

/// `field` set to the Python `value` of the keyword `key`, checked as the header comment says.
template <class T>
void set_from_python(T& field, std::string_view key, const py::handle& value,
                     const option_spec& spec, std::string_view who) {
  const std::string k(key);
  const bool is_bool = py::isinstance<py::bool_>(value);
  const auto wrong = [&](const std::string& wanted) {
    throw option_type_error(std::string(who) + ": " + k + " wants " + wanted + ", not " +
                            type_name(value) + " " + py::repr(value).cast<std::string>());
  };
  if constexpr (std::is_same_v<T, bool>) {
    if (!is_bool) wrong("a bool");
    field = value.cast<bool>();
  } else if constexpr (std::is_enum_v<T>) {
    if (!py::isinstance<py::str>(value)) wrong("a str, " + value_kind<T>());
    const std::string text = value.cast<std::string>();
    T x{};
    if (!from_string(text, x)) {
      std::string names;
      const auto all = enum_names<T>();
      for (std::size_t i = 0; i < all.size(); ++i)
        names += (i == 0 ? "" : i + 1 == all.size() ? " or " : ", ") + all[i];
      throw invalid_argument(std::string(who) + ": " + k + " is " + names + ", not " + text);
    }
    field = x;
  } else if constexpr (std::is_integral_v<T>) {
    if (is_bool || !PyIndex_Check(value.ptr())) wrong("an integer");
    const auto x = py::int_(py::reinterpret_borrow<py::object>(value));
    // Through long long: a value too large for T is out of range, not wrapped.
    long long v = 0;
    try {
      v = x.cast<long long>();
    } catch (const py::cast_error&) {
      throw invalid_argument(std::string(who) + ": " + k + "=" + py::repr(x).cast<std::string>() +
                             " is out of range " + to_string(spec.range));
    }
    check_range(who, key, v, spec.range);
    field = static_cast<T>(v);
  } else {
    if (is_bool || !(PyFloat_Check(value.ptr()) || PyIndex_Check(value.ptr()))) wrong("a number");
    const double x = py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
    check_range(who, key, x, spec.range);
    field = static_cast<T>(x);
  }
}

/// Sets the option `key` that the options struct `opt` declares to `value`; false when it
/// declares no such option.
template <class Options>
bool set_python_option(Options& opt, std::string_view key, const py::handle& value,
                       std::string_view who) {
  bool found = false;
  for_each_option(opt, [&](std::string_view k, auto& field, const option_spec& spec) {
    if (k != key) return;
    set_from_python(field, key, value, spec, who);
    found = true;
  });
  return found;
}

/// Keyword arguments: (name, value) pairs, in their order.
using keyword_options = std::vector<std::pair<std::string, py::handle>>;

/// The keyword arguments `options` set on the options struct `opt`; those it does not declare
/// are returned, in order, for the caller to place or refuse.
template <class Options>
keyword_options set_struct_options(Options& opt, const keyword_options& options,
                                   std::string_view who) {
  keyword_options left;
  for (const auto& [key, value] : options)
    if (!set_python_option(opt, key, value, who)) left.emplace_back(key, value);
  return left;
}

/// The keyword arguments `options` set on the policy `p` (its options structs); those it does
/// not declare are returned, in order.
template <class Policy>
keyword_options set_policy_options(Policy& p, const keyword_options& options,
                                   std::string_view who) {
  keyword_options left;
  for (const auto& option : options) {  // not a structured binding: Clang 14 cannot capture one
    bool found = false;
    for_each_options_struct(p, [&](auto& opt) {
      found = set_python_option(opt, option.first, option.second, who) || found;
    });
    if (!found) left.push_back(option);
  }
  return left;
}

/// The keyword arguments as (name, value) pairs, in their order.
inline keyword_options option_pairs(const py::dict& options) {
  keyword_options out;
  for (const auto& [key, value] : options) out.emplace_back(key.cast<std::string>(), value);
  return out;
}

/// Refuses the first of `left` (keywords no policy of the call declared): "who: the
/// segmentation S has no option k (an option of M)" when another segmentation declares it,
/// else "who: unknown option k".
inline void refuse_left(const keyword_options& left, std::string_view who,
                        std::string_view method = {}) {
  if (left.empty()) return;
  const std::string& key = left.front().first;
  std::string other;
  std::apply(
      [&](const auto&... s) {
        ((other.empty() && has_option(s, key) ? (void)(other = std::string(s.name)) : void()), ...);
      },
      offered_segmentations{});
  if (!method.empty() && !other.empty())
    throw invalid_argument(std::string(who) + ": the segmentation " + std::string(method) +
                           " has no option " + key + " (an option of the method " + other + ")");
  throw invalid_argument(std::string(who) + ": unknown option " + key);
}

/// The declared options of the options struct `opt` as a docstring's lines: "key (kind, unit;
/// range; default D): help".
template <class Options>
std::string struct_doc(const Options& opt) {
  std::string out;
  {
    for (const auto& d : describe_options(opt)) {
      out += "  " + d.key + " (" + (d.is_bool ? std::string("bool") : d.kind);
      if (!d.unit.empty()) out += ", " + d.unit;
      if (!d.range.empty()) out += "; " + d.range;
      out +=
          "; default " +
          (d.is_bool ? std::string(d.default_value == "1" ? "True" : "False") : d.default_value) +
          ")" + (d.help.empty() ? "" : ": " + d.help) + "\n";
    }
  }
  return out;
}

/// The declared options of the policy `p` (its options structs) as a docstring's lines.
template <class Policy>
std::string options_doc(const Policy& p) {
  std::string out;
  for_each_options_struct(p, [&](const auto& opt) { out += struct_doc(opt); });
  return out;
}

}  // namespace arges::python
