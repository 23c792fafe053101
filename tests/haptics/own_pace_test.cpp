// A person's own pace (haptics/own_pace.h): the heading of an object against
// its aim, and the pace learnt while leading.
#include "haptics/own_pace.h"

#include <cmath>

#include <gtest/gtest.h>

namespace hb::haptics {
namespace {

TEST(OwnPace, TheHeadingSplitsTheVelocityAlongAndAcrossTheWayToTheAim) {
  const Heading h = heading_of({1.0, 1.0}, {3.0, 4.0}, {1.0, 11.0});
  EXPECT_NEAR(h.along_u_per_s, 4.0, 1e-12);
  EXPECT_NEAR(h.sideways_u_per_s, 3.0, 1e-12);
  EXPECT_FALSE(h.at_aim);
  EXPECT_TRUE(heading_of({2.0, 2.0}, {1.0, 0.0}, {2.0, 2.0}).at_aim);
  // going away from the aim is negative progress
  EXPECT_NEAR(heading_of({0.0, 0.0}, {-2.0, 0.0}, {5.0, 0.0}).along_u_per_s, -2.0, 1e-12);
}

TEST(OwnPace, ItsWayIsFasterThanTheLeastAndMoreAlongThanAcross) {
  EXPECT_TRUE(going_its_way({2.0, 1.0, false}, 1.5));
  EXPECT_FALSE(going_its_way({1.4, 0.0, false}, 1.5));
  EXPECT_FALSE(going_its_way({2.0, 2.5, false}, 1.5));
  EXPECT_FALSE(going_its_way({2.0, 0.0, true}, 1.5));
}

TEST(OwnPace, ThePaceFollowsTheSpeedLedAtOverItsMemory) {
  const double dt = 0.001;
  const PaceParams p = pace_params(0.8, 1.5, 10.0, dt);
  PaceState s;
  EXPECT_EQ(s.u_per_s, 1.5);
  // 10 s of leading at 4 u/s: one memory, 1 - 1/e of the way from 1.5 to 4
  for (int t = 0; t < 10000; ++t) learn_pace(p, s, {4.0, 0.5, false});
  EXPECT_NEAR(s.u_per_s, 1.5 + 2.5 * (1.0 - std::exp(-1.0)), 1e-6);
  // a ball that goes more across than along, or sits on the aim, teaches nothing
  const double before = s.u_per_s;
  learn_pace(p, s, {4.0, 5.0, false});
  learn_pace(p, s, {0.0, 0.0, true});
  EXPECT_EQ(s.u_per_s, before);
  EXPECT_NEAR(wanted_speed(p, s), 0.8 * before, 1e-12);
  EXPECT_EQ(wanted_speed(p, PaceState{1.0}), 1.5);
}

}  // namespace
}  // namespace hb::haptics
