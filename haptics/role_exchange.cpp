#include "haptics/role_exchange.h"

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "haptics/servo_period.h"

namespace hb::haptics {
namespace {

// a rounding guard: 0.9 * 500 must count as 450, not 450.0000000001
constexpr double kCountEpsilon = 1e-9;

[[noreturn]] void reject(const std::string& field, double value, const char* rule) {
  throw std::invalid_argument("role params: " + field + " = " + std::to_string(value) + " " + rule);
}

void require_positive(const std::string& field, double value) {
  if (!std::isfinite(value) || value <= 0.0) reject(field, value, "must be positive and finite");
}

void require_non_negative(const std::string& field, double value) {
  if (!std::isfinite(value) || value < 0.0) reject(field, value, "must be finite and >= 0");
}

void validate_pair(const std::string& name, const StiffnessPair& k) {
  require_non_negative(name + ".k_hn_N_per_u", k.k_hn_N_per_u);
  require_non_negative(name + ".k_cn_N_per_u", k.k_cn_N_per_u);
  if (k.k_hn_N_per_u + k.k_cn_N_per_u <= 0.0) {
    reject(name + ".k_hn_N_per_u + k_cn_N_per_u", 0.0, "must be positive (control shares)");
  }
}

int ticks_of(const std::string& field, double duration_s, double dt_s) {
  require_positive(field, duration_s);
  const double ticks = std::round(duration_s / dt_s);
  if (ticks < 1.0) reject(field, duration_s, "is shorter than one tick");
  if (ticks > 1e9) reject(field, duration_s, "is too long");
  return static_cast<int>(ticks);
}

void validate_fixed_thresholds(const RoleParams& p) {
  for (int a = 0; a < 2; ++a) {
    const std::string axis = a == 0 ? "[x]" : "[z]";
    const double low = p.tau_low_N[a];
    const double high = p.tau_high_N[a];
    if (!std::isfinite(low)) reject("tau_low_N" + axis, low, "must be finite");
    if (!std::isfinite(high)) reject("tau_high_N" + axis, high, "must be finite");
    if (low > high) reject("tau_low_N" + axis, low, "must not exceed tau_high_N");
  }
}

void validate_adaptive(const RoleParams& p) {
  if (!std::isfinite(p.seed_mean_N)) reject("seed_mean_N", p.seed_mean_N, "must be finite");
  require_non_negative("seed_sigma_N", p.seed_sigma_N);
}

void compile_window(const RoleParams& p, RoleModel& m) {
  m.window_ticks = ticks_of("window_s", p.window_s, kServoPeriod_s);
  if (m.window_ticks > kWindowCapacity_ticks) {
    reject("window_s", p.window_s, "exceeds the window capacity of 2048 ticks");
  }
  if (!std::isfinite(p.window_fraction) || p.window_fraction <= 0.0 || p.window_fraction >= 1.0) {
    reject("window_fraction", p.window_fraction, "must lie in (0, 1)");
  }
  const double share = p.window_fraction * m.window_ticks + kCountEpsilon;
  m.required_ticks = static_cast<int>(std::floor(share)) + 1;
  if (m.required_ticks > m.window_ticks) {
    reject("window_fraction", p.window_fraction, "leaves no count above it in the window");
  }
}

void compile_fsm(const RoleParams& p, RoleModel& m) {
  compile_window(p, m);
  m.transition_ticks = ticks_of("transition_s", p.transition_s, kServoPeriod_s);
  const double n = m.transition_ticks;
  m.dk_hn_N_per_u_per_tick = (p.robot_end.k_hn_N_per_u - p.human_end.k_hn_N_per_u) / n;
  m.dk_cn_N_per_u_per_tick = (p.robot_end.k_cn_N_per_u - p.human_end.k_cn_N_per_u) / n;
  if (p.thresholds == ThresholdMode::kFixed) {
    validate_fixed_thresholds(p);
  } else {
    validate_adaptive(p);
    m.adapt_alpha = forgetting_alpha(p.adapt_time_constant_s, kServoPeriod_s);
  }
}

bool is_transition(RoleState st) {
  return st == RoleState::kS2 || st == RoleState::kS4;
}

void window_reset(ForceWindow& w) {
  w.head = 0;
  w.filled = 0;
  w.below = 0;
  w.above = 0;
}

// running counts: the flag leaving a full window is subtracted
void window_push(ForceWindow& w, int length, bool below, bool above) {
  const auto at = static_cast<std::size_t>(w.head);  // 0 <= head < length <= capacity
  if (w.filled == length) {
    const std::uint8_t old = w.flags[at];
    w.below -= old & 1;
    w.above -= (old >> 1) & 1;
  } else {
    ++w.filled;
  }
  w.flags[at] = static_cast<std::uint8_t>((below ? 1 : 0) | (above ? 2 : 0));
  w.below += below ? 1 : 0;
  w.above += above ? 1 : 0;
  if (++w.head == length) w.head = 0;
}

ForceThresholds channel_thresholds(const RoleModel& m, const RoleChannel& c) {
  if (m.params.thresholds == ThresholdMode::kAdaptive) return forgetting_thresholds(c.moments);
  return c.fixed;
}

RoleEvent enter(RoleChannel& c, RoleState to, RoleInitiator who) {
  RoleEvent ev;
  ev.changed = true;
  ev.from = c.state;
  ev.to = to;
  ev.initiator = who;
  ev.exchange = who == RoleInitiator::kHumanHandover || who == RoleInitiator::kHumanTakeover;
  c.state = to;
  c.ticks_in_state = 0;
  window_reset(c.window);
  return ev;
}

void push_sample(const RoleModel& m, RoleChannel& c, double f_N, bool finite,
                 const ForceThresholds& th) {
  window_push(c.window, m.window_ticks, finite && f_N < th.low_N, finite && f_N > th.high_N);
}

// the window rule of L275 / L453, checked only once the window is full
RoleEvent check_rule(const RoleModel& m, RoleChannel& c) {
  if (c.window.filled < m.window_ticks) return {};
  if (c.state == RoleState::kS1 && c.window.below >= m.required_ticks) {
    return enter(c, RoleState::kS2, RoleInitiator::kHumanHandover);
  }
  if (c.state == RoleState::kS3 && c.window.above >= m.required_ticks) {
    return enter(c, RoleState::kS4, RoleInitiator::kHumanTakeover);
  }
  return {};
}

// a ramp runs transition_ticks ticks; its end starts a fresh window
RoleEvent advance(const RoleModel& m, RoleChannel& c, double f_N, bool finite,
                  const ForceThresholds& th) {
  if (is_transition(c.state)) {
    if (++c.ticks_in_state < m.transition_ticks) return {};
    const RoleState end = c.state == RoleState::kS2 ? RoleState::kS3 : RoleState::kS1;
    const RoleEvent done = enter(c, end, RoleInitiator::kTimer);
    push_sample(m, c, f_N, finite, th);
    return done;
  }
  ++c.ticks_in_state;
  push_sample(m, c, f_N, finite, th);
  return check_rule(m, c);
}

bool adapts(const RoleModel& m, RoleState before) {
  if (m.params.thresholds != ThresholdMode::kAdaptive) return false;
  return !m.params.adapt_only_in_s1 || before == RoleState::kS1;
}

// the sample is compared with the thresholds in force before it is learned
RoleEvent channel_step(const RoleModel& m, RoleChannel& c, double f_N, bool finite) {
  const ForceThresholds th = channel_thresholds(m, c);
  const RoleState before = c.state;
  const RoleEvent ev = advance(m, c, f_N, finite, th);
  if (finite && adapts(m, before)) forgetting_add(c.moments, m.adapt_alpha, f_N);
  return ev;
}

Eigen::Vector2d compared_force(const RoleModel& m, const Eigen::Vector2d& f_hip_N) {
  if (m.params.layout == FsmLayout::kPerAxis) return f_hip_N.cwiseAbs();
  return Eigen::Vector2d::Constant(f_hip_N.norm());
}

std::size_t channel_of_axis(const RoleModel& m, std::size_t axis) {
  return m.params.layout == FsmLayout::kPerAxis ? axis : 0;
}

void fill_fsm_outputs(const RoleModel& m, const RolePolicyState& s, RoleOutput& out) {
  const double window = m.window_ticks;
  for (int a = 0; a < 2; ++a) {
    const auto ai = static_cast<std::size_t>(a);
    const RoleChannel& c = s.channel[channel_of_axis(m, ai)];
    const ForceThresholds th = channel_thresholds(m, c);
    out.state[ai] = c.state;
    out.tau_low_N[a] = th.low_N;
    out.tau_high_N[a] = th.high_N;
    out.fraction_below[a] = c.window.below / window;
    out.fraction_above[a] = c.window.above / window;
    const StiffnessPair k = state_stiffness(m, c.state, c.ticks_in_state);
    out.stiffness.k_hn_N_per_u[a] = k.k_hn_N_per_u;
    out.stiffness.k_cn_N_per_u[a] = k.k_cn_N_per_u;
  }
}

void fill_constant_outputs(const RoleModel& m, RoleOutput& out) {
  const StiffnessPair k = state_stiffness(m, m.params.constant_state, 0);
  out.state = {m.params.constant_state, m.params.constant_state};
  out.stiffness.k_hn_N_per_u.setConstant(k.k_hn_N_per_u);
  out.stiffness.k_cn_N_per_u.setConstant(k.k_cn_N_per_u);
}

void fill_levels(RoleOutput& out) {
  const Eigen::Vector2d& k_hn = out.stiffness.k_hn_N_per_u;
  const Eigen::Vector2d& k_cn = out.stiffness.k_cn_N_per_u;
  out.robot_level = k_cn.cwiseQuotient(k_hn + k_cn);
  out.human_level = Eigen::Vector2d::Ones() - out.robot_level;
  out.robot_icon_level = out.robot_level.mean();
  out.human_icon_level = 1.0 - out.robot_icon_level;
}

}  // namespace

void fix_thresholds(RoleParams& p, double low_N, double high_N) noexcept {
  p.thresholds = ThresholdMode::kFixed;
  p.tau_low_N.setConstant(low_N);
  p.tau_high_N.setConstant(high_N);
}

CalibrationResult apply_calibration(const RoleModel& m, RolePolicyState& s,
                                    const ForceCalibration& c) noexcept {
  RolePolicyState next = initial_role_state(m);
  const bool adaptive = m.params.thresholds == ThresholdMode::kAdaptive;
  // what the channels compare (docs/roles.md, "What is compared")
  const bool per_axis = !adaptive && m.params.layout == FsmLayout::kPerAxis;
  const RunningMoments* compared[2] = {per_axis ? &c.abs_x : &c.norm,
                                       per_axis ? &c.abs_z : &c.norm};
  CalibrationResult r;
  r.applied = compared[0]->count > 0 && compared[1]->count > 0;
  for (int ch = 0; ch < 2; ++ch) {
    RoleChannel& n = next.channel[static_cast<std::size_t>(ch)];
    const RoleChannel& old = s.channel[static_cast<std::size_t>(ch)];
    const RunningMoments& mo = *compared[ch];
    const double sigma = moments_sigma_N(mo);
    const ForceThresholds th{mo.mean_N - sigma, mo.mean_N + sigma};
    if (adaptive) {
      n.moments = r.applied ? forgetting_seed(mo.mean_N, sigma) : old.moments;
    } else {
      n.fixed = r.applied ? th : old.fixed;
    }
    const ForceThresholds in_force =
        adaptive ? (r.applied ? th : forgetting_thresholds(old.moments)) : n.fixed;
    r.tau_low_N[ch] = in_force.low_N;
    r.tau_high_N[ch] = in_force.high_N;
  }
  s = next;
  return r;
}

RoleModel compile_role_model(const RoleParams& p) {
  RoleModel m;
  m.params = p;
  validate_pair("human_end", p.human_end);
  validate_pair("robot_end", p.robot_end);
  m.channels = p.layout == FsmLayout::kPerAxis ? 2 : 1;
  if (p.policy == PolicyKind::kFsm) {
    compile_fsm(p, m);
  } else if (is_transition(p.constant_state)) {
    reject("constant_state", static_cast<int>(p.constant_state), "must be S1 or S3");
  }
  return m;
}

RolePolicyState initial_role_state(const RoleModel& m) noexcept {
  RolePolicyState s;
  for (std::size_t ch = 0; ch < s.channel.size(); ++ch) {
    RoleChannel& c = s.channel[ch];
    c.fixed = {m.params.tau_low_N[static_cast<Eigen::Index>(ch)],
               m.params.tau_high_N[static_cast<Eigen::Index>(ch)]};
    c.moments = forgetting_seed(m.params.seed_mean_N, m.params.seed_sigma_N);
  }
  return s;
}

StiffnessPair state_stiffness(const RoleModel& m, RoleState st, int ticks_in_state) noexcept {
  const StiffnessPair& human = m.params.human_end;
  const StiffnessPair& robot = m.params.robot_end;
  const double steps = ticks_in_state + 1;
  switch (st) {
    case RoleState::kS1:
      return human;
    case RoleState::kS3:
      return robot;
    case RoleState::kS2:
      return {human.k_hn_N_per_u + m.dk_hn_N_per_u_per_tick * steps,
              human.k_cn_N_per_u + m.dk_cn_N_per_u_per_tick * steps};
    case RoleState::kS4:
      return {robot.k_hn_N_per_u - m.dk_hn_N_per_u_per_tick * steps,
              robot.k_cn_N_per_u - m.dk_cn_N_per_u_per_tick * steps};
  }
  return human;
}

RoleOutput role_step(const RoleModel& m, RolePolicyState& s, const RoleInput& in) noexcept {
  RoleOutput out;
  out.channels = m.channels;
  const bool finite = in.f_hip_N.allFinite();
  if (!finite) ++s.bad_numbers;
  const Eigen::Vector2d force = compared_force(m, in.f_hip_N);
  out.user_force_N = finite ? force : Eigen::Vector2d::Zero();
  if (m.params.policy == PolicyKind::kConstant) {
    fill_constant_outputs(m, out);
  } else {
    for (int ch = 0; ch < m.channels; ++ch) {
      const auto i = static_cast<std::size_t>(ch);  // 0 <= ch < channels <= 2
      out.event[i] = channel_step(m, s.channel[i], force[ch], finite);
    }
    fill_fsm_outputs(m, s, out);
  }
  fill_levels(out);
  return out;
}

}  // namespace hb::haptics
