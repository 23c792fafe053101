// The simulated player perceives only what a person at the apparatus
// perceives (issue 13): what the view shows and the force at the stylus. A
// second player, outside the loop, is shown the same views and given the same
// forces as the player in the loop, tick for tick: if anything else (the
// condition, the role state, the controller's plan) reached the player, the
// two hands would part. And the view itself shows the icons only where they
// are drawn.

#include <cstdint>
#include <cstring>
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "game/app/device_io.h"
#include "game/app/run_setup.h"
#include "game/player/simulated_player.h"
#include "game/servo.h"

namespace hb::game {
namespace {

using namespace hb::game::app;

struct Case {
  GameVersion game;
  const char* condition;
  player::Persona persona;
};

// how gtest prints a case (its bytes otherwise)
void PrintTo(const Case& c, std::ostream* os) {
  *os << (c.game == GameVersion::kModified ? "modified " : "original ") << c.condition << ", "
      << player::to_string(c.persona);
}

RunSetup setup_of(const Case& c, std::uint64_t seed) {
  RunChoices choices;
  choices.game = c.game;
  choices.condition = c.condition;
  choices.trials = 2;
  choices.seed = seed;
  return make_run_setup(choices);
}

player::SimulatedPlayer make_player(const ServoParams& p, const player::PlayerParams& subject) {
  return player::SimulatedPlayer(subject, p.model.hand.m_per_u, p.model.negotiation.dt_s,
                                 p.model.board.ball_start_u);
}

class Perception : public ::testing::TestWithParam<Case> {};

TEST_P(Perception, AHandShownTheSameViewsAndForcesMovesTheSameBitForBit) {
  const Case c = GetParam();
  const RunSetup setup = setup_of(c, 5);
  const ServoParams& p = setup.params;
  ServoState state(p);
  const player::PlayerParams subject = player::draw_subject(c.persona, 5);
  player::SimulatedPlayer in_loop = make_player(p, subject);
  player::SimulatedPlayer outside = make_player(p, subject);
  constexpr std::int64_t kTicks = 90000;  // 90 s of play
  int exchanges = 0;
  for (std::int64_t t = 0; t < kTicks; ++t) {
    const player::GameView view = state.view;
    const TickOutput out = play_tick(p, state, {&in_loop, &in_loop});
    outside.observe(view);
    const Eigen::Vector2d hip = outside.read_position_u(t);
    outside.write_force_N(out.sample.roles.f_out_N);
    ASSERT_EQ(std::memcmp(hip.data(), out.sample.hip_u.data(), sizeof(double) * 2), 0)
        << "tick " << t;
    for (int i = 0; i < out.event_count; ++i)
      exchanges += out.events[static_cast<std::size_t>(i)].type == EventType::kRoleExchange;
    if (out.finished) break;
  }
  // the run had something to hide: under RE and VHC the roles changed
  if (std::string(c.condition) == "RE" || std::string(c.condition) == "VHC") {
    EXPECT_GT(exchanges, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Games, Perception,
    ::testing::Values(Case{GameVersion::kModified, "NG", player::Persona::kNovice},
                      Case{GameVersion::kModified, "EC", player::Persona::kExpert},
                      Case{GameVersion::kModified, "RE", player::Persona::kDominant},
                      Case{GameVersion::kModified, "VHC", player::Persona::kSubmissive},
                      Case{GameVersion::kOriginal, "RE", player::Persona::kExpert}),
    // a stable name (the default prints the case's bytes, a pointer among them)
    [](const ::testing::TestParamInfo<Case>& param) {
      const char* game = param.param.game == GameVersion::kModified ? "modified_" : "original_";
      return std::string(game) + param.param.condition;
    });

// the icons' sizes reach the view only where they are drawn (VHC); under RE
// the roles change just as much, unseen
TEST(Perception, TheIconsAreInTheViewOnlyWhereTheyAreDrawn) {
  for (const char* condition : {"RE", "VHC"}) {
    const Case c{GameVersion::kModified, condition, player::Persona::kSubmissive};
    const RunSetup setup = setup_of(c, 2);
    ServoState state(setup.params);
    player::SimulatedPlayer player = make_player(setup.params, player::draw_subject(c.persona, 2));
    double lo = 1.0, hi = 0.0;
    double icon_lo = 1.0, icon_hi = 0.0;
    for (std::int64_t t = 0; t < 60000; ++t) {
      const TickOutput out = play_tick(setup.params, state, {&player, &player});
      lo = std::min(lo, out.sample.roles.icon_robot);
      hi = std::max(hi, out.sample.roles.icon_robot);
      icon_lo = std::min(icon_lo, state.view.icon_robot_scale);
      icon_hi = std::max(icon_hi, state.view.icon_robot_scale);
    }
    SCOPED_TRACE(condition);
    EXPECT_GT(hi - lo, 0.5);  // the robot's share changed in both
    const bool drawn = std::string(condition) == "VHC";
    EXPECT_EQ(state.view.icons_visible, drawn);
    if (drawn) {
      EXPECT_EQ(icon_lo, lo);
      EXPECT_EQ(icon_hi, hi);
    } else {
      EXPECT_EQ(icon_lo, 0.0);
      EXPECT_EQ(icon_hi, 0.0);
    }
  }
}

TEST(Perception, TheViewShowsEveryCylinderDrawnWhetherSolidOrNot) {
  for (const GameVersion version : {GameVersion::kModified, GameVersion::kOriginal}) {
    const RunSetup setup = setup_of({version, "EC", player::Persona::kNovice}, 3);
    const ServoState state(setup.params);
    const auto& targets = setup.params.rules.targets;
    ASSERT_EQ(state.view.cylinder_count, static_cast<int>(targets.size()));
    ASSERT_GE(targets.size(), 4u);
    for (std::size_t i = 0; i < targets.size(); ++i) {
      EXPECT_EQ(state.view.cylinders_u[i], targets[i].centre_u);
    }
    // the modified game's targets are not solid: none is an obstacle
    EXPECT_EQ(state.view.obstacle_count == 0, version == GameVersion::kModified);
  }
}

}  // namespace
}  // namespace hb::game
