#include "game/app/option_values.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "game/input_error.h"
#include "game/text_file.h"

namespace hb::game::app {
namespace {

// 0.001, 1800, 1000000: as a user would type the bound
std::string shortest(double v) {
  char text[32];
  std::snprintf(text, sizeof text, v == std::floor(v) ? "%.0f" : "%g", v);
  return text;
}

}  // namespace

double parse_seconds(const std::string& text, const char* option, double min_s, double max_s) {
  double v = 0.0;
  if (!parse_finite(text, v)) {
    throw InputError("", 0, option, "expected a number of seconds, got " + quote(text));
  }
  if (v < min_s || v > max_s) {
    throw InputError(
        "", 0, option,
        "must be " + shortest(min_s) + " .. " + shortest(max_s) + " s, got " + quote(text));
  }
  return v;
}

std::int64_t parse_whole(const std::string& text, const char* option, std::int64_t min,
                         std::int64_t max) {
  double v = 0.0;
  const std::string range = std::to_string(min) + " .. " + std::to_string(max);
  if (!parse_finite(text, v) || v != std::floor(v)) {
    throw InputError("", 0, option, "expected a whole number " + range + ", got " + quote(text));
  }
  if (v < static_cast<double>(min) || v > static_cast<double>(max)) {
    throw InputError("", 0, option, "must be " + range + ", got " + quote(text));
  }
  return static_cast<std::int64_t>(v);
}

std::uint64_t parse_seed(const std::string& text, const char* option) {
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  const auto [at, ec] = std::from_chars(text.data(), end, v);
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits || ec != std::errc() || at != end) {
    throw InputError("", 0, option,
                     "expected a whole number 0 .. 18446744073709551615, got " + quote(text));
  }
  return v;
}

std::int64_t ticks_in(double seconds, double dt_s, const char* option) {
  const auto ticks = static_cast<std::int64_t>(std::llround(seconds / dt_s));
  if (ticks < 1) {
    throw InputError("", 0, option, "is shorter than one servo tick (" + shortest(dt_s) + " s)");
  }
  return ticks;
}

}  // namespace hb::game::app
