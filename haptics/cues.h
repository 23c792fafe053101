#pragma once
// Vibrotactile cues of the VHC condition (thesis §3.4.3, L505-511): buzzing, a
// 100 Hz vibration during S2, and tremor, a vibration whose frequency wanders
// between 8 and 12 Hz, continuously during S3. Both act along y only, so they
// never enter the x/z dynamics: the servo step adds cue_y_N to the y component
// of the force rendered to the device.
//
// Both oscillators run phase-continuously from the first tick (their phases
// never jump), and each cue is switched on and off through a short smoothstep
// fade, so a state change gives no click. The tremor's frequency follows a
// smoothstep between random targets drawn from a splitmix64 generator held in
// the state: a seed gives one cue sequence. Defaults are argued in
// docs/roles.md, "Cues".

#include <cstdint>

#include "haptics/role_exchange.h"

namespace hb::haptics {

// thesis L509: buzzing is a 100 Hz vibration
inline constexpr double kBuzzFrequency_Hz = 100.0;
// thesis L511: tremor varies between 8 and 12 Hz
inline constexpr double kTremorMin_Hz = 8.0;
// thesis L511: the upper end of the tremor band
inline constexpr double kTremorMax_Hz = 12.0;
// project choice: a third of the Phantom Premium's 1.4 N continuous force, clearly felt at 100 Hz
inline constexpr double kBuzzAmplitude_N = 0.5;
// project choice: noticeable at 8-12 Hz yet below the buzz, so it does not disturb steering
inline constexpr double kTremorAmplitude_N = 0.3;
// project choice: a new tremor target frequency every 0.5 s (4-6 tremor cycles)
inline constexpr double kTremorHold_s = 0.5;
// project choice: 20 ms fades, two buzz cycles, well under the 750 ms ramp of L453
inline constexpr double kCueFade_s = 0.02;
// Phantom Premium 1.5 rated continuous force (vendor data): no cue may exceed it
inline constexpr double kCueAmplitudeLimit_N = 1.4;

struct CueParams {
  double buzz_frequency_Hz = kBuzzFrequency_Hz;
  double buzz_amplitude_N = kBuzzAmplitude_N;
  double tremor_min_Hz = kTremorMin_Hz;
  double tremor_max_Hz = kTremorMax_Hz;
  double tremor_amplitude_N = kTremorAmplitude_N;
  double tremor_hold_s = kTremorHold_s;
  double fade_s = kCueFade_s;
  std::uint64_t seed = 0x5eed;
};

// per-tick constants computed once from validated params
struct CueModel {
  CueParams params;
  double buzz_dphase_rad = 0.0;  // 2 pi f dt
  double two_pi_dt_s = 0.0;      // phase per tick per Hz for the tremor
  double fade_step = 1.0;        // envelope change per tick
  double hold_step = 0.0;        // progress per tick between tremor targets
  int hold_ticks = 500;
};

struct CueState {
  double buzz_phase_rad = 0.0;
  double tremor_phase_rad = 0.0;
  double buzz_envelope = 0.0;
  double tremor_envelope = 0.0;
  double tremor_from_Hz = 10.0;
  double tremor_to_Hz = 10.0;
  int hold_tick = 0;
  std::uint64_t rng = 0;
};

struct CueOutput {
  // add to the y component of the rendered force
  double cue_y_N = 0.0;
  double tremor_frequency_Hz = 0.0;
  // the faded gains in [0, 1]
  double buzz_gain = 0.0;
  double tremor_gain = 0.0;
};

// validates and precomputes; throws std::invalid_argument naming the field
CueModel compile_cue_model(const CueParams& p);

CueState initial_cue_state(const CueModel& m) noexcept;

// one servo tick for the role state of this tick (role_step's state[0])
CueOutput cue_step(const CueModel& m, CueState& s, RoleState state) noexcept;

}  // namespace hb::haptics
