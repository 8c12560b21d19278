// arges/io/mesh_soup.hpp: the points and polygons every mesh reader of arges/io/ produces, and
// the lexing they share: exact numbers, tokens with their line, errors that name the defect.
//
// The readers (off.hpp, obj.hpp, ply.hpp, stl.hpp) parse a file's bytes in memory. A number is
// a whole token or it is refused: "0.5" is not an index, "3.5" not a count, "1x" not a
// coordinate. Integers saturate instead of wrapping, so that a range check refuses
// 99999999999999999999 instead of reading another number. No reader sizes an allocation by
// a count of the file before the bytes that fill it are there: a header that claims 10^8
// vertices in a file of 20 bytes fails at once.
#pragma once

#include <algorithm>
#include <array>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "arges/error.hpp"

namespace arges::io {

/// Points and polygons as read from a file: polygons of any size, 0-based indices into
/// `points` (every index in range, every coordinate finite when a reader returns).
struct mesh_soup {
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> polygons;
};

/// Throws `invalid_mesh(d)` with the message "<name>: <defect>: <where_and_why>" (no "<name>: "
/// when `name` is empty).
[[noreturn]] inline void read_error(std::string_view name, mesh_defect d,
                                    const std::string& where_and_why) {
  const std::string prefix = name.empty() ? "" : std::string(name) + ": ";
  throw invalid_mesh(d, prefix + to_string(d) + ": " + where_and_why);
}

/// A token of the input as an error message quotes it: at most `max_bytes`, printable ASCII as
/// it is, any other byte as \xNN, "..." when cut, in single quotes. A binary file read as text
/// yields tokens of hundreds of raw bytes; the message stays one short, printable line.
inline std::string excerpt(std::string_view t, std::size_t max_bytes = 16) {
  std::string out = "'";
  for (std::size_t i = 0; i < t.size() && i < max_bytes; ++i) {
    const auto c = static_cast<unsigned char>(t[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\' && c != '\'') {
      out += static_cast<char>(c);
    } else {
      static constexpr char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (t.size() > max_bytes) out += "...";
  return out + "'";
}

/// A name of the file (a PLY element or property) as a message quotes it: as it is when it is
/// printable ASCII of at most 32 bytes, else as `excerpt` quotes it.
inline std::string name_text(std::string_view t) {
  const bool plain = t.size() <= 32 && std::all_of(t.begin(), t.end(), [](char c) {
                       return c > 0x20 && c < 0x7f && c != '\\' && c != '\'';
                     });
  return plain ? std::string(t) : excerpt(t);
}

inline std::string at_line(std::size_t line) { return "line " + std::to_string(line) + ": "; }

/// The integer a whole token spells (optional sign, decimal digits), saturated to the range
/// of long long; nullopt when the token is anything else ("0.5", "3x", "", "+").
inline std::optional<long long> parse_integer(std::string_view t) {
  const bool negative = !t.empty() && t[0] == '-';
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.remove_prefix(1);
  if (t.empty() || t[0] < '0' || t[0] > '9') return std::nullopt;
  unsigned long long x = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), x);
  if (r.ptr != t.data() + t.size()) {
    // Digits to the end but too many: saturated; anything else is not an integer.
    for (const char* p = r.ptr; p < t.data() + t.size(); ++p)
      if (*p < '0' || *p > '9') return std::nullopt;
  }
  constexpr auto max = static_cast<unsigned long long>(std::numeric_limits<long long>::max());
  if (r.ec == std::errc::result_out_of_range || x > max)
    return negative ? std::numeric_limits<long long>::min() : std::numeric_limits<long long>::max();
  return negative ? -static_cast<long long>(x) : static_cast<long long>(x);
}

/// The number a whole token spells, correctly rounded to T (as strtod and CGAL's stream
/// readers round: the same value); an optional leading '+'; "nan" and "inf" give themselves,
/// an overflow infinity, an underflow what strtod gives. nullopt for anything else.
template <class T>
std::optional<T> parse_real(std::string_view t) {
  if (!t.empty() && t[0] == '+') {
    t.remove_prefix(1);
    if (!t.empty() && t[0] == '-') return std::nullopt;
  }
  T x{};
  const auto r = std::from_chars(t.data(), t.data() + t.size(), x);
  if (r.ptr != t.data() + t.size()) return std::nullopt;
  if (r.ec == std::errc::result_out_of_range) {
    const std::string s(t);
    if constexpr (sizeof(T) == sizeof(float))
      x = std::strtof(s.c_str(), nullptr);
    else
      x = std::strtod(s.c_str(), nullptr);
  } else if (r.ec != std::errc()) {
    return std::nullopt;
  }
  return x;
}

/// The point of the three tokens `t[first..first+2]`: finite numbers, else an `invalid_mesh`
/// prefixed by `name` naming the element `where()` ("line 7: vertex 5"), which is called only
/// on an error, so that a valid file builds no message.
template <class Where>
std::array<double, 3> parse_point(const std::vector<std::string_view>& t, std::size_t first,
                                  std::string_view name, Where&& where) {
  if (t.size() < first + 3)
    read_error(name, mesh_defect::unreadable,
               where() + " has " + std::to_string(t.size() - first) + " coordinates, not 3");
  std::array<double, 3> p{};
  for (std::size_t k = 0; k < 3; ++k) {
    const auto x = parse_real<double>(t[first + k]);
    if (!x)
      read_error(name, mesh_defect::unreadable,
                 where() + ": " + excerpt(t[first + k]) + " is not a number");
    if (!std::isfinite(*x))
      read_error(name, mesh_defect::non_finite_coordinate,
                 where() + " has the coordinate " + excerpt(t[first + k]));
    p[k] = *x;
  }
  return p;
}

inline bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

/// The lines of a text with their numbers, comments ('#' to the end of the line) and blank
/// lines skipped, each split into whitespace-separated tokens (views into the text).
class line_scanner {
 public:
  explicit line_scanner(std::string_view text) : text_(text) {}
  bool next(std::vector<std::string_view>& tokens) {
    tokens.clear();
    while (pos_ < text_.size() && tokens.empty()) {
      ++line_;
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view l = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      l = l.substr(0, l.find('#'));
      std::size_t i = 0;
      while (i < l.size()) {
        while (i < l.size() && is_space(l[i])) ++i;
        const std::size_t b = i;
        while (i < l.size() && !is_space(l[i])) ++i;
        if (i > b) tokens.push_back(l.substr(b, i - b));
      }
    }
    return !tokens.empty();
  }
  std::size_t line() const { return line_; }
  /// The bytes after the line last returned.
  std::size_t bytes_left() const { return pos_ < text_.size() ? text_.size() - pos_ : 0; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0, line_ = 0;
};

/// The whitespace-separated tokens of a text, across lines, with the line of the last one.
class token_scanner {
 public:
  explicit token_scanner(std::string_view text, std::size_t first_line = 1)
      : text_(text), line_(first_line) {}
  /// The next token; empty at the end of the text.
  std::string_view next() {
    while (pos_ < text_.size() && is_space(text_[pos_])) line_ += text_[pos_++] == '\n';
    const std::size_t b = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(b, pos_ - b);
  }
  /// Skips the rest of the current line (a name after "solid").
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  std::size_t line() const { return line_; }
  std::size_t bytes_left() const { return text_.size() - pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0, line_;
};

}  // namespace arges::io
