#pragma once
// Every parameter of a run, as plain data, const after loading. Defaults are
// thesis Appendix A in the reading derived in docs/model.md.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "haptics/controller_path.h"
#include "haptics/hand_model.h"
#include "haptics/negotiation.h"
#include "physics/board.h"
#include "physics/tilt.h"

namespace hb::game {

enum class GameVersion { kOriginal, kModified };

std::string_view to_string(GameVersion v) noexcept;

// the picture's replaceable parts (docs/config.md, section render): empty
// keeps the project's own meshes in assets/ and the DejaVu font
struct PictureParams {
  std::string board_mesh;
  std::string ball_mesh;
  std::string cylinder_mesh;
  std::string half_sphere_mesh;
  std::string robot_icon_mesh;
  std::string human_icon_mesh;
  std::string font;
};

// a config's K_HN and K_CN, unset unless the config names them
struct StiffnessOverride {
  std::optional<Eigen::Vector2d> k_hn_N_per_u;
  std::optional<Eigen::Vector2d> k_cn_N_per_u;
};

struct ModelParams {
  GameVersion version = GameVersion::kModified;
  physics::BoardParams board;
  physics::TiltParams tilt;
  haptics::NegotiationParams negotiation;
  // a config's stiffness.* (docs/config.md): not a home of K_HN and K_CN,
  // whose one home is the condition's role model (ConditionParams::roles);
  // make_condition puts these into the NG or EC model, RE and VHC refuse them
  StiffnessOverride stiffness;
  haptics::HandParams hand;
  // path.reach_radius_u is derived by finish_params: the config's
  // controller.reach_radius_u, else two ball radii
  haptics::ControllerPathParams path;
  std::optional<double> reach_radius_u;
  // the controller's path (the game replaces it with targets and via points)
  std::vector<Eigen::Vector2d> path_points_u;
  PictureParams picture;
};

// Tables A.1-A.3 for the version, under equal control (EC).
ModelParams default_params(GameVersion version);

// the values derived from others, once the level and the config are
// applied: the reach radius is the config's, else two of the ball's radii
// (the ball need not stop on a path point to move on)
void finish_params(ModelParams& params);

// the values a parameter may take: [lo, hi], or (lo, hi] when lo_open.
// Every numeric config and level field has one (docs/config.md,
// docs/levels.md); a value outside is refused, never clamped.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;
};

bool within(double v, const Range& r) noexcept;
// "in (0, 1000]"
std::string range_text(const Range& r);

// the ranges, shared by the config and the level (the board and the ball
// may be set in both). Bounds are where the model stops meaning anything
// or Box2D (float positions, 1 ms steps) stops being stable; the reasons
// are in docs/config.md.
namespace ranges {
inline constexpr Range kBoardSize_u{1.0, 1000.0};
inline constexpr Range kBallRadius_u{0.05, 100.0};
inline constexpr Range kMass_kg{0.001, 100.0};
inline constexpr Range kWallThickness_u{0.1, 100.0};
inline constexpr Range kRestitution{0.0, 1.0};
inline constexpr Range kFriction{0.0, 10.0};
// a position on (or near) the board, each axis
inline constexpr Range kPosition_u{-1000.0, 1000.0};
inline constexpr Range kSolverIterations{1.0, 100.0};
inline constexpr Range kGravity_m_per_s2{0.1, 100.0};
inline constexpr Range kMaxTilt_rad{0.0, 1.5, true};
inline constexpr Range kSpring_N_per_u{0.0, 1000.0, true};
inline constexpr Range kDamper_Ns_per_u{0.0, 1000.0};
// the controller's PD: omega = sqrt(kp) and kd stay far below 1 / dt
inline constexpr Range kControllerKp_per_s2{0.0, 10000.0};
inline constexpr Range kControllerKd_per_s{0.0, 100.0};
inline constexpr Range kStiffness_N_per_u{0.0, 100.0};
inline constexpr Range kHandMass_kg{0.01, 100.0};
inline constexpr Range kHandDamping_Ns_per_m{0.0, 10000.0};
inline constexpr Range kHandStiffness_N_per_m{0.0, 100000.0};
inline constexpr Range kMetresPerUnit{1e-5, 1.0};
inline constexpr Range kReachRadius_u{0.01, 1000.0};
inline constexpr Range kCylinderRadius_u{0.05, 100.0};
inline constexpr Range kDistance_u{0.0, 1000.0};
// --thresholds and a scenario's thresholds, checked once in make_condition:
// the Premium 1.5's peak force (docs/devices.md) bounds them; a higher one
// could never be crossed and would silently switch exchanges off
inline constexpr Range kFixedThreshold_N{0.0, 8.5};
}  // namespace ranges

}  // namespace hb::game
