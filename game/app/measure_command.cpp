#include "game/app/measure_command.h"

#include <cstdio>
#include <filesystem>
#include <optional>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "game/app/batch_runner.h"
#include "game/app/measures_json.h"
#include "game/app/recorded_run.h"
#include "game/app/run_setup.h"
#include "game/app/sample_reader.h"
#include "game/input_error.h"
#include "game/text_file.h"

namespace hb::game::app {
namespace {

// an event of the file and its line
struct LineEvent {
  Event event;
  int line = 0;
};

[[noreturn]] void bad(const std::string& path, int line, const std::string& field,
                      const std::string& reason) {
  throw InputError(path, line, field, reason);
}

const nlohmann::json& field(const nlohmann::json& j, const char* name, const std::string& path,
                            int line) {
  const auto it = j.find(name);
  if (it == j.end()) bad(path, line, name, "missing");
  return *it;
}

double number(const nlohmann::json& j, const char* name, const std::string& path, int line) {
  const nlohmann::json& v = field(j, name, path, line);
  if (!v.is_number()) bad(path, line, name, "expected a number");
  return v.get<double>();
}

int integer(const nlohmann::json& j, const char* name, const std::string& path, int line) {
  const nlohmann::json& v = field(j, name, path, line);
  if (!v.is_number_integer()) bad(path, line, name, "expected a whole number");
  return v.get<int>();
}

std::string text(const nlohmann::json& j, const char* name, const std::string& path, int line) {
  const nlohmann::json& v = field(j, name, path, line);
  if (!v.is_string()) bad(path, line, name, "expected a string");
  return v.get<std::string>();
}

// S1..S4 -> 1..4
int state_of(const nlohmann::json& j, const char* name, const std::string& path, int line) {
  const std::string s = text(j, name, path, line);
  if (s.size() != 2 || s[0] != 'S' || s[1] < '1' || s[1] > '4') {
    bad(path, line, name, "expected S1..S4, not " + quote(s));
  }
  return s[1] - '0';
}

Message message_of(const std::string& s, const std::string& path, int line) {
  for (const Message m :
       {Message::kGoodJob, Message::kMuchBetter, Message::kExcellent, Message::kYouCanDoBetter}) {
    if (s == to_string(m)) return m;
  }
  bad(path, line, "text", "unknown message " + quote(s));
}

void read_exchange(const nlohmann::json& j, const std::string& path, int line, Event& e) {
  e.type = EventType::kRoleExchange;
  const std::string axis = text(j, "axis", path, line);
  if (axis != "x" && axis != "z" && axis != "xz") bad(path, line, "axis", "expected x, z or xz");
  e.axis = axis == "x" ? 0 : axis == "z" ? 1 : 2;
  e.from = state_of(j, "from", path, line);
  e.to = state_of(j, "to", path, line);
  const std::string who = text(j, "initiator", path, line);
  if (who != "human_handover" && who != "human_takeover") {
    bad(path, line, "initiator", "expected human_handover or human_takeover");
  }
  e.initiator = static_cast<int>(who == "human_handover" ? haptics::RoleInitiator::kHumanHandover
                                                         : haptics::RoleInitiator::kHumanTakeover);
  e.ball_u = {number(j, "x", path, line), number(j, "z", path, line)};
}

// the events the trial records and the measures read: trial starts and
// ends, messages, role exchanges (docs/events.md); the rest are skipped
std::optional<Event> event_of(const nlohmann::json& j, const std::string& path, int line) {
  const std::string type = text(j, "type", path, line);
  Event e;
  e.t_s = number(j, "t", path, line);
  if (type == "trial_start") {
    e.type = EventType::kTrialStart;
  } else if (type == "trial_end") {
    e.type = EventType::kTrialEnd;
    e.completion_time_s = number(j, "completion_time_s", path, line);
    e.count = integer(j, "faults", path, line);
  } else if (type == "message") {
    e.type = EventType::kMessage;
    e.message = message_of(text(j, "text", path, line), path, line);
  } else if (type == "role_exchange") {
    read_exchange(j, path, line, e);
  } else {
    return std::nullopt;
  }
  e.trial = integer(j, "trial", path, line);
  return e;
}

std::vector<LineEvent> read_events(const std::string& path) {
  std::vector<LineEvent> out;
  const std::string all = read_text_file(path);
  const auto lines = split(all, '\n');
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (trim(lines[i]).empty()) continue;
    const int line = static_cast<int>(i) + 1;
    const auto j = nlohmann::json::parse(lines[i], nullptr, false);
    if (!j.is_object()) bad(path, line, "", "expected a JSON object");
    if (const auto e = event_of(j, path, line)) out.push_back({*e, line});
  }
  return out;
}

// the run as it was set up, from the events' run record (as `render` does)
RunChoices recorded_choices(const RecordedRun& r) {
  RunChoices c;
  c.game = parse_game(r.game);
  c.level_path = r.level_file;
  if (!r.level_hash.empty() && file_hash(c.level_path) != r.level_hash) {
    bad(r.path, 1, "level_file", quote(c.level_path) + " changed since the run played it");
  }
  if (!r.config_file.empty()) {
    c.config_path = r.config_file;
    if (file_hash(r.config_file) != r.config_hash) {
      bad(r.path, 1, "config_file", quote(r.config_file) + " changed since the run played it");
    }
  }
  c.condition = r.condition;
  c.seed = r.seed;
  c.first_order = r.first_order;
  c.stylus = "simulated";
  return c;
}

// the run record does not say --practice; the log's first row does (a
// practice game is played as a calibration: docs/conditions.md)
RunSetup setup_for(RunChoices c, const Sample& first, const std::string& log_path) {
  RunSetup setup = make_run_setup(c);
  if (first.roles.calibrating == is_calibration_game(setup.params.condition, 1)) return setup;
  c.practice = first.roles.calibrating;
  setup = make_run_setup(c);
  if (first.roles.calibrating != is_calibration_game(setup.params.condition, 1)) {
    bad(log_path, 2, "calibrating", "the first game's calibration does not fit the condition");
  }
  return setup;
}

// feeds the log's rows and the events of each row's tick to the runs' own
// tick consumer, so the records and measures are built as they were online
class Replay {
 public:
  Replay(const RecordedRun& run, std::vector<LineEvent> events, std::string log_path)
      : choices_(recorded_choices(run)),
        events_(std::move(events)),
        events_path_(run.path),
        log_path_(std::move(log_path)) {}

  void tick(const Sample& s, int line) {
    if (!setup_) {
      setup_.emplace(setup_for(choices_, s, log_path_));
      consumer_.emplace(setup_->params, RunOutputs{}, stats_);
    }
    TickOutput out;
    out.sample = s;
    while (next_ < events_.size() && events_[next_].event.t_s <= s.t_s) {
      if (out.event_count == kMaxEventsPerTick) {
        bad(events_path_, events_[next_].line, "t", "more events at one time than a tick has");
      }
      out.events[static_cast<std::size_t>(out.event_count++)] = events_[next_++].event;
    }
    consumer_->consume(static_cast<std::int64_t>(line), out);
  }

  const RunStats& finish() const {
    if (next_ < events_.size()) {
      bad(events_path_, events_[next_].line, "t", "the events go on after the log ends");
    }
    return stats_;
  }

 private:
  RunChoices choices_;
  std::vector<LineEvent> events_;
  std::string events_path_;
  std::string log_path_;
  std::size_t next_ = 0;
  std::optional<RunSetup> setup_;
  RunStats stats_;
  std::optional<TickConsumer> consumer_;
};

std::string default_events_path(const std::string& log_path) {
  return (std::filesystem::path(log_path).parent_path() / "events.jsonl").string();
}

void print_csv(const std::vector<nlohmann::json>& trials) {
  if (trials.empty()) return;
  std::string header;
  for (const auto& [name, value] : csv_fields(trials.front())) {
    header.append(header.empty() ? "" : ",").append(name);
  }
  std::printf("%s\n", header.c_str());
  for (const nlohmann::json& t : trials) {
    std::string row;
    bool first = true;
    for (const auto& [name, value] : csv_fields(t)) {
      row.append(first ? "" : ",").append(value);
      first = false;
    }
    std::printf("%s\n", row.c_str());
  }
}

}  // namespace

CLI::App* add_measure_command(CLI::App& app, MeasureChoices& c) {
  CLI::App* measure =
      app.add_subcommand("measure", "the measures of every trial of a recorded run");
  measure->add_option("log", c.log_path, "the run's --log CSV")->required();
  measure->add_option("--events", c.events_path,
                      "the run's --events file (default: events.jsonl beside the log)");
  measure->add_option("--format", c.format, "csv (a row a trial) or json (an object a trial)");
  return measure;
}

int measure_recorded_run(const MeasureChoices& choices) {
  if (choices.format != "csv" && choices.format != "json") {
    bad("", 0, "--format", "expected csv or json, not " + quote(choices.format));
  }
  const std::string events_path =
      choices.events_path.empty() ? default_events_path(choices.log_path) : choices.events_path;
  if (choices.events_path.empty() && !std::filesystem::exists(events_path)) {
    bad(events_path, 0, "--events", "no events file beside the log; give --events PATH");
  }
  const RecordedRun run = read_recorded_events(events_path);
  Replay replay(run, read_events(events_path), choices.log_path);
  read_samples(choices.log_path, [&](const Sample& s, int line) { replay.tick(s, line); });
  std::vector<nlohmann::json> trials;
  for (const TrialRecord& t : replay.finish().trials) trials.push_back(trial_json(t));
  if (choices.format == "json") {
    for (const nlohmann::json& t : trials) std::printf("%s\n", t.dump().c_str());
  } else {
    print_csv(trials);
  }
  return 0;
}

}  // namespace hb::game::app
