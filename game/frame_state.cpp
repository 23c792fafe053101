#include "game/frame_state.h"

namespace hb::game {

std::uint32_t done_mask_of(const GameSample& g) noexcept {
  std::uint32_t mask = 0;
  for (std::size_t i = 0; i < g.targets.size(); ++i) {
    if (g.targets[i] == TargetState::kDone) mask |= 1u << i;
  }
  return mask;
}

FrameState frame_state_of(const Sample& s) noexcept {
  FrameState f;
  f.t_s = s.t_s;
  f.ball_u = s.ball_u;
  f.tilt_rad = s.tilt_rad;
  f.hip_u = s.hip_u;
  f.nip_u = s.nip_u;
  f.cip_u = s.cip_u;
  f.path_point_u = s.path_point_u;
  f.f_hip_N = s.f_hip_N;
  f.f_cip_N = s.f_cip_N;
  f.trial = s.game.trial;
  f.target = s.game.target;
  f.done_mask = done_mask_of(s.game);
  f.countdown = s.game.countdown;
  f.in_pit = s.game.in_pit;
  f.role_x = s.roles.state[0];
  f.role_z = s.roles.state[1];
  f.icon_robot = s.roles.icon_robot;
  f.icon_human = s.roles.icon_human;
  return f;
}

}  // namespace hb::game
