#include "bench/cli_checks.h"

#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <string>

namespace rcll::bench {
namespace {
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// lo..hi as a whole number written in decimal, all of the text.
CLI::Validator whole(long long lo, long long hi, const std::string& what) {
  return CLI::Validator(
      [lo, hi, what](std::string& s) -> std::string {
        long long v = 0;
        auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec == std::errc::invalid_argument || p != s.data() + s.size())
          return "expected a whole number " + what + ", got '" + s + "'";
        if (ec == std::errc::result_out_of_range || v < lo || v > hi)
          return "out of range: expected a whole number " + what + ", got '" + s + "'";
        return "";
      },
      what);
}

// lo..hi (above lo when above_lo) as a finite decimal number, all of the text.
CLI::Validator number(double lo, double hi, bool above_lo, const std::string& what) {
  return CLI::Validator(
      [lo, hi, above_lo, what](std::string& s) -> std::string {
        double v = 0;
        auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v))
          return "expected a number " + what + ", got '" + s + "'";
        if (v < lo || v > hi || (above_lo && v == lo))
          return "out of range: expected a number " + what + ", got '" + s + "'";
        return "";
      },
      what);
}
}  // namespace

CLI::Validator whole_at_least(long long lo) { return whole(lo, LLONG_MAX, ">= " + std::to_string(lo)); }
CLI::Validator whole_within(long long lo, long long hi) {
  return whole(lo, hi, std::to_string(lo) + ".." + std::to_string(hi));
}
CLI::Validator number_within(double lo, double hi) { return number(lo, hi, false, num(lo) + ".." + num(hi)); }
CLI::Validator positive_number() { return number(0, HUGE_VAL, true, "> 0"); }
CLI::Validator nonnegative_number() { return number(0, HUGE_VAL, false, ">= 0"); }
}  // namespace rcll::bench
