// Outputs against inputs and against each other: by name, through `..`,
// symbolic and hard links; outputs of the wrong kind (a folder for a file,
// a file for a folder). Each is refused before the run, naming both.
#include "bad_case.h"

namespace hb::test {
namespace {

const std::string kRun = "run --stylus scripted:@ok.csv --duration 1 ";
const std::string kConfig = "{\"hand\": {\"mass_kg\": 0.2}}\n";
const std::string kModified = "{src}/assets/levels/modified.json";

BadCase clash(const std::string& name, const std::string& args,
              std::vector<std::pair<std::string, std::string>> files = {},
              const std::string& setup = "") {
  BadCase c{name, std::move(files), args, {"is the same file as"}};
  c.setup = setup;
  return c;
}

void run_against_inputs(std::vector<BadCase>& out) {
  out.push_back(clash("log_is_script", kRun + "--log @ok.csv"));
  out.push_back(clash("events_is_script", kRun + "--events @ok.csv"));
  out.push_back(clash("summary_is_script", kRun + "--summary @ok.csv"));
  out.push_back(clash("video_is_script", "run --stylus scripted:@s.mp4 --duration 1 --video @s.mp4",
                      {{"s.mp4", "t,x,z\n0,0,0\n1,5,0\n"}}));
  out.push_back(
      clash("log_is_config", kRun + "--config @c.json --log @c.json", {{"c.json", kConfig}}));
  out.push_back(clash("summary_is_config", kRun + "--config @c.json --summary @c.json",
                      {{"c.json", kConfig}}));
  out.push_back(clash("log_is_level", kRun + "--level @l.json --log @l.json", {},
                      "cp " + kModified + " l.json"));
  out.push_back(clash("events_is_level", kRun + "--level @l.json --events @l.json", {},
                      "cp " + kModified + " l.json"));
  out.push_back(clash("log_through_dotdot", kRun + "--log @sub/../ok.csv", {{"sub/x", ""}}));
  out.push_back(clash("log_through_dot", kRun + "--log @./ok.csv"));
  out.push_back(
      clash("log_through_symlink", kRun + "--log @link.csv", {}, "ln -s ok.csv link.csv"));
  out.push_back(clash("script_through_symlink",
                      "run --stylus scripted:@link.csv --duration 1 --log @ok.csv", {},
                      "ln -s ok.csv link.csv"));
  out.push_back(clash("log_is_hard_link", kRun + "--log @hard.csv", {}, "ln ok.csv hard.csv"));
  out.push_back(
      clash("log_through_linked_folder", kRun + "--log @linkdir/ok.csv", {}, "ln -s . linkdir"));
}

void outputs_against_each_other(std::vector<BadCase>& out) {
  out.push_back(clash("log_is_video", kRun + "--video @x.mp4 --log @x.mp4"));
  out.push_back(clash("log_is_events", kRun + "--log @out/same --events @out/same"));
  out.push_back(clash("log_is_summary", kRun + "--log @s.json --summary @s.json"));
  out.push_back(clash("events_is_summary", kRun + "--events @s.json --summary @s.json"));
  out.push_back(clash("events_is_video", kRun + "--events @v.mp4 --video @v.mp4"));
  out.push_back(clash("log_is_events_dotdot", kRun + "--log @a/../e.jsonl --events @e.jsonl"));
  out.push_back(clash("existing_log_linked_as_summary",
                      kRun + "--log @old.csv --summary @link.json", {{"old.csv", "kept\n"}},
                      "ln -s old.csv link.json"));
}

void wrong_kinds(std::vector<BadCase>& out) {
  out.push_back(
      {"log_out_is_folder", {{"d/keep", "x"}}, kRun + "--log @d", {"--log", "existing folder"}});
  out.push_back({"events_is_folder",
                 {{"d/keep", "x"}},
                 kRun + "--events @d",
                 {"--events", "existing folder"}});
  out.push_back({"summary_is_folder",
                 {{"d/keep", "x"}},
                 kRun + "--summary @d",
                 {"--summary", "existing folder"}});
  out.push_back({"video_is_folder",
                 {{"d.mp4/keep", "x"}},
                 kRun + "--video @d.mp4",
                 {"--video", "existing folder"}});
  out.push_back({"frames_is_file", {}, kRun + "--frames @ok.csv", {"--frames", "existing file"}});
  out.push_back({"frames_hold_script",
                 {},
                 "run --stylus scripted:@f/ok.csv --duration 1 --frames @f",
                 {"--frames", "would hold"},
                 2});
  out.back().files = {{"f/ok.csv", "t,x,z\n0,0,0\n1,5,0\n"}};
  out.push_back({"frames_hold_log", {}, kRun + "--frames @f --log @f/log.csv", {"would hold"}});
  out.push_back({"log_folder_is_file",
                 {},
                 kRun + "--log @ok.csv/log.csv",
                 {"--log", "cannot create its folder"}});
}

void render_against_inputs(std::vector<BadCase>& out) {
  const std::string log = "t,x\n";  // never read: the paths are checked first
  const std::string render = "render @log.csv --level " + kModified + " ";
  out.push_back(clash("render_video_is_log",
                      "render @log.mp4 --level " + kModified + " --video @log.mp4",
                      {{"log.mp4", log}}));
  out.push_back(clash("render_video_is_level", "render @log.csv --level @l.mp4 --video @l.mp4",
                      {{"log.csv", log}}, "cp " + kModified + " l.mp4"));
  out.push_back({"render_frames_is_log",
                 {{"log.csv", log}},
                 render + "--frames @log.csv",
                 {"--frames", "existing file"}});
  out.push_back({"render_frames_hold_log",
                 {{"f/log.csv", log}},
                 "render @f/log.csv --level " + kModified + " --frames @f",
                 {"would hold"}});
  out.push_back({"render_video_is_folder",
                 {{"log.csv", log}, {"v.mp4/x", ""}},
                 render + "--video @v.mp4",
                 {"existing folder"}});
  out.push_back(clash("render_video_is_log_symlink", render + "--video @v.mp4", {{"log.csv", log}},
                      "ln -s log.csv v.mp4"));
}

}  // namespace

std::vector<BadCase> output_clash_cases() {
  std::vector<BadCase> out;
  run_against_inputs(out);
  outputs_against_each_other(out);
  wrong_kinds(out);
  render_against_inputs(out);
  return out;
}

}  // namespace hb::test
