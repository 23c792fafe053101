#pragma once
// The haptic negotiation model (thesis §3.1 L209-224, §3.2.2 L247-258).
//
// Three massless points in the board plane: HIP (the human's stylus), CIP (the
// controller's point) and NIP (the negotiated point). Springs HIP-NIP (K_HN)
// and CIP-NIP (K_CN) and the spring K_ON between NIP and the ball hold NIP in
// static equilibrium; the ball is pulled by K_ON and slowed by the damper
// D_ON. A PD controller moves CIP along the controller's path. Units and the
// reading of Appendix A are derived in docs/model.md.
//
// Vectors are (x, z) in board units; index 0 is x, index 1 is z. Stiffnesses
// are per axis, since the experiment-I policy changes them per axis.

#include <cstdint>

#include <Eigen/Core>

#include "haptics/servo_period.h"

namespace hb::haptics {

struct NegotiationParams {
  // docs/model.md "Reading of Appendix A": Table A.3 K_p,ON = 0.5 read as N/u
  double k_on_N_per_u = 0.5;
  // Table A.3 K_d,ON = 0.0015 per tick, times the ball mass: 0.4 * 1.5
  double d_on_Ns_per_u = 0.6;
  // Table A.3 K_p,CT = 5e-6 per tick^2 = 5 s^-2 (mass-normalised PD)
  double kp_ct_per_s2 = 5.0;
  // Table A.3 K_d,CT = 3.5e-3 per tick = 3.5 s^-1
  double kd_ct_per_s = 3.5;
  // the servo period: kServoPeriod_s, not a copy (the application reads
  // it here; one value, no storage)
  static constexpr double dt_s = kServoPeriod_s;
};

// the stiffnesses in force at this tick (the role policy changes them)
struct Stiffness {
  Eigen::Vector2d k_hn_N_per_u{0.25, 0.25};
  Eigen::Vector2d k_cn_N_per_u{0.25, 0.25};
};

struct NegotiationState {
  Eigen::Vector2d cip_u{0.0, 0.0};
  Eigen::Vector2d cip_velocity_u_per_s{0.0, 0.0};
  Eigen::Vector2d nip_u{0.0, 0.0};
  // ticks whose inputs or outputs held a NaN or Inf (forces were zeroed)
  std::int64_t bad_numbers = 0;
};

struct NegotiationInput {
  Eigen::Vector2d hip_u{0.0, 0.0};
  Eigen::Vector2d ball_u{0.0, 0.0};
  Eigen::Vector2d ball_velocity_u_per_s{0.0, 0.0};
  // the point of the controller's path that CIP is steered toward
  Eigen::Vector2d path_point_u{0.0, 0.0};
  Stiffness stiffness;
};

struct NegotiationOutput {
  // forces on NIP from HIP, CIP and the ball; they sum to zero (equilibrium)
  Eigen::Vector2d f_hip_N{0.0, 0.0};
  Eigen::Vector2d f_cip_N{0.0, 0.0};
  Eigen::Vector2d f_ball_N{0.0, 0.0};
  // the force that drives the ball: the K_ON spring's pull alone
  Eigen::Vector2d f_drive_N{0.0, 0.0};
  // what Box2D applies to the ball: f_drive minus the D_ON damper
  Eigen::Vector2d f_on_ball_N{0.0, 0.0};
  // -F_HIP: the force rendered to the user's hand (x, z)
  Eigen::Vector2d f_render_N{0.0, 0.0};
  // false when a NaN or Inf was met and every force was set to zero
  bool finite = true;
};

// Initial state: CIP and NIP at the ball.
NegotiationState initial_negotiation_state(const Eigen::Vector2d& ball_u) noexcept;

// NIP where the three springs balance, per axis.
Eigen::Vector2d nip_equilibrium_u(const NegotiationParams& params, const Stiffness& stiffness,
                                  const Eigen::Vector2d& hip_u, const Eigen::Vector2d& cip_u,
                                  const Eigen::Vector2d& ball_u) noexcept;

// One servo tick: move CIP by the PD, place NIP, compute the forces.
NegotiationOutput negotiation_step(const NegotiationParams& params, NegotiationState& state,
                                   const NegotiationInput& input) noexcept;

}  // namespace hb::haptics
