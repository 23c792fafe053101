#pragma once
// The program's exit status (README "Exit status"): 0 success, 1 failure at
// run time, 2 bad input; 130 for an interrupt (128 + SIGINT).

namespace hb::game::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitBadInput = 2;
// SIGINT or SIGTERM ended the run, its outputs kept (game/app/interrupt.h)
inline constexpr int kExitInterrupted = 130;

}  // namespace hb::game::app
