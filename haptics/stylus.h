#pragma once
// Anything that moves the HIP each tick and receives the rendered force: a
// scripted stylus, the simulated player, a network device, a replayed log.
// The runners call it around the servo step, which never sees it.

#include <cstdint>

#include <Eigen/Core>

namespace hb::haptics {

// what a device can render and reach; defaults and their sources in
// docs/devices.md
struct DeviceLimits {
  // half the usable travel along each board axis (x, z), device millimetres
  Eigen::Vector2d workspace_half_mm{100.0, 100.0};
  // the force the device may render for a moment, and for a long time (N)
  // defaults: the Phantom Premium 1.5 of experiment II, CHAI3D's figures
  // (docs/devices.md); the continuous force has no source
  double peak_force_N = 8.5;
  double continuous_force_N = 1.4;
  // the stiffest virtual spring the device renders stably (N/m)
  double max_stiffness_N_per_m = 800.0;
};

class Stylus {
 public:
  virtual ~Stylus() = default;
  // the HIP position (x, z) in board units for servo tick `tick`; called
  // once per tick, in order, from the servo thread
  virtual Eigen::Vector2d read_position_u(std::int64_t tick) noexcept = 0;
  // the force rendered to the hand at the end of the tick: x and z in the
  // board plane, y vertical (the vibrotactile cues), in N
  virtual void write_force_N(const Eigen::Vector3d& force_N) noexcept = 0;
  // whether there is a position for servo tick `tick`: a device and a script
  // always have one (a script holds its last row); a replayed log ends
  virtual bool has_input(std::int64_t tick) const noexcept {
    (void)tick;
    return true;
  }
  virtual DeviceLimits limits() const noexcept { return {}; }
};

}  // namespace hb::haptics
