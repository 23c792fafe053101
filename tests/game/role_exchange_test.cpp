#include "haptics/role_exchange.h"
#include "game/role_tables.h"

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace hb::haptics {
namespace {

// the thesis's tables per game and condition are the game's (game/role_tables.h)
using game::condition_has_cues;
using game::GuidanceCondition;
using game::role_params;
using GameVariant = game::GameVersion;

// thresholds used by the scripted profiles: forces of 0.2, 1.0 and 2.0 N lie
// below, between and above them
constexpr double kLow_N = 0.5;
constexpr double kHigh_N = 1.5;
const Eigen::Vector2d kBelow{0.2, 0.0};
const Eigen::Vector2d kBetween{1.0, 0.0};
const Eigen::Vector2d kAbove{2.0, 0.0};

RoleModel fixed_model(GameVariant v) {
  RoleParams p = role_params(v, GuidanceCondition::kRoleExchange);
  fix_thresholds(p, kLow_N, kHigh_N);
  return compile_role_model(p);
}

using Profile = std::function<Eigen::Vector2d(int tick)>;

// runs ticks 0..n-1 and keeps every output
std::vector<RoleOutput> run(const RoleModel& m, RolePolicyState& s, int n, const Profile& f) {
  std::vector<RoleOutput> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) out.push_back(role_step(m, s, RoleInput{f(t)}));
  return out;
}

// the first tick at or after `from` whose state on `axis` is `st`, or -1
int first_tick(const std::vector<RoleOutput>& out, RoleState st, int axis = 0, int from = 0) {
  for (int t = from; t < static_cast<int>(out.size()); ++t) {
    if (out[static_cast<std::size_t>(t)].state[static_cast<std::size_t>(axis)] == st) return t;
  }
  return -1;
}

const RoleOutput& at(const std::vector<RoleOutput>& out, int t) {
  return out[static_cast<std::size_t>(t)];
}

// experiment II: between until 600, then below. The window at tick t holds
// ticks t-499..t, of which t-599 are below; "more than 80%" of 500 is 401, so
// S2 starts at t = 1000 and S3 750 ticks later at 1750. Above from 2000: the
// window restarted at 1750, t-1999 ticks are above, so S4 at 2400, S1 at 3150.
TEST(RoleExchange, ModifiedCycleAtTheTicksTheWindowRuleGives) {
  const RoleModel m = fixed_model(GameVariant::kModified);
  RolePolicyState s = initial_role_state(m);
  const auto out = run(m, s, 3500, [](int t) {
    if (t < 600) return kBetween;
    return t < 2000 ? kBelow : kAbove;
  });
  EXPECT_EQ(first_tick(out, RoleState::kS2), 1000);
  EXPECT_EQ(first_tick(out, RoleState::kS3), 1750);
  EXPECT_EQ(first_tick(out, RoleState::kS4), 2400);
  EXPECT_EQ(first_tick(out, RoleState::kS1, 0, 2400), 3150);
  EXPECT_EQ(at(out, 999).state[0], RoleState::kS1);
  EXPECT_EQ(at(out, 1749).state[0], RoleState::kS2);
  EXPECT_EQ(at(out, 3149).state[0], RoleState::kS4);
  // one FSM on the norm: both axes report it
  EXPECT_EQ(at(out, 2000).state[1], RoleState::kS3);
  EXPECT_DOUBLE_EQ(at(out, 999).fraction_below[0], 400.0 / 500.0);
  EXPECT_DOUBLE_EQ(at(out, 2399).fraction_above[0], 400.0 / 500.0);
}

TEST(RoleExchange, EventsNameTheInitiatorAndOnlyHumanOnesAreExchanges) {
  const RoleModel m = fixed_model(GameVariant::kModified);
  RolePolicyState s = initial_role_state(m);
  const auto out = run(m, s, 3500, [](int t) {
    if (t < 600) return kBetween;
    return t < 2000 ? kBelow : kAbove;
  });
  std::vector<int> ticks;
  int exchanges = 0;
  for (int t = 0; t < 3500; ++t) {
    const RoleEvent& e = at(out, t).event[0];
    EXPECT_FALSE(at(out, t).event[1].changed);
    if (!e.changed) continue;
    ticks.push_back(t);
    exchanges += e.exchange ? 1 : 0;
  }
  ASSERT_EQ(ticks, (std::vector<int>{1000, 1750, 2400, 3150}));
  EXPECT_EQ(exchanges, 2);
  const RoleEvent& handover = at(out, 1000).event[0];
  EXPECT_EQ(handover.from, RoleState::kS1);
  EXPECT_EQ(handover.to, RoleState::kS2);
  EXPECT_EQ(handover.initiator, RoleInitiator::kHumanHandover);
  EXPECT_EQ(at(out, 1750).event[0].initiator, RoleInitiator::kTimer);
  EXPECT_FALSE(at(out, 1750).event[0].exchange);
  EXPECT_EQ(at(out, 2400).event[0].initiator, RoleInitiator::kHumanTakeover);
  EXPECT_EQ(at(out, 3150).event[0].to, RoleState::kS1);
}

// experiment I, x: between until 300, then below; "over 90%" of 500 is 451
// ticks, so S2 at t - 299 = 451, t = 750, and S3 1000 ticks later at 1750.
// z stays between the thresholds and never leaves S1.
TEST(RoleExchange, OriginalAxesChangeStateIndependently) {
  const RoleModel m = fixed_model(GameVariant::kOriginal);
  RolePolicyState s = initial_role_state(m);
  const auto out = run(m, s, 2500, [](int t) {
    return Eigen::Vector2d{t < 300 ? 1.0 : 0.2, -1.0};
  });
  EXPECT_EQ(first_tick(out, RoleState::kS2, 0), 750);
  EXPECT_EQ(first_tick(out, RoleState::kS3, 0), 1750);
  EXPECT_EQ(first_tick(out, RoleState::kS2, 1), -1);
  EXPECT_EQ(at(out, 2499).state[1], RoleState::kS1);
  EXPECT_DOUBLE_EQ(at(out, 2499).stiffness.k_cn_N_per_u.x(), 0.09);
  EXPECT_DOUBLE_EQ(at(out, 2499).stiffness.k_cn_N_per_u.y(), 0.03);
  EXPECT_TRUE(at(out, 750).event[0].exchange);
  EXPECT_FALSE(at(out, 750).event[1].changed);
}

TEST(RoleExchange, OriginalTakeoverReturnsThroughS4ToS1) {
  const RoleModel m = fixed_model(GameVariant::kOriginal);
  RolePolicyState s = initial_role_state(m);
  // below from 0: the window is full at 499 with 500 > 450; S3 at 1499; above
  // from 1499 fills the fresh window at 1998; S1 1000 ticks later at 2998
  const auto out = run(m, s, 3200, [](int t) { return t < 1499 ? kBelow : kAbove; });
  EXPECT_EQ(first_tick(out, RoleState::kS2), 499);
  EXPECT_EQ(first_tick(out, RoleState::kS3), 1499);
  EXPECT_EQ(first_tick(out, RoleState::kS4), 1998);
  EXPECT_EQ(first_tick(out, RoleState::kS1, 0, 1998), 2998);
  EXPECT_EQ(at(out, 3199).state[0], RoleState::kS1);
}

// 4 ticks below then 1 between, repeated: exactly 400 of every 500 (80%), and
// 9 of 10 gives exactly 450 (90%); neither is "more than"
TEST(RoleExchange, ExactlyTheFractionDoesNotHandOver) {
  const RoleModel mod = fixed_model(GameVariant::kModified);
  RolePolicyState s = initial_role_state(mod);
  auto out = run(mod, s, 5000, [](int t) { return t % 5 == 4 ? kBetween : kBelow; });
  EXPECT_EQ(first_tick(out, RoleState::kS2), -1);
  EXPECT_DOUBLE_EQ(at(out, 4999).fraction_below[0], 0.8);

  const RoleModel orig = fixed_model(GameVariant::kOriginal);
  s = initial_role_state(orig);
  out = run(orig, s, 5000, [](int t) { return t % 10 == 9 ? kBetween : kBelow; });
  EXPECT_EQ(first_tick(out, RoleState::kS2), -1);
  // 19 of 20 (95%) passes at the first full window
  s = initial_role_state(orig);
  out = run(orig, s, 5000, [](int t) { return t % 20 == 19 ? kBetween : kBelow; });
  EXPECT_EQ(first_tick(out, RoleState::kS2), 499);
}

TEST(RoleExchange, NoExchangeBeforeTheWindowIsFull) {
  const RoleModel m = fixed_model(GameVariant::kModified);
  RolePolicyState s = initial_role_state(m);
  const auto out = run(m, s, 600, [](int) { return Eigen::Vector2d{0.0, 0.0}; });
  EXPECT_EQ(first_tick(out, RoleState::kS2), 499);
  EXPECT_DOUBLE_EQ(at(out, 498).fraction_below[0], 499.0 / 500.0);
}

// forces during the ramp are not counted and the window restarts in S3: with
// force above from the tick after S2 starts, S4 waits for a full fresh window
TEST(RoleExchange, WindowRestartsWhenTheRampEnds) {
  const RoleModel m = fixed_model(GameVariant::kModified);
  RolePolicyState s = initial_role_state(m);
  const auto out = run(m, s, 3200, [](int t) { return t <= 499 ? kBelow : kAbove; });
  EXPECT_EQ(first_tick(out, RoleState::kS2), 499);
  EXPECT_EQ(first_tick(out, RoleState::kS3), 1249);
  EXPECT_EQ(first_tick(out, RoleState::kS4), 1249 + 499);
  EXPECT_EQ(first_tick(out, RoleState::kS1, 0, 1748), 1748 + 750);
  // above in S1 is no reason to change
  EXPECT_EQ(at(out, 3199).state[0], RoleState::kS1);
}

TEST(RoleExchange, ModifiedRampIsLinearContinuousAndSumsToHalf) {
  const RoleModel m = fixed_model(GameVariant::kModified);
  RolePolicyState s = initial_role_state(m);
  const auto out = run(m, s, 3500, [](int t) {
    if (t < 600) return kBetween;
    return t < 2000 ? kBelow : kAbove;
  });
  const double increment = 0.4 / 750.0;
  for (int t = 0; t < 3500; ++t) {
    const Stiffness& k = at(out, t).stiffness;
    EXPECT_NEAR(k.k_hn_N_per_u.x() + k.k_cn_N_per_u.x(), 0.5, 1e-12) << t;
    EXPECT_GE(k.k_hn_N_per_u.x(), 0.05 - 1e-12);
    EXPECT_LE(k.k_hn_N_per_u.x(), 0.45 + 1e-12);
    EXPECT_EQ(k.k_hn_N_per_u.x(), k.k_hn_N_per_u.y());
    if (t == 0) continue;
    const double step = k.k_hn_N_per_u.x() - at(out, t - 1).stiffness.k_hn_N_per_u.x();
    EXPECT_LE(std::abs(step), increment + 1e-12) << t;
  }
  // S2 began at 1000: after j+1 = 375 increments K_HN is half way
  EXPECT_NEAR(at(out, 1374).stiffness.k_hn_N_per_u.x(), 0.25, 1e-12);
  EXPECT_NEAR(at(out, 1000).stiffness.k_hn_N_per_u.x(), 0.45 - increment, 1e-12);
  EXPECT_DOUBLE_EQ(at(out, 999).stiffness.k_hn_N_per_u.x(), 0.45);
  EXPECT_DOUBLE_EQ(at(out, 1750).stiffness.k_hn_N_per_u.x(), 0.05);
  // in S4 (from 2400) the ramp runs back
  EXPECT_NEAR(at(out, 2400 + 374).stiffness.k_cn_N_per_u.x(), 0.25, 1e-12);
}

TEST(RoleExchange, OriginalRampKeepsKhnAndMovesKcnInRange) {
  const RoleModel m = fixed_model(GameVariant::kOriginal);
  RolePolicyState s = initial_role_state(m);
  const auto out = run(m, s, 3200, [](int t) { return t < 1499 ? kBelow : kAbove; });
  const double increment = 0.06 / 1000.0;
  for (int t = 1; t < 3200; ++t) {
    const Stiffness& k = at(out, t).stiffness;
    EXPECT_DOUBLE_EQ(k.k_hn_N_per_u.x(), 0.09);
    EXPECT_GE(k.k_cn_N_per_u.x(), 0.03 - 1e-12);
    EXPECT_LE(k.k_cn_N_per_u.x(), 0.09 + 1e-12);
    const double step = k.k_cn_N_per_u.x() - at(out, t - 1).stiffness.k_cn_N_per_u.x();
    EXPECT_LE(std::abs(step), increment + 1e-12) << t;
  }
  EXPECT_NEAR(at(out, 499 + 499).stiffness.k_cn_N_per_u.x(), 0.06, 1e-12);
}

TEST(RoleExchange, ControlLevelsFollowTheRampSmoothly) {
  const RoleModel m = fixed_model(GameVariant::kModified);
  RolePolicyState s = initial_role_state(m);
  const auto out = run(m, s, 3200, [](int t) { return t <= 499 ? kBelow : kAbove; });
  EXPECT_DOUBLE_EQ(at(out, 0).robot_icon_level, 0.05 / 0.5);
  EXPECT_NEAR(at(out, 1300).robot_icon_level, 0.45 / 0.5, 1e-12);
  for (int t = 1; t < 3200; ++t) {
    const RoleOutput& o = at(out, t);
    EXPECT_NEAR(o.robot_icon_level + o.human_icon_level, 1.0, 1e-12);
    EXPECT_NEAR(o.robot_level.x(), o.stiffness.k_cn_N_per_u.x() / 0.5, 1e-12);
    const double step = o.robot_icon_level - at(out, t - 1).robot_icon_level;
    EXPECT_LE(std::abs(step), 0.8 / 750.0 + 1e-12) << t;
  }
}

// a stationary force of known statistics: |F| uniform on [0.6, 1.8] in a random
// direction, mean 1.2 and sigma 1.2 / sqrt(12) = 0.346; the estimator starts
// off (1.0, 0.1) but not so far that a quarter of the samples below tau_L
// could hand control over
TEST(RoleExchange, AdaptiveThresholdsConvergeToMeanPlusMinusSigma) {
  RoleParams p = role_params(GameVariant::kModified, GuidanceCondition::kRoleExchange);
  p.seed_mean_N = 1.0;
  p.seed_sigma_N = 0.1;
  const RoleModel m = compile_role_model(p);
  RolePolicyState s = initial_role_state(m);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> magnitude(0.6, 1.8);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  RoleOutput o;
  // ten time constants: the seed's weight is e^-10
  for (int t = 0; t < 300000; ++t) {
    const double r = magnitude(rng);
    const double a = angle(rng);
    o = role_step(m, s, RoleInput{{r * std::cos(a), r * std::sin(a)}});
    ASSERT_EQ(o.state[0], RoleState::kS1) << t;
  }
  const double sigma = 1.2 / std::sqrt(12.0);
  EXPECT_NEAR(o.tau_low_N.x(), 1.2 - sigma, 0.01);
  EXPECT_NEAR(o.tau_high_N.x(), 1.2 + sigma, 0.01);
  EXPECT_EQ(o.tau_low_N.x(), o.tau_low_N.y());
}

TEST(RoleExchange, AdaptiveThresholdsStartAtTheSeedAndFreezeOutsideS1) {
  RoleParams p = role_params(GameVariant::kModified, GuidanceCondition::kVisuoHapticCues);
  p.seed_mean_N = 1.0;
  p.seed_sigma_N = 0.5;
  const RoleModel m = compile_role_model(p);
  RolePolicyState s = initial_role_state(m);
  // the first comparison uses the seed: 0.49 is below tau_L = 0.5
  const auto out = run(m, s, 2600, [](int t) { return Eigen::Vector2d{t < 499 ? 0.1 : 1.0, 0.0}; });
  EXPECT_NEAR(at(out, 0).tau_low_N.x(), 0.5, 1e-3);
  EXPECT_NEAR(at(out, 0).tau_high_N.x(), 1.5, 1e-3);
  // the 0.1 N samples of S1 pulled the mean down a little
  EXPECT_LT(at(out, 498).tau_low_N.x() + at(out, 498).tau_high_N.x(), 2.0);
  ASSERT_EQ(first_tick(out, RoleState::kS2), 499);
  ASSERT_EQ(first_tick(out, RoleState::kS3), 1249);
  for (int t = 500; t < 2600; ++t) {
    EXPECT_EQ(at(out, t).tau_low_N.x(), at(out, 499).tau_low_N.x()) << t;
    EXPECT_EQ(at(out, t).tau_high_N.x(), at(out, 499).tau_high_N.x()) << t;
  }
}

TEST(RoleExchange, AdaptingEverywhereFollowsTheForceWhileTheRobotLeads) {
  RoleParams p = role_params(GameVariant::kModified, GuidanceCondition::kRoleExchange);
  p.adapt_only_in_s1 = false;
  const RoleModel m = compile_role_model(p);
  RolePolicyState s = initial_role_state(m);
  const auto out = run(m, s, 2600, [](int t) { return Eigen::Vector2d{t < 499 ? 0.1 : 1.0, 0.0}; });
  ASSERT_EQ(first_tick(out, RoleState::kS3), 1249);
  EXPECT_NE(at(out, 2599).tau_low_N.x(), at(out, 499).tau_low_N.x());
}

TEST(RoleExchange, ConstantConditionsHoldStiffnessAndState) {
  struct Case {
    GameVariant v;
    GuidanceCondition c;
    double k_hn, k_cn;
    RoleState st;
  };
  const std::vector<Case> cases = {
      {GameVariant::kOriginal, GuidanceCondition::kNoGuidance, 0.09, 0.0, RoleState::kS1},
      {GameVariant::kOriginal, GuidanceCondition::kEqualControl, 0.09, 0.09, RoleState::kS3},
      {GameVariant::kModified, GuidanceCondition::kEqualControl, 0.25, 0.25, RoleState::kS3},
      {GameVariant::kModified, GuidanceCondition::kNoGuidance, 0.45, 0.0, RoleState::kS1},
  };
  for (const Case& c : cases) {
    const RoleModel m = compile_role_model(role_params(c.v, c.c));
    RolePolicyState s = initial_role_state(m);
    const auto out = run(m, s, 3000, [](int t) { return t < 1500 ? kBelow : kAbove; });
    for (const RoleOutput& o : out) {
      ASSERT_EQ(o.state[0], c.st);
      ASSERT_EQ(o.state[1], c.st);
      ASSERT_FALSE(o.event[0].changed);
      ASSERT_DOUBLE_EQ(o.stiffness.k_hn_N_per_u.x(), c.k_hn);
      ASSERT_DOUBLE_EQ(o.stiffness.k_cn_N_per_u.y(), c.k_cn);
      ASSERT_DOUBLE_EQ(o.robot_icon_level, c.k_cn / (c.k_hn + c.k_cn));
    }
  }
}

TEST(RoleExchange, ThesisStiffnessTables) {
  const RoleParams re1 = role_params(GameVariant::kOriginal, GuidanceCondition::kRoleExchange);
  EXPECT_DOUBLE_EQ(re1.human_end.k_hn_N_per_u, 0.09);
  EXPECT_DOUBLE_EQ(re1.human_end.k_cn_N_per_u, 0.03);
  EXPECT_DOUBLE_EQ(re1.robot_end.k_cn_N_per_u, 0.09);
  EXPECT_EQ(re1.layout, FsmLayout::kPerAxis);
  const RoleParams vhc = role_params(GameVariant::kModified, GuidanceCondition::kVisuoHapticCues);
  EXPECT_DOUBLE_EQ(vhc.human_end.k_hn_N_per_u, 0.45);
  EXPECT_DOUBLE_EQ(vhc.robot_end.k_hn_N_per_u, 0.05);
  EXPECT_EQ(vhc.layout, FsmLayout::kNorm);
  EXPECT_EQ(vhc.thresholds, ThresholdMode::kAdaptive);
  const RoleModel m = compile_role_model(vhc);
  EXPECT_EQ(m.window_ticks, 500);
  EXPECT_EQ(m.required_ticks, 401);
  EXPECT_EQ(m.transition_ticks, 750);
  EXPECT_EQ(compile_role_model(re1).required_ticks, 451);
  EXPECT_EQ(compile_role_model(re1).transition_ticks, 1000);
  EXPECT_THROW(role_params(GameVariant::kOriginal, GuidanceCondition::kVisuoHapticCues),
               std::invalid_argument);
}

TEST(RoleExchange, NonFiniteForceIsCountedAndNeverTriggers) {
  const RoleModel m = fixed_model(GameVariant::kModified);
  RolePolicyState s = initial_role_state(m);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto out = run(m, s, 1000, [nan](int) { return Eigen::Vector2d{nan, 0.0}; });
  EXPECT_EQ(s.bad_numbers, 1000);
  EXPECT_EQ(first_tick(out, RoleState::kS2), -1);
  EXPECT_TRUE(at(out, 999).stiffness.k_hn_N_per_u.allFinite());
  EXPECT_DOUBLE_EQ(at(out, 999).fraction_below[0], 0.0);
}

void expect_rejected(const RoleParams& p, const std::string& field) {
  try {
    compile_role_model(p);
    ADD_FAILURE() << "accepted bad " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(RoleExchange, BadParamsAreRejectedAtLoadNamingTheField) {
  const RoleParams good = role_params(GameVariant::kModified, GuidanceCondition::kRoleExchange);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  RoleParams p = good;
  p.window_s = -0.5;
  expect_rejected(p, "window_s");
  p = good;
  p.window_s = 3.0;  // 3000 ticks > 2048
  expect_rejected(p, "window_s");
  p = good;
  p.window_s = nan;
  expect_rejected(p, "window_s");
  p = good;
  p.window_fraction = 1.0;
  expect_rejected(p, "window_fraction");
  p = good;
  p.transition_s = 0.0;
  expect_rejected(p, "transition_s");
  p = good;
  fix_thresholds(p, 2.0, 1.0);
  expect_rejected(p, "tau_low_N");
  p = good;
  fix_thresholds(p, 0.5, nan);
  expect_rejected(p, "tau_high_N");
  p = good;
  p.seed_sigma_N = -1.0;
  expect_rejected(p, "seed_sigma_N");
  p = good;
  p.adapt_time_constant_s = nan;
  expect_rejected(p, "adapt_time_constant_s");
  p = good;
  p.human_end.k_hn_N_per_u = -0.1;
  expect_rejected(p, "human_end.k_hn_N_per_u");
  p = good;
  p.robot_end = {0.0, 0.0};
  expect_rejected(p, "robot_end");
  EXPECT_NO_THROW(compile_role_model(good));
}

TEST(Cues, OnlyVhcHasCues) {
  EXPECT_TRUE(condition_has_cues(GuidanceCondition::kVisuoHapticCues));
  EXPECT_FALSE(condition_has_cues(GuidanceCondition::kRoleExchange));
  EXPECT_FALSE(condition_has_cues(GuidanceCondition::kEqualControl));
}

}  // namespace
}  // namespace hb::haptics
