// The measures on constructed trajectories with answers known in closed form
// (docs/measures.md).

#include "game/measures.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "haptics/role_exchange.h"

namespace hb::game {
namespace {

constexpr double kDt_s = 0.001;

// two targets 10 u apart on the x axis, one square pit, one target's via points
MeasuresParams two_targets() {
  MeasuresParams p;
  p.dt_s = kDt_s;
  p.targets = 2;
  p.target_centre_u[0] = {0.0, 0.0};
  p.target_centre_u[1] = {10.0, 0.0};
  p.pits = 1;
  p.pit_corner_count[0] = 4;
  p.pit_corners_u[0] = {Eigen::Vector2d{20, 20}, {24, 20}, {24, 24}, {20, 24}};
  p.via_points = 1;
  p.via_entrance_u[0] = {-10.0, 0.0};
  p.region_reach_u = 3.0;
  return p;
}

Sample at(int tick, Eigen::Vector2d ball_u, int collected, int target) {
  Sample s;
  s.t_s = tick * kDt_s;
  s.ball_u = ball_u;
  s.path_point_u = ball_u;
  s.game.trial = 1;
  s.game.collected = collected;
  s.game.target = target;
  s.stiffness.k_hn_N_per_u = {0.25, 0.25};
  return s;
}

Event trial_end(double completion_s, int faults = 0) {
  Event e;
  e.type = EventType::kTrialEnd;
  e.trial = 1;
  e.completion_time_s = completion_s;
  e.count = faults;
  return e;
}

// the ball at a constant offset d from the segment from target 0 to 1,
// going from its start to its end in n ticks, after one tick at target 0
TrialMeasures along_segment(double d_u, int n) {
  TrialMeasurer m(two_targets());
  m.add_sample(at(0, {0.0, d_u}, 0, 0));
  for (int k = 0; k <= n; ++k) {
    m.add_sample(at(k + 1, {10.0 * k / n, d_u}, 1, 1));
  }
  const Sample last = at(n + 2, {10.0, d_u}, 2, -1);
  m.add_sample(last);
  EXPECT_TRUE(m.add_event(trial_end(1.0), last));
  return m.last();
}

TEST(Measures, BallOnTheIdealSegmentHasZeroDeviationAndItae) {
  const TrialMeasures t = along_segment(0.0, 1000);
  EXPECT_EQ(t.segments, 1);
  EXPECT_EQ(t.path_deviation_u2, 0.0);
  EXPECT_EQ(t.itae_u_s2, 0.0);
  EXPECT_NEAR(t.path_length_u, 10.0, 1e-9);
}

TEST(Measures, ConstantOffsetGivesAreaDTimesLAndItaeOfTheRectangleRule) {
  const double d = 2.0;
  const int n = 1000;
  const TrialMeasures t = along_segment(d, n);
  // area d * L
  EXPECT_NEAR(t.path_deviation_u2, d * 10.0, 1e-9);
  // sum over ticks k = 0..n of (k dt) d dt: d dt^2 n (n + 1) / 2 (1.001; the
  // integral d T^2 / 2 with T = 1 s is 1)
  EXPECT_NEAR(t.itae_u_s2, d * kDt_s * kDt_s * n * (n + 1) / 2.0, 1e-9);
  // t since the trial's start: one tick later for every term
  EXPECT_NEAR(t.itae_trial_time_u_s2, d * kDt_s * kDt_s * (n + 1) * (n + 2) / 2.0, 1e-9);
}

TEST(Measures, StripAreaSplitsIntoTwoTrianglesWhereTheBallCrosses) {
  EXPECT_DOUBLE_EQ(strip_area_u2(0.0, 1.0, 2.0, -1.0), 1.0);
  EXPECT_DOUBLE_EQ(strip_area_u2(0.0, 1.0, 2.0, 3.0), 4.0);
  EXPECT_DOUBLE_EQ(strip_area_u2(2.0, -1.0, 0.0, -3.0), 4.0);
  EXPECT_DOUBLE_EQ(strip_area_u2(0.0, 3.0, 4.0, -1.0), 0.5 * 4.0 * 10.0 / 4.0);
}

// F_HIP (1, 0) N and F_CIP (-0.5, 0) N held; HIP moves 0.01 u a tick, the
// ball 0.005 u, CIP stays: n intervals over n + 1 samples
TrialMeasures known_forces(int n) {
  TrialMeasurer m(two_targets());
  Sample s;
  for (int k = 0; k <= n; ++k) {
    s = at(k, {0.005 * k, 0.0}, 0, 0);
    s.hip_u = {0.01 * k, 0.0};
    s.f_hip_N = {1.0, 0.0};
    s.f_cip_N = {-0.5, 0.0};
    m.add_sample(s);
  }
  m.add_event(trial_end(0.5, 2), s);
  return m.last();
}

TEST(Measures, KnownForceAndDisplacementGiveKnownEnergyWorkAndEfficiency) {
  const int n = 100;
  const TrialMeasures t = known_forces(n);
  EXPECT_NEAR(t.e_h_N_u, 1.0, 1e-12);
  EXPECT_EQ(t.e_c_N_u, 0.0);
  EXPECT_NEAR(t.w_h_N_u, 0.5, 1e-12);
  EXPECT_NEAR(t.w_c_N_u, 0.25, 1e-12);
  EXPECT_NEAR(t.w_total_N_u, 0.25, 1e-12);
  EXPECT_NEAR(t.eta_h, 0.5, 1e-12);
  EXPECT_EQ(t.eta_c, 0.0);  // no energy consumed: 0 by choice
  EXPECT_NEAR(t.eta_total, 0.25, 1e-12);
  EXPECT_NEAR(t.e_h_per_s_N_u_per_s, 2.0, 1e-12);
  EXPECT_NEAR(t.w_total_per_s_N_u_per_s, 0.5, 1e-12);
  EXPECT_EQ(t.faults, 2);
  EXPECT_DOUBLE_EQ(t.faults_per_s, 4.0);
  EXPECT_DOUBLE_EQ(t.completion_time_s, 0.5);
  // W = sum 1/2 K x^2 dt with x = F / K: 1/2 * 1 / 0.25 = 2 N u a second
  EXPECT_NEAR(t.spring_energy_N_u_s, 2.0 * (n + 1) * kDt_s, 1e-12);
  // the forces oppose on every tick; the cancelling part is 0.5 N
  EXPECT_NEAR(t.disagreement_time_s, (n + 1) * kDt_s, 1e-12);
  EXPECT_NEAR(t.disagreement_impulse_N_s, 0.5 * (n + 1) * kDt_s, 1e-12);
  EXPECT_DOUBLE_EQ(t.felt_force_mean_N, 1.0);
  EXPECT_DOUBLE_EQ(t.felt_force_max_N, 1.0);
  EXPECT_DOUBLE_EQ(t.felt_force_p95_N, 1.0);
}

TEST(Measures, FeltForcePercentileIsTheNearestRankWithinOneBin) {
  TrialMeasurer m(two_targets());
  Sample s;
  // 1 mN .. 1000 mN, one tick each: the 950th is 0.950 N
  for (int k = 1; k <= 1000; ++k) {
    s = at(k, {0.0, 0.0}, 0, 0);
    s.f_hip_N = {0.0, 0.001 * k};
    m.add_sample(s);
  }
  m.add_event(trial_end(1.0), s);
  EXPECT_NEAR(m.last().felt_force_p95_N, 0.950, kFeltForceBin_N + 1e-12);
  EXPECT_GE(m.last().felt_force_p95_N, 0.950 - 1e-12);
  EXPECT_NEAR(m.last().felt_force_mean_N, 0.5005, 1e-12);
  EXPECT_DOUBLE_EQ(m.last().felt_force_max_N, 1.0);
}

// target 0's pit region: within 3 u of the line from its entrance (-10, 0)
// to the target (0, 0); entering while the target is not done, exiting after
TEST(Measures, PlacesArePitsThenTheRegionOfATargetEnteredOrLeft) {
  const MeasuresParams p = two_targets();
  std::array<TargetState, kMaxTargets> targets{};
  targets[0] = TargetState::kCurrent;
  EXPECT_EQ(place_of(p, {22.0, 22.0}, targets).place, Place::kInPit);
  EXPECT_EQ(place_of(p, {22.0, 22.0}, targets).index, 0);
  EXPECT_EQ(place_of(p, {-5.0, 2.9}, targets).place, Place::kAtEntrance);
  EXPECT_EQ(place_of(p, {-5.0, 2.9}, targets).index, 0);
  EXPECT_EQ(place_of(p, {-12.9, 0.0}, targets).place, Place::kAtEntrance);
  EXPECT_EQ(place_of(p, {-5.0, 3.1}, targets).place, Place::kOutside);
  EXPECT_EQ(place_of(p, {-13.1, 0.0}, targets).place, Place::kOutside);
  EXPECT_EQ(place_of(p, {19.9, 22.0}, targets).place, Place::kOutside);
  // the same places once the target is done: on the way out
  targets[0] = TargetState::kDone;
  EXPECT_EQ(place_of(p, {-5.0, 2.9}, targets).place, Place::kAtExit);
  EXPECT_EQ(place_of(p, {-12.9, 0.0}, targets).place, Place::kAtExit);
  EXPECT_EQ(place_of(p, {-5.0, 3.1}, targets).place, Place::kOutside);
}

TEST(Measures, ExchangesAreCountedByInitiatorWithWhereTheyHappened) {
  TrialMeasurer m(two_targets());
  Sample s = at(0, {22.0, 21.0}, 0, 0);
  m.add_sample(s);
  Event e;
  e.type = EventType::kRoleExchange;
  e.initiator = static_cast<int>(haptics::RoleInitiator::kHumanTakeover);
  m.add_event(e, s);
  // target 0 collected, the ball on its way out of target 0's corridor
  s = at(1, {-9.0, 1.0}, 1, 1);
  s.game.targets[0] = TargetState::kDone;
  m.add_sample(s);
  e.initiator = static_cast<int>(haptics::RoleInitiator::kHumanHandover);
  m.add_event(e, s);
  m.add_event(trial_end(1.0), s);
  const TrialMeasures& t = m.last();
  EXPECT_EQ(t.role_exchanges, 2);
  EXPECT_EQ(t.exchanges_human_takeover, 1);
  EXPECT_EQ(t.exchanges_human_handover, 1);
  EXPECT_EQ(t.control_points_by_place[0][static_cast<std::size_t>(Place::kInPit)], 1);
  EXPECT_EQ(t.control_points_by_place[1][static_cast<std::size_t>(Place::kAtExit)], 1);
  ASSERT_EQ(t.control_point_count, 2);
  EXPECT_TRUE(t.control_points[0].took);
  EXPECT_FALSE(t.control_points[1].took);
  EXPECT_DOUBLE_EQ(t.control_points[1].t_s, kDt_s);
}

TEST(Measures, AClosedTrialStartsTheNextFromZero) {
  TrialMeasurer m(two_targets());
  Sample s = at(0, {0.0, 0.0}, 0, 0);
  s.f_hip_N = {3.0, 4.0};
  m.add_sample(s);
  m.add_event(trial_end(1.0), s);
  EXPECT_DOUBLE_EQ(m.last().felt_force_max_N, 5.0);
  s = at(1, {0.0, 0.0}, 0, 0);
  m.add_sample(s);
  m.add_event(trial_end(1.0), s);
  EXPECT_EQ(m.last().felt_force_max_N, 0.0);
  EXPECT_EQ(m.last().felt_force_p95_N, 0.0);
}

// the pit of two_targets() is the square [20, 24] x [20, 24]; a ball whose
// centre is in it is in the pit, as the game's rules would have it
TrialMeasures pass_by(const std::vector<Eigen::Vector2d>& path) {
  TrialMeasurer m(two_targets());
  for (std::size_t k = 0; k < path.size(); ++k) {
    Sample s = at(static_cast<int>(k), path[k], 0, 0);
    const bool in =
        path[k].x() >= 20.0 && path[k].x() <= 24.0 && path[k].y() >= 20.0 && path[k].y() <= 24.0;
    s.game.in_pit = in ? 0 : -1;
    m.add_sample(s);
  }
  const Sample last = at(static_cast<int>(path.size()), path.back(), 0, 0);
  m.add_event(trial_end(1.0), last);
  return m.last();
}

TEST(Measures, PitClearanceIsTheLeastDistanceFromTheCentreToAPitEdge) {
  // along z = 18 under the pit's lower edge, then round its corner (24, 24)
  std::vector<Eigen::Vector2d> path;
  for (int k = 0; k <= 100; ++k) path.emplace_back(10.0 + 0.2 * k, 18.0);
  EXPECT_NEAR(pass_by(path).pit_clearance_min_u, 2.0, 1e-12);
  path.clear();
  for (int k = 0; k <= 100; ++k) path.emplace_back(30.0 - 0.04 * k, 30.0 - 0.04 * k);
  EXPECT_NEAR(pass_by(path).pit_clearance_min_u, 2.0 * std::sqrt(2.0), 1e-12);
  // far from the pit first, so that the pit is skipped for a while
  path.clear();
  for (int k = 0; k <= 100; ++k) path.emplace_back(-30.0 + 0.5 * k, 19.5);
  EXPECT_NEAR(pass_by(path).pit_clearance_min_u, 0.5, 1e-12);
}

TEST(Measures, PitClearanceOfAFallIsItsLastTickOutside) {
  // from 2 u below the pit into its middle, 0.01 u a tick, then back out to
  // 1 u below it
  std::vector<Eigen::Vector2d> path;
  for (int k = 0; k <= 400; ++k) path.emplace_back(22.0, 18.0 + 0.01 * k);
  for (int k = 0; k <= 300; ++k) path.emplace_back(22.0, 22.0 - 0.01 * k);
  const double clearance = pass_by(path).pit_clearance_min_u;
  EXPECT_GE(clearance, 0.0);
  EXPECT_LE(clearance, 0.01 + 1e-9);
}

TEST(Measures, PitClearanceLeavesOutTheTicksInAPit) {
  // 1 u below the pit, then in it 0.2 u inside its edge
  const TrialMeasures t = pass_by({{22.0, 19.0}, {22.0, 20.2}, {22.0, 20.2}});
  EXPECT_NEAR(t.pit_clearance_min_u, 1.0, 1e-12);
}

TEST(Measures, PitClearanceIsNaNWithoutPitsAndStartsAfreshEachTrial) {
  MeasuresParams p = two_targets();
  p.pits = 0;
  TrialMeasurer none(p);
  none.add_sample(at(0, {21.0, 21.0}, 0, 0));
  none.add_event(trial_end(1.0), at(1, {21.0, 21.0}, 0, 0));
  EXPECT_TRUE(std::isnan(none.last().pit_clearance_min_u));
  TrialMeasurer m(two_targets());
  m.add_sample(at(0, {22.0, 19.0}, 0, 0));
  m.add_event(trial_end(1.0), at(1, {22.0, 19.0}, 0, 0));
  EXPECT_NEAR(m.last().pit_clearance_min_u, 1.0, 1e-12);
  m.add_sample(at(2, {22.0, 15.0}, 0, 0));
  m.add_event(trial_end(1.0), at(3, {22.0, 15.0}, 0, 0));
  EXPECT_NEAR(m.last().pit_clearance_min_u, 5.0, 1e-12);
}

}  // namespace
}  // namespace hb::game
