// examples/arges/cli.hpp: what every command of the `arges` tool shares: argument lists,
// JSON string escaping, durations, a progress bar on stderr.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace arges::cli {

/// A usage error: printed with the command's usage line (exit status 2 for the retrieval
/// commands).
struct usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The arguments of one command, taken either by name (`flag("--json")`, `option("-o")` or
/// `--svg=OUT`, then `positional()`) or in order (`take()`, `value(option)`).
class arguments {
 public:
  arguments(int argc, char** argv) : args_(argv, argv + argc) {}

  bool flag(std::string_view name) {
    for (std::size_t i = 0; i < args_.size(); ++i)
      if (args_[i] == name) {
        args_.erase(args_.begin() + static_cast<std::ptrdiff_t>(i));
        return true;
      }
    return false;
  }

  std::optional<std::string> option(std::string_view name) {
    for (std::size_t i = 0; i < args_.size(); ++i) {
      if (args_[i] == name) {
        if (i + 1 >= args_.size()) throw usage_error(std::string(name) + " needs a value");
        std::string v = args_[i + 1];
        args_.erase(args_.begin() + static_cast<std::ptrdiff_t>(i), args_.begin() + static_cast<std::ptrdiff_t>(i) + 2);
        return v;
      }
      const std::string prefix = std::string(name) + "=";
      if (args_[i].rfind(prefix, 0) == 0) {
        std::string v = args_[i].substr(prefix.size());
        args_.erase(args_.begin() + static_cast<std::ptrdiff_t>(i));
        return v;
      }
    }
    return std::nullopt;
  }

  /// What is left once flags and options are taken; an unknown `--x` is an error.
  std::vector<std::string> positional() const {
    for (const auto& a : args_)
      if (a.size() > 1 && a[0] == '-') throw usage_error("unknown option " + a);
    return args_;
  }

  bool empty() const { return args_.empty(); }
  const std::string& peek() const { return args_.front(); }
  std::string take() {
    std::string a = std::move(args_.front());
    args_.erase(args_.begin());
    return a;
  }
  /// The value after `option`, which was just taken.
  std::string value(const std::string& option) {
    if (empty()) throw usage_error(option + " needs a value");
    return take();
  }

 private:
  std::vector<std::string> args_;
};

/// The items of a comma-separated option value (`--classes A,B`), empty ones left out; a
/// `usage_error` naming `option` when none is left.
inline std::vector<std::string> comma_list(const std::string& option, const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) items.push_back(item);
  if (items.empty())
    throw usage_error(option + " wants a comma-separated list, not \"" + text + "\"");
  return items;
}

/// `s` as a JSON string literal, quotes included.
inline std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

/// A duration for people: "42s", "3m05s", "1h02m".
inline std::string duration(double seconds) {
  const auto s = static_cast<long>(std::lround(seconds));
  std::ostringstream out;
  if (s >= 3600)
    out << s / 3600 << "h" << std::setw(2) << std::setfill('0') << s % 3600 / 60 << "m";
  else if (s >= 60)
    out << s / 60 << "m" << std::setw(2) << std::setfill('0') << s % 60 << "s";
  else
    out << s << "s";
  return out.str();
}

/// The progress of a long loop on stderr: a bar redrawn in place when stderr is a terminal
/// (done/total, rate, time left), nothing otherwise (the caller prints a summary).
/// Thread-safe; redraws at most 10 times a second.
class progress_bar {
 public:
  explicit progress_bar(std::string what) : what_(std::move(what)), tty_(::isatty(2) != 0) {}
  bool terminal() const { return tty_; }

  void update(std::size_t done, std::size_t total) {
    if (!tty_) return;
    const std::lock_guard lock(mutex_);
    const auto now = clock::now();
    if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0;
    const int width = 30;
    const auto filled = total ? static_cast<int>(width * done / total) : width;
    std::ostringstream line;
    line << '\r' << what_ << " [" << std::string(static_cast<std::size_t>(filled), '#')
         << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << done << '/'
         << total << "  " << std::fixed << std::setprecision(1) << rate << "/s";
    if (rate > 0 && done < total)
      line << "  " << duration(static_cast<double>(total - done) / rate) << " left";
    line << "   ";
    std::cerr << line.str() << std::flush;
  }
  void finish() {
    if (tty_) std::cerr << '\n';
  }

 private:
  using clock = std::chrono::steady_clock;
  std::string what_;
  bool tty_;
  std::mutex mutex_;
  clock::time_point start_ = clock::now(), last_{};
};

}  // namespace arges::cli
