#include "game/rules.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "haptics/polygon.h"
#include "haptics/segment.h"
#include "haptics/servo_period.h"

namespace hb::game {
namespace {

// the orders drawn at load for a run without a trial limit; later trials
// reuse them cyclically
constexpr int kUnlimitedOrders = 1000;
// how far along its route round the cylinders the controller looks for a
// point in sight (u; the simulated player's choice, two ball diameters)
constexpr double kRouteLookahead_u = 16.0;
// a pit is skipped only when the ball is this far out of its box, far above
// the rounding of the even-odd test (about 1e-14 u), so that skipping never
// changes whether the ball is in it (u)
constexpr double kBoxSlack_u = 1e-9;

const std::vector<int>& order_of(const RulesParams& p, int trial) {
  return p.orders[static_cast<std::size_t>(trial - 1) % p.orders.size()];
}

void emit(RulesOutput& out, const Event& e) {
  if (out.event_count < kMaxEventsPerTick)
    out.events[static_cast<std::size_t>(out.event_count++)] = e;
}

Event event_at(EventType type, double t_s, const RulesState& s, const Eigen::Vector2d& ball) {
  Event e;
  e.type = type;
  e.t_s = t_s;
  e.trial = s.trial;
  e.ball_u = ball;
  return e;
}

// every target back to unhit, the first of the order current
void restart_targets(const RulesParams& p, RulesState& s) {
  s.targets.fill(TargetState::kUnhit);
  s.order_pos = 0;
  s.collected = 0;
  s.countdown_ticks = -1;
  s.targets[static_cast<std::size_t>(order_of(p, s.trial).front())] = TargetState::kCurrent;
}

void start_trial(const RulesParams& p, RulesState& s, double t_s, const Eigen::Vector2d& ball,
                 RulesOutput& out) {
  s.trial_start_s = t_s;
  s.faults = 0;
  restart_targets(p, s);
  s.started = true;
  emit(out, event_at(EventType::kTrialStart, t_s, s, ball));
}

Message message_for(const RulesParams& p, double previous_s, double now_s) {
  if (previous_s <= 0.0) return Message::kGoodJob;
  if (now_s >= previous_s) return Message::kYouCanDoBetter;
  const double gain = (previous_s - now_s) / previous_s;
  if (gain >= p.excellent_gain) return Message::kExcellent;
  return gain >= p.much_better_gain ? Message::kMuchBetter : Message::kGoodJob;
}

void end_trial(const RulesParams& p, RulesState& s, double t_s, const Eigen::Vector2d& ball,
               RulesOutput& out) {
  Event end = event_at(EventType::kTrialEnd, t_s, s, ball);
  // whole ticks, so that the time prints as it reads (98.136, not 98.13600000000001)
  end.completion_time_s = std::round((t_s - s.trial_start_s) / haptics::kServoPeriod_s) /
                          std::round(1.0 / haptics::kServoPeriod_s);
  end.count = s.faults;
  emit(out, end);
  if (p.version == GameVersion::kModified) {
    Event m = event_at(EventType::kMessage, t_s, s, ball);
    m.message = message_for(p, s.previous_completion_s, end.completion_time_s);
    emit(out, m);
  }
  s.previous_completion_s = end.completion_time_s;
  ++s.trials_done;
  if (all_trials_done(p, s)) return;
  ++s.trial;
  start_trial(p, s, t_s, ball, out);
}

// the current target is done; the next becomes current, or the trial ends
void complete_target(const RulesParams& p, RulesState& s, double t_s, const Eigen::Vector2d& ball,
                     RulesOutput& out) {
  const int target = current_target(p, s);
  s.targets[static_cast<std::size_t>(target)] = TargetState::kDone;
  ++s.collected;
  s.countdown_ticks = -1;
  s.exit_of = target;
  s.via_stage = p.version == GameVersion::kModified ? 2 : 0;
  const auto& order = order_of(p, s.trial);
  if (++s.order_pos < static_cast<int>(order.size())) {
    s.targets[static_cast<std::size_t>(order[static_cast<std::size_t>(s.order_pos)])] =
        TargetState::kCurrent;
    return;
  }
  end_trial(p, s, t_s, ball, out);
  // a new trial that starts on the target just collected: the ball is in its
  // corridor already, so the path goes back to the target, not out by its
  // exit first (which only began a tug of war with a player heading for the
  // target it sees, docs/game-rules.md)
  if (s.via_stage == 2 && current_target(p, s) == s.exit_of) {
    s.via_stage = 1;
    s.exit_of = -1;
  }
}

void original_rules(const RulesParams& p, RulesState& s, const physics::Board& board, double t_s,
                    RulesOutput& out) {
  const int target = current_target(p, s);
  if (!board.ball_touches_cylinder(static_cast<std::size_t>(target))) return;
  Event hit = event_at(EventType::kTargetHit, t_s, s, board.ball().position_u);
  hit.target = target;
  emit(out, hit);
  complete_target(p, s, t_s, board.ball().position_u, out);
}

void countdown_rules(const RulesParams& p, RulesState& s, const Eigen::Vector2d& ball, double t_s,
                     RulesOutput& out) {
  const int target = current_target(p, s);
  const physics::Cylinder& c = p.targets[static_cast<std::size_t>(target)];
  const double d = (ball - c.centre_u).norm();
  const bool counting = s.countdown_ticks >= 0;
  if (!counting && d <= c.radius_u) {
    s.countdown_ticks = p.countdown_counts * p.count_ticks;
    Event e = event_at(EventType::kCountdownStart, t_s, s, ball);
    e.target = target;
    e.count = p.countdown_counts;
    emit(out, e);
  } else if (counting && d > c.radius_u + p.leave_margin_u) {
    Event e = event_at(EventType::kCountdownReset, t_s, s, ball);
    e.target = target;
    e.count = countdown_counts_left(p, s);
    s.countdown_ticks = -1;
    emit(out, e);
  } else if (counting && --s.countdown_ticks == 0) {
    Event e = event_at(EventType::kTargetCollected, t_s, s, ball);
    e.target = target;
    e.count = s.collected + 1;
    emit(out, e);
    complete_target(p, s, t_s, ball, out);
  }
}

// the pit's corners' box, grown by the slack
PitBox box_of(const Pit& pit) {
  PitBox b{pit.polygon_u.front(), pit.polygon_u.front()};
  for (const Eigen::Vector2d& c : pit.polygon_u) {
    b.low_u = b.low_u.cwiseMin(c);
    b.high_u = b.high_u.cwiseMax(c);
  }
  b.low_u.array() -= kBoxSlack_u;
  b.high_u.array() += kBoxSlack_u;
  return b;
}

bool in_box(const PitBox& b, const Eigen::Vector2d& q) {
  return q.x() >= b.low_u.x() && q.x() <= b.high_u.x() && q.y() >= b.low_u.y() &&
         q.y() <= b.high_u.y();
}

// the even-odd test, after the box (a pit without a derived box is tested)
bool ball_in_pit(const RulesParams& p, std::size_t i, const Eigen::Vector2d& ball) {
  if (i < p.pit_boxes.size() && !in_box(p.pit_boxes[i], ball)) return false;
  return haptics::inside_polygon(p.pits[i].polygon_u, ball);
}

// falling in is a fault that undoes the trial's targets (L470-472); the
// pit's walls close so that only the entrance lets the ball out
void pit_rules(const RulesParams& p, RulesState& s, physics::Board& board, double t_s,
               RulesOutput& out) {
  const Eigen::Vector2d ball = board.ball().position_u;
  if (s.in_pit >= 0) {
    if (ball_in_pit(p, static_cast<std::size_t>(s.in_pit), ball)) return;
    Event e = event_at(EventType::kPitExit, t_s, s, ball);
    e.pit = s.in_pit;
    emit(out, e);
    board.set_gate_closed(static_cast<std::size_t>(s.in_pit), false);
    s.in_pit = -1;
    return;
  }
  for (std::size_t i = 0; i < p.pits.size(); ++i) {
    if (!ball_in_pit(p, i, ball)) continue;
    Event e = event_at(EventType::kFault, t_s, s, ball);
    e.pit = static_cast<int>(i);
    e.count = s.collected;  // targets undone
    emit(out, e);
    s.in_pit = static_cast<int>(i);
    ++s.faults;
    board.set_gate_closed(i, true);
    restart_targets(p, s);
    // after the escape the path starts over at the first target's entrance
    s.via_stage = 0;
    s.exit_of = -1;
    return;
  }
}

bool in_corridor(const ViaPoints& v, const Eigen::Vector2d& ball, double reach_u) {
  return haptics::segment_distance(v.entrance_u, v.target_u, ball) <= reach_u;
}

// the modified game's path: entrance, target, exit of each target (L479-488)
Eigen::Vector2d via_path(const RulesParams& p, RulesState& s, const Eigen::Vector2d& ball) {
  if (s.in_pit >= 0) return p.pits[static_cast<std::size_t>(s.in_pit)].escape_u;
  if (s.via_stage == 2 && s.exit_of >= 0) {
    // out by the exit: reached, or already farther from the collected target
    // than the exit is (a ball that left the corridor some other way is out;
    // pulling it back would only start a tug of war with the player)
    const ViaPoints& left = p.via_points[static_cast<std::size_t>(s.exit_of)];
    const bool out = (ball - left.exit_u).norm() <= p.reach_radius_u ||
                     (ball - left.target_u).norm() >= (left.exit_u - left.target_u).norm();
    if (!out) return left.exit_u;
    s.via_stage = 0;
  }
  const ViaPoints& v = p.via_points[static_cast<std::size_t>(current_target(p, s))];
  // a ball at the entrance or already in the corridor (within reach of the
  // line from the entrance to the target) goes on to the target; one merely
  // nearer the target than the entrance is (beside the corridor, say just out
  // of a pit) still goes round by the entrance
  if (s.via_stage == 0 && in_corridor(v, ball, p.reach_radius_u)) s.via_stage = 1;
  return s.via_stage == 0 ? v.entrance_u : v.target_u;
}

// the original game's path: to the target, round the cylinders in the way
// (the same planner as the simulated player's, planned once per target)
Eigen::Vector2d routed_path(const RulesParams& p, RulesState& s, const Eigen::Vector2d& ball) {
  const int target = current_target(p, s);
  if (s.routed_target != target) {
    // the original game's targets are all solid, so their indices stay the goal's
    std::array<player::ViewObstacle, player::kViewMaxObstacles> solid{};
    const std::size_t n = solid_obstacles(p.targets, solid);
    s.route.plan_from({p.board_half_u, p.ball_radius_u, std::span(solid.data(), n), target}, ball);
    s.routed_target = target;
  }
  // a target beyond the planner's obstacles (more than 16 cylinders): straight
  if (!s.route.planned()) return p.targets[static_cast<std::size_t>(target)].centre_u;
  return s.route.aim(ball, kRouteLookahead_u);
}

Eigen::Vector2d path_point(const RulesParams& p, RulesState& s, const Eigen::Vector2d& ball) {
  if (p.version == GameVersion::kModified && !p.via_points.empty()) return via_path(p, s, ball);
  if (p.targets.empty()) return ball;
  return routed_path(p, s, ball);
}

}  // namespace

const char* to_string(EventType type) noexcept {
  switch (type) {
    case EventType::kTrialStart:
      return "trial_start";
    case EventType::kTargetHit:
      return "target_hit";
    case EventType::kCountdownStart:
      return "countdown_start";
    case EventType::kCountdownReset:
      return "countdown_reset";
    case EventType::kTargetCollected:
      return "target_collected";
    case EventType::kFault:
      return "fault";
    case EventType::kPitExit:
      return "pit_exit";
    case EventType::kTrialEnd:
      return "trial_end";
    case EventType::kMessage:
      return "message";
    case EventType::kRoleExchange:
      return "role_exchange";
    case EventType::kCalibration:
      return "calibration";
  }
  return "unknown";
}

const char* to_string(Message message) noexcept {
  switch (message) {
    case Message::kGoodJob:
      return "Good job";
    case Message::kMuchBetter:
      return "Much better";
    case Message::kExcellent:
      return "Excellent";
    case Message::kYouCanDoBetter:
      return "You can do better";
    case Message::kNone:
      break;
  }
  return "";
}

void derive_rules_constants(RulesParams& p) {
  if (!(p.count_s > 0.0) || !std::isfinite(p.count_s))
    throw std::invalid_argument("rules.count_s: must be > 0");
  if (p.countdown_counts < 1) throw std::invalid_argument("rules.countdown_counts: must be >= 1");
  p.count_ticks = std::max<std::int64_t>(1, std::llround(p.count_s / haptics::kServoPeriod_s));
  p.pit_boxes.clear();
  for (const Pit& pit : p.pits) p.pit_boxes.push_back(box_of(pit));
}

RulesParams make_rules_params(const Level& level, const ModelParams& model, int trials,
                              std::uint64_t seed, int first_order) {
  if (static_cast<int>(level.cylinders.size()) > kMaxTargets) {
    throw std::invalid_argument("cylinders: at most " + std::to_string(kMaxTargets) + " targets");
  }
  if (trials < 0) throw std::invalid_argument("--trials: must be >= 0");
  if (first_order < 0) throw std::invalid_argument("first order: must be >= 0");
  RulesParams p;
  p.version = level.version;
  p.targets = level.cylinders;
  p.pits = level.pits;
  p.via_points = level.via_points;
  // the model's (config-applied) board and reach, the controller's one owner
  p.reach_radius_u = model.path.reach_radius_u;
  p.board_half_u = {model.board.width_u / 2.0, model.board.depth_u / 2.0};
  p.ball_radius_u = model.board.ball_radius_u;
  p.trials = trials;
  const int n_orders = trials > 0 ? trials : kUnlimitedOrders;
  for (int t = 0; t < n_orders; ++t) p.orders.push_back(trial_order(level, first_order + t, seed));
  derive_rules_constants(p);
  return p;
}

RulesOutput rules_step(const RulesParams& p, RulesState& s, physics::Board& board,
                       double t_s) noexcept {
  RulesOutput out;
  const Eigen::Vector2d ball = board.ball().position_u;
  out.path_point_u = ball;
  if (p.targets.empty() || all_trials_done(p, s)) return out;
  if (!s.started) start_trial(p, s, t_s, ball, out);
  if (!p.pits.empty()) pit_rules(p, s, board, t_s, out);
  if (s.in_pit < 0) {
    if (p.version == GameVersion::kOriginal) {
      original_rules(p, s, board, t_s, out);
    } else {
      countdown_rules(p, s, ball, t_s, out);
    }
  }
  if (!all_trials_done(p, s)) out.path_point_u = path_point(p, s, ball);
  return out;
}

int current_target(const RulesParams& p, const RulesState& s) noexcept {
  if (p.targets.empty()) return -1;
  const auto& order = order_of(p, s.trial);
  return order[static_cast<std::size_t>(
      std::min<int>(s.order_pos, static_cast<int>(order.size()) - 1))];
}

int countdown_counts_left(const RulesParams& p, const RulesState& s) noexcept {
  if (s.countdown_ticks < 0) return -1;
  return static_cast<int>((s.countdown_ticks + p.count_ticks - 1) / p.count_ticks);
}

bool all_trials_done(const RulesParams& p, const RulesState& s) noexcept {
  return p.trials > 0 && s.trials_done >= p.trials;
}

}  // namespace hb::game
