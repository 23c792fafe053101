#pragma once
// The rules of both board games (thesis §3.2 L226-245, §3.4.2 L455-488):
// targets hit in order (original) or held through a countdown (modified),
// pits that imprison the ball and undo the trial's targets, the controller's
// path through the via points, trials and their end messages. Choices:
// docs/game-rules.md. The step allocates nothing; params are built at load.

#include <array>
#include <cstdint>
#include <vector>

#include "game/level.h"
#include "haptics/path_planner.h"
#include "physics/board.h"

namespace hb::game {

// the most events one tick can raise (hit + trial end + message + start)
inline constexpr int kMaxEventsPerTick = 8;

enum class TargetState : std::uint8_t { kUnhit, kCurrent, kDone };

enum class EventType : std::uint8_t {
  kTrialStart,
  kTargetHit,
  kCountdownStart,
  kCountdownReset,
  kTargetCollected,
  kFault,
  kPitExit,
  kTrialEnd,
  kMessage,
  // raised by the servo step, not the rules: role exchanges and calibrations
  kRoleExchange,
  kCalibration,
};

enum class Message : std::uint8_t { kNone, kGoodJob, kMuchBetter, kExcellent, kYouCanDoBetter };

const char* to_string(EventType type) noexcept;
const char* to_string(Message message) noexcept;

struct Event {
  EventType type = EventType::kTrialStart;
  double t_s = 0.0;
  int trial = 0;  // 1-based
  int target = -1;
  int pit = -1;
  int count = 0;  // counts, collected targets or undone targets, by type
  Eigen::Vector2d ball_u{0.0, 0.0};
  double completion_time_s = 0.0;
  Message message = Message::kNone;
  // role exchange: axis (0 x, 1 z, 2 both: one FSM on |F|), states 1..4 and
  // who initiated it (haptics::RoleInitiator)
  int axis = 0;
  int from = 0;
  int to = 0;
  int initiator = 0;
  // calibration: the thresholds fixed for the next block (N), per axis
  Eigen::Vector2d tau_low_N{0.0, 0.0};
  Eigen::Vector2d tau_high_N{0.0, 0.0};
};

// the box that holds a pit (grown by a slack above rounding): a ball out of
// it is out of the pit
struct PitBox {
  Eigen::Vector2d low_u{0.0, 0.0};
  Eigen::Vector2d high_u{0.0, 0.0};
};

struct RulesParams {
  GameVersion version = GameVersion::kModified;
  std::vector<physics::Cylinder> targets;
  std::vector<Pit> pits;
  std::vector<ViaPoints> via_points;
  // the order of each trial, drawn at load (docs/levels.md)
  std::vector<std::vector<int>> orders;
  // trials to play; 0: no limit
  int trials = 0;
  // the modified game's count of 10 (L468); a count's length is a choice
  int countdown_counts = 10;
  double count_s = 0.5;
  // the ball leaves the target only this far beyond its rim (no chatter)
  double leave_margin_u = 0.25;
  // the controller's path advances within this distance of a via point
  // (ModelParams::path.reach_radius_u, controller.reach_radius_u)
  double reach_radius_u = 3.0;
  // the original game's controller routes round the cylinders on this board
  Eigen::Vector2d board_half_u{20.0, 20.0};
  double ball_radius_u = 4.0;
  // completion-time improvements for the end messages (docs/game-rules.md)
  double much_better_gain = 0.10;
  double excellent_gain = 0.25;
  // derived at load
  std::int64_t count_ticks = 500;
  // one per pit, so that a tick tests only the pits near the ball
  std::vector<PitBox> pit_boxes;
};

struct RulesState {
  int trial = 1;
  double trial_start_s = 0.0;
  int order_pos = 0;
  std::array<TargetState, kMaxTargets> targets{};
  int collected = 0;
  int faults = 0;
  // ticks left of the countdown, -1 when not counting
  std::int64_t countdown_ticks = -1;
  int in_pit = -1;
  // modified path: 0 to the entrance, 1 to the target, 2 out by the exit
  int via_stage = 0;
  int exit_of = -1;  // the target whose exit the path leads through
  double previous_completion_s = -1.0;
  int trials_done = 0;
  bool started = false;
  // the original game's route to the current target (planned when it changes)
  haptics::PathPlanner route;
  int routed_target = -1;
};

struct RulesOutput {
  Eigen::Vector2d path_point_u{0.0, 0.0};
  std::array<Event, kMaxEventsPerTick> events{};
  int event_count = 0;
};

// derives the per-tick constants and the trial orders; the board, the ball
// and the reach radius come from `model` after the config is applied; throws
// std::invalid_argument naming the field on bad values
RulesParams make_rules_params(const Level& level, const ModelParams& model, int trials,
                              std::uint64_t seed, int first_order = 0);

// the per-tick constants (count_ticks, pit_boxes); call again after changing params;
// throws std::invalid_argument naming the field
void derive_rules_constants(RulesParams& params);

// one tick at time t_s, before the physics step: reads the ball and its
// contacts, closes and opens the pits' walls
RulesOutput rules_step(const RulesParams& params, RulesState& state, physics::Board& board,
                       double t_s) noexcept;

// the current target's cylinder index, or -1 when there are no targets
int current_target(const RulesParams& params, const RulesState& state) noexcept;

// counts left on the countdown (10 .. 1), or -1 when not counting
int countdown_counts_left(const RulesParams& params, const RulesState& state) noexcept;

bool all_trials_done(const RulesParams& params, const RulesState& state) noexcept;

}  // namespace hb::game
