// arges/parameters.ipp: the definitions of parameters.hpp. Included by parameters.hpp when
// header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <cmath>

#include "arges/parameters.hpp"

namespace arges {

ARGES_INLINE std::string shortest_text(double x) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

ARGES_INLINE std::string to_string(const value_range& r) {
  const auto end = [](double x) {
    if (x == std::numeric_limits<double>::max()) return std::string("max");
    if (x == std::numeric_limits<double>::lowest()) return std::string("-max");
    // Whole ends as integers ("500000", not "5e+05"): most ranges are of counts.
    if (x == std::trunc(x) && std::abs(x) < 1e15) return std::to_string(static_cast<long long>(x));
    return shortest_text(x);
  };
  return (r.zero ? "0 or [" : "[") + end(r.min) + ", " + end(r.max) + "]";
}

ARGES_INLINE std::vector<std::pair<std::string, std::string>> parameter_pairs(
    std::string_view text) {
  std::vector<std::pair<std::string, std::string>> pairs;
  std::istringstream in{std::string(text)};
  for (std::string token; in >> token;) {
    const auto eq = token.find('=');
    if (eq == std::string::npos || eq == 0)
      throw invalid_argument("parameters \"" + std::string(text) + "\": \"" + token +
                             "\" is not key=value");
    std::string key = token.substr(0, eq);
    for (const auto& p : pairs)
      if (p.first == key)
        throw invalid_argument("parameters \"" + std::string(text) + "\": " + key +
                               " is given twice");
    pairs.emplace_back(std::move(key), token.substr(eq + 1));
  }
  return pairs;
}

}  // namespace arges
