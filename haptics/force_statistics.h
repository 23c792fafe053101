#pragma once
// Statistics of the user's force for the role-exchange thresholds
// tau_L = mu_F - sigma_F and tau_U = mu_F + sigma_F (thesis L314-318, L440-446).
//
// Two estimators, both O(1) per sample and free of heap allocation:
// - RunningMoments: Welford's exact mean and standard deviation of every sample
//   of a recorded game (the calibration game of experiment I, L312-318, and the
//   practice game of experiment II, L533);
// - ForgettingMoments: an exponentially forgetting mean and variance with a
//   time constant, for the thresholds that adapt as play goes on (L438).
// The magnitudes fed in are the ones the policies compare with the thresholds
// (docs/roles.md, "What is compared"): |F_HIP,x|, |F_HIP,z| and |F_HIP|.

#include <cstdint>

#include <Eigen/Core>

namespace hb::haptics {

struct ForceThresholds {
  double low_N = 0.0;   // tau_L
  double high_N = 0.0;  // tau_U
};

// Welford's running moments; sigma is the population deviation (divide by n):
// a game holds tens of thousands of samples, so n or n-1 differ by < 1e-4
struct RunningMoments {
  std::int64_t count = 0;
  double mean_N = 0.0;
  double m2_N2 = 0.0;  // sum of squared deviations from the running mean
};

void moments_add(RunningMoments& m, double value_N) noexcept;
double moments_sigma_N(const RunningMoments& m) noexcept;

// a calibration game: per-axis magnitudes for experiment I's per-axis FSMs and
// the 2-D norm for experiment II's single FSM; non-finite samples are counted
// and skipped
struct ForceCalibration {
  RunningMoments abs_x;
  RunningMoments abs_z;
  RunningMoments norm;
  std::int64_t bad_samples = 0;
};

// one tick of the calibration game: f_hip_N = K_HN (HIP - NIP), index 0 x, 1 z
void calibration_add(ForceCalibration& c, const Eigen::Vector2d& f_hip_N) noexcept;

// exponential forgetting: each sample has weight alpha = 1 - exp(-dt / T)
struct ForgettingMoments {
  double mean_N = 0.0;
  double variance_N2 = 0.0;
};

// alpha for a time constant; throws std::invalid_argument unless 0 < dt, T finite
double forgetting_alpha(double time_constant_s, double dt_s);
ForgettingMoments forgetting_seed(double mean_N, double sigma_N) noexcept;
void forgetting_add(ForgettingMoments& m, double alpha, double value_N) noexcept;
ForceThresholds forgetting_thresholds(const ForgettingMoments& m) noexcept;

}  // namespace hb::haptics
