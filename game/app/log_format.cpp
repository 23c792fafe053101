#include "game/app/log_format.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "game/input_error.h"

namespace hb::game::app {
namespace {

bool ends_with(const std::string& s, const char* suffix) {
  const std::string_view x(suffix);
  return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
}

}  // namespace

LogFormat log_format_of(const std::string& path) {
  std::string name = std::filesystem::path(path).filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ends_with(name, ".csv.zst")) return LogFormat::kCsvZst;
  if (ends_with(name, ".csv")) return LogFormat::kCsv;
  if (ends_with(name, ".delta.h5")) return LogFormat::kH5Delta;
  if (ends_with(name, ".h5")) return LogFormat::kH5;
  return LogFormat::kUnknown;
}

LogFormat checked_log_format(const std::string& path, const char* option) {
  const LogFormat f = log_format_of(path);
  if (f != LogFormat::kUnknown) return f;
  throw InputError(path, 0, option,
                   "a log is written as .csv, .csv.zst, .h5 or .delta.h5, not " +
                       quote(std::filesystem::path(path).extension().string()));
}

std::string end_mark_line(const char* reason, double t_s) {
  char line[128];
  std::snprintf(line, sizeof line, "# run ended: %s at t = %.3f s\n", reason, t_s);
  return line;
}

}  // namespace hb::game::app
