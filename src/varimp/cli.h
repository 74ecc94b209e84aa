// SPDX-License-Identifier: GPL-3.0-or-later
// Command-line parsing shared by the varimp commands: positional arguments, --flags with values, and
// one clear error line for anything unknown or malformed.
#ifndef VARIMP_CLI_H
#define VARIMP_CLI_H

#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace varimp {

/// A usage problem: the tool prints the message and exits with status 2.
struct Usage_error : std::runtime_error
{
  explicit Usage_error(const std::string& m) : std::runtime_error(m) {}
};

/// Parses `args` against the flags a command knows. `valued` flags take the given number of values
/// (`--size W H` takes 2); `switches` take none.
class Arguments
{
public:
  Arguments(const std::vector<std::string>& args, const std::map<std::string, int>& valued,
            const std::set<std::string>& switches)
  {
    for(std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      if(a.size() > 1 && a[0] == '-' && !is_number(a)) {
        if(switches.count(a)) { switches_.insert(a); continue; }
        auto it = valued.find(a);
        if(it == valued.end()) throw Usage_error("unknown option '" + a + "'");
        std::vector<std::string> values;
        for(int k = 0; k < it->second; ++k) {
          if(i + 1 >= args.size()) throw Usage_error("option '" + a + "' needs a value");
          values.push_back(args[++i]);
        }
        options_[a] = values;
      } else {
        positional_.push_back(a);
      }
    }
  }

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& flag) const { return switches_.count(flag) || options_.count(flag); }

  std::string text(const std::string& flag, const std::string& fallback = "") const
  {
    auto it = options_.find(flag);
    return it == options_.end() ? fallback : it->second.front();
  }

  double real(const std::string& flag, double fallback, std::size_t k = 0) const
  {
    auto it = options_.find(flag);
    if(it == options_.end()) return fallback;
    return parse_real(it->second.at(k), flag);
  }

  long integer(const std::string& flag, long fallback, std::size_t k = 0) const
  {
    auto it = options_.find(flag);
    if(it == options_.end()) return fallback;
    const std::string& s = it->second.at(k);
    char* end = nullptr;
    long v = std::strtol(s.c_str(), &end, 10);
    if(s.empty() || *end != '\0') throw Usage_error("option '" + flag + "' takes a whole number, not '" + s + "'");
    return v;
  }

  /// Requires exactly `n` positional arguments, naming them in the message.
  void expect_positional(std::size_t n, const std::string& names) const
  {
    if(positional_.size() != n)
      throw Usage_error("expected " + names + (positional_.size() > n ? " (too many arguments)" : ""));
  }

  static double parse_real(const std::string& s, const std::string& what)
  {
    char* end = nullptr;
    double v = std::strtod(s.c_str(), &end);
    if(s.empty() || *end != '\0' || !std::isfinite(v))
      throw Usage_error("'" + what + "' takes a finite number, not '" + s + "'");
    return v;
  }

private:
  static bool is_number(const std::string& s)
  {
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    return end != s.c_str() && *end == '\0';
  }

  std::vector<std::string> positional_;
  std::map<std::string, std::vector<std::string>> options_;
  std::set<std::string> switches_;
};

} // namespace varimp

#endif
