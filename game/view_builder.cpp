#include "game/view_builder.h"

#include "game/level.h"

#include <algorithm>

namespace hb::game {

void init_game_view(const ModelParams& m, const RulesParams& rules,
                    const ConditionParams& condition, player::GameView& v) noexcept {
  v.board_half_width_u = m.board.width_u / 2.0;
  v.board_half_depth_u = m.board.depth_u / 2.0;
  v.ball_radius_u = m.board.ball_radius_u;
  v.countdown_game = rules.version == GameVersion::kModified;
  // the icons are drawn where the cues are, under VHC alone (thesis
  // L494-503): the same rule as the picture's (render_command.cpp)
  v.icons_visible = condition_has_cues(condition.condition);
  // experiment II explained the mechanism to the players (L535); experiment I did not (L336)
  v.roles_explained = rules.version == GameVersion::kModified;
  v.obstacle_count = static_cast<int>(solid_obstacles(rules.targets, v.obstacles));
  v.cylinder_count =
      std::min<int>(static_cast<int>(rules.targets.size()), player::kViewMaxCylinders);
  for (int i = 0; i < v.cylinder_count; ++i) {
    v.cylinders_u[static_cast<std::size_t>(i)] =
        rules.targets[static_cast<std::size_t>(i)].centre_u;
  }
  // and within the view's pits (kMaxPits)
  v.pit_count = std::min<int>(static_cast<int>(rules.pits.size()), player::kViewMaxPits);
  for (int i = 0; i < v.pit_count; ++i) {
    const Pit& pit = rules.pits[static_cast<std::size_t>(i)];
    player::ViewPit& vp = v.pits[static_cast<std::size_t>(i)];
    // the level loader keeps a pit within the view's corners (kMaxPitCorners)
    vp.corner_count =
        std::min<int>(static_cast<int>(pit.polygon_u.size()), player::kViewMaxPitCorners);
    for (std::size_t c = 0; c < vp.corners_u.size(); ++c) {
      vp.corners_u[c] = pit.polygon_u[std::min<std::size_t>(c, pit.polygon_u.size() - 1)];
    }
    vp.entrance_edge = pit.entrance_edge;
    vp.entrance_u = pit.entrance_u;
    vp.escape_u = pit.escape_u;
  }
}

void update_game_view(const RulesParams& rules, const Sample& s, player::GameView& v) noexcept {
  v.t_s = s.t_s;
  v.ball_u = s.ball_u;
  v.ball_velocity_u_per_s = s.ball_velocity_u_per_s;
  v.has_target = s.game.target >= 0 && !rules.targets.empty();
  v.in_pit = s.game.in_pit;
  v.counting = s.game.countdown >= 0;
  if (!v.has_target) return;
  const auto t = static_cast<std::size_t>(s.game.target);
  v.target_u = rules.targets[t].centre_u;
  v.target_radius_u = rules.targets[t].radius_u;
}

void show_role_icons(double robot_level, double human_level, player::GameView& v) noexcept {
  if (!v.icons_visible) return;
  v.icon_robot_scale = robot_level;
  v.icon_human_scale = human_level;
}

}  // namespace hb::game
