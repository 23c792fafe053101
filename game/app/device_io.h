#pragma once
// The device's side of a tick, done by every runner (batch, real time,
// scenario) around the pure servo step, which never sees a device.

#include <cstdint>

#include "game/player/game_view.h"
#include "game/servo.h"
#include "haptics/stylus.h"

namespace hb::game::app {

// the device a run plays with: the stylus that gives the HIP and takes the
// force, and the eyes that see the view (the simulated player), or none
struct DeviceIo {
  haptics::Stylus* stylus = nullptr;
  player::Onlooker* onlooker = nullptr;
};

// one tick with the device's I/O around the pure step, as every runner does
// it: the player sees the view of the tick's start, the device gives the HIP,
// the step runs, and its force goes back to the device
TickOutput play_tick(const ServoParams& params, ServoState& state, const DeviceIo& io) noexcept;

// why the stylus has no input for the tick about to be played ("" if it has)
const char* input_missing(const DeviceIo& io, std::int64_t tick) noexcept;

}  // namespace hb::game::app
