#pragma once
// The servo step: one fixed 1 ms tick of stylus -> game rules -> negotiation
// -> physics, returning the tick's log sample and events. It owns no clock,
// does no I/O and allocates nothing; the batch runner and the real-time
// thread both call it.

#include <cmath>
#include <cstdint>

#include "game/condition.h"
#include "game/model_params.h"
#include "game/rules.h"
#include "haptics/force_safety.h"
#include "haptics/stylus.h"

namespace hb::game {

struct ServoParams {
  ModelParams model;
  // no targets: no game, the controller follows model.path_points_u
  RulesParams rules;
  ConditionParams condition;
  // the device's force limit and the start ramp (docs/realtime.md); by
  // default the limit alone, no ramp (the CLI adds it in real time)
  haptics::ForceSafetyParams safety =
      haptics::make_force_safety_params(haptics::DeviceLimits{}, 0.0);
};

// the roles' part of a sample (docs/log-format.md)
struct RoleSample {
  std::array<std::uint8_t, 2> state{1, 1};
  Eigen::Vector2d tau_low_N{0.0, 0.0};
  Eigen::Vector2d tau_high_N{0.0, 0.0};
  Eigen::Vector2d fraction_below{0.0, 0.0};
  Eigen::Vector2d fraction_above{0.0, 0.0};
  double cue_y_N = 0.0;
  // the force rendered to the device: -F_HIP in x and z after the force
  // limit and the start ramp, the cue in y
  Eigen::Vector3d f_out_N{0.0, 0.0, 0.0};
  double icon_robot = 0.0;
  double icon_human = 1.0;
  // a calibration or practice game is being played
  bool calibrating = false;
};

// the game's part of a sample
struct GameSample {
  int trial = 0;       // 1-based; 0 without a game
  int target = -1;     // cylinder index of the current target
  int collected = 0;   // targets done in this trial
  int countdown = -1;  // counts left, -1 when not counting
  int in_pit = -1;     // pit index, -1 when out
  int faults = 0;      // in this trial
  std::array<TargetState, kMaxTargets> targets{};
};

// the whole state at the start of a tick and the forces computed in it;
// every field refers to the same instant t (docs/log-format.md)
struct Sample {
  double t_s = 0.0;
  Eigen::Vector2d hip_u{0.0, 0.0};
  Eigen::Vector2d nip_u{0.0, 0.0};
  Eigen::Vector2d cip_u{0.0, 0.0};
  Eigen::Vector2d ball_u{0.0, 0.0};
  Eigen::Vector2d ball_velocity_u_per_s{0.0, 0.0};
  Eigen::Vector2d f_hip_N{0.0, 0.0};
  Eigen::Vector2d f_cip_N{0.0, 0.0};
  Eigen::Vector2d f_ball_N{0.0, 0.0};
  haptics::Stiffness stiffness;
  Eigen::Vector2d tilt_rad{0.0, 0.0};
  Eigen::Vector2d path_point_u{0.0, 0.0};
  GameSample game;
  RoleSample roles;
};

struct TickOutput {
  Sample sample;
  std::array<Event, kMaxEventsPerTick> events{};
  int event_count = 0;
  // every trial asked for is done: the run may end
  bool finished = false;
};

struct ServoState {
  explicit ServoState(const ServoParams& params);

  std::int64_t tick = 0;
  physics::Board board;
  haptics::NegotiationState negotiation;
  haptics::ControllerPathState path;
  RulesState rules;
  // the role policy's state, with the thresholds in force (a calibration
  // sets them; the compiled params.condition.roles stay const)
  haptics::RolePolicyState roles;
  haptics::CueState cues;
  // the stiffness the role policy chose for this tick
  haptics::Stiffness stiffness;
  haptics::ForceCalibration calibration;
  int calibrations = 0;
  haptics::ForceSafetyState safety;
  haptics::GameView view;
};

TickOutput servo_step(const ServoParams& params, ServoState& state,
                      haptics::Stylus& stylus) noexcept;

// the time of a tick, computed so that it prints exactly (k / 1000, not k * 0.001)
inline double tick_time_s(std::int64_t tick, double dt_s) noexcept {
  return static_cast<double>(tick) / std::round(1.0 / dt_s);
}

}  // namespace hb::game
