#include "haptics/path_planner.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "haptics/segment.h"

namespace hb::haptics {
namespace {

constexpr double kBallRadius_u = 4.0;  // the original game (Table A.1)
const Eigen::Vector2d kHalf{20.0, 20.0};

PlanInput input(const std::vector<Obstacle>& obstacles, int goal) {
  return {kHalf, kBallRadius_u, std::span(obstacles.data(), obstacles.size()), goal};
}

struct Roll {
  int steps = -1;                // to touch the target; -1: never
  double closest_other_u = 1e9;  // the smallest gap to another cylinder
  double x_at_crossing_u = 0.0;  // where the ball last crossed the line z = crossing_z_u
};

// a ball that rolls 0.05 u a step toward the planner's aim, as a careful
// hand would steer it
Roll roll_to_target(PathPlanner& planner, const std::vector<Obstacle>& obstacles, int goal,
                    Eigen::Vector2d ball, double crossing_z_u = 0.0) {
  Roll roll;
  const Obstacle& g = obstacles[static_cast<std::size_t>(goal)];
  for (int step = 0; step < 20000; ++step) {
    if ((ball - g.centre_u).norm() <= g.radius_u + kBallRadius_u + 0.05) {
      roll.steps = step;
      return roll;
    }
    const Eigen::Vector2d to = planner.aim(ball, 16.0) - ball;
    if (to.norm() < 1e-9) return roll;
    const Eigen::Vector2d next = ball + 0.05 * to.normalized();
    if ((ball.y() - crossing_z_u) * (next.y() - crossing_z_u) <= 0.0) {
      roll.x_at_crossing_u = next.x();
    }
    ball = next;
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      if (static_cast<int>(i) == goal) continue;
      const double gap = (ball - obstacles[i].centre_u).norm() - obstacles[i].radius_u;
      roll.closest_other_u = std::min(roll.closest_other_u, gap - kBallRadius_u);
    }
  }
  return roll;
}

TEST(PathPlanner, AimsStraightAtATargetInPlainSight) {
  const std::vector<Obstacle> obstacles{{{10.0, 10.0}, 2.0}, {{-12.0, 8.0}, 2.0}};
  PathPlanner planner;
  planner.plan(input(obstacles, 0));
  ASSERT_TRUE(planner.planned());
  EXPECT_EQ(planner.aim({0.0, 0.0}, 16.0), obstacles[0].centre_u);
}

TEST(PathPlanner, LeadsRoundACylinderThatWallsOffTheDirectWay) {
  // seed 1's original layout, where the simulated player once got stuck: the
  // ball against the left wall, leaning on target 0 and heading for target 6
  // below it; between target 0 and the wall there are 2.2 u, less than the
  // ball's diameter, so the way is round the right of it
  const std::vector<Obstacle> obstacles{{{-11.8, -1.2}, 2.0}, {{-14.0, -12.3}, 2.0}};
  PathPlanner planner;
  planner.plan(input(obstacles, 1));
  const Eigen::Vector2d ball{-16.0, 3.1};
  EXPECT_TRUE(planner.reachable(ball));
  const Roll roll = roll_to_target(planner, obstacles, 1, ball, -1.2);
  EXPECT_GT(roll.steps, 0);
  EXPECT_GT(roll.x_at_crossing_u, -11.8 + 6.0);  // passed right of the blocker
  // it starts leaning on the blocker (6.01 u apart) and never presses into it
  EXPECT_GE(roll.closest_other_u, 0.0);
}

TEST(PathPlanner, FindsTheWayOutOfAPocket) {
  // three cylinders and the right wall form a pocket whose ways out, beside
  // the cylinder in front, are 4.1 u wider than the ball (the route keeps
  // 1.5 u from each cylinder)
  const std::vector<Obstacle> obstacles{
      {{15.0, -8.0}, 2.0}, {{1.0, 0.0}, 2.0}, {{15.0, 8.0}, 2.0}, {{-12.0, 0.0}, 2.0}};
  PathPlanner planner;
  planner.plan(input(obstacles, 3));
  const Eigen::Vector2d ball{16.0, 0.0};
  ASSERT_TRUE(planner.reachable(ball));
  const Roll roll = roll_to_target(planner, obstacles, 3, ball);
  EXPECT_GT(roll.steps, 0);
  EXPECT_GT(roll.closest_other_u, 0.2);  // never touched a cylinder on the way
}

// a random original layout (seed 4) with narrow gaps: cylinders 1 and 5
// leave 8.66 u, 4 and 5 7.90 u, so the pocket right of 5 opens only between
// 1 and 5, and the grid at kSqueezeClearance_u has no cell in that gap
const std::vector<Obstacle> kSeed4{{{-8.717, 7.363}, 2.0},  {{14.912, -8.191}, 2.0},
                                   {{3.580, -13.682}, 2.0}, {{-11.676, -4.078}, 2.0},
                                   {{14.330, 13.243}, 2.0}, {{8.622, 2.801}, 2.0},
                                   {{0.662, 14.420}, 2.0},  {{-7.928, -14.752}, 2.0}};

// whether a ball rolled straight from p to aim touches a cylinder other than
// the goal, or comes nearer one it already leans on
bool rolls_into_a_cylinder(const std::vector<Obstacle>& obstacles, int goal,
                           const Eigen::Vector2d& p, const Eigen::Vector2d& aim) {
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (static_cast<int>(i) == goal) continue;
    const Obstacle& o = obstacles[i];
    const double contact = std::min(o.radius_u + kBallRadius_u, (p - o.centre_u).norm());
    if (segment_distance(p, aim, o.centre_u) < contact - 1e-6) return true;
  }
  return false;
}

TEST(PathPlanner, TakesABallInAPocketOutByAWayItCanRollStraight) {
  // the ball leans on cylinder 5 inside the pocket; the nearest routed cell
  // lies past cylinder 1, where a straight roll presses the ball into 5 and
  // it stays (a stalled route); a routed cell it can roll to leads it out
  PlanInput in = input(kSeed4, 0);
  in.clearance_u = kSqueezeClearance_u;
  PathPlanner planner;
  planner.plan(in);
  const Eigen::Vector2d ball{12.782, -1.523};
  ASSERT_TRUE(planner.reachable(ball));
  const Eigen::Vector2d aim = planner.aim(ball, 16.0);
  EXPECT_FALSE(rolls_into_a_cylinder(kSeed4, 0, ball, aim)) << aim.transpose();
  EXPECT_GT((aim - ball).norm(), 1.0);
}

TEST(PathPlanner, ChoosesAgainWhenAPushWithinTheCellHidesTheAim) {
  // the aim chosen where the ball entered its cell; a push within the same
  // cell puts cylinder 1 between the ball and that aim
  PlanInput in = input(kSeed4, 0);
  in.clearance_u = kSqueezeClearance_u;
  PathPlanner planner;
  planner.plan(in);
  const Eigen::Vector2d entered{13.4193, -2.0704}, pushed{13.4904, -2.3618};
  const Eigen::Vector2d first = planner.aim(entered, 16.0);
  ASSERT_FALSE(rolls_into_a_cylinder(kSeed4, 0, entered, first));
  ASSERT_TRUE(rolls_into_a_cylinder(kSeed4, 0, pushed, first));
  EXPECT_FALSE(rolls_into_a_cylinder(kSeed4, 0, pushed, planner.aim(pushed, 16.0)));
}

TEST(PathPlanner, NeverAimsAtTheCellUnderABallFarFromTheTarget) {
  // balls leaning on every cylinder or up to 1.5 u off it, at both rooms:
  // the aim leads on, at least one cell down the route
  const double cell_u = 2.0 * (kHalf.x() - kBallRadius_u) / kPlanCells;
  for (const double clearance : {1.5, kSqueezeClearance_u}) {
    for (int goal = 0; goal < static_cast<int>(kSeed4.size()); ++goal) {
      PlanInput in = input(kSeed4, goal);
      in.clearance_u = clearance;
      PathPlanner planner;
      planner.plan(in);
      const Eigen::Vector2d target = kSeed4[static_cast<std::size_t>(goal)].centre_u;
      for (const Obstacle& o : kSeed4) {
        for (double off = 0.0; off <= 1.5; off += 0.25) {
          for (double a = 0.0; a < 2.0 * std::numbers::pi; a += 0.01) {
            const Eigen::Vector2d ball = o.centre_u + (o.radius_u + kBallRadius_u + off) *
                                                          Eigen::Vector2d(std::cos(a), std::sin(a));
            if (ball.cwiseAbs().maxCoeff() > kHalf.x() - kBallRadius_u) continue;
            if ((ball - target).norm() < 8.0 || !planner.reachable(ball)) continue;
            const Eigen::Vector2d aim = planner.aim(ball, 16.0);
            EXPECT_GT((aim - ball).norm(), 0.5 * cell_u) << goal << " " << ball.transpose();
          }
        }
      }
    }
  }
}

TEST(PathPlanner, KnowsAWalledInTargetIsOutOfReach) {
  // the target in the corner, two cylinders closing the corner off
  const std::vector<Obstacle> obstacles{
      {{15.0, 15.0}, 2.0}, {{15.0, 5.0}, 2.0}, {{5.0, 15.0}, 2.0}, {{8.0, 8.0}, 2.0}};
  PathPlanner planner;
  planner.plan(input(obstacles, 0));
  EXPECT_FALSE(planner.reachable({0.0, 0.0}));
  planner.plan(input(obstacles, 1));
  EXPECT_TRUE(planner.reachable({0.0, 0.0}));
}

TEST(PathPlanner, WithoutATargetNothingIsPlanned) {
  const std::vector<Obstacle> obstacles{{{10.0, 10.0}, 2.0}};
  PathPlanner planner;
  planner.plan(input(obstacles, 3));
  EXPECT_FALSE(planner.planned());
  EXPECT_FALSE(planner.reachable({0.0, 0.0}));
  EXPECT_EQ(planner.aim({1.0, 2.0}, 16.0), Eigen::Vector2d(1.0, 2.0));
}

}  // namespace
}  // namespace hb::haptics
