#include "game/app/stylus_script.h"

#include <gtest/gtest.h>

#include "game/input_error.h"

namespace hb::game {
namespace {

using namespace hb::game::app;

// the InputError that parsing `text` raises, or a failure
InputError error_of(const std::string& text) {
  try {
    parse_stylus_script(text, "s.csv");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text;
  return InputError("", 0, "", "");
}

TEST(StylusScriptFile, ReadsPositionAndForceModes) {
  const auto pos = parse_stylus_script("t,x,z\n0,1,2\n0.5, 3 ,-4\n", "s.csv");
  EXPECT_EQ(pos.mode, haptics::ScriptMode::kPosition);
  ASSERT_EQ(pos.samples.size(), 2u);
  EXPECT_EQ(pos.samples[1].t_s, 0.5);
  EXPECT_EQ(pos.samples[1].value, Eigen::Vector2d(3.0, -4.0));
  const auto force = parse_stylus_script("t,fx,fz\r\n0,1e-1,2\r\n\r\n", "s.csv");
  EXPECT_EQ(force.mode, haptics::ScriptMode::kForce);
  EXPECT_EQ(force.samples.size(), 1u);
}

TEST(StylusScriptFile, NamesLineAndFieldOfEachProblem) {
  struct Case {
    const char* text;
    int line;
    const char* field;
  };
  const Case cases[] = {
      {"", 1, "header"},                           // empty file
      {"t,x,y\n0,1,2\n", 1, "header"},             // unknown header
      {"t,x,z\n", 2, "row"},                       // no samples
      {"t,x,z\n0,1,2\n1,abc,3\n", 3, "x"},         // not numeric
      {"t,fx,fz\n0,1,nan\n", 2, "fz"},             // not finite
      {"t,x,z\n0,1,2\n1,2\n", 3, "row"},           // too few columns
      {"t,x,z\n0,1,2,3\n", 2, "row"},              // too many columns
      {"t,x,z\n0,1,2\n1,1,1\n0.5,0,0\n", 4, "t"},  // back in time
      {"t,x,z\n0,1,2\n0,1,1\n", 3, "t"},           // repeated time
      {"t,x,z\n-1,1,2\n", 2, "t"},                 // negative time
  };
  for (const Case& c : cases) {
    const InputError e = error_of(c.text);
    EXPECT_EQ(e.file(), "s.csv") << c.text;
    EXPECT_EQ(e.line(), c.line) << c.text;
    EXPECT_EQ(e.field(), c.field) << c.text;
  }
}

}  // namespace
}  // namespace hb::game
