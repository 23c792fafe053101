#pragma once
// The simulated player (`--stylus simulated --persona NAME`): a person's hand
// on the stylus, driven by what the person sees of the game.
//
// Each tick: observe() stores what is visible now in a ring; the player acts
// on what it saw visual_delay_s ago (extrapolated by its prediction share),
// plans an aim point (via points, the escape point of a pit), decides whether
// to steer, relax (hand control over) or push (take control), low-passes the
// intent, adds signal-dependent noise and feeds the voluntary force to the
// same hand model as the scripted force mode, which also feels the rendered
// force. Nothing allocates after construction. docs/simulated-player.md.

#include <array>
#include <cstdint>

#include "game/player/game_view.h"
#include "game/player/personas.h"
#include "haptics/hand_model.h"
#include "haptics/path_planner.h"
#include "haptics/stylus.h"

namespace hb::game::player {

using haptics::DeviceLimits;
using haptics::HandState;
using haptics::PathPlanner;
using haptics::Stylus;

// the longest visual delay the ring holds (255 ms at 1 kHz)
inline constexpr int kPerceptRing = 256;

// where the player is in its plan, which decides its role strategy
enum class PlayZone : std::uint8_t {
  kNone,      // no target: hold still
  kOpen,      // the open board: take control and move fast (thesis L659-706)
  kHandover,  // near a corridor, in it or on a target: give control away
  kPit,       // imprisoned: get out
};

// what the player does with its hand this tick
enum class PlayMode : std::uint8_t { kSteer, kRelax, kTakeOver };

// what the player saw at one tick (the pits do not move: taken from the view)
struct Percept {
  Eigen::Vector2d ball_u{0.0, 0.0};
  Eigen::Vector2d ball_velocity_u_per_s{0.0, 0.0};
  Eigen::Vector2d aim_u{0.0, 0.0};
  PlayZone zone = PlayZone::kNone;
  int in_pit = -1;
  // the robot's share of control as shown or felt, and the role states
  double robot_level = 0.0;
  std::array<std::uint8_t, 2> role_state{1, 1};
  // the target itself, for a player who cuts the corner to it
  Eigen::Vector2d target_u{0.0, 0.0};
  int via_stage = 0;
  // the modified game, whose corridors a careless player cuts short, and
  // the entrance of the target's corridor
  bool countdown_game = false;
  Eigen::Vector2d entrance_u{0.0, 0.0};
};

// the lines of a convex pit's edges, each with its outward unit normal: a
// convex pit lies behind every line, so a point farther than a margin beyond
// one line is farther than it from the pit
struct PitBound {
  // 0 for a pit that is not convex: it has no bound, it is always measured
  int lines = 0;
  std::array<Eigen::Vector2d, kViewMaxPitCorners> normal{};
  // n . x of the edge's points
  std::array<double, kViewMaxPitCorners> offset_u{};
};

PitBound pit_bound(const ViewPit& pit) noexcept;

// whether p lies more than margin_u (and a slack far above rounding) beyond
// one of the bound's lines, and so farther than margin_u from the pit
bool beyond_pit(const PitBound& bound, const Eigen::Vector2d& p, double margin_u) noexcept;

// derived once from the params (like b2StepContext)
struct PlayerModel {
  PlayerParams params;
  double dt_s = 0.001;
  int delay_ticks = 150;
  int haptic_delay_ticks = 60;
  double command_alpha = 0.0;  // first-order low-pass weight per tick
  double release_alpha = 0.0;  // the same filter when the force falls
  double escalation_N_per_tick = 0.0;
  double noise_gain = 1.0;  // makes the filtered noise unit variance
  int patience_ticks = 3000;
  Eigen::Vector2d workspace_half_u{40.0, 40.0};
};

// the player's state; public for tests and the log
struct PlayerState {
  std::array<Percept, kPerceptRing> ring{};
  int head = -1;  // last written
  int filled = 0;
  HandState hand;
  Eigen::Vector2d command_N{0.0, 0.0};  // the low-passed intent
  Eigen::Vector2d noise_unit{0.0, 0.0};
  Eigen::Vector2d voluntary_N{0.0, 0.0};
  Eigen::Vector2d device_N{0.0, 0.0};
  PlayZone zone = PlayZone::kNone;
  PlayMode mode = PlayMode::kSteer;
  // the decisions drawn when the zone was entered
  bool yield_here = false;
  bool shortcut_here = false;
  // after a fall no more shortcuts to this target, and fewer ever after
  bool burnt = false;
  double shortcut_scale = 1.0;
  Eigen::Vector2d burnt_target_u{0.0, 0.0};
  int takeover_ticks = 0;
  // a ball that does not move toward the aim is stuck on something: detour
  int stuck_ticks = 0;
  int detour_ticks = 0;
  double detour_sign = 1.0;
  int relaxed_ticks = 0;
  bool avoiding = false;
  // the motor noise and the per-approach decisions
  PlayerRandom rng{1};
};

PlayerModel make_player_model(const PlayerParams& params, double m_per_u, double dt_s,
                              const DeviceLimits& limits);

// the aim and zone of a view: via points, escape point, or target centre
Percept perceive(const PlayerParams& params, const GameView& view) noexcept;

// signed distance from p to a view pit (negative inside) and the unit
// direction out of it at the nearest boundary point
double pit_distance_u(const ViewPit& pit, const Eigen::Vector2d& p,
                      Eigen::Vector2d& out_dir) noexcept;

class SimulatedPlayer final : public Stylus, public Onlooker {
 public:
  // m_per_u: the device mapping of the run (ModelParams::hand.m_per_u);
  // hip_start_u: where the hand starts (the ball's start)
  SimulatedPlayer(const PlayerParams& subject, double m_per_u, double dt_s,
                  const Eigen::Vector2d& hip_start_u, const DeviceLimits& limits = {});

  void observe(const GameView& view) noexcept override;
  Eigen::Vector2d read_position_u(std::int64_t tick) noexcept override;
  void write_force_N(const Eigen::Vector3d& force_N) noexcept override;
  DeviceLimits limits() const noexcept override { return limits_; }

  const PlayerModel& model() const noexcept { return model_; }
  const PlayerState& state() const noexcept { return state_; }

 private:
  Percept seen() const noexcept;
  const Percept& at_delay(int ticks) const noexcept;
  void enter_zone(PlayZone zone) noexcept;
  PlayMode choose_mode(const Percept& seen) noexcept;
  Eigen::Vector2d intent_N(const Percept& seen, PlayMode mode) const noexcept;
  Eigen::Vector2d avoidance_N(const Percept& seen) noexcept;
  Eigen::Vector2d noisy_voluntary_N() noexcept;
  Eigen::Vector2d detour_N(const Percept& seen) noexcept;
  void route(const GameView& view, Percept& now) noexcept;

  PlayerModel model_;
  PlayerState state_;
  DeviceLimits limits_;
  // the pits of the last view (static geometry, no delay), each with its
  // bound, derived as the pits are copied
  std::array<ViewPit, kViewMaxPits> pits_{};
  std::array<PitBound, kViewMaxPits> pit_bounds_{};
  int pit_count_ = 0;
  // the route round the original game's cylinders to the current target
  PathPlanner planner_;
  Eigen::Vector2d planned_target_u_{0.0, 0.0};
  bool route_planned_ = false;
  bool roles_exchange_ = false;
  bool roles_explained_ = false;
};

}  // namespace hb::game::player
