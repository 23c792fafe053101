#include "game/app/stylus_script.h"

#include "game/input_error.h"
#include "game/text_file.h"

namespace hb::game::app {
namespace {

haptics::ScriptMode parse_header(std::string_view line, const std::string& path) {
  std::string names;
  for (std::string_view f : split(line, ',')) names += std::string(trim(f)) + ",";
  if (names == "t,x,z,") return haptics::ScriptMode::kPosition;
  if (names == "t,fx,fz,") return haptics::ScriptMode::kForce;
  throw InputError(path, 1, "header",
                   "expected 't,x,z' (positions) or 't,fx,fz' (forces), got " + quote(trim(line)));
}

haptics::ScriptSample parse_row(std::string_view line, int line_no, const std::string& path,
                                haptics::ScriptMode mode) {
  const auto fields = split(line, ',');
  if (fields.size() != 3) {
    throw InputError(path, line_no, "row",
                     "expected 3 columns, got " + std::to_string(fields.size()));
  }
  const bool force = mode == haptics::ScriptMode::kForce;
  const char* names[] = {"t", force ? "fx" : "x", force ? "fz" : "z"};
  double v[3];
  for (int i = 0; i < 3; ++i) {
    if (!parse_finite(fields[static_cast<std::size_t>(i)], v[i])) {
      throw InputError(path, line_no, names[i],
                       "not a finite number: " + quote(trim(fields[static_cast<std::size_t>(i)])));
    }
  }
  return {v[0], {v[1], v[2]}};
}

}  // namespace

haptics::StylusScript parse_stylus_script(const std::string& text, const std::string& path) {
  const auto lines = split(text, '\n');
  if (trim(lines.front()).empty()) throw InputError(path, 1, "header", "empty script");
  haptics::StylusScript script;
  script.mode = parse_header(lines.front(), path);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (trim(lines[i]).empty()) continue;
    const int line_no = static_cast<int>(i) + 1;
    const haptics::ScriptSample s = parse_row(lines[i], line_no, path, script.mode);
    if (s.t_s < 0.0) throw InputError(path, line_no, "t", "time is negative");
    if (!script.samples.empty() && s.t_s <= script.samples.back().t_s) {
      throw InputError(path, line_no, "t", "time does not increase (goes back or repeats)");
    }
    script.samples.push_back(s);
  }
  if (script.samples.empty()) throw InputError(path, 2, "row", "empty script: no samples");
  return script;
}

haptics::StylusScript load_stylus_script(const std::string& path) {
  return parse_stylus_script(read_text_file(path), path);
}

}  // namespace hb::game::app
