// The protocols' structure as the thesis gives it (L308-318, L531-542): the
// blocks, their conditions, trials, breaks and orders, and the balance of the
// condition orders over the participants.
#include "game/app/experiment_design.h"

#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "game/app/experiment_study.h"

namespace hb::game::app {
namespace {

using GC = GuidanceCondition;

int trials_of(const ParticipantPlan& p, GC c, Phase phase) {
  int n = 0;
  for (const Block& b : p.blocks) {
    if (b.condition == c && b.phase == phase) n += b.trials;
  }
  return n;
}

TEST(ExperimentDesign, Exp1PlaysFifteenGamesPerConditionInBlocksOfFive) {
  const ParticipantPlan p = plan_participant(Design::kExp1, 1);
  ASSERT_EQ(p.blocks.size(), 9u);
  for (const GC c : {GC::kNoGuidance, GC::kEqualControl, GC::kRoleExchange})
    EXPECT_EQ(trials_of(p, c, Phase::kEvaluation), 15) << to_string(c);
  // blocks of one session continue its trial numbers and its target orders
  for (std::size_t i = 0; i < 9; ++i) {
    const Block& b = p.blocks[i];
    EXPECT_EQ(b.trials, 5);
    EXPECT_EQ(b.first_trial, 1 + 5 * static_cast<int>(i % 3));
    const int games_per_block = b.condition == GC::kRoleExchange ? 6 : 5;
    EXPECT_EQ(b.first_order, games_per_block * static_cast<int>(i % 3)) << i;
    EXPECT_FALSE(b.seeded_by_practice);
  }
}

TEST(ExperimentDesign, Exp1BreaksAfterTheFifthAndTenthGameAndBetweenSessions) {
  const ParticipantPlan p = plan_participant(Design::kExp1, 2);
  EXPECT_EQ(p.blocks[0].break_before_s, 0.0);
  EXPECT_EQ(p.blocks[1].break_before_s, kExp1BlockBreak_s);
  EXPECT_EQ(p.blocks[2].break_before_s, kExp1BlockBreak_s);
  EXPECT_NE(p.blocks[1].break_reason.find("5th"), std::string::npos);
  EXPECT_NE(p.blocks[2].break_reason.find("10th"), std::string::npos);
  EXPECT_EQ(p.blocks[3].break_before_s, kExp1SessionBreak_s);
  EXPECT_EQ(p.blocks[6].break_before_s, kExp1SessionBreak_s);
}

TEST(ExperimentDesign, Exp2IsPracticeThenThreeConditionsThenThePostEvaluation) {
  const ParticipantPlan p = plan_participant(Design::kExp2, 4);
  ASSERT_EQ(p.blocks.size(), 7u);
  EXPECT_EQ(p.blocks[0].phase, Phase::kPractice);
  EXPECT_EQ(p.blocks[0].condition, GC::kNoGuidance);
  EXPECT_TRUE(p.blocks[0].collects_practice);
  for (std::size_t i = 0; i < 3; ++i) {
    const Block& eval = p.blocks[1 + i];
    const Block& post = p.blocks[4 + i];
    EXPECT_EQ(eval.phase, Phase::kEvaluation);
    EXPECT_EQ(eval.condition, p.order[i]);
    EXPECT_EQ(eval.trials, 5);
    EXPECT_EQ(eval.break_before_s, kExp2ConditionBreak_s);
    // the post-evaluation: one trial per condition, in the same order
    EXPECT_EQ(post.phase, Phase::kPostEvaluation);
    EXPECT_EQ(post.condition, p.order[i]);
    EXPECT_EQ(post.trials, 1);
    EXPECT_EQ(post.first_trial, 6);
    EXPECT_EQ(post.first_order, 5);
    const bool exchanges = p.order[i] != GC::kEqualControl;
    EXPECT_EQ(eval.seeded_by_practice, exchanges);
    EXPECT_EQ(post.seeded_by_practice, exchanges);
  }
  EXPECT_EQ(p.blocks[4].break_before_s, kExp2PostBreak_s);
  EXPECT_EQ(p.blocks[5].break_before_s, 0.0);
}

// L533: 5 subjects in each of the 6 permutations
TEST(ExperimentDesign, OrdersAreBalancedOverSixAndThirtyParticipants) {
  for (const Design d : {Design::kExp1, Design::kExp2}) {
    for (const int n : {6, 30}) {
      std::map<std::string, int> count;
      for (int s = 1; s <= n; ++s) ++count[plan_participant(d, s).order_label];
      EXPECT_EQ(count.size(), 6u) << to_string(d) << " " << n;
      for (const auto& [order, k] : count) EXPECT_EQ(k, n / 6) << order;
    }
  }
  EXPECT_EQ(plan_participant(Design::kExp2, 1).order_label, "EC-RE-VHC");
  EXPECT_EQ(plan_participant(Design::kExp2, 6).order_label, "VHC-RE-EC");
  EXPECT_EQ(plan_participant(Design::kExp2, 7).order_label, "EC-RE-VHC");
}

TEST(ExperimentDesign, ParsesItsNames) {
  EXPECT_EQ(parse_design("exp1"), Design::kExp1);
  EXPECT_EQ(parse_design("exp2"), Design::kExp2);
  EXPECT_FALSE(parse_design("exp3").has_value());
}

TEST(ExperimentDesign, StudiesOfOtherSeedsShareNoSubject) {
  // with the study's seed XORed into constant + subject, seed 2's subject 6
  // was seed 1's subject 5
  std::set<std::uint64_t> seeds;
  for (std::uint64_t study = 0; study < 64; ++study) {
    for (int subject = 1; subject <= 100; ++subject) seeds.insert(subject_seed(study, subject));
  }
  EXPECT_EQ(seeds.size(), 6400u);
}

}  // namespace
}  // namespace hb::game::app
