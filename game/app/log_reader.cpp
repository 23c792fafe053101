#include "game/app/log_reader.h"

#include <cmath>
#include <unordered_map>

#include "game/app/log_csv.h"
#include "game/app/log_source.h"
#include "game/input_error.h"
#include "game/text_file.h"

namespace hb::game::app {

namespace {

// a column a frame needs (the log's own list, game/log_csv.h) and where
// the log's header puts it
struct FrameColumn {
  const LogColumn* column;
  std::size_t index;
};

std::vector<FrameColumn> frame_columns(std::string_view header, const std::string& path) {
  std::unordered_map<std::string, std::size_t> at;
  const auto names = split(header, ',');
  for (std::size_t i = 0; i < names.size(); ++i) at[std::string(trim(names[i]))] = i;
  std::vector<FrameColumn> out;
  for (const LogColumn& c : log_columns()) {
    if (c.to_frame == nullptr) continue;
    const auto it = at.find(c.name);
    if (it == at.end()) throw InputError(path, 1, c.name, "column missing from the log");
    out.push_back({&c, it->second});
  }
  return out;
}

double parse_field(std::string_view field, const LogColumn& c, int line, const std::string& path) {
  double v = 0.0;
  if (c.present != nullptr && trim(field).empty()) return c.empty_value;
  if (!parse_finite(field, v)) {
    throw InputError(path, line, c.name, "not a number: " + quote(field));
  }
  if (c.whole && (v != std::floor(v) || v < c.min || v > c.max)) {
    throw InputError(path, line, c.name, "not a whole number in range: " + quote(field));
  }
  return v;
}

FrameState parse_row(const std::vector<std::string_view>& f, const std::vector<FrameColumn>& cols,
                     int line, const std::string& path) {
  FrameState s;
  for (const FrameColumn& c : cols) {
    const std::string_view field = c.index < f.size() ? f[c.index] : std::string_view();
    c.column->to_frame(s, parse_field(field, *c.column, line, path));
  }
  return s;
}

}  // namespace

std::vector<FrameState> read_frame_states(const std::string& path) {
  const std::string text = read_log_text(path);
  const auto lines = split(text, '\n');
  if (trim(lines.front()).empty()) throw InputError(path, 1, "header", "empty log");
  const auto cols = frame_columns(lines.front(), path);
  std::vector<FrameState> out;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    // a '#' line marks how a failed run ended (docs/log-format.md)
    if (trim(lines[i]).empty() || lines[i].front() == '#') continue;
    const int line = static_cast<int>(i) + 1;
    out.push_back(parse_row(split(lines[i], ','), cols, line, path));
    if (out.size() > 1 && !(out.back().t_s > out[out.size() - 2].t_s)) {
      throw InputError(path, line, "t", "time must increase from row to row");
    }
  }
  if (out.empty()) throw InputError(path, 2, "row", "the log has no rows");
  return out;
}

}  // namespace hb::game::app
