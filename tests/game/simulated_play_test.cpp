// "It really plays": the simulated player of every persona finishes the games
// of both versions under every condition within the time limit, on a few
// seeds, through the same servo step and condition wiring as the CLI. The
// full set of seeds runs through the CLI in scripts/play-all-seeds.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "game/app/device_io.h"
#include "game/app/run_setup.h"
#include "game/player/simulated_player.h"
#include "game/servo.h"

namespace hb::game {
namespace {

using namespace hb::game::app;

// the time limits of docs/simulated-player.md: 5 modified trials in 600 s
// (a condition of experiment II), 15 original games in 1800 s (a session of
// experiment I, about half an hour: thesis L308)
constexpr double kModifiedLimit_s = 600.0;
constexpr double kOriginalLimit_s = 1800.0;
// thesis L222: the system's forces lie in 0-4 N; under RE and VHC the ramp
// back to human control (S4) peaks higher, within the device's peak force
constexpr double kThesisRange_N = 4.0;
const double kDevicePeak_N = haptics::DeviceLimits{}.peak_force_N;

struct PlayResult {
  bool finished = false;
  // the subject's own strongest push
  double own_max_N = 0.0;
  double time_s = 0.0;
  int games = 0;
  int faults = 0;
  double max_force_N = 0.0;
  int handovers = 0;
  int takeovers = 0;
  // where the ball was at each exchange, and whether it was near a target's
  // corridor (within the persona's hand-over radius of a via point) or open
  std::vector<Eigen::Vector2d> handover_at_u;
  std::vector<Eigen::Vector2d> takeover_at_u;
  std::vector<double> completion_s;
};

RunChoices choices(GameVersion game, const char* condition, int trials, std::uint64_t seed) {
  RunChoices c;
  c.game = game;
  c.condition = condition;
  c.trials = trials;
  c.seed = seed;
  return c;
}

void count_event(const Event& e, PlayResult& r) {
  if (e.type == EventType::kFault) ++r.faults;
  if (e.type == EventType::kTrialEnd) {
    ++r.games;
    r.completion_s.push_back(e.completion_time_s);
  }
  if (e.type != EventType::kRoleExchange) return;
  const bool handover = e.initiator == static_cast<int>(haptics::RoleInitiator::kHumanHandover);
  (handover ? r.handovers : r.takeovers) += 1;
  (handover ? r.handover_at_u : r.takeover_at_u).push_back(e.ball_u);
}

PlayResult play(player::Persona persona, GameVersion game, const char* condition, int trials,
                std::uint64_t seed) {
  const double limit_s = game == GameVersion::kOriginal ? kOriginalLimit_s : kModifiedLimit_s;
  const RunSetup setup = make_run_setup(choices(game, condition, trials, seed));
  const ServoParams& p = setup.params;
  ServoState state(p);
  const player::PlayerParams subject = player::draw_subject(persona, seed);
  player::SimulatedPlayer player(subject, p.model.hand.m_per_u, p.model.negotiation.dt_s,
                                 p.model.board.ball_start_u);
  const auto max_ticks = static_cast<std::int64_t>(limit_s / p.model.negotiation.dt_s);
  PlayResult r;
  r.own_max_N = subject.max_force_N;
  for (std::int64_t t = 0; t < max_ticks && !r.finished; ++t) {
    const TickOutput out = play_tick(p, state, {&player, &player});
    for (int i = 0; i < out.event_count; ++i)
      count_event(out.events[static_cast<std::size_t>(i)], r);
    r.max_force_N = std::max(r.max_force_N, out.sample.roles.f_out_N.norm());
    r.time_s = out.sample.t_s;
    r.finished = out.finished;
  }
  return r;
}

std::string describe(player::Persona persona, GameVersion game, const char* condition,
                     std::uint64_t seed, const PlayResult& r) {
  char line[256];
  std::snprintf(line, sizeof line,
                "%s %s %s seed %llu: finished %d in %.1f s, %d games, %d faults, max %.2f N "
                "(its own push at most %.2f N), %d handovers, %d takeovers",
                player::to_string(persona), std::string(to_string(game)).c_str(), condition,
                static_cast<unsigned long long>(seed), r.finished ? 1 : 0, r.time_s, r.games,
                r.faults, r.max_force_N, r.own_max_N, r.handovers, r.takeovers);
  return line;
}

}  // namespace
}  // namespace hb::game

namespace hb::game {
namespace {

class SimulatedPlay : public ::testing::TestWithParam<player::Persona> {};

// the modified game: 5 trials under EC, RE and VHC within the time limit
TEST_P(SimulatedPlay, FinishesFiveModifiedTrialsUnderEveryCondition) {
  const player::Persona persona = GetParam();
  for (const char* condition : {"EC", "RE", "VHC"}) {
    const std::uint64_t seed = std::string(condition) == "VHC" ? 2 : 1;
    const PlayResult r = play(persona, GameVersion::kModified, condition, 5, seed);
    SCOPED_TRACE(describe(persona, GameVersion::kModified, condition, seed, r));
    EXPECT_TRUE(r.finished);
    EXPECT_EQ(r.games, 5);
    EXPECT_LT(r.time_s, kModifiedLimit_s);
    if (std::string(condition) == "EC") {
      EXPECT_LE(r.max_force_N, kThesisRange_N);
      EXPECT_EQ(r.handovers + r.takeovers, 0);
    } else {
      EXPECT_LE(r.max_force_N, kDevicePeak_N);
      EXPECT_GT(r.handovers, 0);
    }
  }
}

// the original game: 15 games under NG, EC and RE (RE adds a calibration
// game under NG before each block of 5: 18 games) within the session
TEST_P(SimulatedPlay, FinishesFifteenOriginalGamesUnderEveryCondition) {
  const player::Persona persona = GetParam();
  for (const char* condition : {"NG", "EC", "RE"}) {
    const std::uint64_t seed = 1;
    const PlayResult r = play(persona, GameVersion::kOriginal, condition, 15, seed);
    SCOPED_TRACE(describe(persona, GameVersion::kOriginal, condition, seed, r));
    EXPECT_TRUE(r.finished);
    EXPECT_EQ(r.games, std::string(condition) == "RE" ? 18 : 15);
    EXPECT_LT(r.time_s, kOriginalLimit_s);
    // alone (NG), or leading in RE's human dominance (the controller's
    // spring a third of the hand's), a strong player that turns its push
    // round toward a new target can coast past 4 N on its own spring, the
    // board lagging behind the hand (the seed-1 novice, with a push of at
    // most 3.40 N: 4.03 N under NG before its route kept its own room, 4.004 N
    // under RE since; docs/simulated-player.md, "The arm"); under EC, the
    // partner as stiff as the hand, within 0-4 N
    EXPECT_LE(r.max_force_N, std::string(condition) == "EC" ? kThesisRange_N : kDevicePeak_N);
    if (std::string(condition) != "RE") {
      EXPECT_EQ(r.handovers + r.takeovers, 0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Personas, SimulatedPlay, ::testing::ValuesIn(player::kAllPersonas),
                         [](const ::testing::TestParamInfo<player::Persona>& p) {
                           return std::string(player::to_string(p.param));
                         });

}  // namespace
}  // namespace hb::game
