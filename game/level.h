#pragma once
// A level: the board, the ball, the cylinders, the pits, the via points of
// each target and the target order of each trial. File format (JSON):
// docs/levels.md. The two layouts of the thesis ship in assets/levels/.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "game/assets_dir.h"
#include "game/model_params.h"
#include "game/player/game_view.h"

namespace hb::game {

// the most pits of a level and corners of a pit: what the player's view
// can describe (game/player_view.cpp copies them), so none is ever cut
// the most targets a level may have (the rules' state keeps a fixed array)
inline constexpr int kMaxTargets = 16;
inline constexpr int kMaxPits = player::kViewMaxPits;
inline constexpr int kMaxPitCorners = player::kViewMaxPitCorners;

struct Pit {
  // a convex polygon of 3..kMaxPitCorners corners in the board plane
  std::vector<Eigen::Vector2d> polygon_u;
  // edge i runs from vertex i to vertex i+1; the ball leaves only through it
  int entrance_edge = 0;
  // derived: the middle of the entrance edge, and a point one ball diameter
  // outside it, where the controller leads an imprisoned ball
  Eigen::Vector2d entrance_u{0.0, 0.0};
  Eigen::Vector2d escape_u{0.0, 0.0};
};

// the three via points of a target (thesis Figure 3.17, L479-488)
struct ViaPoints {
  Eigen::Vector2d entrance_u{0.0, 0.0};
  Eigen::Vector2d target_u{0.0, 0.0};
  Eigen::Vector2d exit_u{0.0, 0.0};
};

struct Level {
  std::string name;
  std::string source;  // the file it came from
  GameVersion version = GameVersion::kModified;
  double width_u = 80.0;
  double depth_u = 80.0;
  double ball_radius_u = 1.5;
  double ball_mass_kg = 0.4;
  Eigen::Vector2d ball_start_u{0.0, 0.0};
  std::vector<physics::Cylinder> cylinders;
  std::vector<Pit> pits;
  // one per cylinder in the modified game; empty in the original
  std::vector<ViaPoints> via_points;
  // explicit orders, cycled over the trials; empty: rotate `first_order`
  std::vector<std::vector<int>> orders;
  std::vector<int> first_order;
};

// reads and checks a level; random cylinders are drawn from `seed`
Level load_level(const std::string& path, std::uint64_t seed);
Level parse_level(const std::string& text, const std::string& path, std::uint64_t seed);

// assets/levels/<original|modified>.json
std::string default_level_path(GameVersion version);

// the target order of trial `trial` (0-based): docs/levels.md "Target order"
std::vector<int> trial_order(const Level& level, int trial, std::uint64_t seed);

// the level's board, ball and cylinders into the model's parameters (and
// what derives from them: finish_params)
void apply_level(const Level& level, ModelParams& params);

// the board and ball of a config-applied model back into the level, its
// derived points (pit escapes) again: the rules, the route planner and the
// picture are built from the level, so they see what the physics sees
void take_board(const physics::BoardParams& board, Level& level);

// the solid cylinders as obstacles for the route planner and the player's
// view (a sensor cylinder is none), in order, at most kViewMaxObstacles;
// returns how many
std::size_t solid_obstacles(const std::vector<physics::Cylinder>& cylinders,
                            std::array<player::ViewObstacle, player::kViewMaxObstacles>& out);

}  // namespace hb::game
