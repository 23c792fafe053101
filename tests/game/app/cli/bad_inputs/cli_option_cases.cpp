// The options of run, render and scenario: every number out of its range,
// every name that is not one, every option that does not apply.
#include <tuple>

#include "bad_case.h"

namespace hb::test {
namespace {

const std::string kRun = "run --stylus scripted:@ok.csv ";

// one case per bad value of `option`, each expected to name the option
void values(std::vector<BadCase>& out, const std::string& prefix, const std::string& base,
            const std::string& option,
            std::initializer_list<std::pair<const char*, const char*>> vs) {
  for (const auto& [id, value] : vs) {
    out.push_back({prefix + "_" + id, {}, base + option + " " + value, {option}});
  }
}

void durations(std::vector<BadCase>& out) {
  values(out, "duration", kRun, "--duration",
         {{"word", "abc"},
          {"empty", "''"},
          {"nano", "1e-9"},
          {"zero", "0"},
          {"negative", "-1"},
          {"huge", "1e300"},
          {"nan", "nan"},
          {"inf", "inf"},
          {"overflow", "1e999"},
          {"under_a_tick", "0.0004"},
          {"comma", "1,5"},
          {"unit", "2s"},
          {"hex", "0x10"},
          {"over_range", "1000001"}});
  values(out, "maxtime", kRun + "--trials 1 ", "--max-time",
         {{"word", "abc"},
          {"zero", "0"},
          {"negative", "-5"},
          {"huge", "1e300"},
          {"nan", "nan"},
          {"inf", "-inf"},
          {"under_a_tick", "0.0001"}});
}

void counts(std::vector<BadCase>& out) {
  values(out, "seed", kRun + "--duration 1 ", "--seed",
         {{"negative", "-5"},
          {"word", "abc"},
          {"fraction", "1.5"},
          {"exponent", "1e3"},
          {"two_to_64", "18446744073709551616"},
          {"huge", "99999999999999999999999"},
          {"plus", "+5"},
          {"hex", "0x1f"},
          {"empty", "''"},
          {"space", "' 5'"}});
  values(out, "trials", kRun, "--trials",
         {{"zero", "0"},
          {"negative", "-1"},
          {"fraction", "1.5"},
          {"word", "abc"},
          {"over_range", "10001"},
          {"huge", "1e9"},
          {"nan", "nan"}});
  values(out, "fps", kRun + "--duration 1 --video @v.mp4 ", "--fps",
         {{"zero", "0"},
          {"negative", "-1"},
          {"over_range", "1001"},
          {"fraction", "2.5"},
          {"word", "abc"},
          {"nan", "nan"}});
  values(out, "size", kRun + "--duration 1 --video @v.mp4 ", "--size",
         {{"zero", "0x0"},
          {"narrow", "15x720"},
          {"no_x", "1280"},
          {"no_height", "1280x"},
          {"no_width", "x720"},
          {"too_wide", "7681x720"},
          {"too_high", "1280x4321"},
          {"fraction", "1280.5x720"},
          {"words", "axb"},
          {"odd", "1281x720"}});
}

void names(std::vector<BadCase>& out) {
  values(out, "thresholds", kRun + "--duration 1 --condition RE ", "--thresholds",
         {{"one", "1"},
          {"words", "a,b"},
          {"reversed", "2,1"},
          {"negative", "-1,2"},
          {"three", "1,2,3"},
          {"nan", "nan,1"},
          {"inf", "1,inf"}});
  values(out, "condition", kRun + "--duration 1 ", "--condition",
         {{"unknown", "XX"}, {"empty", "''"}, {"number", "3"}});
  values(out, "game", kRun + "--duration 1 ", "--game",
         {{"chess", "chess"}, {"empty", "''"}, {"capital", "Original"}});
  values(out, "stylus", "run --duration 1 ", "--stylus",
         {{"no_path", "scripted:"},
          {"unknown", "joystick:3"},
          {"port_zero", "udp:0 --realtime"},
          {"port_high", "udp:65536 --realtime"},
          {"port_word", "udp:abc --realtime"},
          {"port_fraction", "udp:1.5 --realtime"},
          {"no_realtime", "udp:5000"},
          {"simulated2", "simulated2"}});
  values(out, "persona", "run --stylus simulated --duration 1 ", "--persona",
         {{"unknown", "boss"}, {"empty", "''"}});
}

// options that would do nothing in this run
void conflicts(std::vector<BadCase>& out) {
  const std::vector<std::tuple<const char*, std::string, const char*>> rows = {
      {"persona_with_script", kRun + "--duration 1 --persona expert", "--persona"},
      {"practice_original", kRun + "--duration 1 --game original --practice", "--practice"},
      {"thresholds_under_ec", kRun + "--duration 1 --condition EC --thresholds 1,2",
       "--thresholds"},
      {"thresholds_under_ng", kRun + "--duration 1 --condition NG --thresholds 1,2",
       "--thresholds"},
      {"bind_without_udp", kRun + "--duration 1 --bind 0.0.0.0", "--bind"},
      {"fps_without_video", kRun + "--duration 1 --fps 25", "--fps"},
      {"size_without_video", kRun + "--duration 1 --size 640x480", "--size"},
      {"overlay_without_video", kRun + "--duration 1 --overlay", "--overlay"},
      {"maxtime_with_duration_only", kRun + "--duration 1 --max-time 5", "--max-time"},
      {"video_and_frames", kRun + "--duration 1 --video @v.mp4 --frames @f", "--video"},
      {"video_avi", kRun + "--duration 1 --video @v.avi", "--video"},
      {"video_no_extension", kRun + "--duration 1 --video @v", "--video"},
      {"video_png", kRun + "--duration 1 --video @v.png", "--video"},
      {"game_against_level",
       kRun + "--duration 1 --game original --level {src}/assets/levels/modified.json",
       "--game says original"},
      {"unknown_option", kRun + "--duration 1 --frobnicate", "frobnicate"},
      {"no_stylus", "run --duration 1", "--stylus"},
      {"no_subcommand", "", "subcommand"},
      {"unknown_subcommand", "play", "subcommand"},
      {"extra_positional", kRun + "--duration 1 extra", "extra"},
      {"render_no_log", "render --video @v.mp4", "log"},
      {"scenario_no_files", "scenario", "files"},
      {"duration_twice", kRun + "--duration 1 --duration 2", "--duration"},
      {"trace_with_script", kRun + "--duration 1 --player-trace @t.csv", "--player-trace"},
      {"trace_txt", "run --stylus simulated --duration 1 --player-trace @t.txt", "--player-trace"},
      {"trace_realtime", "run --stylus simulated --realtime --duration 1 --player-trace @t.csv",
       "simulated time only"},
      {"trace_is_the_log", "run --stylus simulated --duration 1 --log @t.csv --player-trace @t.csv",
       "--player-trace"},
  };
  for (const auto& [name, args, piece] : rows) out.push_back({name, {}, args, {piece}});
}

// a value of any length is quoted in at most about 60 characters
void long_values(std::vector<BadCase>& out) {
  const std::string long_value(5000, '7');
  out.push_back({"seed_5000_digits",
                 {},
                 kRun + "--duration 1 --seed " + long_value,
                 {"--seed", "(5000 characters)"}});
  out.push_back({"duration_5000_chars",
                 {},
                 kRun + "--duration " + std::string(5000, 'x'),
                 {"--duration", "(5000 characters)"}});
  out.push_back({"game_5000_chars",
                 {},
                 kRun + "--duration 1 --game " + std::string(5000, 'g'),
                 {"--game", "(5000 characters)"}});
}

}  // namespace

std::vector<BadCase> cli_option_cases() {
  std::vector<BadCase> out;
  durations(out);
  counts(out);
  names(out);
  conflicts(out);
  long_values(out);
  return out;
}

}  // namespace hb::test
