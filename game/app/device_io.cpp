#include "game/app/device_io.h"

namespace hb::game::app {

TickOutput play_tick(const ServoParams& params, ServoState& state, const DeviceIo& io) noexcept {
  if (io.onlooker != nullptr) io.onlooker->observe(state.view);
  const TickInput input{io.stylus->read_position_u(state.tick)};
  TickOutput out = servo_step(params, state, input);
  io.stylus->write_force_N(out.sample.roles.f_out_N);
  return out;
}

const char* input_missing(const DeviceIo& io, std::int64_t tick) noexcept {
  return io.stylus->has_input(tick) ? "" : "the stylus has no more input (a replayed log ended)";
}

}  // namespace hb::game::app
