#include "game/player/simulated_player.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

namespace hb::game::player {
namespace {

constexpr double kDt_s = 0.001;
constexpr double kMPerU = 0.0025;

// a square pit from (10, -3) to (20, 3), entrance on its left edge
ViewPit square_pit() {
  ViewPit p;
  p.corners_u = {Eigen::Vector2d{10.0, 3.0}, Eigen::Vector2d{10.0, -3.0},
                 Eigen::Vector2d{20.0, -3.0}, Eigen::Vector2d{20.0, 3.0}};
  p.corner_count = 4;
  p.entrance_edge = 0;
  p.entrance_u = {10.0, 0.0};
  p.escape_u = {7.0, 0.0};
  return p;
}

GameView open_view(const Eigen::Vector2d& ball, const Eigen::Vector2d& target) {
  GameView v;
  v.has_target = true;
  v.countdown_game = true;
  v.ball_u = ball;
  v.target_u = target;
  v.entrance_u = target;
  v.exit_u = target;
  v.leave_by_u = target;
  return v;
}

// in target (24, -24)'s corridor of a game that exchanges roles, explained
GameView corridor_view(const Eigen::Vector2d& ball) {
  GameView v = open_view(ball, {24.0, -24.0});
  v.via_stage = 1;
  v.roles_exchange = true;
  v.roles_explained = true;
  return v;
}

// n ticks of the player against a rigid world: the ball stays put and the
// device renders a spring from the HIP back to `anchor`
Eigen::Vector2d run(SimulatedPlayer& player, const GameView& view, int n,
                    const Eigen::Vector2d& anchor, double k_N_per_u) {
  Eigen::Vector2d hip{0.0, 0.0};
  for (int t = 0; t < n; ++t) {
    player.observe(view);
    hip = player.read_position_u(t);
    const Eigen::Vector2d f = k_N_per_u * (anchor - hip);
    player.write_force_N({f.x(), 0.0, f.y()});
  }
  return hip;
}

TEST(Personas, SubjectsOfOnePersonaDifferAndStayInTheirRanges) {
  for (const Persona persona : kAllPersonas) {
    const PersonaDistribution& d = persona_distribution(persona);
    const PlayerParams a = draw_subject(persona, 1);
    const PlayerParams b = draw_subject(persona, 2);
    EXPECT_NE(a.visual_delay_s, b.visual_delay_s) << to_string(persona);
    for (const PlayerParams& p : {a, b}) {
      EXPECT_GE(p.visual_delay_s, d.visual_delay_s.lo);
      EXPECT_LE(p.visual_delay_s, d.visual_delay_s.hi);
      EXPECT_GE(p.max_force_N, d.max_force_N.lo);
      EXPECT_LE(p.max_force_N, d.max_force_N.hi);
      EXPECT_LT(p.max_force_N, 4.0);  // thesis L222: the 0-4 N range
    }
  }
}

TEST(Personas, TheSameSeedGivesTheSameSubjectAndNamesRoundTrip) {
  const PlayerParams a = draw_subject(Persona::kExpert, 7);
  const PlayerParams b = draw_subject(Persona::kExpert, 7);
  EXPECT_EQ(a.play_seed, b.play_seed);
  EXPECT_EQ(a.kp_N_per_u, b.kp_N_per_u);
  for (const Persona p : kAllPersonas) EXPECT_EQ(parse_persona(to_string(p)), p);
  EXPECT_FALSE(parse_persona("genius").has_value());
}

TEST(Personas, TheUnawareNeverUsesTheMechanismAndTheDominantRarelyYields) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    EXPECT_FALSE(draw_subject(Persona::kUnaware, seed).aware_unexplained);
    EXPECT_LT(draw_subject(Persona::kDominant, seed).handover_probability,
              draw_subject(Persona::kSubmissive, seed).handover_probability);
  }
}

TEST(SimulatedPlayer, PitDistanceIsSignedAndPointsOut) {
  const ViewPit pit = square_pit();
  Eigen::Vector2d dir;
  EXPECT_NEAR(pit_distance_u(pit, {8.0, 0.0}, dir), 2.0, 1e-12);
  EXPECT_NEAR(dir.x(), -1.0, 1e-12);
  EXPECT_NEAR(pit_distance_u(pit, {15.0, 2.0}, dir), -1.0, 1e-12);
  EXPECT_NEAR(dir.y(), 1.0, 1e-12);
}

// the modified level's first pit, a thin diagonal one, corners counter-clockwise
ViewPit diagonal_pit() {
  ViewPit p;
  p.corners_u = {Eigen::Vector2d{16.617, -11.6673}, Eigen::Vector2d{33.5876, -28.6378},
                 Eigen::Vector2d{37.8302, -24.3952}, Eigen::Vector2d{20.8597, -7.4246}};
  p.corner_count = 4;
  return p;
}

TEST(SimulatedPlayer, APitIsBeyondTheMarginOnlyWhereItIsFartherThanTheMargin) {
  ViewPit clockwise = diagonal_pit();
  std::reverse(clockwise.corners_u.begin(), clockwise.corners_u.end());
  int beyond = 0;
  int near = 0;
  for (const ViewPit& pit : {square_pit(), diagonal_pit(), clockwise}) {
    const PitBound bound = pit_bound(pit);
    ASSERT_EQ(bound.lines, 4);
    for (const double margin : {-1.0, 0.0, 0.5, 2.0}) {
      for (double x = 0.0; x <= 45.0; x += 0.25) {
        for (double z = -35.0; z <= 10.0; z += 0.25) {
          Eigen::Vector2d dir;
          const double d = pit_distance_u(pit, {x, z}, dir);
          if (beyond_pit(bound, {x, z}, margin)) {
            ++beyond;
            EXPECT_GT(d, margin) << x << ", " << z;
          } else if (d > margin + 0.5) {
            ++near;  // near a corner: measured, though farther than the margin
          }
        }
      }
    }
  }
  EXPECT_GT(beyond, 10000);
  EXPECT_GT(near, 0);
  // straight out of an edge the bound is the distance itself
  const PitBound square = pit_bound(square_pit());
  EXPECT_TRUE(beyond_pit(square, {15.0, 5.01}, 2.0));
  EXPECT_FALSE(beyond_pit(square, {15.0, 4.99}, 2.0));
}

TEST(SimulatedPlayer, APitThatIsNotConvexHasNoBoundAndIsAlwaysMeasured) {
  ViewPit bowtie = square_pit();
  std::swap(bowtie.corners_u[2], bowtie.corners_u[3]);
  const PitBound bound = pit_bound(bowtie);
  EXPECT_EQ(bound.lines, 0);
  EXPECT_FALSE(beyond_pit(bound, {100.0, 100.0}, 0.0));
}

TEST(SimulatedPlayer, AimsAtTheViaPointOfTheStageAndTheEscapeInAPit) {
  const PlayerParams p = draw_subject(Persona::kExpert, 1);
  GameView v = open_view({0.0, 0.0}, {24.0, -24.0});
  v.entrance_u = {12.7, -12.7};
  v.leave_by_u = {10.6, -10.6};
  EXPECT_EQ(perceive(p, v).aim_u, v.entrance_u);
  EXPECT_EQ(perceive(p, v).zone, PlayZone::kOpen);
  v.via_stage = 1;
  EXPECT_EQ(perceive(p, v).aim_u, v.target_u);
  EXPECT_EQ(perceive(p, v).zone, PlayZone::kHandover);
  v.via_stage = 2;
  EXPECT_EQ(perceive(p, v).aim_u, v.leave_by_u);
  v.pit_count = 1;
  v.pits[0] = square_pit();
  v.in_pit = 0;
  EXPECT_EQ(perceive(p, v).aim_u, v.pits[0].escape_u);
  EXPECT_EQ(perceive(p, v).zone, PlayZone::kPit);
}

TEST(SimulatedPlayer, PushesTowardTheTargetWithinItsMaximumForce) {
  const PlayerParams p = draw_subject(Persona::kNovice, 3);
  SimulatedPlayer player(p, kMPerU, kDt_s, {0.0, 0.0});
  run(player, open_view({0.0, 0.0}, {30.0, 0.0}), 2000, {0.0, 0.0}, 0.25);
  const Eigen::Vector2d f = player.state().voluntary_N;
  EXPECT_GT(f.x(), 0.5 * p.cruise_fraction * p.max_force_N);
  EXPECT_LE(f.norm(), p.max_force_N + 1e-12);
}

TEST(SimulatedPlayer, RelaxesNearTheTargetWhenRolesExchange) {
  const PlayerParams p = draw_subject(Persona::kSubmissive, 1);
  ASSERT_GT(p.handover_probability, 0.9);
  SimulatedPlayer player(p, kMPerU, kDt_s, {0.0, 0.0});
  GameView v = corridor_view({0.0, 0.0});
  // the submissive subject hands over on its first approach with probability
  // above 0.9; this seed's stream does, and then its hand is relaxed
  run(player, v, 1000, {0.0, 0.0}, 0.45);
  EXPECT_EQ(player.state().mode, PlayMode::kRelax);
  EXPECT_LT(player.state().voluntary_N.norm(), 1e-3);
}

TEST(SimulatedPlayer, ARobotThatLeavesTheBallStillDoesNotRelieveARelaxedHand) {
  PlayerParams p = draw_subject(Persona::kSubmissive, 1);
  p.handover_probability = 1.0;
  p.relax_patience_s = 1.0;
  GameView v = corridor_view({0.0, 0.0});
  v.role_state = {3, 3};  // the robot holds control
  v.robot_level = 0.9;
  // the ball does not move: after the 1 s patience the player steers again
  SimulatedPlayer still(p, kMPerU, kDt_s, {0.0, 0.0});
  run(still, v, 1500, {0.0, 0.0}, 0.45);
  EXPECT_EQ(still.state().mode, PlayMode::kSteer);
  // the ball rolls toward the target at 2 u/s: the player stays relaxed
  v.ball_velocity_u_per_s = Eigen::Vector2d(1.0, -1.0).normalized() * 2.0;
  SimulatedPlayer relieved(p, kMPerU, kDt_s, {0.0, 0.0});
  run(relieved, v, 1500, {0.0, 0.0}, 0.45);
  EXPECT_EQ(relieved.state().mode, PlayMode::kRelax);
}

TEST(SimulatedPlayer, ACarelessPlayerLeavesForTheNextCorridorAcrossThePit) {
  // stage 2 at target 0 (24, -24): out by the exit, diagonally toward the
  // centre (-x, +z), while the next corridor's entrance lies straight along +z
  GameView v = open_view({20.0, -20.0}, {24.0, 24.0});
  v.via_stage = 2;
  v.leave_by_u = {10.6, -10.6};
  v.entrance_u = {20.0, 12.7};
  for (const double shortcut : {0.0, 1.0}) {
    PlayerParams p = draw_subject(Persona::kNovice, 1);
    p.shortcut_probability = shortcut;
    SimulatedPlayer player(p, kMPerU, kDt_s, {20.0, -20.0});
    // 0.5 s: past the visual delay, before a still ball counts as stuck
    run(player, v, 500, {20.0, -20.0}, 0.25);
    const Eigen::Vector2d f = player.state().command_N;
    SCOPED_TRACE(shortcut);
    EXPECT_GT(f.y(), 0.0);
    if (shortcut > 0.0) {
      EXPECT_LT(std::abs(f.x()), 0.2 * f.norm());  // straight for the entrance
    } else {
      EXPECT_LT(f.x(), -0.5 * f.norm());  // back out by the exit
    }
  }
}

TEST(SimulatedPlayer, StillPushesAwayFromAPitWhileRelaxed) {
  const PlayerParams p = draw_subject(Persona::kExpert, 1);
  SimulatedPlayer player(p, kMPerU, kDt_s, {0.0, 0.0});
  GameView v = corridor_view({8.5, 0.0});
  v.ball_velocity_u_per_s = {3.0, 0.0};  // heading into the pit
  v.pit_count = 1;
  v.pits[0] = square_pit();
  run(player, v, 500, {0.0, 0.0}, 0.45);
  EXPECT_TRUE(player.state().avoiding);
  EXPECT_LT(player.state().voluntary_N.x(), -0.1);
}

TEST(SimulatedPlayer, MotorNoiseGrowsWithTheCommand) {
  PlayerParams p = draw_subject(Persona::kNovice, 5);
  p.kd_Ns_per_u = 0.0;
  // the spread of the voluntary force across its mean, for a small and a large intent
  auto spread = [&](double distance_u) {
    SimulatedPlayer player(p, kMPerU, kDt_s, {0.0, 0.0});
    const GameView v = open_view({0.0, 0.0}, {distance_u, 0.0});
    run(player, v, 2000, {0.0, 0.0}, 0.25);
    double sum = 0.0;
    double sum2 = 0.0;
    constexpr int kN = 4000;
    for (int t = 0; t < kN; ++t) {
      run(player, v, 1, {0.0, 0.0}, 0.25);
      const double y = player.state().voluntary_N.y();
      sum += y;
      sum2 += y * y;
    }
    return std::sqrt(sum2 / kN - (sum / kN) * (sum / kN));
  };
  const double small = spread(0.5);
  const double large = spread(3.0);
  EXPECT_GT(large, 3.0 * small);
}

TEST(SimulatedPlayer, TheSameSeedGivesTheSameBytes) {
  const PlayerParams p = draw_subject(Persona::kDominant, 11);
  SimulatedPlayer a(p, kMPerU, kDt_s, {0.0, 0.0});
  SimulatedPlayer b(p, kMPerU, kDt_s, {0.0, 0.0});
  const GameView v = open_view({0.0, 0.0}, {20.0, 10.0});
  const Eigen::Vector2d ha = run(a, v, 3000, {0.0, 0.0}, 0.25);
  const Eigen::Vector2d hb = run(b, v, 3000, {0.0, 0.0}, 0.25);
  EXPECT_EQ(std::memcmp(ha.data(), hb.data(), sizeof(double) * 2), 0);
}

}  // namespace
}  // namespace hb::game::player
