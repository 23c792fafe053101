#pragma once
// The simulated player's decisions tick by tick (`run --player-trace PATH`):
// where it believes the ball is (its zone), what its hand does (its stance)
// and what that rests on, beside the 1 kHz log and on the same ticks. Written
// under a temporary name and renamed into place when the run ends, like the
// log. Columns: docs/simulated-player.md, "The trace".

#include <string>

#include "game/app/atomic_file.h"
#include "game/player/simulated_player.h"

namespace hb::game::app {

class PlayerTrace {
 public:
  // throws InputError naming `path` when it cannot be created
  PlayerTrace(std::string path, const player::SimulatedPlayer& player);
  // one row: the player's state after the tick at t_s
  void write(double t_s) noexcept;
  void commit() { file_.commit(); }

 private:
  AtomicFile file_;
  const player::SimulatedPlayer& player_;
};

const char* zone_name(player::PlayZone zone) noexcept;
const char* stance_name(player::PlayMode stance) noexcept;

}  // namespace hb::game::app
