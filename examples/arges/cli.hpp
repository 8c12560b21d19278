// examples/arges/cli.hpp: what every command of the `arges` tool shares: its opening
// (`run_command`: the arguments read, --help, errors), argument lists and numbers, the exit
// status and error messages, JSON string escaping, durations, a progress bar on stderr.
#pragma once

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <new>
#include <iomanip>
#include <initializer_list>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <arges/atomic_file.hpp>
#include <arges/json_string.hpp>
#include <arges/parameters.hpp>

namespace arges::cli {

/// The exit status of every command: the work done; an error in the input or the work (a file
/// that cannot be read or written, a bad mesh or database); a usage error (an unknown option,
/// a missing or bad value); done, but some meshes skipped (index, seg-eval).
inline constexpr int exit_ok = 0, exit_error = 1, exit_usage = 2, exit_skipped = 3,
                     exit_interrupted = 130;  // 128 + SIGINT, as a shell reports it

/// The line of each command's --help that states the convention; `more` adds an outcome of
/// the command's own (",\n3 ...").
inline std::string exit_status_help(std::string_view more = "") {
  return "Exit status: 0 ok, 1 error in the input or the work, 2 usage error" +
         std::string(more) + ".\n";
}

/// `prefix` and a usage line ("arges COMMAND ARGS [OPTION] ...") broken before an "[OPTION]"
/// where a line would pass 92 columns, the lines after the first indented under the command's
/// arguments.
inline std::string wrapped_usage(std::string_view usage, std::string_view prefix = "") {
  // The column after "arges COMMAND ".
  const std::size_t indent = prefix.size() + usage.find(' ', usage.find(' ') + 1) + 1;
  std::string out, line(prefix);
  for (std::size_t start = 0; start < usage.size();) {
    const std::size_t end = std::min(usage.find(" [", start + 1), usage.size());
    const std::string_view piece = usage.substr(start, end - start);  // " [...]" but the first
    if (start > 0 && line.size() + piece.size() > 92) {
      out += line + '\n';
      line = std::string(indent - 1, ' ');
    }
    line += piece;
    start = end;
  }
  return out + line;
}

/// A usage error: printed with the command's usage line, exit status `exit_usage`.
struct usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Runs the body `f` of the command `name` (it returns the exit status) and turns what it
/// throws into the message and exit status of the convention above: a `usage_error` with the
/// command's `usage` line, any other exception as it is. Every command goes through here.
template <class F>
int run_command(std::string_view name, std::string_view usage, F&& f) {
  try {
    return f();
  } catch (const usage_error& e) {
    std::cerr << "arges " << name << ": " << e.what() << '\n' << wrapped_usage(usage, "usage: ")
              << "\n(arges " << name << " --help for more)\n";
    return exit_usage;
  } catch (const std::runtime_error& e) {  // arges's errors, the tool's, the file system's
    std::cerr << "arges " << name << ": " << e.what() << '\n';
    return exit_error;
  } catch (const std::bad_alloc&) {
    std::cerr << "arges " << name << ": out of memory\n";
    return exit_error;
  } catch (const std::exception& e) {
    // A logic error (std::length_error, std::out_of_range...) names neither file nor option:
    // a defect of arges itself, said as such.
    std::cerr << "arges " << name << ": internal error (please report it): " << e.what() << '\n';
    return exit_error;
  }
}

/// `text`, the value of `option`, as a T: a whole number for an integral T, a finite one for a
/// floating-point T, within `range` (an option's declared `value_range`, parameters.hpp); else
/// a `usage_error` naming the option, the text and the range.
template <class T>
T number(std::string_view option, const std::string& text, const value_range& range = {}) {
  T x{};
  const bool ok = parse_value(text, x) && range.contains(static_cast<double>(x));
  if (!ok) {
    std::string want = std::is_integral_v<T> ? "an integer" : "a number";
    if (range.max != value_range{}.max)
      want += " in " + to_string(range);
    else if (range.min != value_range{}.min)  // a bound below only: "an integer >= 1"
      want += " >= " + (range.min == std::trunc(range.min)
                            ? std::to_string(static_cast<long long>(range.min))
                            : shortest_text(range.min));
    throw usage_error(std::string(option) + " wants " + want + ", not \"" + text + "\"");
  }
  return x;
}

/// The range of every command's --threads: more threads than this only oversubscribe the
/// cores, and a count of millions has oneTBB try to start that many.
inline constexpr value_range thread_range{1, 1024};

/// `number` at least `min`.
template <class T>
T number(std::string_view option, const std::string& text, T min) {
  return number<T>(option, text, value_range{static_cast<double>(min)});
}

/// The arguments of one command (argv after the command's name), the one reader of every
/// command: taken by name (`flag("--json")`, `option("-o")` or `--svg=OUT`, `last`, `all`),
/// then `positional()`, which refuses an unknown option. What was taken by name is kept
/// (`taken()`), as `--name value` tokens.
class arguments {
 public:
  arguments(int argc, char** argv) : args_(argv, argv + argc) {}
  explicit arguments(std::vector<std::string> args) : args_(std::move(args)) {}

  bool flag(std::string_view name) {
    for (std::size_t i = 0; i < args_.size(); ++i)
      if (args_[i] == name) {
        erase(i, 1);
        taken_.emplace_back(name);
        return true;
      }
    return false;
  }

  std::optional<std::string> option(std::string_view name) {
    for (std::size_t i = 0; i < args_.size(); ++i) {
      std::optional<std::string> v;
      if (args_[i] == name) {
        if (i + 1 >= args_.size()) throw usage_error(std::string(name) + " needs a value");
        v = args_[i + 1];
        erase(i, 2);
      } else if (const std::string prefix = std::string(name) + "=";
                 args_[i].rfind(prefix, 0) == 0) {
        v = args_[i].substr(prefix.size());
        erase(i, 1);
      }
      if (v) {
        taken_.emplace_back(name);
        taken_.push_back(*v);
        return v;
      }
    }
    return std::nullopt;
  }

  /// Every value of `name` (`--name value` or `--name=value`, each taken), in their order: an
  /// option that may be repeated (eval's --node-weights).
  std::vector<std::string> all(std::string_view name) {
    std::vector<std::string> out;
    while (auto v = option(name)) out.push_back(std::move(*v));
    return out;
  }
  /// The last value of `name`, every one taken: an option given twice takes the later value.
  std::optional<std::string> last(std::string_view name) {
    auto values = all(name);
    if (values.empty()) return std::nullopt;
    return std::move(values.back());
  }
  /// Whether the flag `name` is given, every occurrence taken.
  bool flags(std::string_view name) {
    bool any = false;
    while (flag(name)) any = true;
    return any;
  }

  /// What is left once flags and options are taken; an unknown `--x` is an error.
  std::vector<std::string> positional() const {
    for (const auto& a : args_)
      if (a.size() > 1 && a[0] == '-') throw usage_error("unknown option " + a);
    return args_;
  }

  /// The flags and options taken by name so far, in the order they were taken.
  const std::vector<std::string>& taken() const { return taken_; }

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
  void erase(std::size_t i, std::size_t n) {
    const auto first = args_.begin() + static_cast<std::ptrdiff_t>(i);
    args_.erase(first, first + static_cast<std::ptrdiff_t>(n));
  }

  std::vector<std::string> args_, taken_;
};

/// The flag of the option `key` (parameters.hpp): "--" + key, '_' -> '-' ("min_height":
/// "--min-height"); a bool's is also "--no-" + the same.
inline std::string flag_of(std::string_view key) {
  std::string f = "--" + std::string(key);
  std::replace(f.begin(), f.end(), '_', '-');
  return f;
}

/// "a", "a or b", "a, b or c".
inline std::string either(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i)
    out += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  return out;
}

/// An option typed on a command line: its flag as typed ("--no-refine"), the key it sets and
/// its value as text (a bool's "1" or "0").
struct typed_option {
  std::string flag, key, text;
  bool is_bool = false;
};
using typed_options = std::vector<typed_option>;

/// The tokens of `typed` as a command line has them ("--delta 0.55 --no-refine").
inline std::string command_line(const typed_options& typed) {
  std::string out;
  for (const auto& t : typed)
    out += (out.empty() ? "" : " ") + t.flag + (t.is_bool ? "" : " " + t.text);
  return out;
}

/// Takes from `args` the flags of the options `known` describes (each key once, in their
/// order): `--flag VALUE` or `--flag=VALUE`, a bool's `--flag` or `--no-flag`.
inline typed_options take_declared(arguments& args, const std::vector<option_description>& known) {
  typed_options typed;
  std::vector<std::string> seen;
  for (const auto& d : known) {
    if (std::find(seen.begin(), seen.end(), d.key) != seen.end()) continue;
    seen.push_back(d.key);
    const std::string flag = flag_of(d.key);
    if (d.is_bool) {
      const std::string no = "--no-" + flag.substr(2);
      if (args.flag(flag)) typed.push_back({flag, d.key, "1", true});
      if (args.flag(no)) typed.push_back({no, d.key, "0", true});
    } else if (const auto v = args.option(flag)) {
      typed.push_back({flag, d.key, *v});
    }
  }
  return typed;
}

/// Sets `field` to the text typed for its option, or a `usage_error` naming the flag, the text
/// and what the field takes (its range, an enum's names).
template <class T>
void set_typed(T& field, const typed_option& t, const option_spec& spec) {
  if constexpr (std::is_enum_v<T>) {
    if (!from_string(t.text, field))
      throw usage_error(t.flag + " is " + either(enum_names<T>()) + ", not " + t.text);
  } else if constexpr (std::is_same_v<T, bool>) {
    field = t.text == "1";
  } else {
    field = number<T>(t.flag, t.text, spec.range);
  }
}

/// Sets on `opt` each of its declared options that `typed` holds; returns whether any was.
template <class Options>
bool apply_typed(Options& opt, const typed_options& typed) {
  bool any = false;
  for_each_option(opt, [&](std::string_view key, auto& field, const option_spec& spec) {
    for (const auto& t : typed)
      if (t.key == key) {
        set_typed(field, t, spec);
        any = true;
      }
  });
  return any;
}

/// `text` broken into lines of at most `width` columns, the first after `first` (already
/// `column` wide), the others indented by `indent` spaces.
inline std::string wrapped(std::string_view text, std::string first, std::size_t indent,
                           std::size_t width = 92) {
  std::string out, line = std::move(first);
  std::istringstream in{std::string(text)};
  bool fresh = true;  // nothing of the text on the line yet
  for (std::string word; in >> word;) {
    if (!fresh && line.size() + 1 + word.size() > width) {
      out += line + '\n';
      line = std::string(indent, ' ');
      fresh = true;
    }
    line += (fresh ? "" : " ") + word;
    fresh = false;
  }
  return out + line + '\n';
}

/// The --help lines of the options `options` describes (parameters.hpp `describe_options`):
/// each flag with its help, unit, range and default, as the declaration says them;
/// `prefix` (a method's name) before each help.
inline std::string options_help(const std::vector<option_description>& options,
                                std::string_view prefix = "") {
  constexpr std::size_t column = 26;
  std::string out;
  for (const auto& d : options) {
    const std::string flag = flag_of(d.key);
    std::string left = "  " + flag;
    if (d.is_bool)
      left += ", --no-" + flag.substr(2);
    else
      left += d.is_enum ? " " + d.kind : d.is_integral ? " N" : " X";
    std::string says = std::string(prefix) + (prefix.empty() ? "" : ": ") + d.help;
    std::string detail;
    if (!d.unit.empty()) detail += d.unit + "; ";
    if (!d.range.empty()) {  // never broken across lines: '\x1f' a space after wrapping
      std::string r = d.range;
      std::replace(r.begin(), r.end(), ' ', '\x1f');
      detail += r + "; ";
    }
    detail += "default " + (d.is_bool ? (d.default_value == "1" ? flag : "--no-" + flag.substr(2))
                                      : d.default_value);
    says += (d.help.empty() ? "(" : " (") + detail + ")";
    if (left.size() + 1 > column) {
      out += left + '\n';
      left.clear();
    }
    left.resize(column, ' ');
    std::string lines = wrapped(says, left, column);
    std::replace(lines.begin(), lines.end(), '\x1f', ' ');
    out += lines;
  }
  return out;
}

/// For --help or -h: prints `text` and returns true. In one write, so that a reader that stops
/// early (grep -q) cannot cut a second one (SIGPIPE).
inline bool printed_help(arguments& args, const std::string& text) {
  if (!args.flag("--help") && !args.flag("-h")) return false;
  std::cout << text << std::flush;
  return true;
}

/// The opening every command shares: its arguments (argv after the command's name) read,
/// `help()` printed for --help or -h, else `body(args)` run; through `run_command` above, which
/// turns what either throws into the command's message and exit status.
template <class Help, class Body>
int run_command(std::string_view name, std::string_view usage, int argc, char** argv,
                Help&& help, Body&& body) {
  return run_command(name, usage, [&] {
    arguments args(argc, argv);
    if (printed_help(args, help())) return exit_ok;
    return body(args);
  });
}

/// The value of --threads, `text`, as a count (0, all cores, when not given).
inline std::size_t thread_count(const std::optional<std::string>& text) {
  return text ? number<std::size_t>("--threads", *text, thread_range) : 0;
}

/// The value of an option that names a file, if given.
inline std::optional<std::filesystem::path> path_option(const std::optional<std::string>& text) {
  if (!text) return std::nullopt;
  return std::filesystem::path(*text);
}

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

/// What tells two paths of one file apart from two files: an existing file's device and inode
/// (so a symbolic or hard link, or "./x" and "x", is the same file), else its absolute path once
/// "." and ".." and the symbolic links of its existing part are resolved.
struct file_identity {
  bool exists = false;
  dev_t device = 0;
  ino_t inode = 0;
  std::filesystem::path path;
  auto operator<=>(const file_identity&) const = default;
};

inline file_identity identity_of(const std::filesystem::path& p) {
  namespace fs = std::filesystem;
  struct stat st {};
  if (::stat(p.c_str(), &st) == 0) return {true, st.st_dev, st.st_ino, {}};
  std::error_code e;
  const fs::path r = fs::weakly_canonical(p, e);
  return {false, 0, 0, e ? fs::absolute(p, e).lexically_normal() : r};
}

/// Whether the paths `a` and `b` name one file (`file_identity`).
inline bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  return identity_of(a) == identity_of(b);
}

/// A file a command reads, named as its messages name it ("the input mesh").
struct input_file {
  std::string role;
  std::filesystem::path path;
};

/// The files a command reads, each found by its `file_identity` in one look-up, so that a
/// collection's outputs are checked against its inputs in n log n, not n^2.
class input_files {
 public:
  input_files(std::initializer_list<input_file> files = {}) {
    for (const auto& f : files) push_back(f);
  }
  void push_back(input_file f) { files_.emplace(identity_of(f.path), std::move(f)); }
  /// The input that `path` names, if any.
  const input_file* find(const std::filesystem::path& path) const {
    const auto it = files_.find(identity_of(path));
    return it == files_.end() ? nullptr : &it->second;
  }

 private:
  std::map<file_identity, input_file> files_;
};

/// Throws a `usage_error` naming both paths when `output`, the value of `option`, is one of
/// `inputs`: no command writes over a file it reads.
inline void refuse_input_as_output(std::string_view option, const std::filesystem::path& output,
                                   const input_files& inputs) {
  if (const input_file* in = inputs.find(output))
    throw usage_error(std::string(option) + " " + output.string() + " is " + in->role + " " +
                      in->path.string() +
                      ": refused, a command never writes over a file it reads or writes");
}

using arges::json_string;  // JSON string escaping, valid JSON for any bytes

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
