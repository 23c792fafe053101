// The operator's console of a study in real time: a prompt waits for Enter,
// a break lasts its length unless Enter ends it, and a closed input (no
// operator) never leaves the study waiting for a key.
#include "game/app/operator_console.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

namespace hb::game::app {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// a pipe for the operator's keys and a temporary file for what the console says
struct Terminal {
  Terminal() {
    EXPECT_EQ(pipe(keys), 0);
    said = std::tmpfile();
  }
  ~Terminal() {
    if (keys[1] >= 0) close(keys[1]);
    close(keys[0]);
    std::fclose(said);
  }
  void press_enter(int times = 1) {
    for (int i = 0; i < times; ++i) EXPECT_EQ(write(keys[1], "\n", 1), 1);
  }
  void close_keys() {
    close(keys[1]);
    keys[1] = -1;
  }
  std::string text() {
    std::fflush(said);
    std::rewind(said);
    std::string s;
    for (int c = std::fgetc(said); c != EOF; c = std::fgetc(said)) s += static_cast<char>(c);
    return s;
  }
  int keys[2] = {-1, -1};
  std::FILE* said = nullptr;
};

TEST(OperatorConsole, APromptTakesOneEnterEach) {
  Terminal t;
  OperatorConsole op(t.keys[0], t.said);
  t.press_enter(2);
  EXPECT_TRUE(op.wait_for_enter("first"));
  EXPECT_TRUE(op.wait_for_enter("second"));
  EXPECT_EQ(t.text(), "first\nsecond\n");
}

TEST(OperatorConsole, ABreakWithoutEnterLastsItsLength) {
  Terminal t;
  OperatorConsole op(t.keys[0], t.said);
  const Clock::time_point start = Clock::now();
  const std::optional<double> taken = op.take_break(0.4, "a test");
  ASSERT_TRUE(taken.has_value());
  EXPECT_GE(*taken, 0.4);
  EXPECT_GE(seconds_since(start), 0.4);
  EXPECT_NE(t.text().find("break of 0.4 s (a test)"), std::string::npos) << t.text();
  EXPECT_NE(t.text().find("break over after"), std::string::npos) << t.text();
}

TEST(OperatorConsole, EnterEndsABreakEarly) {
  Terminal t;
  OperatorConsole op(t.keys[0], t.said);
  t.press_enter();
  const std::optional<double> taken = op.take_break(30.0, "a test");
  ASSERT_TRUE(taken.has_value());
  EXPECT_LT(*taken, 30.0);
}

TEST(OperatorConsole, AClosedInputGoesOnAtOnceButABreakStillRunsOut) {
  Terminal t;
  OperatorConsole op(t.keys[0], t.said);
  t.close_keys();
  EXPECT_TRUE(op.wait_for_enter("next"));
  EXPECT_TRUE(op.wait_for_enter("and next"));
  EXPECT_NE(t.text().find("no operator input"), std::string::npos) << t.text();
  const std::optional<double> taken = op.take_break(0.3, "a test");
  ASSERT_TRUE(taken.has_value());
  EXPECT_GE(*taken, 0.3);
}

TEST(OperatorConsole, ABreakOfDaysWaitsForTheOperatorNotTheClock) {
  Terminal t;
  OperatorConsole op(t.keys[0], t.said);
  t.press_enter();
  const std::optional<double> taken = op.take_break(3.0 * 24 * 3600, "between sessions");
  ASSERT_TRUE(taken.has_value());
  EXPECT_LT(*taken, 60.0);
  EXPECT_NE(t.text().find("break of 72 h (between sessions)"), std::string::npos) << t.text();
  EXPECT_NE(t.text().find("--resume"), std::string::npos) << t.text();
}

}  // namespace
}  // namespace hb::game::app
