#pragma once
// `--stylus replay:LOG.csv`: moves the HIP as a recorded run's log says, one
// row per tick, whatever stylus recorded it. Since the servo step is a pure
// function of its params, its state and the HIP, a replay with the recording's
// options reproduces its log byte for byte (docs/stylus-scripts.md, "Replay").

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "haptics/stylus.h"

namespace hb::game::app {

class ReplayStylus final : public haptics::Stylus {
 public:
  // reads the log's hip_x and hip_z columns; throws InputError naming the
  // file, the line and the column when it is no log of consecutive ticks
  ReplayStylus(const std::string& log_path, double dt_s);
  Eigen::Vector2d read_position_u(std::int64_t tick) noexcept override;
  void write_force_N(const Eigen::Vector3d& force_N) noexcept override { (void)force_N; }
  bool has_input(std::int64_t tick) const noexcept override;
  std::size_t ticks() const noexcept { return hip_u_.size(); }

 private:
  std::vector<Eigen::Vector2d> hip_u_;
};

}  // namespace hb::game::app
