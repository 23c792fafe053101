#pragma once
// The numbers of the command line, read from their text so that nothing
// wraps, saturates or is replaced: each is checked against its documented
// range (docs/errors.md, `hapticboard run --help`) and a value out of it
// is bad input naming the option and quoting the value.

#include <cstdint>
#include <string>

namespace hb::game::app {

// the ranges of the options (docs/errors.md)
// risk: a longer run has never been played; a week of log is 350 GB
inline constexpr double kMaxRunSeconds = 1e6;
inline constexpr int kMaxTrials = 10000;

// a decimal number of seconds within [min_s, max_s]
double parse_seconds(const std::string& text, const char* option, double min_s, double max_s);

// a whole number within [min, max] (no sign, exponent or fraction unless
// they give a whole number: "1e3" is 1000, "2.5" is refused)
std::int64_t parse_whole(const std::string& text, const char* option, std::int64_t min,
                         std::int64_t max);

// a seed: decimal digits only, 0 .. 2^64 - 1
std::uint64_t parse_seed(const std::string& text, const char* option);

// whole ticks of `dt_s` in `seconds`; refuses a time that rounds to no tick
std::int64_t ticks_in(double seconds, double dt_s, const char* option);

}  // namespace hb::game::app
