#pragma once
// Role-exchange policies: who leads is a pair of stiffnesses (K_HN, K_CN) set
// by a four-state machine driven by the user's force (thesis §3.3.1 L264-283,
// §3.4.1 L436-453). Every choice the thesis leaves open is argued in
// docs/roles.md.
//
// Per tick: role_step(model, state, {f_hip_N}) with F_HIP = K_HN (HIP - NIP) of
// the tick just computed; its stiffness output is the one for the next tick.
// The same step runs the constant NG and EC conditions, so the servo step
// always calls one role step.

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "haptics/force_statistics.h"
#include "haptics/negotiation.h"

namespace hb::haptics {

// thesis Figures 3.4 and 3.14; the value is the state number 1..4 of the log
enum class RoleState : std::uint8_t { kS1 = 1, kS2 = 2, kS3 = 3, kS4 = 4 };

// kConstant: NG and EC; kFsm: RE and VHC
enum class PolicyKind : std::uint8_t { kConstant, kFsm };

// kPerAxis: two FSMs on |F_x| and |F_z| (thesis L281); kNorm: one FSM on |F|
enum class FsmLayout : std::uint8_t { kPerAxis, kNorm };

// kFixed: tau_L, tau_U constant for the run; kAdaptive: mu_F -+ sigma_F as play goes on
enum class ThresholdMode : std::uint8_t { kFixed, kAdaptive };

// who caused a state change: S1->S2 the human hands control over, S3->S4 the
// human takes it over (the role exchanges); S2->S3 and S4->S1 end a ramp
enum class RoleInitiator : std::uint8_t { kNone, kHumanHandover, kHumanTakeover, kTimer };

struct StiffnessPair {
  double k_hn_N_per_u = 0.0;
  double k_cn_N_per_u = 0.0;
};

// thesis L268, L275: the window of the role-exchange rule
inline constexpr double kRoleWindow_s = 0.5;
// project choice: 30 s forgetting, 60 windows, shorter than a 4-target trial (docs/roles.md)
inline constexpr double kAdaptTimeConstant_s = 30.0;
// project fallback when no practice game seeds the estimator: inside the 0-4 N of L222
inline constexpr double kSeedMean_N = 1.0;
// project fallback seed sigma: tau_L = 0.5 N, tau_U = 1.5 N
inline constexpr double kSeedSigma_N = 0.5;
// ring capacity: 2 s at 1 kHz, four thesis windows; longer windows are rejected
inline constexpr int kWindowCapacity_ticks = 2048;

struct RoleParams {
  PolicyKind policy = PolicyKind::kFsm;
  FsmLayout layout = FsmLayout::kNorm;
  ThresholdMode thresholds = ThresholdMode::kAdaptive;
  // S1 and S3 stiffnesses; S2 and S4 ramp linearly between them (L279,
  // L453). No defaults: a task gives its own (the board game's per game and
  // condition: game/role_tables.h); compile_role_model refuses zeros
  StiffnessPair human_end{};
  StiffnessPair robot_end{};
  // the state a constant policy reports (NG: S1, EC: S3; docs/roles.md)
  RoleState constant_state = RoleState::kS1;
  double window_s = kRoleWindow_s;
  // an exchange needs strictly more than this share of the window's ticks
  double window_fraction = 0.0;
  double transition_s = 0.0;
  // kFixed: per axis (index 0 x, 1 z); the norm layout uses index 0
  Eigen::Vector2d tau_low_N{0.5, 0.5};
  Eigen::Vector2d tau_high_N{1.5, 1.5};
  // kAdaptive: the seed (a practice game's statistics, or the fallback)
  double seed_mean_N = kSeedMean_N;
  double seed_sigma_N = kSeedSigma_N;
  double adapt_time_constant_s = kAdaptTimeConstant_s;
  // adapt on samples taken in S1 only (not while the robot leads or K ramps)
  bool adapt_only_in_s1 = true;
};

// per-tick constants, computed once from validated params (like b2StepContext)
struct RoleModel {
  RoleParams params;
  int channels = 1;          // FSMs: 2 per axis, 1 on the norm
  int window_ticks = 500;    // window_s / dt_s
  int required_ticks = 401;  // the least count that is "more than" the fraction
  int transition_ticks = 750;
  double adapt_alpha = 0.0;  // forgetting weight per sample
  // ramp increments per tick from S1 toward S3
  double dk_hn_N_per_u_per_tick = 0.0;
  double dk_cn_N_per_u_per_tick = 0.0;
};

// a ring of per-tick flags (bit 0: below tau_L, bit 1: above tau_U) with counts
struct ForceWindow {
  std::array<std::uint8_t, kWindowCapacity_ticks> flags{};
  int head = 0;
  int filled = 0;
  int below = 0;
  int above = 0;
};

struct RoleChannel {
  RoleState state = RoleState::kS1;
  int ticks_in_state = 0;
  ForceWindow window;
  // kFixed: the thresholds in force (the params' until a calibration sets them)
  ForceThresholds fixed;
  // kAdaptive: the estimator (seeded from the params or a calibration)
  ForgettingMoments moments;
};

struct RolePolicyState {
  std::array<RoleChannel, 2> channel;
  // ticks whose force was NaN or Inf (taken as neither below nor above)
  std::int64_t bad_numbers = 0;
};

struct RoleInput {
  // F_HIP = K_HN (HIP - NIP): negotiation_step's f_hip_N, index 0 x, 1 z
  Eigen::Vector2d f_hip_N{0.0, 0.0};
};

struct RoleEvent {
  bool changed = false;
  RoleState from = RoleState::kS1;
  RoleState to = RoleState::kS1;
  RoleInitiator initiator = RoleInitiator::kNone;
  // true for S1->S2 and S3->S4 only: the exchanges the user initiates
  bool exchange = false;
};

struct RoleOutput {
  // the stiffnesses for the next tick
  Stiffness stiffness;
  // per axis; under the norm layout both entries are the one FSM's
  std::array<RoleState, 2> state{RoleState::kS1, RoleState::kS1};
  // per channel: under the norm layout only event[0] is used (count that one)
  std::array<RoleEvent, 2> event{};
  int channels = 1;
  // what was compared: |F_x|, |F_z| per axis, or |F| in both entries
  Eigen::Vector2d user_force_N{0.0, 0.0};
  // thresholds in force at this tick (zero under a constant policy)
  Eigen::Vector2d tau_low_N{0.0, 0.0};
  Eigen::Vector2d tau_high_N{0.0, 0.0};
  // ticks of the window below tau_L / above tau_U over the window length
  Eigen::Vector2d fraction_below{0.0, 0.0};
  Eigen::Vector2d fraction_above{0.0, 0.0};
  // control shares K/(K_HN + K_CN) per axis of the stiffness output
  Eigen::Vector2d robot_level{0.0, 0.0};
  Eigen::Vector2d human_level{1.0, 1.0};
  // the role-indication icons (L495-499): the mean of the axes, in [0, 1]
  double robot_icon_level = 0.0;
  double human_icon_level = 1.0;
};

// --thresholds LOW,HIGH: fix both thresholds on every axis for the whole run
void fix_thresholds(RoleParams& p, double low_N, double high_N) noexcept;

// what a calibration set: the thresholds in force after it, per axis
struct CalibrationResult {
  // false: no finite sample was recorded, the thresholds in force stay
  bool applied = false;
  Eigen::Vector2d tau_low_N{0.0, 0.0};
  Eigen::Vector2d tau_high_N{0.0, 0.0};
};

// the one calibration rule (thesis L316-318, L440-446; docs/roles.md): after
// a calibration or practice game, tau_L = mu - sigma and tau_U = mu + sigma
// of the game's compared magnitudes, unclamped: per axis (kPerAxis) or on the
// norm under kFixed; under kAdaptive the norm's mu and sigma seed the
// estimator. The state restarts in S1 with fresh windows; the params are not
// touched. Without samples the thresholds in force are kept. No allocation,
// no exception: it runs inside the servo step.
CalibrationResult apply_calibration(const RoleModel& m, RolePolicyState& s,
                                    const ForceCalibration& c) noexcept;

// validates and precomputes; throws std::invalid_argument naming the field
RoleModel compile_role_model(const RoleParams& p);

RolePolicyState initial_role_state(const RoleModel& m) noexcept;

// one servo tick: no allocation, no exception
RoleOutput role_step(const RoleModel& m, RolePolicyState& s, const RoleInput& in) noexcept;

// the stiffness pair of a state after ticks_in_state ticks in it (S2, S4 ramp)
StiffnessPair state_stiffness(const RoleModel& m, RoleState st, int ticks_in_state) noexcept;

}  // namespace hb::haptics
