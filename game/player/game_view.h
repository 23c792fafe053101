#pragma once
// What a player can see of the game at one tick, as plain data: the servo
// step fills it from the game state and hands it to the stylus before reading
// the HIP. Only the simulated player looks at it; a real device ignores it.
// haptics/ knows no game types: the game translates its state into this.

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "haptics/path_planner.h"

namespace hb::game::player {

// the most pits, corners of a pit and solid cylinders a view can describe;
// the game's level loader refuses more (game/level.h), so nothing is cut
inline constexpr int kViewMaxPits = 16;
inline constexpr int kViewMaxPitCorners = 4;
inline constexpr int kViewMaxObstacles = haptics::kPlanMaxObstacles;

// a solid cylinder the ball bumps into (the original game's cylinders)
using ViewObstacle = haptics::Obstacle;

struct ViewPit {
  // a convex quadrilateral or triangle in the board plane (unused corners
  // repeat the last one); the entrance edge runs from corner e to e+1
  std::array<Eigen::Vector2d, kViewMaxPitCorners> corners_u{};
  int corner_count = 0;
  int entrance_edge = 0;
  Eigen::Vector2d entrance_u{0.0, 0.0};
  // a point just outside the entrance
  Eigen::Vector2d escape_u{0.0, 0.0};
};

struct GameView {
  double t_s = 0.0;
  double board_half_width_u = 40.0;
  double board_half_depth_u = 40.0;
  double ball_radius_u = 1.5;
  Eigen::Vector2d ball_u{0.0, 0.0};
  Eigen::Vector2d ball_velocity_u_per_s{0.0, 0.0};
  // false when there is no target (no game, or every trial done)
  bool has_target = false;
  // the modified game: hold the ball on the target through a countdown
  bool countdown_game = false;
  Eigen::Vector2d target_u{0.0, 0.0};
  double target_radius_u = 2.0;
  // the via points of the current target (modified game; else all = target)
  Eigen::Vector2d entrance_u{0.0, 0.0};
  Eigen::Vector2d exit_u{0.0, 0.0};
  // 0: on the way to the entrance, 1: to the target, 2: out by the exit
  int via_stage = 0;
  // the exit the ball should leave by after a collection (stage 2)
  Eigen::Vector2d leave_by_u{0.0, 0.0};
  bool counting = false;
  int in_pit = -1;
  int pit_count = 0;
  std::array<ViewPit, kViewMaxPits> pits{};
  // every solid cylinder, the current target among them
  int obstacle_count = 0;
  std::array<ViewObstacle, kViewMaxObstacles> obstacles{};
  // the role state of each axis (1..4, thesis Figures 3.4 and 3.14) and the
  // robot's share of control in [0, 1] (what the icons show)
  std::array<std::uint8_t, 2> role_state{1, 1};
  double robot_level = 0.0;
  // whether this run exchanges roles at all (RE and VHC)
  bool roles_exchange = false;
  // whether the player has been told about the mechanism (experiment II)
  bool roles_explained = false;
};

// a stylus that looks at the game before it moves: the simulated player. The
// runners show it the view at the start of every tick, before reading the HIP
class Onlooker {
 public:
  virtual ~Onlooker() = default;
  virtual void observe(const GameView& view) noexcept = 0;
};

}  // namespace hb::game::player
