#pragma once
// Checks of numeric command-line values whose refusal says what was expected and what came
// ("--jobs: expected a whole number >= 1, got 0"), in place of CLI11's PositiveNumber /
// NonNegativeNumber / Range, which print "not in range 0.000000 to 1.79769e+308" and, on a word,
// call it out of range. The value is read whole (no sign or blank left over, no hex); CLI11 still
// converts it afterwards and refuses what does not fit the option's type.
#include <CLI/CLI.hpp>

namespace rcll::bench {
/// A whole number (decimal digits, optional leading '-') of at least `lo`.
CLI::Validator whole_at_least(long long lo);
/// A whole number lo..hi.
CLI::Validator whole_within(long long lo, long long hi);
/// A finite decimal number lo..hi.
CLI::Validator number_within(double lo, double hi);
/// A finite decimal number > 0.
CLI::Validator positive_number();
/// A finite decimal number >= 0.
CLI::Validator nonnegative_number();
}  // namespace rcll::bench
