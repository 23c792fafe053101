// Bad input of every kind: one line on stderr naming the file, line and
// field; exit status 2; no output file left behind.
#include <gtest/gtest.h>

#include "cli_harness.h"

namespace hb::test {
namespace {

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir("bad_input");
    write_file(dir_ / "ok.csv", "t,x,z\n0,0,0\n1,5,0\n");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // quoted for the shell
  std::string path(const std::string& name) const { return quoted(dir_ / name); }

  // runs with a log into dir_/out/; expects exit 2, one line containing
  // every piece of `expected`, and nothing in dir_/out/
  void expect_rejected(const std::string& args, std::initializer_list<std::string> expected) {
    std::filesystem::create_directories(dir_ / "out");
    const Result r = run_hapticboard("run " + args + " --log " + path("out/log.csv"));
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    for (const std::string& piece : expected) {
      EXPECT_NE(r.err.find(piece), std::string::npos) << "'" << piece << "' not in: " << r.err;
    }
    EXPECT_EQ(entries_in(dir_ / "out"), 0u) << args;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }

  // a script with `text`, run for 1 s
  void expect_script_rejected(const std::string& text,
                              std::initializer_list<std::string> expected) {
    write_file(dir_ / "s.csv", text);
    expect_rejected("--stylus scripted:" + path("s.csv") + " --duration 1", expected);
  }

  void expect_config_rejected(const std::string& text,
                              std::initializer_list<std::string> expected) {
    write_file(dir_ / "c.json", text);
    expect_rejected(
        "--stylus scripted:" + path("ok.csv") + " --duration 1 --config " + path("c.json"),
        expected);
  }

  std::filesystem::path dir_;
};

TEST_F(BadInput, MissingOrUnreadableScript) {
  expect_rejected("--stylus scripted:" + path("nope.csv") + " --duration 1",
                  {"nope.csv", "cannot open"});
  std::filesystem::create_directories(dir_ / "adir");
  expect_rejected("--stylus scripted:" + path("adir") + " --duration 1",
                  {"adir", "not a regular file"});
}

TEST_F(BadInput, ScriptRows) {
  expect_script_rejected("t,x,z\n0,0,0\n1,zero,0\n", {"s.csv:3", "x", "not a finite number"});
  expect_script_rejected("t,x,z\n0,0,0\n1,0\n", {"s.csv:3", "row", "3 columns"});
  expect_script_rejected("t,x,z\n0,0,0\n2,0,0\n1,0,0\n", {"s.csv:4", "t", "does not increase"});
  expect_script_rejected("", {"s.csv:1", "empty script"});
  expect_script_rejected("t,x,z\n", {"s.csv:2", "empty script"});
  expect_script_rejected("time,x,z\n0,0,0\n", {"s.csv:1", "header"});
  expect_script_rejected("t,fx,fz\n0,inf,0\n", {"s.csv:2", "fx"});
}

TEST_F(BadInput, ConfigKeysAndValues) {
  expect_config_rejected("{\n  \"board\": {\n    \"ball_mas_kg\": 1\n  }\n}\n",
                         {"c.json:3", "board.ball_mas_kg", "unknown key"});
  expect_config_rejected("{\"negotiation\": {\"k_on_N_per_u\": -0.5}}",
                         {"c.json:1", "negotiation.k_on_N_per_u", "must be in"});
  expect_config_rejected("{\"hand\": {\"mass_kg\": 0}}",
                         {"c.json:1", "hand.mass_kg", "must be in"});
  expect_config_rejected("{\"hand\": {\"mass_kg\": 1e999}}", {"c.json:1", "too large"});
  expect_config_rejected("{\"hand\": {\"mass_kg\": NaN}}", {"c.json:1", "not valid JSON"});
  expect_rejected(
      "--stylus scripted:" + path("ok.csv") + " --duration 1 --config " + path("none.json"),
      {"none.json", "cannot open"});
}

TEST_F(BadInput, Options) {
  const std::string stylus = "--stylus scripted:" + path("ok.csv");
  expect_rejected(stylus + " --duration 1 --frobnicate", {"frobnicate"});
  expect_rejected(stylus + " --duration abc", {"--duration"});
  expect_rejected(stylus + " --duration nan", {"--duration"});
  expect_rejected(stylus + " --duration -2", {"--duration"});
  expect_rejected(stylus + " --duration 0", {"--duration"});
  expect_rejected(stylus + " --duration 1 --game chess", {"--game"});
  expect_rejected("--stylus joystick:3 --duration 1", {"--stylus"});
  expect_rejected("--duration 1", {"--stylus"});
}

// --log, --events and --summary make their missing folders, as --video does
TEST(Outputs, MissingFoldersOfTheLogEventsAndSummaryAreCreated) {
  const auto dir = fresh_dir("parent_folders");
  write_file(dir / "ok.csv", "t,x,z\n0,0,0\n1,5,0\n");
  const std::string d = std::string(1, '\'').append(dir.string());
  const Result r = run_hapticboard("run --stylus scripted:" + d + "/ok.csv' --duration 0.1 --log " +
                                   d + "/a/b/log.csv' --events " + d + "/c/e.jsonl' --summary " +
                                   d + "/d/e/f/s.json'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "a/b/log.csv"));
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "c/e.jsonl"));
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "d/e/f/s.json"));
  std::filesystem::remove_all(dir);
}

TEST_F(BadInput, LogFolderThatCannotBeMade) {
  const Result r = run_hapticboard("run --stylus scripted:" + path("ok.csv") +
                                   " --duration 1 --log " + path("ok.csv/dir/log.csv"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("ok.csv/dir/log.csv"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cannot create its folder"), std::string::npos) << r.err;
}

TEST_F(BadInput, LevelFiles) {
  write_file(dir_ / "l.json",
             "{\"game\": \"modified\",\n \"cylinders\": [{\"centre_u\": [0, 0]}],\n"
             " \"via_points\": [], \"colour\": 1}\n");
  const std::string stylus = "--stylus scripted:" + path("ok.csv") + " --duration 1";
  expect_rejected(stylus + " --level " + path("l.json"), {"l.json:3", "colour", "unknown key"});
  write_file(dir_ / "l.json",
             "{\"game\": \"modified\", \"cylinders\": [{\"centre_u\": [20, 20]}]}");
  expect_rejected(stylus + " --level " + path("l.json"), {"l.json", "via_points"});
  expect_rejected(stylus + " --level " + path("none.json"), {"none.json", "cannot open"});
  expect_rejected(stylus + " --game original --level '" + std::string(HB_SOURCE_DIR) +
                      "/assets/levels/modified.json'",
                  {"modified.json", "game", "--game says original"});
  expect_rejected(stylus + " --trials -1", {"--trials"});
  expect_rejected(stylus + " --max-time 0", {"--max-time"});
}

TEST_F(BadInput, ScenarioFiles) {
  write_file(dir_ / "sc.json",
             "{\"duration_s\": 1,\n \"stylus\": {\"mode\": \"sideways\", \"rows\": []}}");
  const Result r = run_hapticboard("scenario " + path("sc.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("sc.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("stylus.mode"), std::string::npos) << r.err;
}

TEST_F(BadInput, MaxTimeStopsAnEndlessRunAndKeepsWhatWasRecorded) {
  // a hand that holds still never finishes a trial against the controller
  std::filesystem::create_directories(dir_ / "out");
  const Result r = run_hapticboard("run --stylus scripted:" + path("ok.csv") +
                                   " --trials 3 --max-time 5 --summary " + path("out/s.json") +
                                   " --log " + path("out/l.csv"));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("max time"), std::string::npos) << r.err;
  const std::string summary = read_file(dir_ / "out/s.json");
  EXPECT_NE(summary.find("\"ended\": \"max_time\""), std::string::npos) << summary;
  // 5 s: a header, 5000 rows and the line that marks the end (docs/log-format.md)
  const std::string log = read_file(dir_ / "out/l.csv");
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 5002);
  EXPECT_NE(log.find("\n# run ended: max_time at t = 4.999 s\n"), std::string::npos);
}

TEST(Cli, EverySubcommandHasHelp) {
  const Result top = run_hapticboard("--help");
  EXPECT_EQ(top.status, 0);
  EXPECT_NE(top.out.find("run"), std::string::npos);
  const Result run = run_hapticboard("run --help");
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("--stylus"), std::string::npos);
  EXPECT_NE(run.out.find("--config"), std::string::npos);
  EXPECT_NE(run.out.find("--level"), std::string::npos);
  const Result scenario = run_hapticboard("scenario --help");
  EXPECT_EQ(scenario.status, 0);
  EXPECT_NE(scenario.out.find("files"), std::string::npos);
}

TEST(Cli, NoSubcommandIsBadInput) {
  EXPECT_EQ(run_hapticboard("").status, 2);
}

}  // namespace
}  // namespace hb::test
