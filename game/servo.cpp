#include "game/servo.h"

#include <algorithm>

#include "game/view_builder.h"

namespace hb::game {
namespace {

// the controller's goal: the game's path, unless a custom path was given
Eigen::Vector2d controller_goal(const ServoParams& p, ServoState& state, const RulesOutput& rules,
                                const Eigen::Vector2d& ball_u) {
  const ModelParams& m = p.model;
  if (m.path_points_u.empty()) return rules.path_point_u;
  advance_path(m.path, m.path_points_u, state.path, ball_u);
  return haptics::path_point_u(m.path_points_u, state.path, ball_u);
}

GameSample game_sample(const RulesParams& p, const RulesState& s) {
  GameSample g;
  if (p.targets.empty()) return g;
  g.trial = s.trial;
  g.target = all_trials_done(p, s) ? -1 : current_target(p, s);
  g.collected = s.collected;
  g.countdown = countdown_counts_left(p, s);
  g.in_pit = s.in_pit;
  g.faults = s.faults;
  g.targets = s.targets;
  return g;
}

void emit(TickOutput& out, const Event& e) {
  if (out.event_count < kMaxEventsPerTick)
    out.events[static_cast<std::size_t>(out.event_count++)] = e;
}

bool calibrating(const ServoParams& p, const ServoState& s) {
  return !p.rules.targets.empty() && is_calibration_game(p.condition, s.rules.trial);
}

// the statistics of the calibration (or practice) game set the next block's
// thresholds (L312-318) or seed the adaptive ones (docs/conditions.md); the
// rule is haptics::apply_calibration's, the thresholds live in the state
void finish_calibration(const ServoParams& p, ServoState& s, TickOutput& out, double t_s) {
  const haptics::CalibrationResult r =
      haptics::apply_calibration(p.condition.roles, s.roles, s.calibration);
  s.calibration = haptics::ForceCalibration{};
  Event e;
  e.type = EventType::kCalibration;
  e.t_s = t_s;
  e.trial = s.rules.trial;
  e.count = ++s.calibrations;
  e.tau_low_N = r.tau_low_N;
  e.tau_high_N = r.tau_high_N;
  emit(out, e);
}

void copy_rule_events(const ServoParams& p, ServoState& s, const RulesOutput& rules,
                      TickOutput& out, double t_s) {
  for (int i = 0; i < rules.event_count; ++i) {
    const Event& e = rules.events[static_cast<std::size_t>(i)];
    emit(out, e);
    if (e.type == EventType::kTrialEnd && p.condition.calibrates &&
        is_calibration_game(p.condition, e.trial)) {
      finish_calibration(p, s, out, t_s);
    }
  }
}

// the role model is the one home of the stiffness: a constant policy's
// never changes, the FSM's follows role_step
haptics::Stiffness tick_stiffness(const ServoParams& p, const ServoState& s, bool calib) {
  if (calib) return p.condition.no_guidance;
  return s.stiffness;
}

// the cues follow the most engaged axis: buzz while one axis is in S2,
// tremor while one is in S3 (docs/conditions.md)
haptics::RoleState cue_state(const haptics::RoleOutput& ro) {
  const auto in = [&](haptics::RoleState st) { return ro.state[0] == st || ro.state[1] == st; };
  if (in(haptics::RoleState::kS2)) return haptics::RoleState::kS2;
  if (in(haptics::RoleState::kS3)) return haptics::RoleState::kS3;
  return ro.state[0];
}

void role_events(const haptics::RoleOutput& ro, const Sample& s, TickOutput& out) {
  for (int ch = 0; ch < ro.channels; ++ch) {
    const haptics::RoleEvent& ev = ro.event[static_cast<std::size_t>(ch)];
    if (!ev.exchange) continue;
    Event e;
    e.type = EventType::kRoleExchange;
    e.t_s = s.t_s;
    e.trial = s.game.trial;
    e.axis = ro.channels == 1 ? 2 : ch;
    e.from = static_cast<int>(ev.from);
    e.to = static_cast<int>(ev.to);
    e.initiator = static_cast<int>(ev.initiator);
    e.ball_u = s.ball_u;
    emit(out, e);
  }
}

void step_roles(const ServoParams& p, ServoState& st, bool calib, const Eigen::Vector2d& f_hip,
                TickOutput& out) {
  RoleSample& r = out.sample.roles;
  r.calibrating = calib;
  if (calib) {
    haptics::calibration_add(st.calibration, f_hip);
    // under NG the human alone has control, as the icons show
    show_role_icons(0.0, 1.0, st.view);
    return;
  }
  const haptics::RoleOutput ro = haptics::role_step(p.condition.roles, st.roles, {f_hip});
  if (p.condition.roles.params.policy == haptics::PolicyKind::kFsm) st.stiffness = ro.stiffness;
  r.state = {static_cast<std::uint8_t>(ro.state[0]), static_cast<std::uint8_t>(ro.state[1])};
  r.tau_low_N = ro.tau_low_N;
  r.tau_high_N = ro.tau_high_N;
  r.fraction_below = ro.fraction_below;
  r.fraction_above = ro.fraction_above;
  r.icon_robot = ro.robot_icon_level;
  r.icon_human = ro.human_icon_level;
  role_events(ro, out.sample, out);
  show_role_icons(ro.robot_icon_level, ro.human_icon_level, st.view);
  if (p.condition.cues_on)
    r.cue_y_N = haptics::cue_step(p.condition.cues, st.cues, cue_state(ro)).cue_y_N;
}

// the start of tick state.tick, before the device is read: the rules' step
// on the board as the last tick left it, the controller's goal, and the view
// a player sees (thesis Figure 3.3: the game state the person reacts to)
void begin_tick(const ServoParams& p, ServoState& st) noexcept {
  TickStart& b = st.start;
  b.sample = Sample{};
  Sample& s = b.sample;
  s.t_s = tick_time_s(st.tick, p.model.negotiation.dt_s);
  const physics::BallState ball = st.board.ball();
  s.ball_u = ball.position_u;
  s.ball_velocity_u_per_s = ball.velocity_u_per_s;
  b.rules = rules_step(p.rules, st.rules, st.board, s.t_s);
  s.game = game_sample(p.rules, st.rules);
  s.path_point_u = controller_goal(p, st, b.rules, ball.position_u);
  s.roles.calibrating = calibrating(p, st);
  update_game_view(p.rules, s, st.view);
}

}  // namespace

ServoState::ServoState(const ServoParams& params)
    : board(params.model.board),
      negotiation(haptics::initial_negotiation_state(params.model.board.ball_start_u)),
      roles(haptics::initial_role_state(params.condition.roles)),
      cues(haptics::initial_cue_state(params.condition.cues)) {
  init_game_view(params.model, params.rules, params.condition, view);
  // a constant policy's state (NG: S1, EC: S3), or the FSM's start in S1
  const haptics::RoleModel& rm = params.condition.roles;
  const haptics::RoleState first = rm.params.policy == haptics::PolicyKind::kConstant
                                       ? rm.params.constant_state
                                       : haptics::RoleState::kS1;
  const haptics::StiffnessPair k = haptics::state_stiffness(rm, first, 0);
  stiffness = {Eigen::Vector2d::Constant(k.k_hn_N_per_u),
               Eigen::Vector2d::Constant(k.k_cn_N_per_u)};
  begin_tick(params, *this);
}

TickOutput servo_step(const ServoParams& params, ServoState& state,
                      const TickInput& input) noexcept {
  const ModelParams& m = params.model;
  TickOutput out;
  Sample& s = out.sample;
  s = state.start.sample;
  copy_rule_events(params, state, state.start.rules, out, s.t_s);
  const bool calib = s.roles.calibrating;
  s.hip_u = input.hip_u;

  haptics::NegotiationInput in;
  in.hip_u = s.hip_u;
  in.ball_u = s.ball_u;
  in.ball_velocity_u_per_s = s.ball_velocity_u_per_s;
  in.path_point_u = s.path_point_u;
  in.stiffness = tick_stiffness(params, state, calib);
  const haptics::NegotiationOutput f =
      haptics::negotiation_step(m.negotiation, state.negotiation, in);
  s.nip_u = state.negotiation.nip_u;
  s.cip_u = state.negotiation.cip_u;
  s.f_hip_N = f.f_hip_N;
  s.f_cip_N = f.f_cip_N;
  s.f_ball_N = f.f_ball_N;
  s.stiffness = in.stiffness;
  s.tilt_rad = physics::board_tilt_rad(m.tilt, f.f_drive_N, m.board.ball_mass_kg);
  step_roles(params, state, calib, f.f_hip_N, out);
  // the limit and the ramp act on the board-plane force alone, so that the
  // cue on y never changes what x and z feel (docs/conditions.md)
  const haptics::ForceSafetyOutput safe = haptics::force_safety_step(
      params.safety, state.safety, {f.f_render_N.x(), 0.0, f.f_render_N.y()});
  s.roles.f_out_N = {safe.force_N.x(), s.roles.cue_y_N, safe.force_N.z()};

  state.board.step(f.f_on_ball_N, m.negotiation.dt_s);
  ++state.tick;
  out.finished = all_trials_done(params.rules, state.rules);
  begin_tick(params, state);
  return out;
}

}  // namespace hb::game
