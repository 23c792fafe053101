#include "haptics/negotiation_habits.h"

#include <gtest/gtest.h>

namespace hb::haptics {
namespace {

HabitParams habits() {
  HabitParams p;
  p.reaction_ticks = 100;
  p.fight_patience_ticks = 1000;
  p.relax_patience_ticks = 500;
  p.trust_learning = 0.25;
  return p;
}

TEST(NegotiationHabits, ALeadNotFollowedIsPushedAfterTheReactionTimeAndGivenUpAfterThePatience) {
  const HabitParams p = habits();
  HabitState s;
  s.trust = 0.6;
  for (int t = 1; t <= 100; ++t) EXPECT_EQ(lead(p, s, true, false), Stance::kSteer);
  EXPECT_EQ(lead(p, s, true, false), Stance::kTakeOver);
  for (int t = 102; t <= 1000; ++t) EXPECT_EQ(lead(p, s, true, false), Stance::kTakeOver);
  // tick 1001 of the fight: it gives way, for the relax patience while
  // nothing moves, and on while the partner moves things
  EXPECT_EQ(lead(p, s, true, false), Stance::kRelax);
  for (int t = 0; t < 300; ++t) EXPECT_TRUE(giving_way(p, s, true));
  for (int t = 0; t < 500; ++t) EXPECT_TRUE(giving_way(p, s, false));
  EXPECT_FALSE(giving_way(p, s, false));
  // the partner took the lead meanwhile: more trust
  EXPECT_DOUBLE_EQ(s.trust, 0.6 + 0.25 * 0.4);
}

// the partner moves the ball into a new approach before the giving way has
// counted down: what it showed (a partner that took the lead) is still learnt;
// cut short before anything moved, it teaches nothing
TEST(NegotiationHabits, AGivingWayCutShortByANewApproachStillTeachesWhatItShowed) {
  const HabitParams p = habits();
  HabitState s;
  s.trust = 0.6;
  for (int t = 0; t <= 1000; ++t) lead(p, s, true, false);
  for (int t = 0; t < 50; ++t) EXPECT_TRUE(giving_way(p, s, true));
  begin_approach(p, s, false);
  EXPECT_DOUBLE_EQ(s.trust, 0.6 + 0.25 * 0.4);
  EXPECT_FALSE(giving_way(p, s, false));
  HabitState still;
  still.trust = 0.6;
  for (int t = 0; t <= 1000; ++t) lead(p, still, true, false);
  for (int t = 0; t < 50; ++t) EXPECT_TRUE(giving_way(p, still, false));
  begin_approach(p, still, false);
  EXPECT_DOUBLE_EQ(still.trust, 0.6);
}

TEST(NegotiationHabits, GivingWayToNobodyLowersTheTrustUntilItFightsOn) {
  const HabitParams p = habits();
  HabitState s;
  s.trust = 0.9;
  int episodes = 0;
  for (int fight = 0; fight < 10; ++fight) {
    Stance last = Stance::kSteer;
    for (int t = 0; t <= 1000; ++t) last = lead(p, s, true, false);
    bool gave_way = false;
    while (giving_way(p, s, false)) gave_way = true;
    EXPECT_EQ(gave_way, last == Stance::kRelax);
    episodes += gave_way ? 1 : 0;
  }
  // a lone player, nothing moves when it gives way: 0.9 -> 0.675 -> 0.506
  // -> 0.380, three fights end in giving way, and then it fights on
  EXPECT_EQ(episodes, 3);
  EXPECT_NEAR(s.trust, 0.9 * 0.75 * 0.75 * 0.75, 1e-12);
  for (int t = 0; t < 100; ++t) EXPECT_EQ(lead(p, s, true, false), Stance::kSteer);
  EXPECT_EQ(lead(p, s, true, false), Stance::kTakeOver);
}

TEST(NegotiationHabits, OneWhoDoesNotKnowThatPushingTakesTheLeadOnlySteers) {
  const HabitParams p = habits();
  HabitState s;
  s.trust = 0.6;
  for (int t = 0; t < 1000; ++t) EXPECT_EQ(lead(p, s, false, false), Stance::kSteer);
  EXPECT_EQ(lead(p, s, false, false), Stance::kRelax);
  // one that does not trust the partner fights on, steering
  HabitState wary;
  wary.trust = 0.2;
  for (int t = 0; t < 3000; ++t) EXPECT_EQ(lead(p, wary, false, false), Stance::kSteer);
}

TEST(NegotiationHabits, ALeadFollowedNeverPushes) {
  const HabitParams p = habits();
  HabitState s;
  for (int t = 0; t < 5000; ++t) EXPECT_EQ(lead(p, s, true, true), Stance::kSteer);
}

TEST(NegotiationHabits, ARelaxedApproachThatRelievesRaisesTheTrustWhenItEnds) {
  const HabitParams p = habits();
  HabitState s;
  s.trust = 0.5;
  for (int t = 0; t < 2000; ++t) EXPECT_EQ(relax(p, s, true, true, true), Stance::kRelax);
  EXPECT_DOUBLE_EQ(s.trust, 0.5);  // learnt when the approach ends
  begin_approach(p, s, false);
  EXPECT_DOUBLE_EQ(s.trust, 0.5 + 0.25 * 0.5);
  begin_approach(p, s, false);  // an approach without relaxing teaches nothing
  EXPECT_DOUBLE_EQ(s.trust, 0.625);
}

// the same relaxed approach, relieved all along, ended by a fall: relying on
// the partner brought a fault, and the trust falls instead; a giving way
// ended by a fall too, whether or not the partner moved things
TEST(NegotiationHabits, ARelaxedApproachOrAGivingWayThatEndsInAFallLowersTheTrust) {
  const HabitParams p = habits();
  HabitState s;
  s.trust = 0.5;
  for (int t = 0; t < 2000; ++t) relax(p, s, true, true, true);
  begin_approach(p, s, true);
  EXPECT_DOUBLE_EQ(s.trust, 0.5 - 0.25 * 0.5);
  begin_approach(p, s, true);  // a fall without relying on anyone teaches nothing
  EXPECT_DOUBLE_EQ(s.trust, 0.375);
  HabitState g;
  g.trust = 0.6;
  for (int t = 0; t <= 1000; ++t) lead(p, g, true, false);
  for (int t = 0; t < 50; ++t) EXPECT_TRUE(giving_way(p, g, true));
  begin_approach(p, g, true);
  EXPECT_DOUBLE_EQ(g.trust, 0.6 - 0.25 * 0.6);
  EXPECT_FALSE(giving_way(p, g, false));
}

TEST(NegotiationHabits, ARelaxedHandNotRelievedTrustsLessAndLeadsAgainForTheApproach) {
  const HabitParams p = habits();
  HabitState s;
  s.trust = 0.8;
  for (int t = 0; t < 500; ++t) EXPECT_EQ(relax(p, s, false, true, false), Stance::kRelax);
  EXPECT_EQ(relax(p, s, false, true, false), Stance::kSteer);
  EXPECT_DOUBLE_EQ(s.trust, 0.8 - 0.25 * 0.8);
  // relieved later in the same approach, it still leads; the end teaches nothing more
  EXPECT_EQ(relax(p, s, true, true, true), Stance::kSteer);
  begin_approach(p, s, false);
  EXPECT_DOUBLE_EQ(s.trust, 0.6);
  EXPECT_EQ(relax(p, s, true, true, true), Stance::kRelax);
}

}  // namespace
}  // namespace hb::haptics
