#include "haptics/force_statistics.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "game/role_tables.h"
#include "haptics/role_exchange.h"

namespace hb::haptics {
namespace {

// the thesis's tables per game and condition are the game's (game/role_tables.h)
using game::GuidanceCondition;
using game::role_params;
using GameVariant = game::GameVersion;

TEST(ForceStatistics, RunningMomentsOfAKnownSequence) {
  RunningMoments m;
  for (double v : {1.0, 2.0, 3.0, 4.0, 5.0}) moments_add(m, v);
  EXPECT_EQ(m.count, 5);
  EXPECT_DOUBLE_EQ(m.mean_N, 3.0);
  // population deviation: sqrt((4 + 1 + 0 + 1 + 4) / 5)
  EXPECT_DOUBLE_EQ(moments_sigma_N(m), std::sqrt(2.0));
}

TEST(ForceStatistics, CalibrationUsesMagnitudesPerAxisAndTheNorm) {
  ForceCalibration c;
  const std::vector<double> x = {1.0, -2.0, 3.0, -4.0, 5.0};
  for (double v : x) calibration_add(c, {v, -2.0});
  calibration_add(c, {std::numeric_limits<double>::quiet_NaN(), 0.0});
  EXPECT_EQ(c.bad_samples, 1);
  EXPECT_EQ(c.abs_x.count, 5);
  EXPECT_DOUBLE_EQ(c.abs_x.mean_N, 3.0);
  EXPECT_DOUBLE_EQ(moments_sigma_N(c.abs_x), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(c.abs_z.mean_N, 2.0);
  EXPECT_DOUBLE_EQ(moments_sigma_N(c.abs_z), 0.0);
  double norm_mean = 0.0;
  for (double v : x) norm_mean += std::hypot(v, 2.0) / 5.0;
  EXPECT_NEAR(c.norm.mean_N, norm_mean, 1e-12);
}

TEST(ForceStatistics, CalibrationFixesPerAxisThresholdsOfExperimentOne) {
  ForceCalibration c;
  for (double v : {1.0, 2.0, 3.0, 4.0, 5.0}) calibration_add(c, {v, 0.5 * v});
  const RoleModel m =
      compile_role_model(role_params(GameVariant::kOriginal, GuidanceCondition::kRoleExchange));
  RolePolicyState s = initial_role_state(m);
  s.channel[0].state = RoleState::kS3;
  const CalibrationResult r = apply_calibration(m, s, c);
  EXPECT_TRUE(r.applied);
  // the thresholds live in the state, the block restarts in S1
  EXPECT_EQ(s.channel[0].state, RoleState::kS1);
  EXPECT_DOUBLE_EQ(s.channel[0].fixed.low_N, 3.0 - std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(s.channel[0].fixed.high_N, 3.0 + std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(s.channel[1].fixed.low_N, 1.5 - 0.5 * std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(s.channel[1].fixed.high_N, 1.5 + 0.5 * std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(r.tau_low_N.y(), 1.5 - 0.5 * std::sqrt(2.0));
  // and the compiled params are untouched
  EXPECT_DOUBLE_EQ(m.params.tau_low_N.x(), 0.5);
}

TEST(ForceStatistics, CalibrationKeepsTheThesisFormulaUnclamped) {
  // sigma > mu: tau_L = mu - sigma < 0 (L316), not clamped to 0 (docs/roles.md)
  ForceCalibration c;
  for (double v : {0.0, 0.0, 0.0, 9.0}) calibration_add(c, {v, v});
  const RoleModel m =
      compile_role_model(role_params(GameVariant::kOriginal, GuidanceCondition::kRoleExchange));
  RolePolicyState s = initial_role_state(m);
  const CalibrationResult r = apply_calibration(m, s, c);
  EXPECT_DOUBLE_EQ(r.tau_low_N.x(), 2.25 - std::sqrt(15.1875));
  EXPECT_LT(s.channel[0].fixed.low_N, 0.0);
}

TEST(ForceStatistics, CalibrationWithoutSamplesKeepsTheThresholdsInForce) {
  ForceCalibration first;
  for (double v : {1.0, 2.0, 3.0}) calibration_add(first, {v, v});
  ForceCalibration empty;
  calibration_add(empty, {std::numeric_limits<double>::quiet_NaN(), 0.0});
  for (GuidanceCondition g : {GuidanceCondition::kRoleExchange}) {
    for (GameVariant v : {GameVariant::kOriginal, GameVariant::kModified}) {
      const RoleModel m = compile_role_model(role_params(v, g));
      RolePolicyState s = initial_role_state(m);
      const CalibrationResult a = apply_calibration(m, s, first);
      const CalibrationResult b = apply_calibration(m, s, empty);
      EXPECT_TRUE(a.applied);
      EXPECT_FALSE(b.applied);
      EXPECT_EQ(a.tau_low_N, b.tau_low_N);
      EXPECT_EQ(a.tau_high_N, b.tau_high_N);
    }
  }
}

TEST(ForceStatistics, PracticeGameSeedsTheAdaptiveEstimator) {
  ForceCalibration c;
  for (double v : {1.0, 2.0, 3.0, 4.0, 5.0}) calibration_add(c, {0.0, v});
  const RoleModel m =
      compile_role_model(role_params(GameVariant::kModified, GuidanceCondition::kVisuoHapticCues));
  RolePolicyState s = initial_role_state(m);
  const CalibrationResult r = apply_calibration(m, s, c);
  EXPECT_EQ(m.params.thresholds, ThresholdMode::kAdaptive);
  EXPECT_DOUBLE_EQ(s.channel[0].moments.mean_N, 3.0);
  EXPECT_DOUBLE_EQ(s.channel[0].moments.variance_N2, 2.0);
  EXPECT_DOUBLE_EQ(r.tau_low_N.x(), 3.0 - std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(r.tau_high_N.x(), 3.0 + std::sqrt(2.0));
}

TEST(ForceStatistics, ForgettingAlphaFromTheTimeConstant) {
  const double expected = 1.0 - std::exp(-0.001 / 30.0);
  EXPECT_NEAR(forgetting_alpha(30.0, 0.001), expected, 1e-12 * expected);
  EXPECT_THROW(forgetting_alpha(0.0, 0.001), std::invalid_argument);
  EXPECT_THROW(forgetting_alpha(std::nan(""), 0.001), std::invalid_argument);
  EXPECT_THROW(forgetting_alpha(30.0, -0.001), std::invalid_argument);
}

TEST(ForceStatistics, ForgettingMeanIsTheExponentiallyWeightedSum) {
  const double a = 0.1;
  ForgettingMoments m = forgetting_seed(2.0, 0.5);
  const std::vector<double> xs = {1.0, 4.0, -1.0, 0.5, 3.0};
  for (double x : xs) forgetting_add(m, a, x);
  // seed weight (1-a)^n, sample k weight a (1-a)^(n-1-k)
  const auto n = static_cast<double>(xs.size());
  double expected = std::pow(1.0 - a, n) * 2.0;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    expected += a * std::pow(1.0 - a, n - 1.0 - static_cast<double>(k)) * xs[k];
  }
  EXPECT_NEAR(m.mean_N, expected, 1e-12);
}

TEST(ForceStatistics, ForgettingSettlesOnAConstantForce) {
  ForgettingMoments m = forgetting_seed(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) forgetting_add(m, 0.01, 2.5);
  const ForceThresholds th = forgetting_thresholds(m);
  EXPECT_NEAR(m.mean_N, 2.5, 1e-6);
  EXPECT_NEAR(th.low_N, 2.5, 1e-3);
  EXPECT_NEAR(th.high_N, 2.5, 1e-3);
}

}  // namespace
}  // namespace hb::haptics
