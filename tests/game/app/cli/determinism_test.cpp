// Same inputs, config and seed: the same bytes, on every run.
#include <gtest/gtest.h>

#include "cli_harness.h"

namespace hb::test {
namespace {

const std::string kSource = HB_SOURCE_DIR;

// the modified game under EC with the demo script, all three outputs
std::string demo_args(const std::filesystem::path& dir) {
  return "run --stylus scripted:'" + kSource + "/assets/scripts/demo_force.csv'" +
         " --duration 30 --game modified --seed 3 --log '" + (dir / "log.csv").string() +
         "' --events '" + (dir / "events.jsonl").string() + "' --summary '" +
         (dir / "summary.json").string() + "'";
}

TEST(Determinism, TwinRunsWriteIdenticalOutputs) {
  const auto a = fresh_dir("twin_a"), b = fresh_dir("twin_b");
  ASSERT_EQ(run_hapticboard(demo_args(a)).status, 0);
  ASSERT_EQ(run_hapticboard(demo_args(b)).status, 0);
  const std::string log = read_file(a / "log.csv");
  EXPECT_GT(log.size(), 1000000u);  // 30 000 rows
  EXPECT_EQ(log, read_file(b / "log.csv"));
  EXPECT_FALSE(read_file(a / "events.jsonl").empty());
  EXPECT_EQ(read_file(a / "events.jsonl"), read_file(b / "events.jsonl"));
  EXPECT_EQ(read_file(a / "summary.json"), read_file(b / "summary.json"));
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

TEST(Determinism, AnotherSeedGivesAnotherRun) {
  const auto a = fresh_dir("seed_a");
  ASSERT_EQ(run_hapticboard(demo_args(a)).status, 0);
  std::string other = demo_args(a);
  other.replace(other.find("--seed 3"), 8, "--seed 4");
  other.replace(other.find("log.csv"), 7, "log4.csv");
  ASSERT_EQ(run_hapticboard(other).status, 0);
  EXPECT_NE(read_file(a / "log.csv"), read_file(a / "log4.csv"));
  std::filesystem::remove_all(a);
}

// The golden hash pins the whole model: any change to the physics, the
// springs, the stylus or the log format changes it. When a change is meant,
// regenerate with scripts/update-golden and say why in the commit.
TEST(Determinism, DemoLogMatchesTheGoldenHash) {
  const auto dir = fresh_dir("golden");
  ASSERT_EQ(run_hapticboard(demo_args(dir)).status, 0);
  std::string golden = read_file(kSource + "/tests/golden/demo_log.fnv1a64");
  golden.erase(golden.find_last_not_of(" \n") + 1);
  EXPECT_EQ(fnv1a64_hex(read_file(dir / "log.csv")), golden);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hb::test
