#include "haptics/force_statistics.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hb::haptics {

void moments_add(RunningMoments& m, double value_N) noexcept {
  ++m.count;
  const double delta = value_N - m.mean_N;
  m.mean_N += delta / static_cast<double>(m.count);
  m.m2_N2 += delta * (value_N - m.mean_N);
}

double moments_sigma_N(const RunningMoments& m) noexcept {
  if (m.count == 0) return 0.0;
  return std::sqrt(m.m2_N2 / static_cast<double>(m.count));
}

void calibration_add(ForceCalibration& c, const Eigen::Vector2d& f_hip_N) noexcept {
  if (!f_hip_N.allFinite()) {
    ++c.bad_samples;
    return;
  }
  moments_add(c.abs_x, std::abs(f_hip_N.x()));
  moments_add(c.abs_z, std::abs(f_hip_N.y()));
  moments_add(c.norm, f_hip_N.norm());
}

double forgetting_alpha(double time_constant_s, double dt_s) {
  if (!std::isfinite(dt_s) || dt_s <= 0.0) {
    throw std::invalid_argument("dt_s = " + std::to_string(dt_s) + " must be positive");
  }
  if (!std::isfinite(time_constant_s) || time_constant_s <= 0.0) {
    throw std::invalid_argument("adapt_time_constant_s = " + std::to_string(time_constant_s) +
                                " must be positive and finite");
  }
  return -std::expm1(-dt_s / time_constant_s);
}

ForgettingMoments forgetting_seed(double mean_N, double sigma_N) noexcept {
  return {mean_N, sigma_N * sigma_N};
}

// the incremental exponentially weighted variance (West 1979): exact for the
// weights alpha (1 - alpha)^k, with the seed as the weight of the past
void forgetting_add(ForgettingMoments& m, double alpha, double value_N) noexcept {
  const double delta = value_N - m.mean_N;
  m.mean_N += alpha * delta;
  m.variance_N2 = (1.0 - alpha) * (m.variance_N2 + alpha * delta * delta);
}

ForceThresholds forgetting_thresholds(const ForgettingMoments& m) noexcept {
  const double sigma = std::sqrt(m.variance_N2);
  return {m.mean_N - sigma, m.mean_N + sigma};
}

}  // namespace hb::haptics
