#include "game/app/recorded_run.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "game/input_error.h"
#include "game/json_input.h"
#include "game/text_file.h"

namespace hb::game::app {
namespace {

// the event types the program writes (docs/events.md)
constexpr const char* kEventTypes[] = {
    "run",    "trial_start", "target_hit", "countdown_start", "countdown_reset", "target_collected",
    "fault",  "pit_exit",    "trial_end",  "message",         "role_exchange",   "calibration",
    "failure"};

bool known_type(const std::string& type) {
  for (const char* t : kEventTypes) {
    if (type == t) return true;
  }
  return false;
}

// one line of the file, with typed reads that name the line and field
class EventLine {
  // a JSON error names the line of the file, not the line within the line
  static JsonInput parsed(std::string_view text, const std::string& path, int line) {
    try {
      return JsonInput(std::string(text), path);
    } catch (const InputError& e) {
      throw InputError(path, line, e.field(), e.reason());
    }
  }

 public:
  EventLine(std::string_view text, const std::string& path, int line)
      : in_(parsed(text, path, line)), path_(path), line_(line) {
    if (!in_.root().is_object()) fail("", "expected a JSON object");
  }
  [[noreturn]] void fail(const std::string& field, const std::string& reason) const {
    throw InputError(path_, line_, field, reason);
  }
  const nlohmann::json& at(const char* field) const {
    const auto it = in_.root().find(field);
    if (it == in_.root().end()) fail(field, "missing");
    return *it;
  }
  bool has(const char* field) const { return in_.root().contains(field); }
  std::string text(const char* field) const {
    if (!at(field).is_string()) fail(field, "expected a string");
    return at(field).get<std::string>();
  }
  double number(const char* field) const {
    const nlohmann::json& v = at(field);
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(field, "expected a finite number");
    return v.get<double>();
  }
  std::uint64_t unsigned_integer(const char* field) const {
    if (!at(field).is_number_unsigned()) fail(field, "expected a whole number >= 0");
    return at(field).get<std::uint64_t>();
  }

 private:
  JsonInput in_;
  std::string path_;
  int line_;
};

void read_run_record(const EventLine& e, RecordedRun& r) {
  r.has_run_record = true;
  r.game = e.text("game");
  if (r.game != "original" && r.game != "modified") e.fail("game", "expected original or modified");
  r.level_file = e.text("level_file");
  if (e.has("level_hash")) r.level_hash = e.text("level_hash");
  if (e.has("config_file")) r.config_file = e.text("config_file");
  if (e.has("config_hash")) r.config_hash = e.text("config_hash");
  r.condition = e.text("condition");
  r.seed = e.unsigned_integer("seed");
  if (e.has("first_order")) {
    const std::uint64_t first = e.unsigned_integer("first_order");
    if (first > 1000000) e.fail("first_order", "expected a whole number 0..1000000");
    r.first_order = static_cast<int>(first);
  }
}

void read_line(const EventLine& e, int line, RecordedRun& r) {
  const double t = e.number("t");
  if (t < r.last_t_s) e.fail("t", "goes back in time (the line before has a later t)");
  r.last_t_s = t;
  const std::string type = e.text("type");
  if (!known_type(type)) e.fail("type", "unknown event type " + quote(type));
  if ((type == "run") != (line == 1)) {
    e.fail("type", "the run record must be the first line, and only the first");
  }
  if (type == "run") read_run_record(e, r);
  if (type == "message") r.messages.emplace_back(t, e.text("text"));
  if (type == "trial_start") {
    const std::uint64_t trial = e.unsigned_integer("trial");
    if (trial != r.trial_starts.size() + 1) e.fail("trial", "trials must start 1, 2, 3, ...");
    r.trial_starts.push_back(static_cast<int>(trial));
  }
}

}  // namespace

RecordedRun read_recorded_events(const std::string& path) {
  RecordedRun r;
  r.path = path;
  const std::string text = read_text_file(path);
  const auto lines = split(text, '\n');
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (trim(lines[i]).empty()) continue;
    const int line = static_cast<int>(i) + 1;
    read_line(EventLine(lines[i], path, line), line, r);
  }
  if (!r.has_run_record) throw InputError(path, 1, "type", "no run record (an empty events file)");
  return r;
}

std::string file_hash(const std::string& path) {
  return fnv1a64_hex(read_text_file(path));
}

}  // namespace hb::game::app
