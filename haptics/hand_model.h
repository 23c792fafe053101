#pragma once
// A hand holding the stylus, as a mass-damper-spring in device coordinates.
//
// In force mode a script gives the hand's voluntary force (the simulated
// player has an arm of its own, haptics/arm_model.h); the hand then moves
// under that force plus the force the device renders, so a relaxed hand (no
// voluntary force) is pulled to NIP by the HIP-NIP spring, as a person's
// relaxed hand is. Parameters and their sources: docs/model.md "The hand".

#include <Eigen/Core>

namespace hb::haptics {

struct HandParams {
  // effective mass of fingers, hand and the stylus at the grip point
  double mass_kg = 0.3;
  // viscous damping of a relaxed pen grip
  double damping_Ns_per_m = 4.0;
  // pull toward the rest position; zero lets the springs alone place the hand
  double stiffness_N_per_m = 0.0;
  // the device workspace mapping: metres of stylus travel per board unit
  double m_per_u = 0.0025;
};

struct HandState {
  Eigen::Vector2d position_u{0.0, 0.0};
  Eigen::Vector2d velocity_u_per_s{0.0, 0.0};
  Eigen::Vector2d rest_u{0.0, 0.0};
};

// One tick of semi-implicit Euler; forces in N, the state in board units.
void hand_step(const HandParams& params, HandState& state, const Eigen::Vector2d& voluntary_N,
               const Eigen::Vector2d& device_N, double dt_s) noexcept;

}  // namespace hb::haptics
