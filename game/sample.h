#pragma once
// One tick's sample: the whole state at the start of a tick and the forces
// computed in it, as the log prints it (docs/log-format.md). The servo step
// fills it; the log, the video and the player's view read it.

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "game/rules.h"
#include "haptics/negotiation.h"

namespace hb::game {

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

}  // namespace hb::game
