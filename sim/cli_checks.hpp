// Checks of command-line values shared by every subcommand, as CLI11
// validators: CLI11's own Range lets NaN through (every comparison with NaN
// is false) and reads "inf" as a number, and its unsigned conversion takes
// "-1" as the largest value. A value refused here fails the parse, so the
// message names the option ("--dt: want a finite number in [0, 1e+06], got
// 'nan'") and the exit code is the usage error's.
#pragma once

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

namespace rs::cli {

// The whole of `s` as a double (a leading '+' allowed), or false.
inline bool parse_double(std::string_view s, double& v) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && ptr == s.data() + s.size() && !s.empty();
}

// A finite number in [lo, hi].
inline CLI::Validator finite_in(double lo, double hi) {
  std::ostringstream range;
  range << "[" << lo << ", " << hi << "]";
  const std::string r = range.str();
  return CLI::Validator(
      [lo, hi, r](std::string& s) -> std::string {
        double v = 0.0;
        if (!parse_double(s, v) || !std::isfinite(v) || v < lo || v > hi)
          return "want a finite number in " + r + ", got '" + s + "'";
        return {};
      },
      "NUMBER in " + r, "finite_in");
}

// An unsigned decimal integer in [lo, hi] (digits only: no sign, no exponent).
inline CLI::Validator integer_in(uint64_t lo, uint64_t hi) {
  const std::string r = std::to_string(lo) + ".." + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, r](std::string& s) -> std::string {
        uint64_t v = 0;
        const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || v < lo || v > hi)
          return "want an integer in " + r + ", got '" + s + "'";
        return {};
      },
      "INT in " + r, "integer_in");
}

}  // namespace rs::cli
