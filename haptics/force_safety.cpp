#include "haptics/force_safety.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace hb::haptics {

ForceSafetyParams make_force_safety_params(const DeviceLimits& limits, double ramp_time_s,
                                           double dt_s) {
  assert(std::isfinite(limits.peak_force_N) && limits.peak_force_N >= 0.0);
  assert(ramp_time_s >= 0.0 && dt_s > 0.0);
  ForceSafetyParams p;
  p.peak_force_N = limits.peak_force_N;
  p.ramp_time_s = ramp_time_s;
  p.ramp_ticks = std::llround(ramp_time_s / dt_s);
  return p;
}

double ramp_fraction(std::int64_t tick, std::int64_t ramp_ticks) noexcept {
  if (ramp_ticks <= 0 || tick >= ramp_ticks) return 1.0;
  const double s =
      static_cast<double>(std::max<std::int64_t>(tick, 0)) / static_cast<double>(ramp_ticks);
  return s * s * (3.0 - 2.0 * s);
}

ForceSafetyOutput force_safety_step(const ForceSafetyParams& params, ForceSafetyState& state,
                                    const Eigen::Vector3d& requested_N) noexcept {
  ForceSafetyOutput out;
  out.allowed_N = params.peak_force_N * ramp_fraction(state.tick, params.ramp_ticks);
  // saturate: a run longer than 2^63 ticks keeps its full allowance
  if (state.tick < params.ramp_ticks) ++state.tick;

  if (!requested_N.allFinite()) {
    out.bad_number = true;
    ++state.bad_numbers;
    return out;
  }
  const double norm = requested_N.norm();
  if (norm > out.allowed_N) {
    // scale along the same direction; norm > allowed >= 0 so the division is safe
    out.force_N = requested_N * (out.allowed_N / norm);
    out.clamped = true;
    ++state.clamped_ticks;
    return out;
  }
  out.force_N = requested_N;
  return out;
}

}  // namespace hb::haptics
