// The behaviour the thesis describes, checked on the whole servo step with
// the default parameters (docs/model.md derives them).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "game/app/batch_runner.h"
#include "game/condition.h"
#include "haptics/scripted_stylus.h"

namespace hb::game {
namespace {

using namespace hb::game::app;

haptics::ScriptedStylus relaxed_hand(const ModelParams& p, Eigen::Vector2d start_u = {0, 0}) {
  return {{haptics::ScriptMode::kForce, {{0.0, {0.0, 0.0}}}}, p.hand, p.negotiation.dt_s, start_u};
}

// the model under equal control of its version; the role model holds the
// stiffness (a config's stiffness.* in `p` reaches it)
ServoParams under_equal_control(const ModelParams& p) {
  ConditionChoices ec;
  ec.condition = GuidanceCondition::kEqualControl;
  return {p, {}, make_condition(ec, p)};
}

// distance of p from the segment a-b
double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double w = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + w * ab - p).norm();
}

TEST(ModelBehaviour, UnderEqualControlTheBallFollowsThePath) {
  ModelParams p = default_params(GameVersion::kModified);
  p.path_points_u = {{25, 0}, {25, -25}, {-25, -25}};
  // one ball radius (the default is two): the corners are cut by less
  p.path.reach_radius_u = p.board.ball_radius_u;
  const ServoParams sp = under_equal_control(p);
  ServoState state(sp);
  auto hand = relaxed_hand(p);
  // the polyline the ball should follow: start, then the path points
  const Eigen::Vector2d corners[] = {{0, 0}, {25, 0}, {25, -25}, {-25, -25}};
  double worst_u = 0.0;
  for (int tick = 0; tick < 45000; ++tick) {
    const Sample s = play_tick(sp, state, {&hand, nullptr}).sample;
    double d = 1e9;
    for (int i = 0; i < 3; ++i)
      d = std::min(d, distance_to_segment(s.ball_u, corners[i], corners[i + 1]));
    worst_u = std::max(worst_u, d);
  }
  EXPECT_EQ(state.path.reached, 2u);  // reached (25,0) and (25,-25), heading on
  EXPECT_LT((state.board.ball().position_u - corners[3]).norm(), 2.0);
  // cutting corners costs a little; the ball never strays far from the path
  EXPECT_LT(worst_u, 2.0);
}

TEST(ModelBehaviour, ForcesFeltStayWithinTheDeviceRangeInOrdinaryPlay) {
  for (const GameVersion v : {GameVersion::kOriginal, GameVersion::kModified}) {
    ModelParams p = default_params(v);
    p.path_points_u = {{15, 15}, {-15, 15}};
    const ServoParams sp = under_equal_control(p);
    ServoState state(sp);
    // a hand that pushes toward the controller's goal and then against it
    haptics::ScriptedStylus hand({haptics::ScriptMode::kForce,
                                  {{0.0, {0.0, 0.0}},
                                   {1.0, {2.0, 2.0}},
                                   {4.0, {2.0, 2.0}},
                                   {5.0, {-2.0, 0.0}},
                                   {9.0, {-2.0, 0.0}},
                                   {10.0, {0.0, 0.0}}}},
                                 p.hand, p.negotiation.dt_s, {0, 0});
    const RunStats stats = run_batch(sp, state, {&hand, nullptr}, {20000, false}, {});
    EXPECT_LE(stats.max_render_force_N, 4.0) << to_string(v);
    EXPECT_GT(stats.max_render_force_N, 0.5) << to_string(v);  // they are felt
  }
}

// seconds for the ball to go from x = -28 to x = +28 when the hand pushes
// with a steady 2 N and the controller does not help (NG)
double crossing_time_s(GameVersion v) {
  ModelParams p = default_params(v);
  const double start = -p.board.width_u / 2.0 + p.board.ball_radius_u + 1.0;
  p.board.ball_start_u = {start, 0.0};
  p.stiffness.k_cn_N_per_u = Eigen::Vector2d(0.0, 0.0);
  const ServoParams sp = under_equal_control(p);
  ServoState state(sp);
  haptics::ScriptedStylus hand({haptics::ScriptMode::kForce, {{0.0, {2.0, 0.0}}}}, p.hand,
                               p.negotiation.dt_s, p.board.ball_start_u);
  for (int tick = 0; tick < 120000; ++tick) {
    const Sample s = play_tick(sp, state, {&hand, nullptr}).sample;
    if (s.ball_u.x() >= -start) return s.t_s;
  }
  return 1e9;
}

TEST(ModelBehaviour, TheBallCrossesTheBoardInSeconds) {
  EXPECT_LT(crossing_time_s(GameVersion::kOriginal), 15.0);
  EXPECT_GT(crossing_time_s(GameVersion::kOriginal), 1.0);
  EXPECT_LT(crossing_time_s(GameVersion::kModified), 30.0);
  EXPECT_GT(crossing_time_s(GameVersion::kModified), 2.0);
}

TEST(ModelBehaviour, RelaxedHandConvergesToNip) {
  ModelParams p = default_params(GameVersion::kModified);
  const ServoParams sp = under_equal_control(p);
  ServoState state(sp);
  auto hand = relaxed_hand(p, {12.0, -6.0});
  Sample s;
  for (int tick = 0; tick < 10000; ++tick) s = play_tick(sp, state, {&hand, nullptr}).sample;
  EXPECT_LT((s.hip_u - s.nip_u).norm(), 0.05);
}

TEST(ModelBehaviour, TiltExplainsTheBallsAccelerationInTheOpen) {
  ModelParams p = default_params(GameVersion::kModified);
  p.path_points_u = {{20, 10}};
  const ServoParams sp = under_equal_control(p);
  ServoState state(sp);
  auto hand = relaxed_hand(p);
  for (int tick = 0; tick < 3000; ++tick) {
    const Sample s = play_tick(sp, state, {&hand, nullptr}).sample;
    if (tick < 100 || std::abs(s.tilt_rad.y()) >= p.tilt.max_tilt_rad) continue;
    // m a + d v is the force gravity must give along the tilted board
    const physics::BallState& b = state.board.ball();
    const double need_x = p.board.ball_mass_kg * b.acceleration_u_per_s2.x() +
                          p.negotiation.d_on_Ns_per_u * s.ball_velocity_u_per_s.x();
    const double weight = p.board.ball_mass_kg * p.tilt.gravity_m_per_s2;
    ASSERT_NEAR(std::tan(-s.tilt_rad.y()) * weight, need_x, 2e-3) << "t=" << s.t_s;
  }
}

}  // namespace
}  // namespace hb::game
