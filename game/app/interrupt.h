#pragma once
// SIGINT and SIGTERM end a run cleanly: the loop stops at the end of the
// tick, the outputs are flushed with whole rows, the summary says
// "interrupted", and the program exits with 130.

#include "game/app/exit_status.h"

namespace hb::game::app {

// installs the handlers (idempotent)
void catch_interrupts() noexcept;

// a signal arrived; async-signal-safe to set, cheap to read every tick
bool interrupted() noexcept;

}  // namespace hb::game::app
