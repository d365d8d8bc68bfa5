#pragma once
// The benchmarks' positional arguments (agent_bench, render_bench): a number given is read whole
// and range-checked; anything else ends the program with exit 2 and what was expected, instead
// of atoi's silent 0 (or the default) for a word.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace rcll_test {
/// argv[i] as a number lo..hi (whole when `whole`), or `def` when there is no argv[i].
inline double bench_arg(int argc, char** argv, int i, double def, double lo, double hi, bool whole, const char* what) {
  if (i >= argc) return def;
  const std::string s = argv[i];
  double v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v) || v < lo || v > hi ||
      (whole && v != std::floor(v))) {
    std::fprintf(stderr, "%s: %s: expected %s %g..%g, got '%s'\n", argv[0], what, whole ? "a whole number" : "a number",
                 lo, hi, s.c_str());
    std::exit(2);
  }
  return v;
}
}  // namespace rcll_test
