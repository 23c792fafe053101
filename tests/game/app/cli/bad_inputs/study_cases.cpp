// The options of experiment and measure, and the log formats: every value
// out of its range, every name that is not one, every folder that cannot
// hold a new study or resume an old one.
#include "bad_case.h"

namespace hb::test {
namespace {

const std::string kExp = "experiment --design exp2 --out @s ";

void numbers(std::vector<BadCase>& out) {
  const std::pair<const char*, const char*> subjects[] = {{"zero", "0"},     {"negative", "-1"},
                                                          {"word", "many"},  {"fraction", "2.5"},
                                                          {"huge", "10000"}, {"overflow", "1e999"}};
  for (const auto& [id, v] : subjects)
    out.push_back(
        {std::string("exp_subjects_") + id, {}, kExp + "--subjects " + v, {"--subjects"}});
  const std::pair<const char*, const char*> jobs[] = {
      {"zero", "0"}, {"word", "all"}, {"huge", "257"}, {"negative", "-2"}};
  for (const auto& [id, v] : jobs)
    out.push_back({std::string("exp_jobs_") + id, {}, kExp + "--jobs " + v, {"--jobs"}});
  const std::pair<const char*, const char*> shards[] = {
      {"no_slash", "2"}, {"zero", "0/2"}, {"over", "3/2"}, {"word", "a/b"}, {"none_of", "1/0"}};
  for (const auto& [id, v] : shards)
    out.push_back({std::string("exp_shard_") + id, {}, kExp + "--shard " + v, {"--shard"}});
  out.push_back({"exp_seed_negative", {}, kExp + "--seed -1", {"--seed"}});
  out.push_back({"exp_seed_word", {}, kExp + "--seed abc", {"--seed"}});
}

void names(std::vector<BadCase>& out) {
  out.push_back({"exp_design_word", {}, "experiment --design exp3 --out @s", {"--design", "exp3"}});
  out.push_back({"exp_design_empty", {}, "experiment --design '' --out @s", {"--design"}});
  out.push_back({"exp_design_missing", {}, "experiment --out @s", {"--design"}});
  out.push_back({"exp_out_missing", {}, "experiment --design exp1", {"--out"}});
  out.push_back({"exp_persona_word", {}, kExp + "--persona wizard", {"--persona", "wizard"}});
}

// a study with people: the stylus and what goes with it
void people(std::vector<BadCase>& out) {
  out.push_back({"exp_stylus_word", {}, kExp + "--stylus mouse", {"--stylus", "mouse"}});
  out.push_back({"exp_stylus_scripted", {}, kExp + "--stylus scripted:x.csv", {"--stylus"}});
  out.push_back({"exp_stylus_port_zero", {}, kExp + "--stylus udp:0 --realtime", {"--stylus"}});
  out.push_back({"exp_stylus_port_word", {}, kExp + "--stylus udp:dev --realtime", {"--stylus"}});
  out.push_back(
      {"exp_udp_not_realtime", {}, kExp + "--stylus udp:47999", {"--stylus", "--realtime"}});
  out.push_back({"exp_udp_persona",
                 {},
                 kExp + "--stylus udp:47999 --realtime --persona expert",
                 {"--persona", "simulated"}});
  out.push_back({"exp_bind_simulated", {}, kExp + "--bind 0.0.0.0", {"--bind", "udp"}});
  out.push_back({"exp_realtime_jobs", {}, kExp + "--realtime --jobs 2", {"--jobs", "one"}});
  out.push_back({"exp_level_missing", {}, kExp + "--level @nothing.json", {"nothing.json"}});
  out.push_back({"exp_level_other_game",
                 {},
                 "experiment --design exp1 --out @s --level {src}/assets/levels/modified.json",
                 {"modified.json", "game"}});
  out.push_back({"exp_log_trials_word", {}, kExp + "--log-trials some", {"--log-trials", "some"}});
  out.push_back({"exp_log_trials_zero", {}, kExp + "--log-trials EC:0", {"--log-trials", "EC:0"}});
  out.push_back({"exp_log_trials_empty_item", {}, kExp + "--log-trials EC,,RE", {"--log-trials"}});
  out.push_back({"exp_video_trials_phase", {}, kExp + "--video-trials warmup", {"--video-trials"}});
  out.push_back({"exp_log_format_word", {}, kExp + "--log-format txt", {"--log-format", "txt"}});
  out.push_back(
      {"exp_log_format_h5delta", {}, kExp + "--log-format h5delta", {"--log-format", "h5delta"}});
  out.push_back({"exp_config_bad_key",
                 {{"c.json", "{\"negotiation\": {\"k_on\": 1}}"}},
                 kExp + "--config @c.json",
                 {"c.json", "k_on"}});
}

void folders(std::vector<BadCase>& out) {
  out.push_back({"exp_out_not_empty", {{"s/mine.txt", "mine"}}, kExp, {"--out", "not empty"}});
  out.push_back({"exp_out_is_file", {{"s", "a file"}}, kExp, {"--out", "existing file"}});
  out.push_back({"exp_resume_nothing", {}, kExp + "--resume", {"--resume", "no study"}});
  out.push_back({"exp_resume_other_study",
                 {{"s/manifest.json", "{\"design\": \"exp1\"}"}},
                 kExp + "--resume",
                 {"manifest.json", "another study"}});
  out.push_back({"exp_resume_broken_manifest",
                 {{"s/manifest.json", "{not json"}},
                 kExp + "--resume",
                 {"manifest.json", "another study"}});
}

// merge: folders that are not the finished shards of one study
void merges(std::vector<BadCase>& out) {
  out.push_back(
      {"merge_no_study", {{"a/x.txt", "x"}}, "merge --out @m @a", {"manifest.json", "no study"}});
  out.push_back({"merge_not_a_shard",
                 {{"a/manifest.json", "{\"design\": \"exp2\"}"}},
                 "merge --out @m @a",
                 {"manifest.json", "not the manifest of a shard"}});
  out.push_back({"merge_unfinished",
                 {{"a/manifest.json", "{\"shard\": \"1/1\"}"}},
                 "merge --out @m @a",
                 {"trials.csv", "not finished"}});
  out.push_back({"merge_part_missing",
                 {{"a/manifest.json", "{\"shard\": \"1/2\"}"}, {"a/trials.csv", ""}},
                 "merge --out @m @a",
                 {"shard", "a part of 2, but 1 shards were given"}});
}

void logs(std::vector<BadCase>& out) {
  const char* exts[] = {"txt", "zst", "hdf5", "gz", "delta"};
  for (const char* e : exts) {
    out.push_back({std::string("log_extension_") + e,
                   {},
                   "run --stylus scripted:@ok.csv --duration 1 --log @log." + std::string(e),
                   {"--log", std::string(".") + e}});
  }
  out.push_back({"log_zst_not_zstd",
                 {{"l.csv.zst", "t,hip_x\n0,0\n"}},
                 "render @l.csv.zst --frames @f",
                 {"l.csv.zst"}});
  out.push_back(
      {"log_h5_not_hdf5", {{"l.h5", "not an hdf5 file"}}, "render @l.h5 --frames @f", {"l.h5"}});
  out.push_back({"log_delta_h5_not_hdf5",
                 {{"l.delta.h5", "not an hdf5 file"}},
                 "render @l.delta.h5 --frames @f",
                 {"l.delta.h5", "not an HDF5 file"}});
}

}  // namespace

std::vector<BadCase> study_cases() {
  std::vector<BadCase> out;
  numbers(out);
  names(out);
  folders(out);
  people(out);
  logs(out);
  merges(out);
  return out;
}

}  // namespace hb::test
