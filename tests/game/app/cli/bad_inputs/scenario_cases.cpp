#include "bad_case.h"

namespace hb::test {
namespace {

// a 2 s scenario of the modified game's default level, a still hand;
// `tail` adds keys (after a comma)
std::string scenario(const std::string& tail) {
  return "{\"game\": \"modified\",\n"
         " \"stylus\": {\"mode\": \"force\", \"rows\": [[0, 0, 0], [1, 0, 0]]},\n"
         " \"duration_s\": 2,\n " +
         tail + "}\n";
}

BadCase sc(const std::string& name, const std::string& text, std::vector<std::string> expected) {
  expected.insert(expected.begin(), "s.json");
  BadCase c{"scenario_" + name, {{"s.json", text}}, "scenario @s.json", std::move(expected)};
  c.expected_out = "1 of the files are bad input (not played)\n0 passed, 1 failed\n";
  return c;
}

// one expect_state entry
BadCase state(const std::string& name, const std::string& entry,
              std::vector<std::string> expected) {
  return sc(name, scenario("\"expect_state\": [" + entry + "]"), std::move(expected));
}

BadCase event(const std::string& name, const std::string& key, const std::string& entry,
              std::vector<std::string> expected) {
  return sc(name, scenario("\"" + key + "\": [" + entry + "]"), std::move(expected));
}

}  // namespace

std::vector<BadCase> scenario_cases() {
  const std::string ok_state = "\"expect_state\": [{\"t\": 1, \"trial\": 1}]";
  return {
      // issue 10: a check far beyond the end, with wrong values, once passed
      state("state_after_the_end", "{\"t\": 999, \"collected\": 7}",
            {":4", "expect_state[0].t", "beyond the scenario's last tick"}),
      state("state_at_the_end", "{\"t\": 2, \"trial\": 1}", {"expect_state[0].t", "beyond"}),
      state("state_negative_time", "{\"t\": -1, \"trial\": 1}", {"expect_state[0].t"}),
      state("state_unknown_field", "{\"t\": 1, \"colected\": 1}",
            {"expect_state[0].colected", "unknown state field"}),
      state("state_checks_nothing", "{\"t\": 1}", {"expect_state[0]", "names no state field"}),
      state("state_reversed_range", "{\"t\": 1, \"ball_x\": [5, 1]}",
            {"expect_state[0].ball_x", "reversed"}),
      state("state_fraction_of_whole_field", "{\"t\": 1, \"collected\": 1.5}",
            {"expect_state[0].collected", "whole number"}),
      state("state_string_value", "{\"t\": 1, \"trial\": \"one\"}", {"expect_state[0].trial"}),
      state("state_null_for_counter", "{\"t\": 1, \"faults\": null}",
            {"expect_state[0].faults", "null"}),
      state("state_time_too_large", "{\"t\": 1e999, \"trial\": 1}",
            {"expect_state[0].t", "too large for a double"}),
      event("event_unknown_type", "expect_events", "{\"type\": \"goal\", \"t\": [0, 1]}",
            {"expect_events[0].type", "unknown event type"}),
      event("event_reversed_window", "expect_events", "{\"type\": \"fault\", \"t\": [1, 0.5]}",
            {"expect_events[0].t", "reversed"}),
      event("event_window_after_the_end", "expect_events", "{\"type\": \"fault\", \"t\": [1, 999]}",
            {"expect_events[0].t", "beyond"}),
      event("no_event_window_after_the_end", "expect_no_events",
            "{\"type\": \"fault\", \"t\": [5, 9]}", {"expect_no_events[0].t", "beyond"}),
      event("event_without_window", "expect_events", "{\"type\": \"fault\"}",
            {"expect_events[0].t", "missing"}),
      event("event_window_of_one", "expect_events", "{\"type\": \"fault\", \"t\": [1]}",
            {"expect_events[0].t"}),
      event("no_event_unknown_field", "expect_no_events",
            "{\"type\": \"fault\", \"t\": [0, 2], \"trget\": 0}",
            {"expect_no_events[0].trget", "no field"}),
      event("no_event_with_count", "expect_no_events",
            "{\"type\": \"fault\", \"t\": [0, 2], \"count\": 1}",
            {"expect_no_events[0].count", "no meaning"}),
      event("event_negative_count", "expect_events",
            "{\"type\": \"fault\", \"t\": [0, 2], \"count\": -1}", {"expect_events[0].count"}),
      event("event_fraction_count", "expect_events",
            "{\"type\": \"fault\", \"t\": [0, 2], \"count\": 1.5}", {"expect_events[0].count"}),
      event("event_unknown_message", "expect_no_events",
            "{\"type\": \"message\", \"t\": [0, 2], \"text\": \"Well done\"}",
            {"expect_no_events[0].text", "no message"}),
      event("event_fraction_target", "expect_no_events",
            "{\"type\": \"fault\", \"t\": [0, 2], \"pit\": 0.5}",
            {"expect_no_events[0].pit", "whole number"}),
      sc("nothing_expected", scenario("\"description\": \"no checks\""), {"expects nothing"}),
      sc("duration_below_one_tick",
         scenario(ok_state).replace(scenario(ok_state).find("\"duration_s\": 2"), 15,
                                    "\"duration_s\": 1e-9"),
         {"duration_s", "less than one tick"}),
      sc("duration_huge",
         scenario(ok_state).replace(scenario(ok_state).find("\"duration_s\": 2"), 15,
                                    "\"duration_s\": 1e300"),
         {"duration_s"}),
      sc("seed_negative", scenario("\"seed\": -5, " + ok_state), {"seed"}),
      sc("trials_zero", scenario("\"trials\": 0, " + ok_state), {"trials"}),
      sc("trials_huge", scenario("\"trials\": 1e20, " + ok_state), {"trials"}),
      sc("practice_not_boolean", scenario("\"practice\": \"yes\", " + ok_state), {"practice"}),
      sc("condition_unknown", scenario("\"condition\": \"XX\", " + ok_state), {"condition"}),
      sc("config_out_of_range",
         scenario("\"config\": {\"board\": {\"friction\": -1}}, " + ok_state),
         {":4", "config.board.friction"}),
      sc("duplicate_key", scenario(ok_state + ",\n " + ok_state),
         {":5", "expect_state", "given twice"}),
      sc("stylus_row_too_large",
         scenario(ok_state).replace(scenario(ok_state).find("[1, 0, 0]"), 9, "[1, 1e999, 0]"),
         {":2", "stylus.rows[1][1]"}),
  };
}

}  // namespace hb::test
