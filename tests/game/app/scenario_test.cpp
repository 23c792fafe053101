// The scenario runner never passes what it did not check (issue 10 §3).
#include "game/app/scenario.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "game/input_error.h"
#include "game/json_input.h"

namespace hb::game {
namespace {

using namespace hb::game::app;

struct Ran {
  int status = -1;
  std::string out, err;
};

std::string contents(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) s.append(buf, n);
  std::fclose(f);
  return s;
}

class Scenario : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() / ("hb_scenario_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // a 2 s scenario of the modified game with a still hand, `tail` added
  std::string write(const std::string& name, const std::string& tail) {
    const auto path = (dir_ / name).string();
    std::ofstream(path) << "{\"game\": \"modified\",\n"
                           " \"stylus\": {\"mode\": \"force\", \"rows\": [[0, 0, 0], [1, 0, 0]]},\n"
                           " \"duration_s\": 2,\n "
                        << tail << "}\n";
    return path;
  }

  static Ran run(const std::vector<std::string>& files) {
    std::FILE* out = std::tmpfile();
    std::FILE* err = std::tmpfile();
    Ran r;
    r.status = run_scenarios(files, out, err);
    r.out = contents(out);
    r.err = contents(err);
    return r;
  }

  std::filesystem::path dir_;
};

TEST_F(Scenario, ACheckAfterTheEndWithWrongValuesIsBadInputNotAPass) {
  // issue 10: t = 999 in a 20 s scenario with wrong values once printed PASS
  const Ran r = run({write("late.json", "\"expect_state\": [{\"t\": 999, \"collected\": 7}]")});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out.find("PASS"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("late.json:4: expect_state[0].t"), std::string::npos) << r.err;
}

TEST_F(Scenario, TheLastTickCanBeCheckedAndTheEndCannot) {
  EXPECT_EQ(run({write("last.json", "\"expect_state\": [{\"t\": 1.999, \"trial\": 1}]")}).status,
            0);
  EXPECT_EQ(run({write("end.json", "\"expect_state\": [{\"t\": 2, \"trial\": 1}]")}).status, 2);
}

TEST_F(Scenario, ABadFileDoesNotStopTheOthersAndTheTotalsEndTheOutput) {
  const std::string good = write("good.json", "\"expect_state\": [{\"t\": 1, \"trial\": 1}]");
  const std::string failing = write("failing.json", "\"expect_state\": [{\"t\": 1, \"trial\": 3}]");
  const std::string bad =
      write("bad.json", "\"expect_events\": [{\"type\": \"goal\", \"t\": [0, 1]}]");
  const Ran r = run({bad, good, failing});
  EXPECT_EQ(r.status, 2);  // bad input outranks a failure
  EXPECT_NE(r.out.find("PASS " + good), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAIL " + failing), std::string::npos) << r.out;
  const std::string totals = "1 of the files are bad input (not played)\n1 passed, 2 failed\n";
  ASSERT_GE(r.out.size(), totals.size());
  EXPECT_EQ(r.out.substr(r.out.size() - totals.size()), totals) << r.out;
  EXPECT_NE(r.err.find("bad.json:4: expect_events[0].type"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST_F(Scenario, FailuresWithoutBadInputExitOne) {
  const Ran r = run({write("good.json", "\"expect_state\": [{\"t\": 1, \"trial\": 1}]"),
                     write("failing.json", "\"expect_state\": [{\"t\": 1, \"trial\": 3}]")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("1 passed, 1 failed\n"), std::string::npos) << r.out;
}

TEST_F(Scenario, OneBadFileAloneIsRefusedAndStillTotalled) {
  const Ran r = run({write("bad.json", "\"expect_state\": [{\"t\": 1}]")});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "1 of the files are bad input (not played)\n0 passed, 1 failed\n");
  EXPECT_NE(r.err.find("expect_state[0]: names no state field"), std::string::npos) << r.err;
}

TEST_F(Scenario, ExpectationsThatCouldNeverBeCheckedAreRefused) {
  struct Case {
    const char* tail;
    const char* field;
  };
  const Case cases[] = {
      {R"("expect_state": [{"t": 1, "colected": 1}])", "expect_state[0].colected"},
      {R"("expect_state": [{"t": 1, "ball_x": [3, 1]}])", "expect_state[0].ball_x"},
      {R"("expect_state": [{"t": 1, "collected": 0.5}])", "expect_state[0].collected"},
      {R"("expect_state": [{"t": -0.5, "trial": 1}])", "expect_state[0].t"},
      {R"("expect_events": [{"type": "fault", "t": [1, 0]}])", "expect_events[0].t"},
      {R"("expect_events": [{"type": "fault", "t": [0, 3]}])", "expect_events[0].t"},
      {R"("expect_no_events": [{"type": "fault", "t": [0, 2], "pt": 1}])",
       "expect_no_events[0].pt"},
      {R"("expect_no_events": [{"type": "fault", "t": [0, 2], "count": 0}])",
       "expect_no_events[0].count"},
      {R"("expect_no_events": [{"type": "message", "t": [0, 2], "text": "Bravo"}])",
       "expect_no_events[0].text"},
      {R"("description": "nothing")", ""},
      {R"("seed": -5, "expect_state": [{"t": 1, "trial": 1}])", "seed"},
      {R"("trials": 0, "expect_state": [{"t": 1, "trial": 1}])", "trials"},
      {R"("practice": 1, "expect_state": [{"t": 1, "trial": 1}])", "practice"},
      {R"("condition": "X", "expect_state": [{"t": 1, "trial": 1}])", "condition"},
  };
  for (const Case& c : cases) {
    const Ran r = run({write("s.json", c.tail)});
    EXPECT_EQ(r.status, 2) << c.tail;
    EXPECT_NE(r.err.find(std::string("s.json:")), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(std::string(c.field) + (*c.field ? ": " : "")), std::string::npos)
        << c.tail << "\n"
        << r.err;
  }
}

TEST(JsonInput, RefusesKeysGivenTwiceAndNumbersNoDoubleHolds) {
  const auto error_of = [](const std::string& text) {
    try {
      JsonInput(text, "f.json");
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << text;
    return InputError("", 0, "", "");
  };
  const InputError twice = error_of("{\"a\": {\"b\": 1,\n\"c\": [{\"d\": 1,\n \"d\": 2}]}}");
  EXPECT_EQ(twice.line(), 3);
  EXPECT_EQ(twice.field(), "a.c[0].d");
  const InputError escaped = error_of("{\"k\": 1, \"\\u006b\": 2}");
  EXPECT_EQ(escaped.field(), "k");
  const InputError big = error_of("[0,\n 1,\n 1e999]");
  EXPECT_EQ(big.line(), 3);
  EXPECT_EQ(big.field(), "[2]");
  EXPECT_EQ(std::string(big.what()).find("parse"), std::string::npos) << big.what();
  const InputError small = error_of("{\"x\": 1e-999}");
  EXPECT_EQ(small.field(), "x");
  // the same key in two objects is no duplicate; a subnormal is a double
  EXPECT_NO_THROW(JsonInput("{\"a\": {\"k\": 1}, \"b\": {\"k\": 4.9e-324}}", "f.json"));
  const JsonInput in("{\n\"a\": [\n 1,\n {\"b\": 2}]}", "f.json");
  EXPECT_EQ(in.line("a"), 2);
  EXPECT_EQ(in.line("a[1].b"), 4);
  EXPECT_EQ(in.line("a[1].missing"), 4);
}

TEST(JsonInput, IntegersAreRefusedNotCut) {
  const JsonInput in(R"({"a": 2.5, "b": 1e20, "c": 5000000000, "d": -5, "e": 7})", "f.json");
  for (const char* k : {"a", "b", "c", "d"}) {
    EXPECT_THROW(in.integer(in.root()[k], k, 0, 100), InputError) << k;
  }
  EXPECT_EQ(in.integer(in.root()["e"], "e", 0, 100), 7);
  EXPECT_THROW(in.unsigned_integer(in.root()["d"], "d"), InputError);
  EXPECT_THROW(in.integer(in.root()["c"], "c", 1), InputError);  // the int overload
}

}  // namespace
}  // namespace hb::game
