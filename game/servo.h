#pragma once
// The servo step: one fixed 1 ms tick of game rules -> negotiation -> roles
// -> physics, a pure function of the const params, the state and the tick's
// input (the HIP), returning the tick's log sample, events and the force for
// the device. It owns no clock, does no I/O and allocates nothing; the batch,
// real-time and scenario runners read the device before it and write the
// force after it (game/batch_runner.h play_tick).

#include <cmath>
#include <cstdint>

#include "game/condition.h"
#include "game/model_params.h"
#include "game/player/game_view.h"
#include "game/rules.h"
#include "game/sample.h"
#include "haptics/force_safety.h"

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

struct TickOutput {
  Sample sample;
  std::array<Event, kMaxEventsPerTick> events{};
  int event_count = 0;
  // every trial asked for is done: the run may end
  bool finished = false;
};

// what the device gives the step: the HIP as it was read at the start of the
// tick. The hand's force reaches the step through it (F_H = K_HN (HIP - NIP),
// thesis Figure 3.3): the thesis's devices measure positions, not forces
struct TickInput {
  Eigen::Vector2d hip_u{0.0, 0.0};
};

// the start of the tick about to be stepped, made at the end of the tick
// before (and by the constructor for tick 0): the rules' step on the board as
// that tick left it, and the sample's fields that do not depend on the HIP
struct TickStart {
  RulesOutput rules;
  Sample sample;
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
  TickStart start;
  // what a player sees at the start of this tick, before it moves the HIP
  player::GameView view;
};

TickOutput servo_step(const ServoParams& params, ServoState& state,
                      const TickInput& input) noexcept;

// the time of a tick, computed so that it prints exactly (k / 1000, not k * 0.001)
inline double tick_time_s(std::int64_t tick, double dt_s) noexcept {
  return static_cast<double>(tick) / std::round(1.0 / dt_s);
}

}  // namespace hb::game
