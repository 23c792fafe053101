#include "game/rules.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "game/input_error.h"
#include "haptics/polygon.h"

namespace hb::game {
namespace {

Level four_targets() {
  Level l;
  l.version = GameVersion::kModified;
  for (const Eigen::Vector2d& c : {Eigen::Vector2d(20, 0), Eigen::Vector2d(0, 20),
                                   Eigen::Vector2d(-20, 0), Eigen::Vector2d(0, -20)}) {
    l.cylinders.push_back({c, 2.5, true});
    l.via_points.push_back({c * 0.5, c, c * 0.4});
  }
  return l;
}

// the model a run of the level builds its rules from
ModelParams model_of(const Level& level) {
  ModelParams m = default_params(level.version);
  apply_level(level, m);
  return m;
}

// the message after a trial of `now_s` that followed one of `previous_s`
Message message_after(double previous_s, double now_s) {
  Level level = four_targets();
  RulesParams p = make_rules_params(level, model_of(level), 0, 1);
  RulesState s;
  s.previous_completion_s = previous_s;
  s.trial_start_s = 0.0;
  s.started = true;
  s.order_pos = 3;
  s.targets[static_cast<std::size_t>(current_target(p, s))] = TargetState::kCurrent;
  s.countdown_ticks = 1;
  physics::BoardParams bp;
  bp.cylinders = level.cylinders;
  bp.ball_start_u = p.targets[static_cast<std::size_t>(current_target(p, s))].centre_u;
  physics::Board board(bp);
  const RulesOutput out = rules_step(p, s, board, now_s);
  for (int i = 0; i < out.event_count; ++i) {
    if (out.events[static_cast<std::size_t>(i)].type == EventType::kMessage) {
      return out.events[static_cast<std::size_t>(i)].message;
    }
  }
  ADD_FAILURE() << "no message";
  return Message::kNone;
}

TEST(Rules, MessageFollowsTheCompletionTimeRule) {
  EXPECT_EQ(message_after(-1.0, 50.0), Message::kGoodJob);         // first trial
  EXPECT_EQ(message_after(50.0, 50.0), Message::kYouCanDoBetter);  // not better
  EXPECT_EQ(message_after(50.0, 60.0), Message::kYouCanDoBetter);
  EXPECT_EQ(message_after(50.0, 46.0), Message::kGoodJob);     // 8% faster
  EXPECT_EQ(message_after(50.0, 44.0), Message::kMuchBetter);  // 12% faster
  EXPECT_EQ(message_after(50.0, 37.0), Message::kExcellent);   // 26% faster
}

TEST(Rules, CountdownLastsTenCountsOfTheConfiguredLength) {
  RulesParams p = make_rules_params(four_targets(), model_of(four_targets()), 1, 1);
  p.count_s = 0.3;
  derive_rules_constants(p);
  EXPECT_EQ(p.count_ticks, 300);
  RulesState s;
  s.countdown_ticks = 10 * p.count_ticks;
  EXPECT_EQ(countdown_counts_left(p, s), 10);
  s.countdown_ticks = 9 * p.count_ticks + 1;
  EXPECT_EQ(countdown_counts_left(p, s), 10);
  s.countdown_ticks = 9 * p.count_ticks;
  EXPECT_EQ(countdown_counts_left(p, s), 9);
  s.countdown_ticks = 1;
  EXPECT_EQ(countdown_counts_left(p, s), 1);
  p.count_s = 0.0;
  EXPECT_THROW(derive_rules_constants(p), std::invalid_argument);
}

// the controller's path point after one rules step with the ball at `ball`
struct PathProbe {
  Level level;
  RulesParams params;
  RulesState state;
  Eigen::Vector2d point(const Eigen::Vector2d& ball) {
    physics::BoardParams bp;
    bp.width_u = level.width_u;
    bp.depth_u = level.depth_u;
    bp.ball_radius_u = level.ball_radius_u;
    bp.cylinders = level.cylinders;
    bp.ball_start_u = ball;
    physics::Board board(bp);
    return rules_step(params, state, board, 0.0).path_point_u;
  }
};

PathProbe probe(Level level) {
  PathProbe p{level, make_rules_params(level, model_of(level), 0, 1), {}};
  return p;
}

TEST(ControllerPath, OriginalGameGoesRoundACylinderInTheWay) {
  // the original board; target 0 below, cylinder 1 straight between it and
  // the ball, closer to the left edge than the ball's diameter
  Level l;
  l.version = GameVersion::kOriginal;
  l.width_u = l.depth_u = 40.0;
  l.ball_radius_u = 4.0;
  l.cylinders = {{{-14.0, -12.3}, 2.0, false}, {{-11.8, -1.2}, 2.0, false}};
  l.orders = {{0, 1}};
  PathProbe pr = probe(l);
  const Eigen::Vector2d ball{-12.0, 8.5};
  const Eigen::Vector2d aim = pr.point(ball);
  EXPECT_NE(aim, l.cylinders[0].centre_u);
  // the straight way from the ball to the path point passes the blocker
  const Eigen::Vector2d c = l.cylinders[1].centre_u, d = aim - ball;
  const double t = std::clamp((c - ball).dot(d) / d.squaredNorm(), 0.0, 1.0);
  EXPECT_GT((ball + t * d - c).norm(), 2.0 + 4.0) << aim.transpose();
  // with nothing in the way the path point is the target itself
  EXPECT_EQ(pr.point({-6.0, -8.0}), l.cylinders[0].centre_u);
}

TEST(ControllerPath, ModifiedGameEntersTheCorridorOnlyByItsEntrance) {
  PathProbe pr = probe(four_targets());
  pr.point({0.0, 0.0});  // starts the first trial
  const int t = current_target(pr.params, pr.state);
  const ViaPoints& v = pr.params.via_points[static_cast<std::size_t>(t)];
  const Eigen::Vector2d axis = (v.target_u - v.entrance_u).normalized();
  const Eigen::Vector2d side{-axis.y(), axis.x()};
  // nearer the target than the entrance is, but 5 u beside the corridor's
  // axis (as a ball just out of a pit beside it): round by the entrance
  const Eigen::Vector2d beside = v.entrance_u + 3.0 * axis + 5.0 * side;
  ASSERT_LT((beside - v.target_u).norm(), (v.entrance_u - v.target_u).norm());
  EXPECT_EQ(pr.point(beside), v.entrance_u);
  // in the corridor, on its axis: on to the target
  EXPECT_EQ(pr.point(v.entrance_u + 3.0 * axis), v.target_u);
}

TEST(ControllerPath, ModifiedGameLeavesByTheExitUnlessTheBallIsAlreadyOut) {
  PathProbe pr = probe(four_targets());
  pr.point({0.0, 0.0});  // starts the first trial
  const int next = current_target(pr.params, pr.state);
  const int left = (next + 1) % 4;  // as if this one had just been collected
  const ViaPoints& v = pr.params.via_points[static_cast<std::size_t>(left)];
  // in the corridor, between the target and the exit: out by the exit
  pr.state.via_stage = 2;
  pr.state.exit_of = left;
  EXPECT_EQ(pr.point(0.5 * (v.target_u + v.exit_u)), v.exit_u);
  // farther from the collected target than the exit is: out already, so on
  // to the next target's entrance
  pr.state.via_stage = 2;
  const Eigen::Vector2d out =
      v.exit_u + 4.0 * (v.exit_u - v.target_u).normalized() + Eigen::Vector2d(4.0, -4.0);
  ASSERT_GT((out - v.target_u).norm(), (v.exit_u - v.target_u).norm());
  EXPECT_EQ(pr.point(out), pr.params.via_points[static_cast<std::size_t>(next)].entrance_u);
}

TEST(TargetOrder, EachBlockStartsOnceAtEveryTargetAndAlternatesDirection) {
  const Level level = four_targets();
  std::vector<int> firsts;
  for (int trial = 0; trial < 4; ++trial) {
    const std::vector<int> o = trial_order(level, trial, 7);
    ASSERT_EQ(o.size(), 4u);
    firsts.push_back(o[0]);
    // a rotation of 0,1,2,3, reversed on odd trials
    const int step = trial % 2 == 0 ? 1 : 3;
    for (std::size_t i = 1; i < 4; ++i) EXPECT_EQ(o[i], (o[i - 1] + step) % 4) << trial;
  }
  std::sort(firsts.begin(), firsts.end());
  EXPECT_EQ(firsts, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(trial_order(level, 2, 7), trial_order(level, 2, 7));  // seeded
}

TEST(TargetOrder, DifferentSeedsGiveDifferentSessions) {
  const Level level = four_targets();
  int differing = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    differing += trial_order(level, 0, seed) != trial_order(level, 0, seed + 100) ? 1 : 0;
  }
  EXPECT_GT(differing, 3);
}

TEST(Rules, APitsBoxHoldsThePitSoABallOutOfTheBoxIsOutOfThePit) {
  Level level = four_targets();
  Pit pit;
  pit.polygon_u = {
      {16.617, -11.6673}, {33.5876, -28.6378}, {37.8302, -24.3952}, {20.8597, -7.4246}};
  level.pits = {pit};
  const RulesParams p = make_rules_params(level, model_of(level), 1, 1);
  ASSERT_EQ(p.pit_boxes.size(), 1u);
  const PitBox& box = p.pit_boxes[0];
  EXPECT_NEAR(box.low_u.x(), 16.617, 1e-8);
  EXPECT_NEAR(box.high_u.y(), -7.4246, 1e-8);
  int inside = 0;
  for (double x = 10.0; x <= 45.0; x += 0.1) {
    for (double z = -35.0; z <= 0.0; z += 0.1) {
      const Eigen::Vector2d q{x, z};
      const bool in_box =
          (q.array() >= box.low_u.array()).all() && (q.array() <= box.high_u.array()).all();
      const bool in_pit = haptics::inside_polygon(pit.polygon_u, q);
      if (in_pit) ++inside;
      EXPECT_TRUE(in_box || !in_pit) << x << ", " << z;
    }
  }
  EXPECT_GT(inside, 1000);
}

TEST(Polygon, InsideTest) {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  EXPECT_TRUE(haptics::inside_polygon(square, {2, 2}));
  EXPECT_FALSE(haptics::inside_polygon(square, {5, 2}));
  EXPECT_FALSE(haptics::inside_polygon(square, {2, -0.1}));
  const std::vector<Eigen::Vector2d> tilted = {{0, 0}, {10, 10}, {8, 12}, {-2, 2}};
  EXPECT_TRUE(haptics::inside_polygon(tilted, {4, 5}));
  EXPECT_FALSE(haptics::inside_polygon(tilted, {6, 2}));
}

}  // namespace
}  // namespace hb::game
