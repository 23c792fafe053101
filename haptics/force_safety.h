#pragma once
// Force safety: the last step before a force reaches the hand. It clamps the
// force vector's norm to what the device may render (keeping its direction),
// ramps the allowed force up smoothly from zero at the start of a run so the
// first tick never jumps, and turns a NaN or Inf into zero force and a flag
// the caller turns into an event and the end of the run (exit status 1).
// A pure step: params, state, input; no allocation, no clock.

#include <cstdint>

#include <Eigen/Core>

#include "haptics/servo_period.h"
#include "haptics/stylus.h"  // DeviceLimits

namespace hb::haptics {

struct ForceSafetyParams {
  // the device's peak force (DeviceLimits::peak_force_N, docs/devices.md)
  double peak_force_N = DeviceLimits{}.peak_force_N;
  // risk: a run that starts with the springs stretched would otherwise jerk the
  // hand on the first tick; 1 s is long enough to feel as a smooth onset and
  // short against a 15-game session (docs/devices.md, "Start ramp")
  double ramp_time_s = 1.0;
  // per-tick constant, computed once by make_force_safety_params
  std::int64_t ramp_ticks = 1000;
};

ForceSafetyParams make_force_safety_params(const DeviceLimits& limits, double ramp_time_s = 1.0,
                                           double dt_s = kServoPeriod_s);

struct ForceSafetyState {
  // ticks since the start (or the last restart) of the ramp
  std::int64_t tick = 0;
  // counted, never hidden: ticks with a NaN/Inf force, ticks clamped to the allowed force
  std::int64_t bad_numbers = 0;
  std::int64_t clamped_ticks = 0;
};

struct ForceSafetyOutput {
  Eigen::Vector3d force_N{0.0, 0.0, 0.0};
  // the largest norm allowed this tick (ramp times peak)
  double allowed_N = 0.0;
  bool clamped = false;
  // the requested force had a NaN or Inf: the output is zero and the run must end
  bool bad_number = false;
};

// the allowed fraction of the peak force at ramp tick k: a smoothstep
// 3 s^2 - 2 s^3 of s = k / ramp_ticks, so both the force and its rate start at zero
double ramp_fraction(std::int64_t tick, std::int64_t ramp_ticks) noexcept;

ForceSafetyOutput force_safety_step(const ForceSafetyParams& params, ForceSafetyState& state,
                                    const Eigen::Vector3d& requested_N) noexcept;

// starts the ramp again from zero (after a pause, or when a device reconnects)
inline void restart_ramp(ForceSafetyState& state) noexcept {
  state.tick = 0;
}

}  // namespace hb::haptics
