#include "game/app/scenario.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

#include "game/app/batch_runner.h"
#include "game/app/event_log.h"
#include "game/app/run_setup.h"
#include "game/app/stylus_script.h"
#include "game/config.h"
#include "game/input_error.h"
#include "game/json_input.h"
#include "game/text_file.h"

namespace hb::game::app {
namespace {

using nlohmann::json;

// risk: a longer scenario is a typo (a scenario tests a rule in seconds);
// an hour of ticks is still played in about a minute
constexpr double kMaxDuration_s = 3600.0;
// the most trials a scenario may ask for (as many as an hour could play)
constexpr int kMaxTrials = 1000;
// the largest exact `count` of an event expectation (one per tick for an hour)
constexpr std::int64_t kMaxCount = 3600000;

struct EventExpectation {
  json want;  // type, t: [lo, hi], fields that must match; count (exact)
  bool absent = false;
};

struct StateExpectation {
  double t_s = 0.0;
  std::int64_t tick = 0;
  json want;
};

struct Scenario {
  std::string path;
  std::string description;
  RunSetup setup;
  haptics::StylusScript script;
  std::int64_t ticks = 0;
  std::vector<EventExpectation> events;
  std::vector<StateExpectation> states;
};

std::string relative_to(const std::string& file, const std::string& path) {
  if (path.empty() || path.front() == '/') return path;
  return (std::filesystem::path(file).parent_path() / path).string();
}

std::string exact(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.17g", v);
  return s;
}

// a time for a message: enough digits to tell ticks apart
std::string shown(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.10g", v);
  return s;
}

haptics::StylusScript read_stylus(const JsonInput& in, const json& s) {
  in.check_keys(s, "stylus", {"mode", "rows", "file"});
  if (s.contains("file")) {
    if (s.contains("rows") || s.contains("mode"))
      in.fail_at("stylus.file", "give either a file or mode and rows");
    return load_stylus_script(relative_to(in.path(), in.string(s["file"], "stylus.file")));
  }
  const std::string mode = s.contains("mode") ? in.string(s["mode"], "stylus.mode") : "";
  if (mode != "position" && mode != "force")
    in.fail_at("stylus.mode", "expected position or force");
  if (!s.contains("rows") || !s["rows"].is_array())
    in.fail_at("stylus.rows", "expected [[t, a, b], ...]");
  std::string csv = mode == "position" ? "t,x,z\n" : "t,fx,fz\n";
  const json& rows = s["rows"];
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string f = "stylus.rows[" + std::to_string(i) + "]";
    if (!rows[i].is_array() || rows[i].size() != 3) in.fail_at(f, "each row is [t, a, b]");
    // every digit kept: the script reads what the file says
    for (std::size_t k = 0; k < 3; ++k) {
      csv += exact(in.number(rows[i][k], f + "[" + std::to_string(k) + "]", in.line(f)));
      csv += k < 2 ? "," : "\n";
    }
  }
  return parse_stylus_script(csv, in.path() + " (stylus.rows)");
}

// the fields each event type has, and whether each is a whole number, as
// the event log writes them (game/event_log.cpp): an expectation naming
// another field could never match
const std::map<std::string, json>& event_fields() {
  static const std::map<std::string, json> fields = [] {
    std::map<std::string, json> m;
    for (int t = 0; t <= static_cast<int>(EventType::kCalibration); ++t) {
      Event e;
      e.type = static_cast<EventType>(t);
      m[to_string(e.type)] = event_json(e);
    }
    return m;
  }();
  return fields;
}

// the texts a message event can carry
std::set<std::string> message_texts() {
  std::set<std::string> out;
  for (const Message msg :
       {Message::kGoodJob, Message::kMuchBetter, Message::kExcellent, Message::kYouCanDoBetter}) {
    out.insert(to_string(msg));
  }
  return out;
}

// a wanted number or [lo, hi] range that a value like `like` could match;
// throws naming `field` otherwise
void check_wanted(const JsonInput& in, const json& want, const json& like, const std::string& field,
                  bool null_ok) {
  const bool whole = like.is_number_integer();
  if (want.is_null()) {
    if (!null_ok) in.fail_at(field, "null can never match");
    return;
  }
  if (like.is_number()) {
    if (want.is_array()) {
      if (want.size() != 2 || !want[0].is_number() || !want[1].is_number())
        in.fail_at(field, "expected a number or a [lo, hi] range");
      if (want[0].get<double>() > want[1].get<double>())
        in.fail_at(field, "the range " + quote(want.dump()) + " is reversed");
      return;
    }
    if (!want.is_number()) in.fail_at(field, "expected a number or a [lo, hi] range");
    if (whole && !want.is_number_integer())
      in.fail_at(field, "is a whole number; " + quote(want.dump()) + " can never match");
    return;
  }
  if (like.is_string() && !want.is_string()) in.fail_at(field, "expected a string");
  if (like.is_array() && (!want.is_array() || want.size() != like.size()))
    in.fail_at(field, "expected a list of " + std::to_string(like.size()) + " numbers");
}

void read_event_expectations(const JsonInput& in, const json& root, const char* key,
                             double duration_s, Scenario& sc) {
  if (!root.contains(key)) return;
  const json& list = root[key];
  const bool absent = std::string(key) == "expect_no_events";
  if (!list.is_array()) in.fail_at(key, "expected a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string f = std::string(key) + "[" + std::to_string(i) + "]";
    const json& e = list[i];
    if (!e.is_object()) in.fail_at(f, "expected an object");
    if (!e.contains("type")) in.fail_at(f + ".type", "missing");
    const std::string type = in.string(e["type"], f + ".type");
    const auto known = event_fields().find(type);
    if (known == event_fields().end())
      in.fail_at(f + ".type", "unknown event type " + quote(type) + " (docs/events.md)");
    if (!e.contains("t")) in.fail_at(f + ".t", "missing: a time window [from, to]");
    const json& t = e["t"];
    if (!t.is_array() || t.size() != 2) in.fail_at(f + ".t", "expected a time window [from, to]");
    const double lo = in.number(t[0], f + ".t[0]", Range{0.0, kMaxDuration_s});
    const double hi = in.number(t[1], f + ".t[1]", Range{0.0, kMaxDuration_s});
    if (lo > hi) in.fail_at(f + ".t", "the window " + quote(t.dump()) + " is reversed");
    if (lo >= duration_s || hi > duration_s) {
      in.fail_at(f + ".t", "the window " + quote(t.dump()) +
                               " reaches beyond the scenario (duration_s " + shown(duration_s) +
                               ")");
    }
    for (const auto& [name, value] : e.items()) {
      const std::string vf = f + "." + name;
      if (name == "type" || name == "t") continue;
      if (name == "count") {
        if (absent) in.fail_at(vf, "has no meaning in expect_no_events");
        in.integer(value, vf, 0, kMaxCount);
        continue;
      }
      if (!known->second.contains(name)) {
        in.fail_at(vf, "a " + type + " event has no field " + quote(name) + " (docs/events.md)");
      }
      check_wanted(in, value, known->second[name], vf, false);
      if (name == "text" && message_texts().count(value.get<std::string>()) == 0)
        in.fail_at(vf, "no message says " + quote(value.get<std::string>()));
    }
    sc.events.push_back({e, absent});
  }
}

// the state fields a scenario can check, as JSON values of the sample
json state_json(const Sample& s) {
  json j;
  j["trial"] = s.game.trial;
  j["target"] = s.game.target;
  j["collected"] = s.game.collected;
  j["countdown"] = s.game.countdown < 0 ? json() : json(s.game.countdown);
  j["in_pit"] = s.game.in_pit;
  j["faults"] = s.game.faults;
  j["ball_x"] = s.ball_u.x();
  j["ball_z"] = s.ball_u.y();
  return j;
}

void read_state_expectations(const JsonInput& in, const json& root, double dt_s, Scenario& sc) {
  if (!root.contains("expect_state")) return;
  const json& list = root["expect_state"];
  if (!list.is_array()) in.fail_at("expect_state", "expected a list");
  const json like = state_json(Sample{});
  const double last_s = static_cast<double>(sc.ticks - 1) * dt_s;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string f = "expect_state[" + std::to_string(i) + "]";
    const json& s = list[i];
    if (!s.is_object()) in.fail_at(f, "expected an object");
    if (!s.contains("t")) in.fail_at(f + ".t", "missing");
    const double t = in.number(s["t"], f + ".t", Range{0.0, kMaxDuration_s});
    const std::int64_t tick = std::llround(t / dt_s);
    if (tick >= sc.ticks) {
      in.fail_at(f + ".t",
                 "t = " + shown(t) + " is beyond the scenario's last tick (t = " + shown(last_s) +
                     " of duration_s " + shown(static_cast<double>(sc.ticks) * dt_s) + ")");
    }
    if (s.size() < 2) in.fail_at(f, "names no state field to check");
    for (const auto& [name, value] : s.items()) {
      if (name == "t") continue;
      const std::string vf = f + "." + name;
      if (!like.contains(name)) {
        in.fail_at(vf,
                   "unknown state field " + quote(name) +
                       " (trial, target, collected, countdown, in_pit, faults, ball_x, ball_z)");
      }
      // the countdown is null when not counting; its value is a whole number
      const json field_like = name == "countdown" ? json(0) : like[name];
      check_wanted(in, value, field_like, vf, name == "countdown");
    }
    sc.states.push_back({t, tick, s});
  }
}

// an error of the run's choices names an option (--condition); in a
// scenario it is the key of the same name
[[noreturn]] void as_scenario_key(const JsonInput& in, const InputError& e) {
  if (!e.file().empty() || e.field().rfind("--", 0) != 0) throw e;
  const std::string key = e.field().substr(2);
  throw InputError(in.path(), in.line(key), key, e.reason());
}

Scenario load_scenario(const std::string& path) {
  const JsonInput in(read_text_file(path), path);
  const json& root = in.root();
  in.check_keys(
      root, "",
      {"description", "game", "level", "config", "seed", "trials", "stylus", "duration_s",
       "condition", "thresholds", "practice", "expect_events", "expect_no_events", "expect_state"});
  Scenario sc;
  sc.path = path;
  RunChoices choices;
  if (root.contains("description")) sc.description = in.string(root["description"], "description");
  if (root.contains("game")) {
    const std::string g = in.string(root["game"], "game");
    if (g != "original" && g != "modified")
      in.fail_at("game", "expected original or modified, got " + quote(g));
    choices.game = g == "original" ? GameVersion::kOriginal : GameVersion::kModified;
  }
  if (root.contains("level"))
    choices.level_path = relative_to(path, in.string(root["level"], "level"));
  if (root.contains("seed")) choices.seed = in.unsigned_integer(root["seed"], "seed");
  if (root.contains("trials"))
    choices.trials = static_cast<int>(in.integer(root["trials"], "trials", 1, kMaxTrials));
  if (root.contains("condition")) choices.condition = in.string(root["condition"], "condition");
  if (root.contains("thresholds")) {
    // any two numbers here: their range and order are checked once, by
    // make_condition (as for --thresholds), and named at this line
    constexpr double kBig = std::numeric_limits<double>::max();
    const Eigen::Vector2d t = in.vec2(root["thresholds"], "thresholds", Range{-kBig, kBig});
    choices.thresholds = std::pair{t.x(), t.y()};
  }
  if (root.contains("practice")) choices.practice = in.boolean(root["practice"], "practice");
  if (!root.contains("stylus")) in.fail("stylus", "missing", 1);
  sc.script = read_stylus(in, root["stylus"]);
  if (!root.contains("duration_s")) in.fail("duration_s", "missing", 1);
  const double duration_s =
      in.number(root["duration_s"], "duration_s", Range{0.0, kMaxDuration_s, true});
  // the scenario's config is applied inside the setup, before the rules and
  // the level's board are built from the model
  const auto scenario_config = [&](ModelParams& m) {
    if (!root.contains("config")) return;
    apply_config_json(in, root["config"], "config", m);
    check_stiffness_override(m, parse_condition(choices.condition), path, "config.");
    validate_params(m, path);
  };
  try {
    sc.setup = make_run_setup(choices, scenario_config);
  } catch (const InputError& e) {
    as_scenario_key(in, e);
  }
  const ModelParams& m = sc.setup.params.model;
  const double dt_s = m.negotiation.dt_s;
  sc.ticks = std::llround(duration_s / dt_s);
  if (sc.ticks < 1) {
    in.fail_at("duration_s",
               shown(duration_s) + " s is less than one tick (" + shown(dt_s) + " s)");
  }
  read_event_expectations(in, root, "expect_events", duration_s, sc);
  read_event_expectations(in, root, "expect_no_events", duration_s, sc);
  read_state_expectations(in, root, dt_s, sc);
  if (sc.events.empty() && sc.states.empty()) {
    in.fail("", "expects nothing: give expect_events, expect_no_events or expect_state", 1);
  }
  return sc;
}

// a wanted value: a number, null, a string, or a [lo, hi] range
bool matches(const json& want, const json& got) {
  if (want.is_array() && want.size() == 2 && got.is_number()) {
    return got.get<double>() >= want[0].get<double>() && got.get<double>() <= want[1].get<double>();
  }
  if (want.is_number() && got.is_number())
    return std::abs(want.get<double>() - got.get<double>()) < 1e-9;
  return want == got;
}

bool event_matches(const json& want, const json& got) {
  if (got["type"] != want["type"]) return false;
  const double t = got["t"].get<double>();
  if (t < want["t"][0].get<double>() || t > want["t"][1].get<double>()) return false;
  for (const auto& [key, value] : want.items()) {
    if (key == "type" || key == "t" || key == "count") continue;
    if (!got.contains(key) || !matches(value, got[key])) return false;
  }
  return true;
}

std::string what_happened(const json& want, const std::vector<json>& events) {
  std::ostringstream s;
  int shown = 0;
  for (const json& e : events) {
    if (e["type"] != want["type"]) continue;
    s << (shown++ == 0 ? "" : "; ") << e.dump();
    if (shown == 4) break;
  }
  return shown == 0 ? "no " + want["type"].get<std::string>() + " event at all" : s.str();
}

int check_events(const Scenario& sc, const std::vector<json>& events, std::FILE* out) {
  int failed = 0;
  for (const EventExpectation& x : sc.events) {
    std::int64_t n = 0;
    for (const json& e : events) n += event_matches(x.want, e) ? 1 : 0;
    const bool ok =
        x.absent ? n == 0
                 : (x.want.contains("count") ? n == x.want["count"].get<std::int64_t>() : n > 0);
    if (ok) continue;
    ++failed;
    std::fprintf(out, "  FAILED %s %s: %lld matching; what happened: %s\n",
                 x.absent ? "expect no" : "expect", x.want.dump().c_str(),
                 static_cast<long long>(n), what_happened(x.want, events).c_str());
  }
  return failed;
}

int check_state(const StateExpectation& x, const Sample& s, std::FILE* out) {
  const json got = state_json(s);
  int failed = 0;
  for (const auto& [key, value] : x.want.items()) {
    if (key == "t") continue;
    if (matches(value, got[key])) continue;
    ++failed;
    std::fprintf(out, "  FAILED state at t=%g: %s should be %s, is %s\n", x.t_s, key.c_str(),
                 value.dump().c_str(), got[key].dump().c_str());
  }
  return failed;
}

int play(const Scenario& sc, std::FILE* out) {
  const ServoParams& params = sc.setup.params;
  const ModelParams& m = params.model;
  haptics::ScriptedStylus stylus(sc.script, m.hand, m.negotiation.dt_s, m.board.ball_start_u);
  ServoState state(params);
  std::vector<json> events;
  int failed = 0;
  for (std::int64_t k = 0; k < sc.ticks; ++k) {
    const TickOutput tick = play_tick(params, state, {&stylus, nullptr});
    for (int e = 0; e < tick.event_count; ++e)
      events.push_back(event_json(tick.events[static_cast<std::size_t>(e)]));
    for (const StateExpectation& x : sc.states) {
      if (x.tick == k) failed += check_state(x, tick.sample, out);
    }
  }
  return failed + check_events(sc, events, out);
}

}  // namespace

int run_scenarios(const std::vector<std::string>& files, std::FILE* out, std::FILE* err) {
  int passed = 0, failed = 0, bad = 0;
  for (const std::string& f : files) {
    try {
      const Scenario sc = load_scenario(f);
      const int failures = play(sc, out);
      std::fprintf(out, "%s %s%s%s\n", failures == 0 ? "PASS" : "FAIL", f.c_str(),
                   sc.description.empty() ? "" : ": ", sc.description.c_str());
      (failures == 0 ? passed : failed) += 1;
    } catch (const InputError& e) {
      std::fprintf(err, "hapticboard: %s\n", e.what());
      ++bad;
    } catch (const std::exception& e) {
      std::fprintf(err, "hapticboard: error: %s: %s\n", f.c_str(), e.what());
      ++failed;
    }
  }
  // the totals always end the output, bad files counted as failed
  if (bad > 0) std::fprintf(out, "%d of the files are bad input (not played)\n", bad);
  std::fprintf(out, "%d passed, %d failed\n", passed, failed + bad);
  std::fflush(out);
  std::fflush(err);
  if (bad > 0) return 2;
  return failed > 0 ? 1 : 0;
}

}  // namespace hb::game::app
