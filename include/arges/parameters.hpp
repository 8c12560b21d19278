// arges/parameters.hpp: an options struct's one declaration of its options, and what is made
// from it: the text a database file records ("delta=0.4 d1=0.1 ..."), the options read back,
// the range checks, and the description a command line's flags and --help, Python's keyword
// arguments and docstrings are made of (docs/tool.md, docs/python.md).
//
// An options struct declares its fields once, in a static member
//   template <class Self, class Visit> static void fields(Self& o, Visit&& visit)
// that calls, for each field,
//   visit("persistence", o.persistence, option_spec{.range = {0, 1},
//                                                    .unit = "share of pf's range",
//                                                    .help = "a limb's least persistence"});
// The key is the C++ field's name, always (the flag is "--" + key with '_' -> '-', the Python
// keyword the key itself); the type is the field's; the default is the field's value in a
// default-constructed struct (its default member initializer); `option_spec` says the range
// (numbers; bools and enums ignore it), the unit and a one-line help. Enums list their values
// from their `to_string`/`from_string` overloads (found by ADL, `enum_names`).
//
// `write_parameters` and `read_parameters` both go through the declaration, so writing and
// reading cannot disagree, and a policy rebuilt from its recorded text records the same text
// (databases compare it when they load). The range is the one place an option's bounds are
// written: every reader of a value (a recorded text, the tool's command line, Python's keyword
// arguments, `check_options` of a struct built in code) holds the value to it.
// Values: numbers in the shortest text that reads back as the same double (`shortest_text`:
// "0.005", not "0.0050000000000000001"), bools as 0/1, enums by their names. Files written
// before (doubles at 17 significant digits) still load: `load_database` compares a recorded
// text with a policy's after rebuilding the policy from it (`same_parameters`), not byte for
// byte. The format is parsed in one place, `parameter_pairs`.
// Definitions: parameters.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/error.hpp"

namespace arges {

/// The shortest text that reads back as `x` ("0.1", not "0.10000000000000001").
std::string shortest_text(double x);

/// The values a number option accepts: `min` to `max`, both included, and 0 too when `zero`
/// (an option whose 0 turns its rule off while small values would make it run for ever: a
/// sweep's step). The defaults admit every finite value, never NaN or an infinity.
struct value_range {
  double min = std::numeric_limits<double>::lowest();
  double max = std::numeric_limits<double>::max();
  bool zero = false;

  bool contains(double x) const { return (min <= x && x <= max) || (zero && x == 0); }
};

/// "[1, 1000]", "0 or [0.001, 1]": the range as messages state it.
std::string to_string(const value_range& r);

/// What an option's declaration says beside its name, type and default (see the header
/// comment): the values it accepts (a number's; bools and enums ignore it), the unit its value
/// is in ("radians", "share of the surface area"; empty for a count or a choice) and one line
/// of help (what the option does, lower case, no final stop).
struct option_spec {
  value_range range{};
  std::string_view unit{};
  std::string_view help{};
};

/// Calls f(key, field, spec) for each option `opt` declares, in its order, `spec` its
/// `option_spec`. `Options` may be const. Every option declares one (a compile error
/// otherwise): its help, its unit, and for a number its range.
template <class Options, class F>
void for_each_option(Options& opt, F&& f) {
  std::remove_const_t<Options>::fields(
      opt, [&](std::string_view key, auto& field, const auto&... declared) {
        static_assert(sizeof...(declared) == 1 &&
                          (std::is_same_v<std::remove_cvref_t<decltype(declared)>, option_spec> && ...),
                      "declare each option as visit(key, field, option_spec{...})");
        f(key, field, declared...);
      });
}

/// The names of the values of the enum E, in the order of their numbers: E(0), E(1), ... as
/// long as `to_string` names each and `from_string` reads the name back to it.
template <class E>
std::vector<std::string> enum_names() {
  std::vector<std::string> names;
  using U = std::underlying_type_t<E>;
  for (U i = 0; i < 64; ++i) {
    const E e = static_cast<E>(i);
    const std::string name = to_string(e);
    E back{};
    if (name.empty() || !from_string(name, back) || back != e) break;
    names.push_back(name);
  }
  return names;
}

/// What a field of type T takes, for help texts and messages: "an integer", "a number",
/// "0 or 1" (a bool), "transitive|representative" (an enum).
template <class T>
std::string value_kind() {
  if constexpr (std::is_same_v<T, bool>)
    return "0 or 1";
  else if constexpr (std::is_enum_v<T>) {
    std::string out;
    for (const auto& n : enum_names<T>()) out += (out.empty() ? "" : "|") + n;
    return out;
  } else if constexpr (std::is_integral_v<T>)
    return "an integer";
  else
    return "a number";
}

/// A value as a recorded text writes it: a number in its `shortest_text` (integers as they
/// are), a bool 0 or 1, an enum by its name.
template <class T>
std::string value_text(const T& value) {
  if constexpr (std::is_enum_v<T>)
    return to_string(value);
  else if constexpr (std::is_same_v<T, bool>)
    return value ? "1" : "0";
  else if constexpr (std::is_floating_point_v<T>)
    return shortest_text(static_cast<double>(value));
  else
    return std::to_string(value);
}

/// One option as `describe_options` tells it: everything its declaration says, as text.
struct option_description {
  std::string key;            // the C++ field's name
  std::string kind;           // `value_kind`: "an integer", "a number", "0 or 1", "a|b"
  std::string range;          // `to_string(value_range)` for a number, empty otherwise
  std::string default_value;  // `value_text` of the default
  std::string unit, help;
  bool is_bool = false, is_enum = false, is_integral = false;
};

/// The options `opt` declares, its values as the defaults (pass a default-constructed struct,
/// or the one of a policy whose defaults differ: the merge tree's refine stage).
template <class Options>
std::vector<option_description> describe_options(const Options& opt) {
  std::vector<option_description> out;
  for_each_option(opt, [&](std::string_view key, const auto& value, const option_spec& spec) {
    using T = std::remove_cvref_t<decltype(value)>;
    option_description d;
    d.key = std::string(key);
    d.kind = value_kind<T>();
    d.is_bool = std::is_same_v<T, bool>;
    d.is_enum = std::is_enum_v<T>;
    d.is_integral = std::is_integral_v<T> && !d.is_bool;
    if constexpr (!std::is_enum_v<T> && !std::is_same_v<T, bool>) d.range = to_string(spec.range);
    d.default_value = value_text(value);
    d.unit = std::string(spec.unit);
    d.help = std::string(spec.help);
    out.push_back(std::move(d));
  });
  return out;
}

/// Throws `invalid_argument` "`who`: key=value is out of range [min, max]" when `value` is
/// not in `range`.
template <class T>
void check_range(std::string_view who, std::string_view key, const T& value,
                 const value_range& range) {
  const auto x = static_cast<double>(value);
  if (range.contains(x) && (!std::is_integral_v<T> || static_cast<T>(x) == value)) return;
  std::ostringstream v;
  if constexpr (std::is_floating_point_v<T>)
    v << shortest_text(static_cast<double>(value));
  else
    v << value;
  throw invalid_argument(std::string(who) + ": " + std::string(key) + "=" + v.str() +
                         " is out of range " + to_string(range));
}

/// Checks every number field of `opt` against its declared range (`check_range`): what a
/// policy built in code with options set by hand runs before it works.
template <class Options>
void check_options(const Options& opt, std::string_view who) {
  for_each_option(opt, [&](std::string_view key, const auto& value, const option_spec& spec) {
    using T = std::remove_cvref_t<decltype(value)>;
    if constexpr (!std::is_enum_v<T> && !std::is_same_v<T, bool>)
      check_range(who, key, value, spec.range);
  });
}

/// The declared range of the field of `opt` at the address of `field` (a member of `opt` or
/// of a nested struct it lists), nullopt when `opt` lists no such number field: how the tool
/// finds the bounds of the field a command-line option sets.
template <class Options, class T>
std::optional<value_range> range_of(const Options& opt, const T& field) {
  std::optional<value_range> found;
  for_each_option(opt, [&](std::string_view, const auto& value, const option_spec& spec) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(value)>, T>)
      if (&value == &field) found = spec.range;
  });
  return found;
}

/// Appends " key=value" for each field of `opt` to `out`, doubles in their `shortest_text`.
template <class Options>
void write_parameters(std::ostream& out, const Options& opt) {
  for_each_option(opt, [&](std::string_view key, const auto& value, const option_spec&) {
    out << ' ' << key << '=' << value_text(value);
  });
}

/// Sets `e` to the one of `values` whose `to_string` is `text`: the `from_string` of an enum
/// option. False when none is.
template <class E, std::size_t N>
bool enum_from_string(std::string_view text, E& e, const E (&values)[N]) {
  for (const E x : values)
    if (text == to_string(x)) {
      e = x;
      return true;
    }
  return false;
}

/// The (key, value) pairs of the "key=value" tokens separated by spaces of `text`, as
/// `write_parameters` writes them, in their order. Throws `invalid_argument` for a token
/// without '=' or a key given twice.
std::vector<std::pair<std::string, std::string>> parameter_pairs(std::string_view text);

/// Reads all of `text` as a T: a bool as 0 or 1, an integer exactly (decimal digits, no
/// fraction, no exponent, in T's range), a floating-point number finite. False for anything
/// else. The one reader of an option's value, from a recorded text or a command line.
template <class T>
bool parse_value(std::string_view text, T& x) {
  const char* const end = text.data() + text.size();
  if constexpr (std::is_same_v<T, bool>) {
    if (text != "0" && text != "1") return false;
    x = text == "1";
    return true;
  } else if constexpr (std::is_integral_v<T>) {
    const auto r = std::from_chars(text.data(), end, x);
    return r.ec == std::errc() && r.ptr == end;
  } else {
    double d = 0;
    const auto r = std::from_chars(text.data(), end, d);
    if (r.ec != std::errc() || r.ptr != end || !std::isfinite(d)) return false;
    x = static_cast<T>(d);
    return true;
  }
}

/// Sets `field` to `text` read as its type (`parse_value`; an enum by its name); false, and
/// `field` unchanged, when the text does not read. The range is not checked.
template <class T>
bool set_from_text(T& field, std::string_view text) {
  if constexpr (std::is_enum_v<T>) {
    T x{};
    if (!from_string(text, x)) return false;
    field = x;
  } else {
    T x{};
    if (!parse_value(text, x)) return false;
    field = x;
  }
  return true;
}

/// "key=value" tokens separated by spaces (`parameter_pairs`), read into options by key.
class parameter_text {
 public:
  /// Throws `invalid_argument` for a token without '=' or a key given twice.
  explicit parameter_text(std::string_view text) : text_(text) {
    for (auto& [key, value] : parameter_pairs(text))
      values_.emplace(std::move(key), std::move(value));
  }

  /// The value of `key`, removed from the text; empty when it is absent.
  std::optional<std::string> take(std::string_view key) {
    const auto it = values_.find(key);
    if (it == values_.end()) return std::nullopt;
    std::string v = std::move(it->second);
    values_.erase(it);
    return v;
  }

  /// Sets each field of `opt` whose key is present; absent keys keep their values. Throws
  /// `invalid_argument` naming the key for a value that is not of the field's type or not in
  /// its declared range (`value_range`). A number field must declare its range.
  template <class Options>
  void read(Options& opt) {
    for_each_option(opt, [&](std::string_view key, auto& field, const option_spec& spec) {
      using T = std::remove_cvref_t<decltype(field)>;
      const auto v = take(key);
      if (!v) return;
      T x = field;
      if (!set_from_text(x, *v)) bad(key, *v);
      if constexpr (!std::is_enum_v<T> && !std::is_same_v<T, bool>)
        check_range("parameters \"" + text_ + "\"", key, x, spec.range);
      field = x;
    });
  }

  /// Throws `invalid_argument` naming the first key no field took (a misspelt or foreign one).
  void expect_all_read(std::string_view who) const {
    if (!values_.empty())
      throw invalid_argument(std::string(who) + " has no option \"" + values_.begin()->first +
                             "\" (parameters \"" + text_ + "\")");
  }

 private:
  [[noreturn]] void bad(std::string_view key, const std::string& value) const {
    throw invalid_argument("parameters \"" + text_ + "\": " + std::string(key) + "=" + value +
                           " is not a valid value");
  }

  std::string text_;
  std::map<std::string, std::string, std::less<>> values_;
};

/// "key=value ..." for each field of `opt`: the `parameters()` of a policy with one options
/// struct.
template <class Options>
std::string parameters_of(const Options& opt) {
  std::ostringstream o;
  write_parameters(o, opt);
  const std::string text = o.str();
  return text.empty() ? text : text.substr(1);  // without the leading space
}

/// The options whose `parameters_of` are `text` (keys absent keep the values of `opt`, the
/// defaults unless given): the `from_parameters` of a policy with one options struct, `who`,
/// named in the errors. Throws `invalid_argument` for a key that is not an option or a value
/// that does not read.
template <class Options>
Options options_from(std::string_view text, std::string_view who, Options opt = {}) {
  parameter_text p(text);
  p.read(opt);
  p.expect_all_read(who);
  return opt;
}

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/parameters.ipp"
#endif
