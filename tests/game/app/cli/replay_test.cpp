// `--stylus replay:LOG`: a recorded run replayed from its logged HIP gives its
// log back byte for byte, whatever stylus recorded it (the servo step is a
// pure function of its params, its state and the HIP). The network device's
// case is in realtime_cli_test.cpp.
#include <gtest/gtest.h>

#include <string>

#include "cli_harness.h"

namespace hb::test {
namespace {

const std::string kSource = HB_SOURCE_DIR;

// appended, not "'" + p.string() + "'": GCC 12's -Wrestrict false positive on
// records with `stylus`, replays with the same options, compares the logs
void expect_replay_matches(const std::string& name, const std::string& stylus,
                           const std::string& options) {
  const auto dir = fresh_dir("replay_" + name);
  const Result rec =
      run_hapticboard("run --stylus " + stylus + " " + options + " --log " + quoted(dir / "a.csv"));
  ASSERT_EQ(rec.status, 0) << rec.err;
  const Result rep = run_hapticboard("run --stylus replay:" + quoted(dir / "a.csv") + " " +
                                     options + " --log " + quoted(dir / "b.csv"));
  ASSERT_EQ(rep.status, 0) << rep.err;
  const std::string a = read_file(dir / "a.csv");
  EXPECT_GT(a.size(), 100000u) << name;
  EXPECT_EQ(a, read_file(dir / "b.csv")) << name;
  std::filesystem::remove_all(dir);
}

TEST(Replay, ASimulatedPlayersRunReplaysByteForByte) {
  expect_replay_matches("simulated", "simulated --persona dominant",
                        "--game modified --condition VHC --trials 2 --seed 5");
}

TEST(Replay, AScriptedForceRunReplaysByteForByte) {
  expect_replay_matches("scripted", "scripted:'" + kSource + "/assets/scripts/demo_force.csv'",
                        "--game original --condition RE --duration 20 --seed 3");
}

// another seed is another game (the target orders): the same HIP then gives
// another log, so the replay really runs the step rather than copying rows
TEST(Replay, AReplayUnderOtherOptionsGivesAnotherLog) {
  const auto dir = fresh_dir("replay_other");
  const std::string opts = "--game modified --condition RE --trials 1";
  ASSERT_EQ(
      run_hapticboard("run --stylus simulated " + opts + " --seed 5 --log " + quoted(dir / "a.csv"))
          .status,
      0);
  const Result r = run_hapticboard("run --stylus replay:" + quoted(dir / "a.csv") + " " + opts +
                                   " --condition EC --seed 5 --log " + quoted(dir / "b.csv"));
  EXPECT_NE(read_file(dir / "a.csv"), read_file(dir / "b.csv")) << r.err;
  std::filesystem::remove_all(dir);
}

// a log shorter than the run: the run ends at its last row, as a failure that
// keeps what was played and says why
TEST(Replay, ALogShorterThanTheRunEndsItAsAFailure) {
  const auto dir = fresh_dir("replay_short");
  ASSERT_EQ(
      run_hapticboard("run --stylus simulated --duration 2 --log " + quoted(dir / "a.csv")).status,
      0);
  const Result r =
      run_hapticboard("run --stylus replay:" + quoted(dir / "a.csv") + " --duration 3 --log " +
                      quoted(dir / "b.csv") + " --events " + quoted(dir / "e.jsonl"));
  EXPECT_EQ(r.status, 1) << r.err;
  const std::string b = read_file(dir / "b.csv");
  EXPECT_NE(b.find("# run ended: failure at t = 1.999 s"), std::string::npos) << b.substr(0, 200);
  EXPECT_NE(read_file(dir / "e.jsonl").find("a replayed log ended"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hb::test
