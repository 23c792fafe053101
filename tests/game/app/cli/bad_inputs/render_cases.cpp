// render's inputs: a log, its events and a level that do not agree, rows
// that are not numbers or go back in time, events of the wrong types.
// Each case records a real 0.3 s run first (its setup), then spoils it.
#include "bad_case.h"

namespace hb::test {
namespace {

const std::string kRecord =
    "{bin} run --stylus simulated --duration 0.3 --log log.csv --events e.jsonl >/dev/null";
const std::string kRender = "render @log.csv --events @e.jsonl --video @out/v.mp4";
const std::string kOriginal = "{src}/assets/levels/original.json";

BadCase spoiled(const std::string& name, const std::string& spoil,
                std::vector<std::string> expected, const std::string& args = kRender) {
  BadCase c{name, {}, args, std::move(expected)};
  c.setup = kRecord + (spoil.empty() ? "" : " && " + spoil);
  return c;
}

// awk that sets field F of line N of the log to V
std::string set_log(int line, int field, const std::string& value) {
  return "awk -F, -v OFS=, 'NR==" + std::to_string(line) + "{$" + std::to_string(field) + "=\"" +
         value + "\"}1' log.csv > l2 && mv l2 log.csv";
}

std::string append_event(const std::string& json) {
  return "echo '" + json + "' >> e.jsonl";
}

void log_rows(std::vector<BadCase>& out) {
  out.push_back(
      spoiled("log_time_goes_back",
              "awk 'NR==4{l=$0;next} NR==5{print;print l;next}1' log.csv > l2 && mv l2 log.csv",
              {"log.csv:5", "t", "increase"}));
  out.push_back(spoiled("log_time_repeats", "awk 'NR==3{print}1' log.csv > l2 && mv l2 log.csv",
                        {"log.csv:4", "t", "increase"}));
  out.push_back(spoiled("log_missing_column", "cut -d, -f1-48 log.csv > l2 && mv l2 log.csv",
                        {"log.csv:1", "icon_human", "column missing"}));
  out.push_back(
      spoiled("log_ball_word", set_log(3, 8, "abc"), {"log.csv:3", "ball_x", "not a number"}));
  out.push_back(spoiled("log_ball_nan", set_log(3, 9, "nan"), {"log.csv:3", "ball_z"}));
  out.push_back(spoiled("log_force_inf", set_log(7, 12, "inf"), {"log.csv:7", "f_hip_x"}));
  out.push_back(spoiled("log_time_empty", set_log(9, 1, ""), {"log.csv:9", "t"}));
  out.push_back(spoiled("log_target_fraction", set_log(3, 27, "2.5"), {"log.csv:3", "target"}));
  out.push_back(spoiled("log_done_mask_huge", set_log(3, 32, "1e30"), {"log.csv:3", "done_mask"}));
  out.push_back(spoiled("log_trial_negative", set_log(3, 26, "-1"), {"log.csv:3", "trial"}));
  out.push_back(spoiled("log_role_seven", set_log(3, 33, "7"), {"log.csv:3", "role_x"}));
  out.push_back(spoiled("log_in_pit_huge", set_log(3, 30, "1e300"), {"log.csv:3", "in_pit"}));
  out.push_back(spoiled("log_short_row",
                        "awk 'NR==6{print \"0.005,1\";next}1' log.csv > l2 && mv l2 log.csv",
                        {"log.csv:6"}));
  out.push_back(spoiled("log_empty", ": > log.csv", {"log.csv:1", "empty log"}));
  out.push_back(spoiled("log_header_only", "head -1 log.csv > l2 && mv l2 log.csv",
                        {"log.csv:2", "no rows"}));
  out.push_back(spoiled("log_target_not_in_level", set_log(50, 27, "7"),
                        {"log.csv", "target", "does not have"}));
  out.push_back(spoiled("log_done_mask_not_in_level", set_log(50, 32, "16"),
                        {"log.csv", "done_mask", "does not have"}));
  out.push_back(spoiled("log_ball_off_the_board", set_log(80, 8, "75"),
                        {"log.csv", "ball_x", "leaves the board"}));
  out.push_back(spoiled("log_ball_starts_elsewhere", set_log(2, 8, "30"),
                        {"log.csv:2", "ball_x", "does not start"}));
  out.push_back(spoiled("log_missing", "rm log.csv", {"log.csv", "cannot open"}));
  out.push_back(
      spoiled("log_is_folder", "rm log.csv && mkdir log.csv", {"log.csv", "not a regular file"}));
}

void events(std::vector<BadCase>& out) {
  out.push_back(spoiled("events_seed_string", "sed -i 's/\"seed\":1/\"seed\":\"x\"/' e.jsonl",
                        {"e.jsonl:1", "seed", "whole number"}));
  out.push_back(spoiled("events_seed_negative", "sed -i 's/\"seed\":1/\"seed\":-1/' e.jsonl",
                        {"e.jsonl:1", "seed"}));
  out.push_back(spoiled("events_game_chess", "sed -i 's/\"modified\"/\"chess\"/' e.jsonl",
                        {"e.jsonl:1", "game"}));
  out.push_back(spoiled("events_level_file_number",
                        "sed -i 's/\"level_file\":\"[^\"]*\"/\"level_file\":5/' e.jsonl",
                        {"e.jsonl:1", "level_file", "string"}));
  out.push_back(spoiled("events_no_level_file", "sed -i 's/\"level_file\":\"[^\"]*\",//' e.jsonl",
                        {"e.jsonl:1", "level_file", "missing"}));
  out.push_back(spoiled("events_not_json", append_event("{not json"), {"e.jsonl:3", "JSON"}));
  out.push_back(spoiled("events_array_line", append_event("[1,2]"), {"e.jsonl:3", "object"}));
  out.push_back(spoiled("events_unknown_type", append_event("{\"t\":0.1,\"type\":\"teleport\"}"),
                        {"e.jsonl:3", "type", "unknown"}));
  out.push_back(spoiled("events_type_number", append_event("{\"t\":0.1,\"type\":4}"),
                        {"e.jsonl:3", "type", "string"}));
  out.push_back(spoiled("events_no_time", append_event("{\"type\":\"message\",\"text\":\"a\"}"),
                        {"e.jsonl:3", "t", "missing"}));
  out.push_back(spoiled("events_time_string",
                        append_event("{\"t\":\"0.1\",\"type\":\"message\",\"text\":\"a\"}"),
                        {"e.jsonl:3", "t", "finite number"}));
  out.push_back(spoiled("events_time_goes_back",
                        append_event("{\"t\":0.2,\"type\":\"message\",\"text\":\"a\"}") + " && " +
                            append_event("{\"t\":0.1,\"type\":\"message\",\"text\":\"b\"}"),
                        {"e.jsonl:4", "t", "back in time"}));
  out.push_back(spoiled("events_message_without_text",
                        append_event("{\"t\":0.1,\"type\":\"message\"}"),
                        {"e.jsonl:3", "text", "missing"}));
  out.push_back(spoiled("events_no_run_record", "sed -i 1d e.jsonl", {"e.jsonl:1", "run record"}));
  out.push_back(
      spoiled("events_run_twice", "head -1 e.jsonl >> e.jsonl", {"e.jsonl:3", "run record"}));
  out.push_back(spoiled("events_empty", ": > e.jsonl", {"e.jsonl", "no run record"}));
  out.push_back(spoiled("events_trial_skips",
                        append_event("{\"t\":0.1,\"trial\":3,\"type\":\"trial_start\"}"),
                        {"e.jsonl:3", "trial", "1, 2, 3"}));
  out.push_back(spoiled("events_more_trials_than_log",
                        append_event("{\"t\":0.1,\"trial\":2,\"type\":\"trial_start\"}"),
                        {"e.jsonl", "trial", "log ends in trial 1"}));
  out.push_back(spoiled("events_after_the_log",
                        append_event("{\"t\":0.29,\"type\":\"message\",\"text\":\"a\"}") +
                            " && head -101 log.csv > l2 && mv l2 log.csv",
                        {"e.jsonl", "after the log ends"}));
  out.push_back(spoiled("events_missing", "rm e.jsonl", {"e.jsonl", "cannot open"}));
}

// the command line against what the events recorded
void agreement(std::vector<BadCase>& out) {
  out.push_back(spoiled("render_other_level", "", {"e.jsonl:1", "level_hash", "not the level"},
                        kRender + " --level " + kOriginal));
  out.push_back(spoiled("render_other_game", "", {"e.jsonl:1", "game", "--game says"},
                        kRender + " --game original"));
  out.push_back(spoiled("render_other_condition", "",
                        {"e.jsonl:1", "condition", "--condition says"},
                        kRender + " --condition VHC"));
  BadCase changed{
      "render_level_changed_since", {}, kRender, {"e.jsonl:1", "level_file", "changed"}};
  changed.setup = "cp {src}/assets/levels/modified.json l.json && " + kRecord +
                  " --level l.json && echo ' ' >> l.json";
  out.push_back(changed);
  BadCase config{"render_config_changed_since",
                 {{"c.json", "{\"negotiation\": {\"kd_ct_per_s\": 3}}\n"}},
                 kRender,
                 {"config_file", "changed"}};
  config.setup = kRecord + " --config c.json && echo ' ' >> c.json";
  out.push_back(config);
  // a modified game's log drawn on the original board, which is half as wide
  out.push_back(spoiled("render_modified_log_original_level", set_log(150, 8, "30"),
                        {"log.csv", "ball_x", "leaves the board"},
                        "render @log.csv --level " + kOriginal + " --video @out/v.mp4"));
  out.push_back(spoiled("render_no_picture", "", {"--video"}, "render @log.csv --events @e.jsonl"));
  out.push_back(spoiled("render_avi", "", {"--video", "avi"},
                        "render @log.csv --events @e.jsonl --video @v.avi"));
  out.push_back(spoiled("render_fps_zero", "", {"--fps"}, kRender + " --fps 0"));
  out.push_back(spoiled("render_size_bad", "", {"--size"}, kRender + " --size 10x10"));
  out.push_back(spoiled("render_game_chess", "", {"--game"},
                        "render @log.csv --game chess --video @out/v.mp4"));
}

}  // namespace

std::vector<BadCase> render_cases() {
  std::vector<BadCase> out;
  log_rows(out);
  events(out);
  agreement(out);
  return out;
}

}  // namespace hb::test
