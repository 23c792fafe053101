#include "haptics/cues.h"

#include "haptics/servo_period.h"
#include "haptics/splitmix64.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hb::haptics {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

[[noreturn]] void reject(const char* field, double value, const char* rule) {
  throw std::invalid_argument(std::string("cue params: ") + field + " = " + std::to_string(value) +
                              " " + rule);
}

void require_positive(const char* field, double value) {
  if (!std::isfinite(value) || value <= 0.0) reject(field, value, "must be positive and finite");
}

void require_amplitude(const char* field, double value) {
  if (!std::isfinite(value) || value < 0.0) reject(field, value, "must be finite and >= 0");
  if (value > kCueAmplitudeLimit_N) reject(field, value, "exceeds the device's 1.4 N");
}

void require_below_nyquist(const char* field, double f_Hz, double dt_s) {
  require_positive(field, f_Hz);
  if (f_Hz >= 0.5 / dt_s) reject(field, f_Hz, "must be below half the servo rate");
}

double draw_tremor_Hz(const CueParams& p, std::uint64_t& rng) {
  // the top 53 bits give a uniform double in [0, 1)
  const double u = unit_interval(splitmix64_next(rng));
  return p.tremor_min_Hz + (p.tremor_max_Hz - p.tremor_min_Hz) * u;
}

double smoothstep(double u) {
  return u * u * (3.0 - 2.0 * u);
}

// the frequency glides between targets with zero slope at each target (C1)
double advance_tremor_Hz(const CueModel& m, CueState& s) {
  const double w = smoothstep(s.hold_tick * m.hold_step);
  const double f = s.tremor_from_Hz + (s.tremor_to_Hz - s.tremor_from_Hz) * w;
  if (++s.hold_tick == m.hold_ticks) {
    s.hold_tick = 0;
    s.tremor_from_Hz = s.tremor_to_Hz;
    s.tremor_to_Hz = draw_tremor_Hz(m.params, s.rng);
  }
  return f;
}

double wrap_phase(double phase_rad) {
  return phase_rad >= kTwoPi ? phase_rad - kTwoPi : phase_rad;
}

double approach(double envelope, bool on, double step) {
  return on ? std::min(envelope + step, 1.0) : std::max(envelope - step, 0.0);
}

}  // namespace

CueModel compile_cue_model(const CueParams& p) {
  require_below_nyquist("buzz_frequency_Hz", p.buzz_frequency_Hz, kServoPeriod_s);
  require_below_nyquist("tremor_min_Hz", p.tremor_min_Hz, kServoPeriod_s);
  require_below_nyquist("tremor_max_Hz", p.tremor_max_Hz, kServoPeriod_s);
  if (p.tremor_min_Hz > p.tremor_max_Hz) {
    reject("tremor_min_Hz", p.tremor_min_Hz, "must not exceed tremor_max_Hz");
  }
  require_amplitude("buzz_amplitude_N", p.buzz_amplitude_N);
  require_amplitude("tremor_amplitude_N", p.tremor_amplitude_N);
  require_positive("tremor_hold_s", p.tremor_hold_s);
  if (!std::isfinite(p.fade_s) || p.fade_s < 0.0) reject("fade_s", p.fade_s, "must be >= 0");
  CueModel m;
  m.params = p;
  m.buzz_dphase_rad = kTwoPi * p.buzz_frequency_Hz * kServoPeriod_s;
  m.two_pi_dt_s = kTwoPi * kServoPeriod_s;
  const double fade_ticks = std::round(p.fade_s / kServoPeriod_s);
  m.fade_step = fade_ticks >= 1.0 ? 1.0 / fade_ticks : 1.0;
  const double hold_ticks = std::round(p.tremor_hold_s / kServoPeriod_s);
  if (hold_ticks < 1.0 || hold_ticks > 1e9) {
    reject("tremor_hold_s", p.tremor_hold_s, "must span 1 to 1e9 ticks");
  }
  m.hold_ticks = static_cast<int>(hold_ticks);
  m.hold_step = 1.0 / hold_ticks;
  return m;
}

CueState initial_cue_state(const CueModel& m) noexcept {
  CueState s;
  s.rng = m.params.seed;
  s.tremor_from_Hz = draw_tremor_Hz(m.params, s.rng);
  s.tremor_to_Hz = draw_tremor_Hz(m.params, s.rng);
  return s;
}

CueOutput cue_step(const CueModel& m, CueState& s, RoleState state) noexcept {
  CueOutput out;
  out.tremor_frequency_Hz = advance_tremor_Hz(m, s);
  s.buzz_phase_rad = wrap_phase(s.buzz_phase_rad + m.buzz_dphase_rad);
  s.tremor_phase_rad = wrap_phase(s.tremor_phase_rad + m.two_pi_dt_s * out.tremor_frequency_Hz);
  s.buzz_envelope = approach(s.buzz_envelope, state == RoleState::kS2, m.fade_step);
  s.tremor_envelope = approach(s.tremor_envelope, state == RoleState::kS3, m.fade_step);
  out.buzz_gain = smoothstep(s.buzz_envelope);
  out.tremor_gain = smoothstep(s.tremor_envelope);
  out.cue_y_N = m.params.buzz_amplitude_N * out.buzz_gain * std::sin(s.buzz_phase_rad) +
                m.params.tremor_amplitude_N * out.tremor_gain * std::sin(s.tremor_phase_rad);
  return out;
}

}  // namespace hb::haptics
