#include "game/app/replay_stylus.h"

#include "game/app/log_reader.h"
#include "game/frame_state.h"
#include "game/input_error.h"
#include "game/servo.h"

namespace hb::game::app {

ReplayStylus::ReplayStylus(const std::string& log_path, double dt_s) {
  const std::vector<FrameState> rows = read_frame_states(log_path);
  hip_u_.reserve(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    // a log with a gap (a real-time run that dropped rows) cannot be replayed
    const double expected_s = tick_time_s(static_cast<std::int64_t>(k), dt_s);
    if (rows[k].t_s != expected_s) {
      throw InputError(log_path, static_cast<int>(k) + 2, "t",
                       "a replay needs one row per tick from t = 0: expected " +
                           std::to_string(expected_s) + " s, got " + std::to_string(rows[k].t_s));
    }
    hip_u_.push_back(rows[k].hip_u);
  }
}

Eigen::Vector2d ReplayStylus::read_position_u(std::int64_t tick) noexcept {
  // the runners ask has_input first; past the end the last row is held
  const auto k = static_cast<std::size_t>(tick);
  return k < hip_u_.size() ? hip_u_[k] : hip_u_.back();
}

bool ReplayStylus::has_input(std::int64_t tick) const noexcept {
  return tick >= 0 && static_cast<std::size_t>(tick) < hip_u_.size();
}

}  // namespace hb::game::app
