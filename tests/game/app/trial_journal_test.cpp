// The trial journal of a block played in real time: every line appended is
// read back, a line cut off by a crash is left out, and a broken whole line
// is refused with its line number.
#include "game/app/trial_journal.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "game/input_error.h"

namespace hb::game::app {
namespace {

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         (name + "-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
}

TEST(TrialJournal, LinesAppendedAreReadBackInOrderAcrossOpenings) {
  const auto path = temp_path("journal-order");
  std::filesystem::remove(path);
  {
    TrialJournal j(path.string());
    j.append({{"part", 1}, {"trial", {{"completion_time_s", 6.5}}}});
  }
  {
    TrialJournal j(path.string());  // a resumed study appends to the same file
    j.append({{"part", 2}, {"trial", {{"completion_time_s", 7.25}}}});
  }
  const auto lines = read_journal(path.string());
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["part"], 1);
  EXPECT_EQ(lines[1]["trial"]["completion_time_s"], 7.25);
  std::filesystem::remove(path);
}

TEST(TrialJournal, ALastLineCutOffByACrashIsLeftOut) {
  const auto path = temp_path("journal-cut");
  std::ofstream(path) << "{\"part\":1}\n{\"part\":1,\"tri";
  const auto lines = read_journal(path.string());
  EXPECT_EQ(lines.size(), 1u);
  std::filesystem::remove(path);
}

TEST(TrialJournal, NoFileIsNoTrials) {
  EXPECT_TRUE(read_journal(temp_path("journal-none").string()).empty());
}

TEST(TrialJournal, ABrokenWholeLineIsRefusedWithItsNumber) {
  const auto path = temp_path("journal-broken");
  std::ofstream(path) << "{\"part\":1}\n[1, 2]\n";
  try {
    read_journal(path.string());
    FAIL() << "a line that is no object was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":2:"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace hb::game::app
