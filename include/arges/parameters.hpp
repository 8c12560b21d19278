// arges/parameters.hpp: a policy's options as the text a database file records
// ("delta=0.4 d1=0.1 ..."), and the options read back.
//
// An options struct lists its fields once, in a static member
//   template <class Self, class Visit> static void fields(Self& o, Visit&& visit)
// that calls visit("key", o.field) for each field. `write_parameters` and `read_parameters`
// both go through that list, so writing and reading cannot disagree, and a policy rebuilt
// from its recorded text records the same text (databases compare it when they load).
// Values: numbers in the shortest text that reads back as the same double (`shortest_text`:
// "0.005", not "0.0050000000000000001"), bools as 0/1, enums by the names of their
// `to_string`/`from_string` overloads (found by ADL). Files written before (doubles at 17
// significant digits) still load: `load_database` compares a recorded text with a policy's
// after rebuilding the policy from it (`same_parameters`), not byte for byte.
// The format is parsed in one place, `parameter_pairs`.
// Definitions: parameters.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <charconv>
#include <cstddef>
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

/// Appends " key=value" for each field of `opt` to `out`, doubles in their `shortest_text`.
template <class Options>
void write_parameters(std::ostream& out, const Options& opt) {
  Options::fields(opt, [&](std::string_view key, const auto& value) {
    using T = std::remove_cvref_t<decltype(value)>;
    out << ' ' << key << '=';
    if constexpr (std::is_enum_v<T>)
      out << to_string(value);
    else if constexpr (std::is_floating_point_v<T>)
      out << shortest_text(static_cast<double>(value));
    else
      out << value;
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
  /// `invalid_argument` naming the key for a value that is not of the field's type.
  template <class Options>
  void read(Options& opt) {
    Options::fields(opt, [&](std::string_view key, auto& field) {
      const auto v = take(key);
      if (!v) return;
      using T = std::remove_cvref_t<decltype(field)>;
      if constexpr (std::is_enum_v<T>) {
        if (!from_string(*v, field)) bad(key, *v);
      } else {
        std::istringstream in(*v);
        T x{};
        if (!(in >> x) || !(in >> std::ws).eof()) bad(key, *v);
        field = x;
      }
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
