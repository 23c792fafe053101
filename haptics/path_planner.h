#pragma once
// A route round circular obstacles on a rectangular board (the original
// game's cylinders): a grid over the board's configuration space (where the
// ball's centre can be), the cells a ball of the given radius cannot occupy
// blocked, and a breadth-first distance from the cells that touch the goal
// obstacle. The mover aims at the farthest point down that distance it can
// see in a straight line (a string-pulled route). The controller's route and
// the simulated player's use it. Fixed-size storage, no allocation: plan() runs inside
// the 1 kHz step when the target changes (45 us, bench_player), aim() every tick.
// The game also uses reachable() to reject layouts with a walled-in target.
// docs/simulated-player.md ("Route").

#include <array>
#include <cstdint>
#include <span>

#include <Eigen/Core>

namespace hb::haptics {

// a solid disc the ball bumps into (the original game's cylinders)
struct Obstacle {
  Eigen::Vector2d centre_u{0.0, 0.0};
  double radius_u = 0.0;
};

// the most obstacles a plan holds (fixed storage)
inline constexpr int kPlanMaxObstacles = 16;

// cells per side of the grid
inline constexpr int kPlanCells = 64;
// the room kept where there is no roomier way (u)
inline constexpr double kSqueezeClearance_u = 0.2;

struct PlanInput {
  Eigen::Vector2d board_half_u{20.0, 20.0};  // the board's half extents
  double ball_radius_u = 4.0;
  std::span<const Obstacle> obstacles;
  int goal = -1;  // the target among the obstacles
  // the room the route keeps from the other cylinders (choice: a person
  // steering a ball late and noisily gives an obstacle room; with 0.5 u the
  // simulated players grazed cylinders); a straight line keeps 2/3 of it
  double clearance_u = 1.5;
};

class PathPlanner {
 public:
  // the distance field toward obstacles[goal]; an invalid goal clears it
  void plan(const PlanInput& input) noexcept;
  // plan(), and if that leaves no way from `from`, again with only
  // kSqueezeClearance_u of room (through where the ball just fits)
  void plan_from(PlanInput input, const Eigen::Vector2d& from) noexcept;
  bool planned() const noexcept { return goal_ >= 0; }
  // whether a ball at p can roll to the target without passing a cylinder
  bool reachable(const Eigen::Vector2d& p) const noexcept;
  // the point to steer for from p: the target when it is in plain sight, else
  // the farthest route point within lookahead_u visible from p, else the next
  // one down the route, never the cell under the ball; a ball off the route
  // takes it up at the nearest routed cell it can roll to straight. Kept while
  // p stays in the same grid cell while it still sees it (the per-tick cost is
  // then one straight-line check)
  Eigen::Vector2d aim(const Eigen::Vector2d& p, double lookahead_u) noexcept;

 private:
  Eigen::Vector2d aim_from(const Eigen::Vector2d& p, double lookahead_u) const noexcept;
  int cell_of(const Eigen::Vector2d& p) const noexcept;
  Eigen::Vector2d centre_of(int cell) const noexcept;
  bool blocked_at(const Eigen::Vector2d& p, double extra_u) const noexcept;
  bool clear_line(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const noexcept;
  int nearest_routed(int cell, const Eigen::Vector2d* seen_from) const noexcept;
  int entry_cell(const Eigen::Vector2d& p) const noexcept;
  int downhill(int cell) const noexcept;
  void spread_from(int queued) noexcept;

  static constexpr int kCount = kPlanCells * kPlanCells;
  std::array<Obstacle, kPlanMaxObstacles> obstacles_{};
  int obstacle_count_ = 0;
  int goal_ = -1;
  double ball_radius_u_ = 0.0;
  double clearance_u_ = 0.0;
  Eigen::Vector2d half_u_{0.0, 0.0};  // the ball centre's range
  Eigen::Vector2d cell_u_{1.0, 1.0};
  // steps to the target, -1 where the ball cannot be or cannot get to it
  std::array<std::int16_t, kCount> distance_{};
  std::array<std::int16_t, kCount> queue_{};
  int aimed_cell_ = -1;
  Eigen::Vector2d aimed_u_{0.0, 0.0};
  bool aimed_seen_ = false;  // whether the ball saw the aim when it was chosen
};

}  // namespace hb::haptics
