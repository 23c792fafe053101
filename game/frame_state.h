#pragma once
// What a video frame shows, as plain data: exactly the values the 1 kHz log
// holds, so that a frame drawn live and a frame drawn from the log are the
// same bytes (the log's numbers read back to the same doubles).

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "game/sample.h"

namespace hb::game {

struct FrameState {
  double t_s = 0.0;
  Eigen::Vector2d ball_u{0.0, 0.0};
  Eigen::Vector2d tilt_rad{0.0, 0.0};
  Eigen::Vector2d hip_u{0.0, 0.0};
  Eigen::Vector2d nip_u{0.0, 0.0};
  Eigen::Vector2d cip_u{0.0, 0.0};
  Eigen::Vector2d path_point_u{0.0, 0.0};
  Eigen::Vector2d f_hip_N{0.0, 0.0};
  Eigen::Vector2d f_cip_N{0.0, 0.0};
  int trial = 0;
  int target = -1;
  std::uint32_t done_mask = 0;  // bit i: cylinder i hit or collected
  int countdown = -1;
  int in_pit = -1;
  int role_x = 1;
  int role_z = 1;
  double icon_robot = 0.0;
  double icon_human = 1.0;
};

FrameState frame_state_of(const Sample& s) noexcept;

// the bitmask of the targets that are done (the log's done_mask column)
std::uint32_t done_mask_of(const GameSample& g) noexcept;

}  // namespace hb::game
