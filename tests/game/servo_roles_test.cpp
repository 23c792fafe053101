// The role policies and cues inside the servo step.
#include <gtest/gtest.h>

#include <cstddef>

#include "game/app/batch_runner.h"
#include "game/app/run_setup.h"
#include "game/config.h"
#include "game/input_error.h"
#include "haptics/scripted_stylus.h"

namespace hb::game {
namespace {

using namespace hb::game::app;

RunSetup setup_for(const std::string& condition, std::optional<std::pair<double, double>> th) {
  RunChoices c;
  c.game = GameVersion::kModified;
  c.condition = condition;
  c.thresholds = th;
  c.trials = 1;
  return make_run_setup(c);
}

// a hand that relaxes, pushes from 3 s to 6 s, and relaxes again
haptics::StylusScript push_script() {
  return {haptics::ScriptMode::kForce,
          {{0.0, {0, 0}}, {3.0, {0, 0}}, {3.1, {2.5, 0}}, {6.0, {2.5, 0}}, {6.1, {0, 0}}}};
}

std::vector<TickOutput> play(const RunSetup& setup, int ticks) {
  const ModelParams& m = setup.params.model;
  haptics::ScriptedStylus stylus(push_script(), m.hand, m.negotiation.dt_s, m.board.ball_start_u);
  ServoState state(setup.params);
  std::vector<TickOutput> out;
  for (int i = 0; i < ticks; ++i) out.push_back(play_tick(setup.params, state, {&stylus, nullptr}));
  return out;
}

TEST(ServoRoles, RelaxedHandHandsOverAndTheStiffnessFollowsNextTick) {
  const RunSetup setup = setup_for("RE", std::pair{0.3, 1.0});
  const auto out = play(setup, 3000);
  int handover_tick = -1;
  for (int i = 0; i < 3000 && handover_tick < 0; ++i) {
    const TickOutput& o = out[static_cast<std::size_t>(i)];
    for (int e = 0; e < o.event_count; ++e) {
      if (o.events[static_cast<std::size_t>(e)].type == EventType::kRoleExchange) handover_tick = i;
    }
  }
  // a relaxed hand is below tau_L from the first tick: the first full
  // 500-tick window (ticks 0..499) decides, at tick 499
  ASSERT_EQ(handover_tick, 499);
  EXPECT_EQ(out[499].sample.roles.state[0], 2);
  EXPECT_EQ(out[499].sample.stiffness.k_hn_N_per_u.x(), 0.45);  // this tick: still S1's
  EXPECT_LT(out[500].sample.stiffness.k_hn_N_per_u.x(), 0.45);  // the next: ramping
  for (const TickOutput& t : out) {
    const auto& k = t.sample.stiffness;
    ASSERT_NEAR(k.k_hn_N_per_u.x() + k.k_cn_N_per_u.x(), 0.5, 1e-12);
  }
  EXPECT_EQ(out[499 + 751].sample.roles.state[0], 3);
}

TEST(ServoRoles, CuesChangeNothingInTheBoardPlane) {
  const auto th = std::pair{0.3, 1.0};
  const auto re = play(setup_for("RE", th), 8000);
  const auto vhc = play(setup_for("VHC", th), 8000);
  bool cued = false;
  for (std::size_t i = 0; i < re.size(); ++i) {
    ASSERT_EQ(re[i].sample.ball_u, vhc[i].sample.ball_u) << i;
    ASSERT_EQ(re[i].sample.roles.f_out_N.x(), vhc[i].sample.roles.f_out_N.x());
    EXPECT_EQ(re[i].sample.roles.cue_y_N, 0.0);
    const int st = vhc[i].sample.roles.state[0];
    if (st == 1) {
      ASSERT_EQ(vhc[i].sample.roles.cue_y_N, 0.0) << i;
    }
    cued = cued || vhc[i].sample.roles.cue_y_N != 0.0;
    ASSERT_EQ(vhc[i].sample.roles.f_out_N.y(), vhc[i].sample.roles.cue_y_N);
  }
  EXPECT_TRUE(cued);
}

// the stiffness a run of `setup` plays with at its first tick
haptics::Stiffness first_stiffness(const RunSetup& setup) {
  return ServoState(setup.params).stiffness;
}

TEST(ServoRoles, ConditionsSetTheThesisStiffnesses) {
  EXPECT_EQ(first_stiffness(setup_for("EC", {})).k_hn_N_per_u.x(), 0.25);
  EXPECT_EQ(first_stiffness(setup_for("EC", {})).k_cn_N_per_u.x(), 0.25);
  RunChoices ng;
  ng.game = GameVersion::kOriginal;
  ng.condition = "NG";
  const RunSetup o = make_run_setup(ng);
  EXPECT_EQ(first_stiffness(o).k_hn_N_per_u.x(), 0.09);
  EXPECT_EQ(first_stiffness(o).k_cn_N_per_u.x(), 0.0);
  RunChoices re = ng;
  re.condition = "RE";
  re.trials = 10;
  const RunSetup r = make_run_setup(re);
  // two blocks of 5, each opened by a calibration game (L312-318)
  EXPECT_EQ(r.params.rules.trials, 12);
  EXPECT_TRUE(is_calibration_game(r.params.condition, 1));
  EXPECT_FALSE(is_calibration_game(r.params.condition, 2));
  EXPECT_TRUE(is_calibration_game(r.params.condition, 7));
}

// plays a modified RE run with a practice game until the practice game is
// over and 2 s after; the calibration events and the last tick
struct PracticeRun {
  std::vector<Event> calibrations;
  Sample last;
};

PracticeRun play_practice(std::optional<std::pair<double, double>> th) {
  RunChoices c;
  c.game = GameVersion::kModified;
  c.condition = "RE";
  c.thresholds = th;
  c.practice = true;
  c.trials = 1;
  c.stylus = "simulated";
  const RunSetup setup = make_run_setup(c);
  const auto stylus = make_stylus(c, setup.params);
  ServoState state(setup.params);
  PracticeRun r;
  std::int64_t after = -1;
  for (std::int64_t i = 0; i < 600000 && after != 0; ++i) {
    const TickOutput out = play_tick(setup.params, state, stylus.io());
    for (int e = 0; e < out.event_count; ++e) {
      const Event& ev = out.events[static_cast<std::size_t>(e)];
      if (ev.type == EventType::kCalibration) r.calibrations.push_back(ev);
      if (ev.type == EventType::kTrialEnd && ev.trial == 1) after = 2000;
    }
    r.last = out.sample;
    if (after > 0) --after;
  }
  EXPECT_EQ(after, 0) << "the practice game did not end";
  return r;
}

TEST(ServoRoles, FixedThresholdsOutlastThePracticeGame) {
  // --thresholds skips calibration (docs/conditions.md): the practice game
  // is played but sets nothing
  const PracticeRun fixed = play_practice(std::pair{0.3, 1.0});
  EXPECT_TRUE(fixed.calibrations.empty());
  EXPECT_FALSE(fixed.last.roles.calibrating);
  EXPECT_EQ(fixed.last.roles.tau_low_N, Eigen::Vector2d(0.3, 0.3));
  EXPECT_EQ(fixed.last.roles.tau_high_N, Eigen::Vector2d(1.0, 1.0));
  // without --thresholds the practice game seeds the adaptive thresholds
  const PracticeRun seeded = play_practice({});
  ASSERT_EQ(seeded.calibrations.size(), 1u);
  EXPECT_NE(seeded.calibrations[0].tau_high_N.x(), haptics::kSeedMean_N + haptics::kSeedSigma_N);
}

TEST(ServoRoles, AConfigStiffnessReachesEcAndIsRefusedUnderRe) {
  const auto with = [](const std::string& condition, const std::string& config) {
    RunChoices c;
    c.game = GameVersion::kModified;
    c.condition = condition;
    return make_run_setup(c, [&](ModelParams& m) { apply_config_text(config, "c.json", m); });
  };
  const RunSetup ec = with("EC", R"({"stiffness": {"k_hn_N_per_u": 2.0, "k_cn_N_per_u": 0}})");
  const haptics::Stiffness k = first_stiffness(ec);
  EXPECT_EQ(k.k_hn_N_per_u, Eigen::Vector2d(2.0, 2.0));
  EXPECT_EQ(k.k_cn_N_per_u, Eigen::Vector2d(0.0, 0.0));
  // the role output (icons, view) is built from the same value
  EXPECT_EQ(ec.params.condition.roles.params.human_end.k_hn_N_per_u, 2.0);
  EXPECT_THROW(with("RE", R"({"stiffness": {"k_hn_N_per_u": 2.0}})"), InputError);
  EXPECT_THROW(with("VHC", R"({"stiffness": {"k_cn_N_per_u": 0.1}})"), InputError);
  EXPECT_THROW(with("EC", R"({"stiffness": {"k_hn_N_per_u": [0.1, 0.2]}})"), InputError);
}

}  // namespace
}  // namespace hb::game
