// `hapticboard experiment --realtime` as an operator runs it: the terminal
// says what comes next and waits for Enter, each trial is kept on the disk as
// it ends, and a study cut off by Ctrl-C or by a crash (SIGKILL) goes on with
// --resume from its first unfinished trial, losing none. A person's device
// (udp:PORT) that falls silent stops the study, keeping what was played.
// The simulated participants play a level of one target near the start, so
// that a trial takes about 6 s of wall-clock time.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_harness.h"

namespace hb::test {
namespace {

namespace fs = std::filesystem;
const std::string kSource = HB_SOURCE_DIR;

// one target near the ball's start: a trial takes about 6 s
const std::string kQuickLevel = kSource + "/tests/game/app/cli/quick_modified.json";

std::size_t lines_in(const fs::path& path) {
  if (!fs::exists(path)) return 0;
  const std::string text = read_file(path);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// waits (at most 90 s) until the journal holds `lines` trials
bool wait_for_trials(const fs::path& journal, std::size_t lines) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(90);
  while (lines_in(journal) < lines) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return true;
}

nlohmann::json first_line(const fs::path& path) {
  const std::string text = read_file(path);
  return nlohmann::json::parse(text.substr(0, text.find('\n')));
}

struct LiveStudy {
  fs::path dir = fresh_dir("live_study");
  std::string args;
  LiveStudy() {
    // the operator's Enters: more than the study asks for
    write_file(dir / "enter.txt", std::string(200, '\n'));
    args = "experiment --design exp2 --realtime --level " + quoted(fs::path(kQuickLevel)) + " --out " +
           quoted(dir / "s") + " < " + quoted(dir / "enter.txt");
  }
  ~LiveStudy() { fs::remove_all(dir); }
  fs::path file(const std::string& name) const { return dir / "s" / "s001" / name; }
  // runs to its end with the operator's Enters (run_hapticboard closes stdin)
  Result run(const std::string& more) const {
    const std::string cmd = std::string("'") + HB_BINARY + "' " + args + more + " >" +
                            quoted(dir / "out.txt") + " 2>" + quoted(dir / "err.txt");
    const int raw = std::system(cmd.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_file(dir / "out.txt"),
            read_file(dir / "err.txt")};
  }
};

TEST(ExperimentLive, AStudyCutByCtrlCAndByACrashResumesAtItsFirstUnfinishedTrial) {
  LiveStudy st;
  const fs::path journal = st.file("b02_evaluation_EC.trials.jsonl");
  // Ctrl-C after the practice game and the first EC trial
  int pid = spawn_hapticboard(st.args);
  ASSERT_TRUE(wait_for_trials(journal, 1));
  ::kill(pid, SIGINT);
  EXPECT_EQ(wait_exit_status(pid), 130);
  EXPECT_TRUE(fs::exists(st.file("b01_practice_NG.rows.json")));
  EXPECT_FALSE(fs::exists(st.file("b02_evaluation_EC.rows.json")));
  const auto cut = nlohmann::json::parse(read_file(st.file("b02_evaluation_EC.summary.json")));
  EXPECT_EQ(cut["ended"], "interrupted");
  EXPECT_FALSE(fs::exists(st.dir / "s" / "trials.csv"));
  // resumed at EC's trial 2, then killed outright once it is played
  pid = spawn_hapticboard(st.args + " --resume");
  ASSERT_TRUE(wait_for_trials(journal, 2));
  ::kill(pid, SIGKILL);
  wait_exit_status(pid);
  EXPECT_EQ(lines_in(journal), 2u);
  // the crashed part's events stay under their temporary name, as far as
  // they reached the disk; its trial 2 is in the journal
  bool crashed_part_kept = false;
  for (const auto& e : fs::directory_iterator(st.dir / "s" / "s001")) {
    const std::string name = e.path().filename().string();
    crashed_part_kept |= name.rfind("b02_evaluation_EC.p2.events.jsonl.part", 0) == 0;
  }
  EXPECT_TRUE(crashed_part_kept);
  // the last sitting plays on from trial 3, as the block's next part
  const Result last = st.run(" --resume");
  ASSERT_EQ(last.status, 0) << last.err;
  const auto part2 = first_line(st.file("b02_evaluation_EC.p2.events.jsonl"))["experiment"];
  EXPECT_EQ(part2["first_trial"], 3);
  EXPECT_EQ(part2["part"], 2);
  EXPECT_TRUE(part2["break_taken_s"].is_null());
  const std::string csv = read_file(st.dir / "s" / "trials.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 19);
  for (int trial = 1; trial <= 5; ++trial) {
    const std::string row = ",EC,evaluation," + std::to_string(trial) + ",";
    EXPECT_EQ(csv.find(row), csv.rfind(row)) << row;
    EXPECT_NE(csv.find(row), std::string::npos) << row;
  }
  // the break before RE was taken in this sitting, ended by the operator's Enter
  const auto re = first_line(st.file("b03_evaluation_RE.events.jsonl"))["experiment"];
  ASSERT_TRUE(re["break_taken_s"].is_number()) << re.dump();
  EXPECT_LT(re["break_taken_s"].get<double>(), 60.0);
  // what the operator was told
  EXPECT_NE(last.err.find("trials 3-5 (played on from an interrupted block)"), std::string::npos)
      << last.err;
  EXPECT_NE(last.err.find("break of 60 s (between conditions (L542))"), std::string::npos);
  EXPECT_NE(last.err.find("next: block 7 of 7, VHC (post), trial 6"), std::string::npos);
}

TEST(ExperimentLive, ADeviceThatFallsSilentStopsTheStudyAndKeepsWhatWasPlayed) {
  LiveStudy st;
  const int port = 46000 + static_cast<int>(::getpid() % 1000);
  const std::string args = "experiment --design exp2 --stylus udp:" + std::to_string(port) +
                           " --realtime --out " + quoted(st.dir / "s") + " < " +
                           quoted(st.dir / "enter.txt");
  const std::string client = "python3 '" + kSource + "/scripts/udp-reference-client' --port " +
                             std::to_string(port) + " --duration 2 --circle 40 > /dev/null 2>&1";
  for (const char* events : {"b01_practice_NG.events.jsonl", "b01_practice_NG.p2.events.jsonl"}) {
    const int game = spawn_hapticboard(args + (fs::exists(st.dir / "s") ? " --resume" : ""));
    ::usleep(800 * 1000);
    EXPECT_EQ(std::system(client.c_str()), 0);
    EXPECT_EQ(wait_exit_status(game), 1) << events;
    const std::string e = read_file(st.file(events));
    EXPECT_NE(e.find("the device stopped sending"), std::string::npos) << events;
    EXPECT_NE(e.find("\"stylus\":\"udp:" + std::to_string(port) + "\""), std::string::npos);
    EXPECT_FALSE(fs::exists(st.file("b01_practice_NG.rows.json")));
  }
  const auto summary = nlohmann::json::parse(read_file(st.file("b01_practice_NG.summary.json")));
  EXPECT_GT(summary["realtime"]["udp"]["received"].get<int>(), 1000) << summary.dump();
  const auto m = nlohmann::json::parse(read_file(st.dir / "s" / "manifest.json"));
  EXPECT_FALSE(m["participants"][0].contains("player"));
  EXPECT_FALSE(fs::exists(st.dir / "s" / "trials.csv"));
}

}  // namespace
}  // namespace hb::test
