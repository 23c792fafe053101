#include "haptics/arm_model.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace hb::haptics {
namespace {

constexpr double kDt_s = 0.001;

// the force of a minimum-jerk filter after each tick of a unit step
std::vector<double> step_response(double time_to_go_s, int ticks) {
  ShapedForce s;
  std::vector<double> out;
  for (int i = 0; i < ticks; ++i) {
    shape_force(s, {1.0, 0.0}, time_to_go_s, kDt_s);
    out.push_back(s.force_N.x());
  }
  return out;
}

// the bound follows_at keeps: at its shortest time to go the filter settles
// on the step; at 5 ticks, below the stability limit of about 6.2, it blows up
TEST(ArmModel, TheShortestTimeToGoAllowedStillSettlesAndAShorterOneDiverges) {
  const std::vector<double> at_bound = step_response(kMinTimeToGoTicks * kDt_s, 1000);
  EXPECT_NEAR(at_bound.back(), 1.0, 1e-6);
  const std::vector<double> below = step_response(5.0 * kDt_s, 1000);
  EXPECT_FALSE(std::abs(below.back()) < 1e3);
  ArmParams p;
  EXPECT_TRUE(follows_at(p, kDt_s));
  p.fall_time_s = 7.9 * kDt_s;
  EXPECT_FALSE(follows_at(p, kDt_s));
  p.fall_time_s = std::nan("");
  EXPECT_FALSE(follows_at(p, kDt_s));
}

TEST(ArmModel, AStepOfIntentIsFollowedWithABellShapedRate) {
  const double t = 0.3;
  const std::vector<double> f = step_response(t, 1000);
  // half way at 0.585 T, within a tick or two
  int half = 0;
  while (f[static_cast<std::size_t>(half)] < 0.5) ++half;
  EXPECT_NEAR(half * kDt_s, 0.585 * t, 0.003);
  // the rate starts at zero, rises to one peak and falls back: bell-shaped
  std::vector<double> rate(f.size());
  for (std::size_t i = 1; i < f.size(); ++i) rate[i] = (f[i] - f[i - 1]) / kDt_s;
  EXPECT_LT(rate[1], 0.01);  // N/s, against a peak of 4.5 N/s
  std::size_t peak = 1;
  for (std::size_t i = 1; i < rate.size(); ++i) peak = rate[i] > rate[peak] ? i : peak;
  EXPECT_NEAR(static_cast<double>(peak) * kDt_s, 0.51 * t, 0.01);
  for (std::size_t i = 2; i <= peak; ++i) EXPECT_GE(rate[i], rate[i - 1]);
  const auto settled = static_cast<std::size_t>(0.9 * t / kDt_s);
  for (std::size_t i = peak + 1; i < settled; ++i) EXPECT_LE(rate[i], rate[i - 1]);
  // it settles on the goal with under 2% overshoot
  double most = 0.0;
  for (const double v : f) most = std::max(most, v);
  EXPECT_GT(most, 1.0);
  EXPECT_LT(most, 1.02);
  EXPECT_NEAR(f.back(), 1.0, 1e-3);
}

TEST(ArmModel, AForceLetGoOfFallsFasterThanItRose) {
  ArmParams p;
  ArmState s = arm_at_rest({0.0, 0.0});
  for (int i = 0; i < 1000; ++i) shape_voluntary(p, s, {2.0, 0.0}, kDt_s);
  ASSERT_NEAR(s.voluntary.force_N.x(), 2.0, 1e-3);
  int fall = 0;
  while (s.voluntary.force_N.x() > 1.0) shape_voluntary(p, s, {0.0, 0.0}, kDt_s), ++fall;
  EXPECT_NEAR(fall * kDt_s, 0.585 * p.fall_time_s, 0.002);
}

TEST(ArmModel, PushingASpringTheFingertipSitsBehindTheHandByTheForceOverItsStiffness) {
  ArmParams p;
  ArmState s = arm_at_rest({0.0, 0.0});
  const double k_N_per_u = 0.25;  // a device spring toward the origin
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector2d device = -k_N_per_u * s.grip_u;
    arm_step(p, s, {2.0, 0.0}, device, kDt_s);
  }
  // at rest: the spring holds 2 N, the pad is pressed by 2 N
  EXPECT_NEAR(s.grip_u.x(), 2.0 / k_N_per_u, 1e-3);
  const double pad_m = (s.hand_u.x() - s.grip_u.x()) * p.m_per_u;
  EXPECT_NEAR(pad_m, 2.0 / p.grip_stiffness_N_per_m, 1e-6);
  EXPECT_NEAR(s.hand_velocity_u_per_s.norm(), 0.0, 1e-6);
}

TEST(ArmModel, TheFingertipGivesWayToAForceBeforeTheArmDoes) {
  ArmParams p;
  ArmState s = arm_at_rest({0.0, 0.0});
  for (int i = 0; i < 20; ++i) arm_step(p, s, {0.0, 0.0}, {-3.0, 0.0}, kDt_s);
  EXPECT_LT(s.grip_u.x(), 0.0);
  EXPECT_LT(s.hand_u.x(), 0.0);
  EXPECT_GT(std::abs(s.grip_u.x()), 2.0 * std::abs(s.hand_u.x()));
}

TEST(ArmModel, AStiffSmallFingertipOnAStiffSpringStaysBounded) {
  ArmParams p;
  p.grip_stiffness_N_per_m = 400.0;
  p.grip_mass_kg = 0.003;
  p.grip_damping_Ns_per_m = 1.0;
  ArmState s = arm_at_rest({10.0, 0.0});
  double most = 0.0;
  for (int i = 0; i < 10000; ++i) {
    // the modified game's stiffest HIP spring, 0.45 N/u (180 N/m), a tick late
    const Eigen::Vector2d device = -0.45 * s.grip_u;
    arm_step(p, s, {0.0, 0.0}, device, kDt_s);
    most = std::max(most, s.grip_u.norm());
  }
  EXPECT_LE(most, 10.0 + 1e-9);
  EXPECT_LT(s.grip_u.norm(), 0.1);
}

}  // namespace
}  // namespace hb::haptics
