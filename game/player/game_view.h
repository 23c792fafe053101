#pragma once
// What a player can see of the game at one tick, as plain data: the servo
// step fills it from the game state and hands it to the stylus before reading
// the HIP. Only the simulated player looks at it; a real device ignores it.
// haptics/ knows no game types: the game translates its state into this.

#include <array>

#include <Eigen/Core>

#include "haptics/path_planner.h"

namespace hb::game::player {

// the most pits, corners of a pit and solid cylinders a view can describe;
// the game's level loader refuses more (game/level.h), so nothing is cut
inline constexpr int kViewMaxPits = 16;
inline constexpr int kViewMaxPitCorners = 4;
inline constexpr int kViewMaxObstacles = haptics::kPlanMaxObstacles;
inline constexpr int kViewMaxCylinders = 16;

// a solid cylinder the ball bumps into (the original game's cylinders)
using ViewObstacle = haptics::Obstacle;

struct ViewPit {
  // a convex quadrilateral or triangle in the board plane (unused corners
  // repeat the last one); the entrance edge runs from corner e to e+1
  std::array<Eigen::Vector2d, kViewMaxPitCorners> corners_u{};
  int corner_count = 0;
  int entrance_edge = 0;
  Eigen::Vector2d entrance_u{0.0, 0.0};
  // a point just outside the entrance: the players were told that a ball
  // leaves a pit only toward its entrance (L470-472), its open end
  Eigen::Vector2d escape_u{0.0, 0.0};
};

// What a person at the apparatus perceives, and nothing more: the board as
// drawn (ball, the cylinders and which one is the target by its colour, the
// pits and the one that is highlighted, the countdown), the role icons only
// when they are drawn (VHC), and what the protocol's instructions told (which
// game, whether the mechanism was explained). The force and its vibration
// reach the player through the stylus (Stylus::write_force_N). Not here, on
// purpose: the condition, the role state, the thresholds, the controller's
// via points and path (docs/simulated-player.md "What it perceives").
struct GameView {
  double t_s = 0.0;
  double board_half_width_u = 40.0;
  double board_half_depth_u = 40.0;
  double ball_radius_u = 1.5;
  Eigen::Vector2d ball_u{0.0, 0.0};
  // the ball's motion as seen (people perceive visual speed directly)
  Eigen::Vector2d ball_velocity_u_per_s{0.0, 0.0};
  // false when no cylinder is coloured as the target (no game, or all done)
  bool has_target = false;
  // the instructions: the modified game, hold the ball on the target
  // through a countdown
  bool countdown_game = false;
  // the cylinder coloured as the target
  Eigen::Vector2d target_u{0.0, 0.0};
  double target_radius_u = 2.0;
  // the countdown is shown
  bool counting = false;
  // the highlighted pit (the ball fell in), -1 for none
  int in_pit = -1;
  int pit_count = 0;
  std::array<ViewPit, kViewMaxPits> pits{};
  // the centre of every cylinder drawn (the targets of both games, whether
  // solid or not; the level loader keeps their number within the view's)
  int cylinder_count = 0;
  std::array<Eigen::Vector2d, kViewMaxCylinders> cylinders_u{};
  // every solid cylinder, the current target among them
  int obstacle_count = 0;
  std::array<ViewObstacle, kViewMaxObstacles> obstacles{};
  // the role icons (VHC, thesis L494-503): drawn or not, and their sizes as
  // drawn, in [0, 1]; when they are not drawn the sizes stay at these values
  bool icons_visible = false;
  double icon_robot_scale = 0.0;
  double icon_human_scale = 1.0;
  // the instructions: whether the mechanism was explained (experiment II)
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
